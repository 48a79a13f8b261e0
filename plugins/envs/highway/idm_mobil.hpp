#pragma once
// The behaviour of highway-env's IDMVehicle: IDM for speed, MOBIL for lane changes, the
// lane-following controller for steering (IDMVehicle.act and change_lane_policy).

#include <span>
#include <vector>

#include "lane_occupancy.hpp"
#include "mthrl/driving/idm.hpp"
#include "mthrl/driving/lane_follower.hpp"
#include "road.hpp"
#include "vehicle.hpp"

namespace highway {

// Constants of the traffic model; defaults are highway-env 1.12.1's.
struct TrafficParams {
  mthrl::driving::IdmParams idm;  // idm.delta is replaced by each vehicle's own DELTA
  mthrl::driving::LaneFollowerParams follower;
  double politeness = 0.0;
  double lane_change_min_acc_gain = 0.2;         // [m/s^2]
  double lane_change_max_braking_imposed = 2.0;  // [m/s^2]
  double lane_change_delay = 1.0;                // [s]
};

// What an IDM vehicle sees while it decides: the road, every vehicle, the lane occupancy of the
// current frame, and the vehicles with a lane change in progress (kept up to date as targets
// change during the act phase, since later vehicles see earlier decisions).
struct TrafficContext {
  const TrafficParams& params;
  const Road& road;
  std::span<Vehicle> vehicles;
  const LaneOccupancy& occupancy;
  std::vector<int>& changing_lane;  // IDM vehicles with lane != target_lane, any order
};

// IDMVehicle.act for vehicle `index`: MOBIL (which may change its target lane), then the new
// steering and acceleration command. A crashed vehicle keeps its old command.
void act_idm(TrafficContext& context, int index);

// IDM acceleration of vehicle `follower` behind `leader` (-1: free road) as evaluated by vehicle
// `self` (its DELTA), with highway-env's target-speed rule. 0 when follower is -1.
double idm_acceleration_for(const TrafficContext& context, int self, int follower, int leader);

}  // namespace highway
