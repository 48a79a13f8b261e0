#pragma once
// Initial traffic of an episode: highway-env's create_random spawning, or the paper's scenario.
//
// highway-env (highway-v0 / highway-fast-v0): the ego at 25 m/s, then every other vehicle in a
// random lane at U(0.7, 0.8) x the speed limit, each placed ahead of the farthest vehicle so far
// by spacing (12 + v) exp(-5 n_lanes / 40) U(0.9, 1.1): single file, all ahead of the ego.
//
// Paper: the ego and its surrounding vehicles in random lanes, ahead of AND behind the ego, with
// random speeds; the number of vehicles follows from a V/C ratio (see PaperTraffic).

#include <vector>

#include "mthrl/rl/rng.hpp"
#include "road.hpp"
#include "vehicle.hpp"

namespace highway {

struct HighwayEnvTraffic {
  int vehicles_count = 20;        // other vehicles
  double vehicles_density = 1.0;  // spacing = 1 / density
  double ego_spacing = 1.5;
  double ego_speed = 25.0;
  int initial_lane = -1;                // ego lane, -1 = random
  bool others_check_collisions = true;  // false in highway-fast-v0
};

// Capacity model: a lane carries at most `capacity` vehicles per hour; V/C = vc_ratio gives a flow
// q = vc_ratio * capacity, and at the mean initial speed v_m the density k = q / v_m vehicles per
// metre and lane. The spawn window [-spawn_behind, +spawn_ahead] around the ego then holds
// N = round(k * window * n_lanes) surrounding vehicles. Defaults: 2000 veh/h/lane, 15-25 m/s, a
// 800 m window on 3 lanes at V/C 0.3 -> 20 vehicles (highway-fast-v0's count).
struct PaperTraffic {
  double vc_ratio = 0.3;
  double capacity = 2000.0;  // vehicles per hour and lane
  double speed_min = 15.0, speed_max = 25.0;
  double spawn_behind = 200.0, spawn_ahead = 600.0;  // window around the ego [m]
  double min_gap = 10.0;  // bumper-to-bumper spacing at spawn, same lane [m]

  // Surrounding vehicles implied by the capacity model.
  int vehicle_count(int lanes) const;
  // The most surrounding vehicles the window can hold with min_gap spacing.
  int max_vehicle_count(int lanes) const;
};

// How the ego behaves in the traffic model (the parity switch).
struct EgoModel {
  bool has_target_speed = false;  // parity: no target speed (IDM for the ego uses 0)
  double target_speed = 18.0;     // used by other vehicles' MOBIL when has_target_speed
  bool clip_persists = true;      // parity: the speed clip edits the held command

  // Gives `ego` this model's fields (a spawned ego, or one read from a highway-env init CSV).
  void apply_to(Vehicle& ego) const {
    ego.has_target_speed = has_target_speed;
    ego.target_speed = target_speed;
    ego.clip_persists = clip_persists;
  }
};

// The ego (index 0, a plain vehicle) followed by IDM vehicles, lanes and directions set.
std::vector<Vehicle> spawn_highway_env(const Road& road, const HighwayEnvTraffic& traffic,
                                       const EgoModel& ego, mthrl::rl::Rng& random);
std::vector<Vehicle> spawn_paper(const Road& road, const PaperTraffic& traffic, const EgoModel& ego,
                                 mthrl::rl::Rng& random);

}  // namespace highway
