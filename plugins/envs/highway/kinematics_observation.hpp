#pragma once
// highway-env's Kinematics observation (KinematicObservation with its highway-v0 defaults):
// 5 rows of [presence, x, y, vx, vy]; row 0 the observer in absolute values, then up to 4 other
// vehicles closer than 200 m and not more than 10 m behind (along the observer's lane), nearest
// first by |longitudinal distance| (stable), relative to the observer. x, y, vx, vy are mapped
// to [-1, 1] over [-200, 200] m, [-4 n_lanes, 4 n_lanes] m, [-80, 80] m/s and clipped; missing rows
// are zero; the result is float32.

#include <array>

#include "simulation.hpp"

namespace highway {

inline constexpr int kKinematicsRows = 5;
inline constexpr int kKinematicsFeatures = 5;
using KinematicsObservation = std::array<float, kKinematicsRows * kKinematicsFeatures>;

KinematicsObservation kinematics_observation(const Simulation& sim, int observer = 0);

}  // namespace highway
