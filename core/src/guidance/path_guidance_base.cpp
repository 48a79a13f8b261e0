#include "mthrl/guidance/path_guidance_base.hpp"

#include "mthrl/guidance/ego_frame.hpp"
#include "mthrl/guidance/incremental_update.hpp"

namespace mthrl::guidance {

PathGuidanceBase::PathGuidanceBase(int option_count, const SamplingOptions& sampling,
                                   const EncodingOptions& encoding)
    : sampling_(sampling), encoder_(option_count, sampling.points, encoding) {}

PathGuidanceBase::~PathGuidanceBase() = default;

void PathGuidanceBase::update(MotionGuidance& guidance, const DrivingScene& scene) const {
  reexpress(guidance, ego_origin(scene, guidance.frame.lane));
  inverse_into(guidance, scene, guidance.observed);
}

void PathGuidanceBase::update_and_encode(MotionGuidance& guidance, const DrivingScene& scene,
                                         std::span<float> out) const {
  encoder_.reexpress_and_encode_points(guidance, ego_origin(scene, guidance.frame.lane), out);
  inverse_into(guidance, scene, guidance.observed);
  encoder_.encode_head(guidance, out);
}

std::size_t PathGuidanceBase::encoding_size() const { return encoder_.size(); }

void PathGuidanceBase::encode(const MotionGuidance& guidance, std::span<float> out) const {
  encoder_(guidance, out);
}

}  // namespace mthrl::guidance
