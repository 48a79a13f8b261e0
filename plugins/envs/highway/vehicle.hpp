#pragma once
// One simulated vehicle: highway-env's Vehicle (plain kinematic, e.g. an RL-driven ego) or
// IDMVehicle (IDM longitudinal control + MOBIL lane changes + the lane-following controller).

#include <cmath>

#include "mthrl/driving/bicycle.hpp"

namespace highway {

// highway-env's Vehicle constants.
inline constexpr double kLength = 5.0;
inline constexpr double kWidth = 2.0;
inline constexpr double kMaxSpeed = 40.0;
inline constexpr double kMinSpeed = -40.0;

enum class Behaviour { kPlain, kIdm };

struct Vehicle {
  // --- Kinematic state (world frame) ---
  double x = 0, y = 0;
  double heading = 0;
  double speed = 0;
  double cos_heading = 1, sin_heading = 0;  // cached after every state change
  int lane = 0;                             // closest lane, updated after every step

  // --- Command ---
  // The command the vehicle holds until it acts again. highway-env clips it in place, so a clip
  // persists (clip_persists, the parity behaviour); otherwise each frame clips a copy.
  mthrl::driving::BicycleCommand command;
  mthrl::driving::BicycleCommand applied;  // what the last step integrated, after clipping
  bool clip_persists = true;

  // --- Collisions ---
  bool check_collisions = true;
  bool crashed = false;
  bool impact_pending = false;
  double impact_x = 0, impact_y = 0;

  // --- Behaviour (IDM vehicles only, except target_speed) ---
  Behaviour behaviour = Behaviour::kPlain;
  int target_lane = 0;
  // A plain highway-env Vehicle has no target speed; IDM evaluated for it then uses 0 (the
  // "ego quirk"). Vehicles with has_target_speed use target_speed.
  bool has_target_speed = false;
  double target_speed = 0;
  double delta = 4.0;  // IDM exponent, randomised in [3.5, 4.5] at spawn
  double timer = 0;    // seconds since the last MOBIL decision
  bool enable_lane_change = true;

  bool is_idm() const { return behaviour == Behaviour::kIdm; }
  double vx() const { return speed * cos_heading; }
  double vy() const { return speed * sin_heading; }
  // Calls f(name, field) on every field above, in a fixed order: what a saved env state holds
  // per vehicle (env_state.cpp). A field added to Vehicle must be added here too; the resume
  // tests in env_state_test.cpp fail when one that matters is missing.
  template <class Self, class F>
  static void for_each_field(Self& v, F&& f) {
    f("x", v.x), f("y", v.y), f("heading", v.heading), f("speed", v.speed);
    f("cos_heading", v.cos_heading), f("sin_heading", v.sin_heading), f("lane", v.lane);
    f("command.acceleration", v.command.acceleration), f("command.steering", v.command.steering);
    f("applied.acceleration", v.applied.acceleration), f("applied.steering", v.applied.steering);
    f("clip_persists", v.clip_persists), f("check_collisions", v.check_collisions);
    f("crashed", v.crashed), f("impact_pending", v.impact_pending);
    f("impact_x", v.impact_x), f("impact_y", v.impact_y), f("behaviour", v.behaviour);
    f("target_lane", v.target_lane), f("has_target_speed", v.has_target_speed);
    f("target_speed", v.target_speed), f("delta", v.delta), f("timer", v.timer);
    f("enable_lane_change", v.enable_lane_change);
  }

  // Refreshes cos/sin of the heading (exact shortcut for the common heading 0).
  void update_direction() {
    cos_heading = heading == 0 ? 1.0 : std::cos(heading);
    sin_heading = heading == 0 ? heading : std::sin(heading);
  }
};

}  // namespace highway
