#pragma once
// The two rule-based low-level controllers, as functions of the scene and the guidance:
//
//   pid:          highway-env's ControlledVehicle / MDPVehicle. Steering from the lateral cascade
//                 onto the target lane's centreline (driving::lane_steering), acceleration
//                 (v_target - v) / 0.6 (KP_A = 1/0.6). The discrete behaviour arrives as the
//                 guidance's target lane and target speed (plugins/guidance/discrete).
//   idm_stanley:  the conservative prior F_p-m of the low-level safety correction. Stanley
//                 tracking of the guidance's path points, IDM acceleration behind the leader
//                 in the ego's lane towards a desired speed v* (the paper's 18 m/s).
//
//   stanley_acceleration:  RL-PTA's low level. Stanley tracking of the guidance's path points,
//                 and the acceleration that the high level chose with them
//                 (guidance.action.params[1]: hybrid_quintic with acceleration_parameter).
//
// Without a guidance (a flat method), pid and idm_stanley keep the ego's current lane: pid at the
// configured target speed, idm_stanley with Stanley tracking that lane's centreline;
// stanley_acceleration needs one.

#include "mthrl/driving/idm.hpp"
#include "mthrl/driving/lane_follower.hpp"
#include "mthrl/driving/stanley.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/scene.hpp"

namespace mthrl::rule {

enum class Controller { kPid, kIdmStanley, kStanleyAcceleration };

struct ControllerOptions {
  Controller controller = Controller::kPid;
  // pid: the speed tracked when no guidance is bound; idm_stanley: IDM's desired speed v0.
  double target_speed = 18.0;
  driving::LaneFollowerParams lane_follower;  // pid
  driving::IdmParams idm;                     // idm_stanley
  driving::StanleyOptions stanley;            // idm_stanley
};

// A command before the policy's action bounds are applied.
struct ControlCommand {
  double steering = 0;      // [rad]
  double acceleration = 0;  // [m/s^2]
};

// `guidance` may be null (keep the current lane).
ControlCommand pid_command(const DrivingScene& scene, const MotionGuidance* guidance,
                           const ControllerOptions& options);
ControlCommand idm_stanley_command(const DrivingScene& scene, const MotionGuidance* guidance,
                                   const ControllerOptions& options);
// Throws std::logic_error without a guidance, or one whose action has no acceleration.
ControlCommand stanley_acceleration_command(const DrivingScene& scene,
                                            const MotionGuidance* guidance,
                                            const ControllerOptions& options);
// The command of options.controller.
ControlCommand controller_command(const DrivingScene& scene, const MotionGuidance* guidance,
                                  const ControllerOptions& options);

}  // namespace mthrl::rule
