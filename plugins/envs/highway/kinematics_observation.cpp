#include "kinematics_observation.hpp"

#include <algorithm>
#include <cmath>

#include "mthrl/driving/math.hpp"

namespace highway {
namespace {

constexpr double kPerceptionDistance = 5.0 * kMaxSpeed;  // 200 m
constexpr int kOthers = kKinematicsRows - 1;

// lmap to [-1, 1] then clip, as normalize_obs does.
double normalise(double value, double lo, double hi) {
  return mthrl::driving::clip(mthrl::driving::lmap(value, lo, hi, -1, 1), -1, 1);
}

}  // namespace

KinematicsObservation kinematics_observation(const Simulation& sim, int observer) {
  const Vehicle& ego = sim.vehicle(observer);
  const LaneOccupancy& occupancy = sim.occupancy();
  const double ego_s = occupancy.local(ego.lane, observer).s;

  // Candidates (index, |lane distance|), kept in list order for the stable sort.
  struct Candidate {
    int index;
    double distance;
  };
  std::array<Candidate, kOthers> nearest{};
  int count = 0;
  const auto vehicles = sim.vehicles();
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const int index = static_cast<int>(i);
    if (index == observer) continue;
    const Vehicle& v = vehicles[i];
    const double dx = v.x - ego.x, dy = v.y - ego.y;
    if (!(std::sqrt(dx * dx + dy * dy) < kPerceptionDistance)) continue;
    const double ahead = occupancy.local(ego.lane, index).s - ego_s;
    if (!(-2 * kLength < ahead)) continue;
    // Insert into the running top-4 by |distance|; equal distances keep list order.
    const Candidate c{index, std::abs(ahead)};
    int pos = count;
    while (pos > 0 && c.distance < nearest[static_cast<std::size_t>(pos - 1)].distance) --pos;
    if (pos >= kOthers) continue;
    for (int k = std::min(count, kOthers - 1); k > pos; --k) {
      nearest[static_cast<std::size_t>(k)] = nearest[static_cast<std::size_t>(k - 1)];
    }
    nearest[static_cast<std::size_t>(pos)] = c;
    count = std::min(count + 1, kOthers);
  }

  const double y_range = 4.0 * sim.road().lane_count();
  const double v_range = 2 * kMaxSpeed;
  KinematicsObservation obs{};
  auto write_row = [&](int row, double x, double y, double vx, double vy) {
    float* out = &obs[static_cast<std::size_t>(row * kKinematicsFeatures)];
    out[0] = 1.0f;
    out[1] = static_cast<float>(normalise(x, -kPerceptionDistance, kPerceptionDistance));
    out[2] = static_cast<float>(normalise(y, -y_range, y_range));
    out[3] = static_cast<float>(normalise(vx, -v_range, v_range));
    out[4] = static_cast<float>(normalise(vy, -v_range, v_range));
  };
  write_row(0, ego.x, ego.y, ego.vx(), ego.vy());
  for (int k = 0; k < count; ++k) {
    const Vehicle& v = sim.vehicle(nearest[static_cast<std::size_t>(k)].index);
    write_row(k + 1, v.x - ego.x, v.y - ego.y, v.vx() - ego.vx(), v.vy() - ego.vy());
  }
  return obs;
}

}  // namespace highway
