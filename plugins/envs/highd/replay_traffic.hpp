#pragma once
// The logged vehicles of one episode, in the ego's normalised frame (geometry.hpp): every track
// of the ego's driving direction but the ego's own, replayed from its log and interpolated
// linearly between frames to any time, and, when `reactive` is on, switched to IDM once the ego
// is closer than the vehicle's desired gap (it then follows the nearest vehicle ahead in its lane,
// the ego included, at its speed at the switch as desired speed, keeping its lateral position).
//
// Time t = 0 is the ego track's initialFrame; the log ends at the recording's last frame.

#include <memory>
#include <vector>

#include "highd_config.hpp"
#include "mthrl/highd/geometry.hpp"
#include "mthrl/scene.hpp"
#include "recording_index.hpp"

namespace highd {

class ReplayTraffic {
 public:
  ReplayTraffic(std::shared_ptr<const LoadedRecording> loaded, int ego_track,
                const HighdConfig& config);

  const mthrl::highd::DirectionFrame& frame() const { return frame_; }
  const mthrl::highd::Recording& recording() const { return recording_; }
  // The ego track's logged state at its first frame (id 0).
  mthrl::VehicleState ego_start() const;
  // Seconds from the ego's first frame to the recording's last frame.
  double log_duration() const { return log_duration_; }

  // Moves to time `t` (>= the previous time): writes every logged vehicle present then into
  // `out` (cleared first; ids are track ids), given the ego's current state. One object replays
  // one episode.
  void advance(double t, const mthrl::VehicleState& ego, std::vector<mthrl::VehicleState>& out);

  // What advance() changes, for Env::save_state: the time, and per replayed track (in a fixed
  // order) whether it reacts and its simulated state and desired speed. restore() puts back what
  // dynamic_state() gave, on a replay of the same episode; std::invalid_argument for another
  // track count.
  struct TrackState {
    bool reactive = false;
    mthrl::VehicleState simulated;
    double target_speed = 0;
  };
  double time() const { return time_; }
  std::vector<TrackState> dynamic_state() const;
  void restore(double time, const std::vector<TrackState>& tracks);

  // A row's state in the normalised frame (lane left at -1).
  static mthrl::VehicleState state_of(const mthrl::highd::TrackRow& row,
                                      const mthrl::highd::DirectionFrame& frame);

 private:
  struct Track {
    std::size_t index = 0;  // into the recording's tracks
    bool reactive = false;
    mthrl::VehicleState simulated;  // valid while reactive
    double target_speed = 0;
  };

  // The logged state of `track` at frame position p (initial_frame <= p <= final_frame).
  mthrl::VehicleState logged(const Track& track, double p) const;
  void simulate(Track& track, double dt, const mthrl::VehicleState& ego,
                const std::vector<mthrl::VehicleState>& others) const;

  std::shared_ptr<const LoadedRecording> loaded_;
  const mthrl::highd::Recording& recording_;
  mthrl::highd::DirectionFrame frame_;
  std::size_t ego_index_;
  bool reactive_;
  mthrl::driving::IdmParams idm_;
  double start_frame_, log_duration_;
  double time_ = 0;
  std::vector<Track> tracks_;  // of the ego's direction, sorted by initialFrame
};

}  // namespace highd
