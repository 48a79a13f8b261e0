#pragma once
// The part every path-point guidance plugin shares: the incremental update (Eq. 5) and the
// encoding. A plugin derives from it and writes action_space_into(), build_into() and
// inverse_into(); update() relabels guidance.observed with the latter, in place.

#include "mthrl/export.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/guidance/encoding.hpp"
#include "mthrl/guidance/path_guidance.hpp"

namespace mthrl::guidance {

class MTHRL_API PathGuidanceBase : public Guidance {
 public:
  ~PathGuidanceBase() override;

  // Re-expresses the guidance about the ego (reexpress()) and sets observed = inverse(), in place:
  // no allocation once the guidance has been built.
  void update(MotionGuidance& guidance, const DrivingScene& scene) const override;
  std::size_t encoding_size() const override;
  void encode(const MotionGuidance& guidance, std::span<float> out) const override;
  // update() and encode() with one pass over the points (GuidanceEncoder::
  // reexpress_and_encode_points), relabelling before the one-hot is written.
  void update_and_encode(MotionGuidance& guidance, const DrivingScene& scene,
                         std::span<float> out) const override;

 protected:
  PathGuidanceBase(int option_count, const SamplingOptions& sampling,
                   const EncodingOptions& encoding);
  const SamplingOptions& sampling() const { return sampling_; }

 private:
  SamplingOptions sampling_;
  GuidanceEncoder encoder_;
};

}  // namespace mthrl::guidance
