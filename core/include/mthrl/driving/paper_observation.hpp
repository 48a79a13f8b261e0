#pragma once
// The paper's state (Eq. 19, as docs/paper-reading.md reads it), read from any DrivingScene so
// that every env offering it (highway, highd) computes the same 42 values:
//   ego:        [lane id, x, y, heading, vx, vy]
//   6 slots:    [presence, dx, dy, dheading, dvx, dvy] for the front and rear vehicle in the ego's
//               lane, the lane to its left (id - 1) and to its right (id + 1), in that order.
// A slot is present when the lane exists and its neighbour on that side (DrivingScene::neighbour)
// lies within dx in [-behind, ahead] = [-80, 160] m; dx is the difference of Frenet s on the
// ego's lane, dheading is wrapped to [-pi, pi). Missing slots are all zero.
//
// The normalised view maps each feature to about [-1, 1] and clips it:
//   lane id -> [-1, 1] over [0, n_lanes - 1]; x -> [-1, 1] over [0, road length];
//   y -> [-1, 1] over the road's width (from lane 0's outer edge, n_lanes x lane 0's width);
//   heading, dheading / pi; vx, vy, dvx, dvy / 40 m/s; dx / ahead; dy / (2 lane widths);
//   presence unchanged.

#include <array>
#include <span>

#include "mthrl/config/key_table.hpp"
#include "mthrl/export.hpp"
#include "mthrl/scene.hpp"

namespace mthrl::driving {

inline constexpr int kEgoFeatures = 6;
inline constexpr int kNeighbourSlots = 6;
inline constexpr int kNeighbourFeatures = 6;
inline constexpr int kPaperObservationSize = kEgoFeatures + kNeighbourSlots * kNeighbourFeatures;
// The velocity scale of the normalised view (highway-env's maximum speed) [m/s].
inline constexpr double kObservationSpeedScale = 40.0;

struct PaperObservationParams {
  double behind = 80.0;  // observation range behind the ego [m]
  double ahead = 160.0;  // ... and ahead [m]
};

using PaperObservation = std::array<double, kPaperObservationSize>;

// The raw state in physical units.
MTHRL_API PaperObservation paper_observation(const DrivingScene& scene,
                                             const PaperObservationParams& params);
// The normalised view of a raw state; `road_length` is the extent x is mapped over [m].
MTHRL_API void normalise_paper_observation(const PaperObservation& raw, const DrivingScene& scene,
                                           double road_length, const PaperObservationParams& params,
                                           std::span<float> out);

// The keys of PaperObservationParams: observation_behind, observation_ahead.
inline KeyTable<PaperObservationParams> paper_observation_keys() {
  using O = PaperObservationParams;
  return {
      KeySpec::real("observation_behind", &O::behind)
          .at_least(0)
          .doc("paper state range behind [m]"),
      KeySpec::real("observation_ahead", &O::ahead).above(0).doc("paper state range ahead [m]"),
  };
}

}  // namespace mthrl::driving
