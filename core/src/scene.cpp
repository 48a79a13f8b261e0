#include "mthrl/scene.hpp"

#include <cmath>

namespace mthrl {

double VehicleState::vx() const { return speed * std::cos(heading); }
double VehicleState::vy() const { return speed * std::sin(heading); }

DrivingScene::~DrivingScene() = default;

}  // namespace mthrl
