#pragma once
// The paper's state (Eq. 19, as docs/paper-reading.md reads it): 42 values.
//   ego:        [lane id, x, y, heading, vx, vy]
//   6 slots:    [presence, dx, dy, dheading, dvx, dvy] for the front and rear vehicle in the ego's
//               lane, the lane to its left (id - 1) and to its right (id + 1), in that order.
// A slot is present when the lane exists and its nearest vehicle on that side (highway-env's
// neighbour rule, 1 m lane margin) lies within dx in [-80, 160] m; dx is measured along the
// ego's lane, dheading is wrapped to [-pi, pi). Missing slots are all zero.
//
// The normalised view maps each feature to about [-1, 1] and clips it:
//   lane id -> [-1, 1] over [0, n_lanes - 1]; x -> [-1, 1] over [0, road length];
//   y -> [-1, 1] over the road's width; heading, dheading / pi; vx, vy, dvx, dvy / 40 m/s;
//   dx / 160 m; dy / (2 lane widths); presence unchanged.

#include <array>
#include <span>

#include "simulation.hpp"

namespace highway {

inline constexpr int kEgoFeatures = 6;
inline constexpr int kNeighbourSlots = 6;
inline constexpr int kNeighbourFeatures = 6;
inline constexpr int kPaperObservationSize = kEgoFeatures + kNeighbourSlots * kNeighbourFeatures;

struct PaperObservationParams {
  double behind = 80.0;  // observation range behind the ego [m]
  double ahead = 160.0;  // ... and ahead [m]
};

using PaperObservation = std::array<double, kPaperObservationSize>;

// The raw state in physical units.
PaperObservation paper_observation(const Simulation& sim, const PaperObservationParams& params);
// The normalised view of a raw state.
void normalise_paper_observation(const PaperObservation& raw, const Road& road,
                                 const PaperObservationParams& params, std::span<float> out);

}  // namespace highway
