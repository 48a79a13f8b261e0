#include "single_env.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "highway_env_reward.hpp"
#include "init_csv.hpp"
#include "kinematics_observation.hpp"

namespace py = pybind11;

namespace mthrl_python {

std::vector<py::ssize_t> observation_shape(const highway::HighwayConfig& config) {
  if (config.observation == highway::ObservationModel::kKinematics) {
    return {highway::kKinematicsRows, highway::kKinematicsFeatures};
  }
  return {static_cast<py::ssize_t>(mthrl::driving::kPaperObservationSize)};
}

SingleEnv::SingleEnv(const highway::HighwayConfig& config)
    : env_(config), observation_(env_.spec().observation_size) {
  env_.observe_normalised(observation_);
}

void SingleEnv::reset(std::uint64_t seed) {
  env_.reset(seed);
  env_.observe_normalised(observation_);
}

void SingleEnv::reset_from_init_csv(const std::string& path) {
  std::vector<highway::Vehicle> vehicles;
  try {
    vehicles = highway::read_init_csv(path, env_.simulation().road());
  } catch (const std::runtime_error& e) {
    throw py::value_error(e.what());  // a bad input file, as a bad config: ValueError
  }
  env_.reset_to(std::move(vehicles));
  env_.observe_normalised(observation_);
}

py::tuple SingleEnv::step(py::array_t<double, py::array::c_style | py::array::forcecast> action) {
  const mthrl::StepResult r =
      env_.step(std::span<const double>(action.data(), static_cast<std::size_t>(action.size())));
  env_.observe_normalised(observation_);
  py::dict step_info = info();
  step_info["elapsed_steps"] = r.elapsed_steps;
  return py::make_tuple(r.reward, r.terminated, r.truncated, step_info);
}

py::array SingleEnv::observation(py::handle owner) {
  return py::array_t<float>(observation_shape(config()), observation_.data(), owner);
}

py::array_t<double> SingleEnv::vehicles() const {
  const auto& all = env_.simulation().vehicles();
  constexpr py::ssize_t kColumns = std::size(kVehicleColumns);
  py::array_t<double> out({static_cast<py::ssize_t>(all.size()), kColumns});
  auto rows = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < static_cast<py::ssize_t>(all.size()); ++i) {
    const highway::Vehicle& v = all[static_cast<std::size_t>(i)];
    const double values[kColumns] = {
        v.x,
        v.y,
        v.heading,
        v.speed,
        static_cast<double>(v.lane),
        v.is_idm() ? static_cast<double>(v.target_lane) : std::numeric_limits<double>::quiet_NaN(),
        v.crashed ? 1.0 : 0.0,
        v.applied.acceleration,
        v.applied.steering};
    for (py::ssize_t c = 0; c < kColumns; ++c) rows(i, c) = values[c];
  }
  return out;
}

// highway-env's info keys where they exist (speed, crashed, rewards), plus the step count.
py::dict SingleEnv::info() const {
  const highway::Simulation& sim = env_.simulation();
  const highway::Vehicle& ego = sim.vehicle(0);
  py::dict info;
  info["speed"] = ego.speed;
  info["crashed"] = ego.crashed;
  info["on_road"] = highway::on_road(sim, 0);
  info["time"] = env_.scene().time();
  if (config().reward == highway::RewardModel::kHighwayEnv) {
    const highway::HighwayEnvReward r =
        highway::highway_env_reward(sim, config().highway_env_reward);
    py::dict rewards;
    rewards["collision_reward"] = r.collision;
    rewards["right_lane_reward"] = r.right_lane;
    rewards["high_speed_reward"] = r.high_speed;
    rewards["on_road_reward"] = r.on_road;
    info["rewards"] = rewards;
  }
  return info;
}

}  // namespace mthrl_python
