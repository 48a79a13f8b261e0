#pragma once
// The ego's Frenet frame: the frame in which MotionGuidance points are expressed (guidance.hpp).
// Coordinates are Frenet (s, r) on a reference lane, shifted so that the ego is at the origin.
// On the straight parallel lanes of a highway, s and r differ from the world x, y by constants,
// so a translation of the origin is exact; on a curved lane it stays exact in Frenet terms.

#include "mthrl/export.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/scene.hpp"

namespace mthrl::guidance {

// The ego's Frenet coordinates on `lane`, stamped with the scene's time.
MTHRL_API FrenetOrigin ego_origin(const DrivingScene& scene, int lane);

// The ego's heading relative to the direction of `lane` at the ego, wrapped to [-pi, pi).
MTHRL_API double ego_heading_in_lane(const DrivingScene& scene, int lane);

// Lateral offset of `lane`'s centreline from the ego, measured in the frame of `origin` (positive
// towards higher lane ids). For the ego's own lane it is minus its offset from the centre.
MTHRL_API double lane_centre_offset(const DrivingScene& scene, const FrenetOrigin& origin,
                                    int lane);

// World position of a point expressed in the frame of `origin`.
MTHRL_API void frame_to_world(const DrivingScene& scene, const FrenetOrigin& origin,
                              const PathPoint& point, double* x, double* y);

}  // namespace mthrl::guidance
