#include "mthrl/driving/paper_observation.hpp"

#include "mthrl/driving/math.hpp"

namespace mthrl::driving {

PaperObservation paper_observation(const DrivingScene& scene,
                                   const PaperObservationParams& params) {
  const VehicleState& ego = scene.ego();
  PaperObservation obs{};
  obs[0] = ego.lane;
  obs[1] = ego.x;
  obs[2] = ego.y;
  obs[3] = ego.heading;
  obs[4] = ego.vx();
  obs[5] = ego.vy();
  const double ego_s = scene.to_frenet(ego.lane, ego.x, ego.y).s;
  const int lanes[3] = {ego.lane, ego.lane - 1, ego.lane + 1};
  for (int k = 0; k < 3; ++k) {
    const Side sides[2] = {Side::kFront, Side::kRear};
    for (int side = 0; side < 2; ++side) {
      const std::optional<VehicleState> v = scene.neighbour(lanes[k], sides[side]);
      if (!v) continue;
      const double dx = scene.to_frenet(ego.lane, v->x, v->y).s - ego_s;
      if (dx < -params.behind || dx > params.ahead) continue;
      double* out =
          &obs[static_cast<std::size_t>(kEgoFeatures + (2 * k + side) * kNeighbourFeatures)];
      out[0] = 1;
      out[1] = dx;
      out[2] = v->y - ego.y;
      out[3] = wrap_to_pi(v->heading - ego.heading);
      out[4] = v->vx() - ego.vx();
      out[5] = v->vy() - ego.vy();
    }
  }
  return obs;
}

void normalise_paper_observation(const PaperObservation& raw, const DrivingScene& scene,
                                 double road_length, const PaperObservationParams& params,
                                 std::span<float> out) {
  const int lanes = scene.lane_count();
  const double width = scene.lane_width(0);
  double x0 = 0, y0 = 0;  // lane 0's centreline at its start
  scene.from_frenet(0, {0, 0}, &x0, &y0);
  const double y_low = y0 - width / 2;
  auto put = [&](std::size_t i, double v) { out[i] = static_cast<float>(clip(v, -1, 1)); };
  put(0, lanes > 1 ? lmap(raw[0], 0, lanes - 1, -1, 1) : 0.0);
  put(1, lmap(raw[1], 0, road_length, -1, 1));
  put(2, lmap(raw[2], y_low, y_low + lanes * width, -1, 1));
  put(3, raw[3] / kPi);
  put(4, raw[4] / kObservationSpeedScale);
  put(5, raw[5] / kObservationSpeedScale);
  for (int k = 0; k < kNeighbourSlots; ++k) {
    const std::size_t b = static_cast<std::size_t>(kEgoFeatures + k * kNeighbourFeatures);
    put(b + 0, raw[b + 0]);
    put(b + 1, raw[b + 1] / params.ahead);
    put(b + 2, raw[b + 2] / (2 * width));
    put(b + 3, raw[b + 3] / kPi);
    put(b + 4, raw[b + 4] / kObservationSpeedScale);
    put(b + 5, raw[b + 5] / kObservationSpeedScale);
  }
}

}  // namespace mthrl::driving
