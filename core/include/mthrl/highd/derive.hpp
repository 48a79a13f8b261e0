#pragma once
// Completing a recording from the raw trajectories, as a writer of highD-format data must:
// given, per row, frame, id, the box (x, y, width, height), velocities and accelerations, and,
// per track, id, width, height, class and drivingDirection (tracks ids 1..N, rows grouped by id
// with consecutive frames), and the recording's id, frameRate, duration and lane markings,
// complete_recording computes every other column so that the format's relations hold:
//   - rows: laneId from the centre's y and the markings; front/backSightDistance from the centre
//     to the section's ends along the direction of travel; the eight neighbour ids, per frame
//     from geometry (same lane: the nearest ahead / behind; the lanes to the left (towards the
//     median) and right: a vehicle whose box overlaps along x is alongside, else the nearest
//     ahead / behind); dhw = bumper-to-bumper gap to the preceding vehicle, thw = dhw / |vx|,
//     ttc = dhw / closing speed when closing (each 0 when undefined), precedingXVelocity;
//   - tracksMeta: initial/finalFrame and numFrames from the rows; traveledDistance (distance
//     along x between the first and last centre); min/max/meanXVelocity of |xVelocity|;
//     minDHW/minTHW/minTTC over the rows where they are defined (-1 when never);
//     numLaneChanges (changes of laneId);
//   - recordingMeta: numVehicles, numCars, numTrucks, totalDrivenDistance = sum of
//     traveledDistance, totalDrivenTime = sum of (numFrames - 1) / frameRate.

#include "mthrl/export.hpp"
#include "mthrl/highd/recording.hpp"

namespace mthrl::highd {

// `x_low`, `x_high`: the section's extent along image x [m].
MTHRL_API void complete_recording(Recording& recording, double x_low, double x_high);

}  // namespace mthrl::highd
