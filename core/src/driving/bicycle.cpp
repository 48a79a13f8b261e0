#include "mthrl/driving/bicycle.hpp"

#include <algorithm>
#include <cmath>

namespace mthrl::driving {

void clip_command(const BicycleParams& params, double speed, bool crashed,
                  BicycleCommand* command) {
  if (crashed) {
    command->steering = 0;
    command->acceleration = -1.0 * speed;
  }
  if (speed > params.max_speed) {
    command->acceleration = std::min(command->acceleration, 1.0 * (params.max_speed - speed));
  } else if (speed < params.min_speed) {
    command->acceleration = std::max(command->acceleration, 1.0 * (params.min_speed - speed));
  }
}

// A zero steering angle gives beta = 0 exactly; skipping tan/atan/sin keeps the result.
double bicycle_slip(double steering) {
  return steering == 0 ? steering : std::atan(0.5 * std::tan(steering));
}

namespace {

double yaw_rate_of_slip(const BicycleParams& params, double speed, double beta) {
  const double sin_beta = beta == 0 ? beta : std::sin(beta);
  return speed * sin_beta / (params.length / 2);
}

}  // namespace

double bicycle_yaw_rate(const BicycleParams& params, double speed, double steering) {
  return yaw_rate_of_slip(params, speed, bicycle_slip(steering));
}

void bicycle_step(const BicycleParams& params, const BicycleCommand& command, double dt,
                  BicycleState* state) {
  const double beta = bicycle_slip(command.steering);
  const double course = state->heading + beta;
  const double speed = state->speed;
  state->x += speed * std::cos(course) * dt;
  state->y += speed * std::sin(course) * dt;
  state->heading += yaw_rate_of_slip(params, speed, beta) * dt;
  state->speed += command.acceleration * dt;
}

}  // namespace mthrl::driving
