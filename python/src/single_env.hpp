#pragma once
// One highway env for Python: the simulator plus an observation buffer that the env owns and
// that Python sees as a NumPy array without a copy (observation()). reset() and step() write the
// new observation into it, so an array returned earlier shows the newest one.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>
#include <vector>

#include "environment.hpp"

namespace mthrl_python {

// The shape of an observation: (5, 5) for Kinematics (highway-env's layout), (42,) for paper.
std::vector<pybind11::ssize_t> observation_shape(const highway::HighwayConfig& config);

class SingleEnv {
 public:
  explicit SingleEnv(const highway::HighwayConfig& config);

  void reset(std::uint64_t seed);
  // A new episode from a highway-env *_init.csv (every vehicle right after its reset).
  void reset_from_init_csv(const std::string& path);
  // (reward, terminated, truncated, info); action = [steering rad, acceleration m/s^2].
  pybind11::tuple step(
      pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast> action);

  // A float32 view of the env's buffer; `owner` is the Python object of this env (kept alive by
  // the array).
  pybind11::array observation(pybind11::handle owner);
  // Every vehicle (row 0 = the ego) as float64 columns kVehicleColumns.
  pybind11::array_t<double> vehicles() const;
  pybind11::dict info() const;

  highway::HighwayEnvironment& env() { return env_; }
  const highway::HighwayConfig& config() const { return env_.config(); }

 private:
  highway::HighwayEnvironment env_;
  std::vector<float> observation_;
};

// The columns of SingleEnv::vehicles(), named as in the reference *_sim.csv files.
inline constexpr const char* kVehicleColumns[] = {
    "x", "y", "heading", "speed", "lane_id", "target_lane_id", "crashed", "acc_cmd", "steer_cmd"};

}  // namespace mthrl_python
