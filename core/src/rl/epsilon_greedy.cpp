#include "mthrl/rl/epsilon_greedy.hpp"

#include <stdexcept>

namespace mthrl::rl {

int argmax(std::span<const double> values) {
  if (values.empty()) throw std::invalid_argument("rl::argmax: no values");
  int best = 0;
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (values[i] > values[best]) best = static_cast<int>(i);
  }
  return best;
}

int epsilon_greedy(std::span<const double> values, double epsilon, Rng& rng) {
  if (rng.bernoulli(epsilon)) return rng.uniform_int(static_cast<int>(values.size()));
  return argmax(values);
}

}  // namespace mthrl::rl
