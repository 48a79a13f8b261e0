#pragma once
// The part every path-point guidance plugin shares: the incremental update (Eq. 5) and the
// encoding. A plugin derives from it and writes action_space(), build() and inverse().

#include "mthrl/export.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/tracking/encoding.hpp"
#include "mthrl/tracking/path_guidance.hpp"

namespace mthrl::tracking {

class MTHRL_API PathGuidanceBase : public Guidance {
 public:
  ~PathGuidanceBase() override;

  // Re-expresses the guidance about the ego (reexpress()) and sets observed = inverse().
  void update(MotionGuidance& guidance, const DrivingScene& scene) const override;
  std::size_t encoding_size() const override;
  void encode(const MotionGuidance& guidance, std::span<float> out) const override;

 protected:
  PathGuidanceBase(int option_count, const SamplingOptions& sampling,
                   const EncodingOptions& encoding);
  const SamplingOptions& sampling() const { return sampling_; }

 private:
  int option_count_;
  SamplingOptions sampling_;
  EncodingOptions encoding_;
};

}  // namespace mthrl::tracking
