#include "spawn.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mthrl/driving/math.hpp"
#include "simulation.hpp"

namespace highway {
namespace {

// Python's x % 1.0 (result in [0, 1)).
double python_mod1(double x) {
  double m = std::fmod(x, 1.0);
  if (m < 0) m += 1.0;
  return m;
}

Vehicle make_ego(const Road& road, int lane, double s, double speed, const EgoModel& model) {
  Vehicle v;
  road.lane(lane).position(s, 0, &v.x, &v.y);
  v.heading = road.lane(lane).heading();
  v.speed = speed;
  place_vehicle(road, &v);
  model.apply_to(v);
  return v;
}

// An IDMVehicle as its constructor and randomize_behavior() make it.
Vehicle make_idm(const Road& road, int lane, double s, double speed, mthrl::rl::Rng& random) {
  Vehicle v;
  road.lane(lane).position(s, 0, &v.x, &v.y);
  v.heading = road.lane(lane).heading();
  v.speed = speed;
  place_vehicle(road, &v);
  v.behaviour = Behaviour::kIdm;
  v.has_target_speed = true;
  v.target_speed = speed;
  v.timer = python_mod1((v.x + v.y) * mthrl::driving::kPi);
  v.delta = random.uniform(3.5, 4.5);
  return v;
}

// A stretch of lane where vehicle centres may go.
struct Segment {
  double from, to;
  double length() const { return std::max(to - from, 0.0); }
};

// The free segments of a lane: the whole window, minus +-spacing around the ego in its lane.
std::vector<Segment> free_segments(bool ego_lane, double ego_s, double lo, double hi,
                                   double spacing) {
  std::vector<Segment> segments = {{lo, hi}};
  if (ego_lane) segments = {{lo, ego_s - spacing}, {ego_s + spacing, hi}};
  std::erase_if(segments, [](const Segment& s) { return s.to < s.from; });
  return segments;
}

int capacity_of(const std::vector<Segment>& segments, double spacing) {
  double free = 0;
  for (const Segment& s : segments) free += s.length();
  return segments.empty() ? 0 : static_cast<int>(std::floor(free / spacing)) + 1;
}

// m centres at least `spacing` apart, uniform over the configurations of the segments laid end
// to end (order statistics of m uniforms, shifted by i * spacing).
std::vector<double> place_in_segments(int m, const std::vector<Segment>& segments, double spacing,
                                      mthrl::rl::Rng& random) {
  double free = 0;
  for (const Segment& s : segments) free += s.length();
  std::vector<double> u(static_cast<std::size_t>(m));
  for (double& x : u) x = random.uniform(0, free - (m - 1) * spacing);
  std::sort(u.begin(), u.end());
  std::vector<double> centres;
  for (int i = 0; i < m; ++i) {
    double c = u[static_cast<std::size_t>(i)] + i * spacing;
    for (const Segment& s : segments) {
      if (c <= s.length() || &s == &segments.back()) {
        centres.push_back(s.from + std::min(c, s.length()));
        break;
      }
      c -= s.length();
    }
  }
  return centres;
}

}  // namespace

int PaperTraffic::vehicle_count(int lanes) const {
  const double mean_speed = 0.5 * (speed_min + speed_max);
  const double density = vc_ratio * capacity / 3600.0 / mean_speed;  // vehicles / m / lane
  const double count = density * (spawn_behind + spawn_ahead) * lanes;
  // Saturates, so that the config check refuses a huge (or .inf) V/C or capacity by its count
  // instead of overflowing std::lround.
  if (!(count < std::numeric_limits<int>::max())) return std::numeric_limits<int>::max();
  return static_cast<int>(std::lround(count));
}

int PaperTraffic::max_vehicle_count(int lanes) const {
  const double spacing = kLength + min_gap;
  int total = 0;
  for (int lane = 0; lane < lanes; ++lane) {
    total += capacity_of(
        free_segments(lane == 0, spawn_behind, 0, spawn_behind + spawn_ahead, spacing), spacing);
  }
  return total;
}

std::vector<Vehicle> spawn_highway_env(const Road& road, const HighwayEnvTraffic& t,
                                       const EgoModel& ego_model, mthrl::rl::Rng& random) {
  const int lanes = road.lane_count();
  const double lane_factor = std::exp(-5.0 / 40 * lanes);
  std::vector<Vehicle> vehicles;
  // create_random: x0 = farthest s so far (or 3 offsets), plus offset U(0.9, 1.1).
  auto next_s = [&](int lane, double speed, double spacing) {
    const double offset = spacing * (12 + 1.0 * speed) * lane_factor;
    double s = 3 * offset;
    if (!vehicles.empty()) {
      s = road.lane(lane).local(vehicles[0].x, vehicles[0].y).s;
      for (const Vehicle& v : vehicles) s = std::max(s, road.lane(lane).local(v.x, v.y).s);
    }
    return s + offset * random.uniform(0.9, 1.1);
  };
  const int ego_lane = t.initial_lane >= 0 ? t.initial_lane : random.uniform_int(lanes);
  vehicles.push_back(make_ego(road, ego_lane, next_s(ego_lane, t.ego_speed, t.ego_spacing),
                              t.ego_speed, ego_model));
  for (int i = 0; i < t.vehicles_count; ++i) {
    const int lane = random.uniform_int(lanes);
    const double limit = road.lane(lane).speed_limit();
    const double speed = random.uniform(0.7 * limit, 0.8 * limit);
    const double s = next_s(lane, speed, 1 / t.vehicles_density);
    Vehicle v = make_idm(road, lane, s, speed, random);
    v.check_collisions = t.others_check_collisions;
    vehicles.push_back(v);
  }
  return vehicles;
}

std::vector<Vehicle> spawn_paper(const Road& road, const PaperTraffic& t, const EgoModel& ego_model,
                                 mthrl::rl::Rng& random) {
  const int lanes = road.lane_count();
  const double spacing = kLength + t.min_gap;
  // The window starts at s = kLength so every vehicle is on the road (s >= 0).
  const double lo = kLength, ego_s = kLength + t.spawn_behind, hi = ego_s + t.spawn_ahead;
  const int ego_lane = random.uniform_int(lanes);
  std::vector<Vehicle> vehicles;
  vehicles.push_back(
      make_ego(road, ego_lane, ego_s, random.uniform(t.speed_min, t.speed_max), ego_model));

  // Lanes: uniform among the lanes that still have room.
  std::vector<std::vector<Segment>> segments;
  std::vector<int> room, count(static_cast<std::size_t>(lanes), 0);
  for (int lane = 0; lane < lanes; ++lane) {
    segments.push_back(free_segments(lane == ego_lane, ego_s, lo, hi, spacing));
    room.push_back(capacity_of(segments.back(), spacing));
  }
  // The env's configuration check guarantees the count fits (max_vehicle_count).
  const int n = t.vehicle_count(lanes);
  for (int i = 0; i < n; ++i) {
    std::vector<int> open;
    for (int lane = 0; lane < lanes; ++lane) {
      if (count[static_cast<std::size_t>(lane)] < room[static_cast<std::size_t>(lane)]) {
        open.push_back(lane);
      }
    }
    if (open.empty()) break;
    ++count[static_cast<std::size_t>(
        open[static_cast<std::size_t>(random.uniform_int(static_cast<int>(open.size())))])];
  }
  // Positions per lane, then speeds; vehicles listed lane by lane, rear to front.
  for (int lane = 0; lane < lanes; ++lane) {
    const auto l = static_cast<std::size_t>(lane);
    for (double s : place_in_segments(count[l], segments[l], spacing, random)) {
      vehicles.push_back(make_idm(road, lane, s, random.uniform(t.speed_min, t.speed_max), random));
    }
  }
  return vehicles;
}

}  // namespace highway
