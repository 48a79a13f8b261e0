#include "vector_env.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "single_env.hpp"

namespace py = pybind11;

namespace mthrl_python {

VectorEnv::VectorEnv(const highway::HighwayConfig& config, int num_envs) {
  if (num_envs < 1) throw std::invalid_argument("VectorEnv: num_envs must be >= 1");
  const auto n = static_cast<std::size_t>(num_envs);
  for (std::size_t i = 0; i < n; ++i) {
    envs_.push_back(std::make_unique<highway::HighwayEnvironment>(config));
  }
  observation_size_ = envs_.front()->spec().observation_size;
  observations_.resize(n * observation_size_);
  rewards_.resize(n);
  terminated_ = std::make_unique<bool[]>(n);
  truncated_ = std::make_unique<bool[]>(n);
  elapsed_.resize(n);
  next_seed_.resize(n);
  needs_reset_.resize(n);
  reset(0);
}

void VectorEnv::observe(std::size_t i) {
  envs_[i]->observe_normalised(
      std::span<float>(observations_.data() + i * observation_size_, observation_size_));
}

void VectorEnv::restart(std::size_t i, std::uint64_t seed) {
  envs_[i]->reset(seed);
  rewards_[i] = 0;
  terminated_[i] = truncated_[i] = false;
  elapsed_[i] = 0;
}

void VectorEnv::reset(std::uint64_t seed) {
  const std::size_t n = envs_.size();
  py::gil_scoped_release release;
  for (std::size_t i = 0; i < n; ++i) {
    restart(i, seed + i);
    next_seed_[i] = seed + i + n;
    needs_reset_[i] = 0;
    observe(i);
  }
}

void VectorEnv::step(py::array_t<double, py::array::c_style | py::array::forcecast> actions) {
  const std::size_t n = envs_.size();
  if (actions.ndim() != 2 || actions.shape(0) != static_cast<py::ssize_t>(n) ||
      actions.shape(1) != 2) {
    throw std::invalid_argument(
        fmt::format("VectorEnv.step: actions must have shape ({}, 2), got {} dimension(s) of "
                    "size {}",
                    n, actions.ndim(), actions.ndim() > 0 ? actions.shape(0) : 0));
  }
  // A copy, so that other Python threads may change the caller's array while the GIL is free.
  const std::vector<double> a(actions.data(), actions.data() + 2 * n);
  for (std::size_t i = 0; i < 2 * n; ++i) {
    if (!std::isfinite(a[i])) {
      throw std::invalid_argument(
          fmt::format("VectorEnv.step: action of env {} is not finite", i / 2));
    }
  }
  py::gil_scoped_release release;
  for (std::size_t i = 0; i < n; ++i) {
    if (needs_reset_[i]) {
      restart(i, next_seed_[i]);
      next_seed_[i] += n;
    } else {
      const mthrl::StepResult r = envs_[i]->step(std::span<const double>(a.data() + 2 * i, 2));
      rewards_[i] = r.reward;
      terminated_[i] = r.terminated;
      truncated_[i] = r.truncated;
      elapsed_[i] = r.elapsed_steps;
    }
    needs_reset_[i] = terminated_[i] || truncated_[i];
    observe(i);
  }
}

py::array VectorEnv::observations(py::handle owner) {
  std::vector<py::ssize_t> shape = observation_shape(envs_.front()->config());
  shape.insert(shape.begin(), static_cast<py::ssize_t>(envs_.size()));
  return py::array_t<float>(shape, observations_.data(), owner);
}

py::array VectorEnv::rewards(py::handle owner) {
  return py::array_t<double>({static_cast<py::ssize_t>(envs_.size())}, rewards_.data(), owner);
}

py::array VectorEnv::terminated(py::handle owner) {
  return py::array_t<bool>({static_cast<py::ssize_t>(envs_.size())}, terminated_.get(), owner);
}

py::array VectorEnv::truncated(py::handle owner) {
  return py::array_t<bool>({static_cast<py::ssize_t>(envs_.size())}, truncated_.get(), owner);
}

py::array VectorEnv::elapsed_steps(py::handle owner) {
  return py::array_t<std::int64_t>({static_cast<py::ssize_t>(envs_.size())}, elapsed_.data(),
                                   owner);
}

}  // namespace mthrl_python
