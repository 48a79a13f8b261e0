#include "mthrl/tracking/path_guidance_base.hpp"

#include "mthrl/tracking/ego_frame.hpp"
#include "mthrl/tracking/incremental_update.hpp"

namespace mthrl::tracking {

PathGuidanceBase::PathGuidanceBase(int option_count, const SamplingOptions& sampling,
                                   const EncodingOptions& encoding)
    : option_count_(option_count), sampling_(sampling), encoding_(encoding) {}

PathGuidanceBase::~PathGuidanceBase() = default;

void PathGuidanceBase::update(MotionGuidance& guidance, const DrivingScene& scene) const {
  reexpress(guidance, ego_origin(scene, guidance.frame.lane));
  guidance.observed = inverse(guidance, scene);
}

std::size_t PathGuidanceBase::encoding_size() const {
  return encoded_size(option_count_, sampling_.points);
}

void PathGuidanceBase::encode(const MotionGuidance& guidance, std::span<float> out) const {
  encode_guidance(guidance, option_count_, sampling_.points, encoding_, out);
}

}  // namespace mthrl::tracking
