#include "inverting_gradients.hpp"

namespace mthrl::pac {

void invert_gradients(nn::Matrix& ascent, nn::ConstMatrixRef<float> p, float p_min, float p_max) {
  const float inv_range = 1.0f / (p_max - p_min);
  for (Eigen::Index i = 0; i < ascent.rows(); ++i) {
    for (Eigen::Index j = 0; j < ascent.cols(); ++j) {
      float& g = ascent(i, j);
      g *= g > 0 ? (p_max - p(i, j)) * inv_range : (p(i, j) - p_min) * inv_range;
    }
  }
}

}  // namespace mthrl::pac
