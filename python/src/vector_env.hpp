#pragma once
// N highway envs of one config stepped by one call with the GIL released. Results go into
// buffers the vector env owns (observations (N, ...) float32, rewards float64, terminated and
// truncated bool, elapsed steps int64), which Python sees as NumPy arrays without a copy and
// which the next reset()/step() overwrites.
//
// Autoreset is Gymnasium's "next step" mode: the step() after env i finished resets it (its
// action is ignored) and reports its first observation with reward 0, terminated and truncated
// false. Env i's k-th episode (k = 0, 1, ...) after reset(seed) has seed seed + i + k N, so env i
// is exactly a single env reset with those seeds in turn.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "environment.hpp"

namespace mthrl_python {

class VectorEnv {
 public:
  VectorEnv(const highway::HighwayConfig& config, int num_envs);

  int num_envs() const { return static_cast<int>(envs_.size()); }
  void reset(std::uint64_t seed);
  // actions: (N, 2) [steering, acceleration] per env. Checks every action before any env moves.
  void step(
      pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast> actions);

  // Views of the result buffers; `owner` is this object's Python handle.
  pybind11::array observations(pybind11::handle owner);
  pybind11::array rewards(pybind11::handle owner);
  pybind11::array terminated(pybind11::handle owner);
  pybind11::array truncated(pybind11::handle owner);
  pybind11::array elapsed_steps(pybind11::handle owner);

 private:
  void observe(std::size_t i);
  // A new episode of env i from `seed`, with its step results cleared (reset and autoreset).
  void restart(std::size_t i, std::uint64_t seed);

  std::vector<std::unique_ptr<highway::HighwayEnvironment>> envs_;
  std::size_t observation_size_;
  std::vector<float> observations_;
  std::vector<double> rewards_;
  std::unique_ptr<bool[]> terminated_, truncated_;  // NumPy bools: one byte each
  std::vector<std::int64_t> elapsed_;
  std::vector<std::uint64_t> next_seed_;
  std::vector<char> needs_reset_;
};

}  // namespace mthrl_python
