#include "replay_traffic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "mthrl/driving/idm.hpp"

namespace highd {
namespace {

using mthrl::VehicleState;
using mthrl::highd::TrackRow;

TrackRow lerp(const TrackRow& a, const TrackRow& b, double u) {
  auto mix = [u](double p, double q) { return p + (q - p) * u; };
  TrackRow r = a;
  r.x = mix(a.x, b.x), r.y = mix(a.y, b.y);
  r.x_velocity = mix(a.x_velocity, b.x_velocity), r.y_velocity = mix(a.y_velocity, b.y_velocity);
  r.x_acceleration = mix(a.x_acceleration, b.x_acceleration);
  r.y_acceleration = mix(a.y_acceleration, b.y_acceleration);
  return r;
}

}  // namespace

ReplayTraffic::ReplayTraffic(std::shared_ptr<const LoadedRecording> loaded, int ego_track,
                             const HighdConfig& config)
    : loaded_(std::move(loaded)),
      recording_(loaded_->recording),
      frame_(recording_.meta,
             recording_.tracks[static_cast<std::size_t>(ego_track - 1)].driving_direction,
             loaded_->x_low, loaded_->x_high),
      ego_index_(static_cast<std::size_t>(ego_track - 1)),
      reactive_(config.reactive),
      idm_(config.idm) {
  const mthrl::highd::TrackMeta& ego = recording_.tracks[ego_index_];
  const double rate = recording_.meta.frame_rate;
  start_frame_ = ego.initial_frame;
  const double last_frame = std::round(recording_.meta.duration * rate);
  log_duration_ = (last_frame - start_frame_) / rate;
  for (std::size_t i = 0; i < recording_.tracks.size(); ++i) {
    const mthrl::highd::TrackMeta& t = recording_.tracks[i];
    if (i == ego_index_ || t.driving_direction != ego.driving_direction) continue;
    if (t.final_frame < ego.initial_frame) continue;
    Track track;
    track.index = i;
    tracks_.push_back(track);
  }
  std::stable_sort(tracks_.begin(), tracks_.end(), [&](const Track& a, const Track& b) {
    return recording_.tracks[a.index].initial_frame < recording_.tracks[b.index].initial_frame;
  });
}

VehicleState ReplayTraffic::state_of(const TrackRow& row,
                                     const mthrl::highd::DirectionFrame& frame) {
  VehicleState s;
  s.id = row.id;
  frame.to_frame(row.x + row.width / 2, row.y + row.height / 2, &s.x, &s.y);
  const double vx = frame.sign() * row.x_velocity, vy = frame.sign() * row.y_velocity;
  const double ax = frame.sign() * row.x_acceleration, ay = frame.sign() * row.y_acceleration;
  s.heading = std::atan2(vy, vx);
  s.speed = std::hypot(vx, vy);
  const double c = std::cos(s.heading), n = std::sin(s.heading);
  s.acceleration = ax * c + ay * n;
  s.lateral_acceleration = -ax * n + ay * c;
  s.length = row.width;
  s.width = row.height;
  return s;
}

VehicleState ReplayTraffic::ego_start() const {
  VehicleState s = state_of(recording_.rows_of(ego_index_).front(), frame_);
  s.id = 0;
  return s;
}

VehicleState ReplayTraffic::logged(const Track& track, double p) const {
  const auto rows = recording_.rows_of(track.index);
  const double offset = p - recording_.tracks[track.index].initial_frame;
  const std::size_t i = std::min(static_cast<std::size_t>(offset), rows.size() - 1);
  const std::size_t j = std::min(i + 1, rows.size() - 1);
  return state_of(lerp(rows[i], rows[j], offset - static_cast<double>(i)), frame_);
}

void ReplayTraffic::advance(double t, const VehicleState& ego, std::vector<VehicleState>& out) {
  const double dt = t - time_;
  time_ = t;
  const double p = start_frame_ + t * recording_.meta.frame_rate;
  out.clear();
  for (Track& track : tracks_) {
    const mthrl::highd::TrackMeta& meta = recording_.tracks[track.index];
    if (track.reactive) {
      if (track.simulated.x <= frame_.length()) out.push_back(track.simulated);
      continue;
    }
    if (p < meta.initial_frame) break;  // sorted: the rest starts later
    if (p > meta.final_frame) continue;
    out.push_back(logged(track, p));
  }
  if (!reactive_) return;
  for (std::size_t k = 0; k < out.size(); ++k) {
    VehicleState& v = out[k];
    auto it = std::find_if(tracks_.begin(), tracks_.end(),
                           [&](const Track& tr) { return recording_.tracks[tr.index].id == v.id; });
    if (it->reactive) {
      simulate(*it, dt, ego, out);
      v = it->simulated;
      continue;
    }
    // Behind the ego in its lane, closer than its desired gap (centre to centre, as IDM): react.
    const double distance = ego.x - v.x;
    if (distance > 0 && std::abs(ego.y - v.y) < (ego.width + v.width) / 2 &&
        distance < mthrl::driving::idm_desired_gap(idm_, v.speed, v.vx() - ego.vx())) {
      it->reactive = true;
      it->simulated = v;
      it->simulated.heading = 0;
      it->simulated.lateral_acceleration = 0;
      it->target_speed = v.speed;
    }
  }
}

std::vector<ReplayTraffic::TrackState> ReplayTraffic::dynamic_state() const {
  std::vector<TrackState> out;
  out.reserve(tracks_.size());
  for (const Track& t : tracks_) {
    out.push_back(
        {.reactive = t.reactive, .simulated = t.simulated, .target_speed = t.target_speed});
  }
  return out;
}

void ReplayTraffic::restore(double time, const std::vector<TrackState>& tracks) {
  if (tracks.size() != tracks_.size()) {
    throw std::invalid_argument("highd: the saved traffic has " + std::to_string(tracks.size()) +
                                " tracks, this episode's replay " + std::to_string(tracks_.size()));
  }
  time_ = time;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    tracks_[i].reactive = tracks[i].reactive;
    tracks_[i].simulated = tracks[i].simulated;
    tracks_[i].target_speed = tracks[i].target_speed;
  }
}

void ReplayTraffic::simulate(Track& track, double dt, const VehicleState& ego,
                             const std::vector<VehicleState>& others) const {
  VehicleState& v = track.simulated;
  const VehicleState* leader = nullptr;
  auto consider = [&](const VehicleState& o) {
    if (o.id == v.id || o.x <= v.x || std::abs(o.y - v.y) >= (o.width + v.width) / 2) return;
    if (leader == nullptr || o.x < leader->x) leader = &o;
  };
  consider(ego);
  for (const VehicleState& o : others) consider(o);
  mthrl::driving::IdmLeader ahead;
  if (leader != nullptr) ahead = {leader->x - v.x, v.speed - leader->vx()};
  double a = mthrl::driving::idm_acceleration(idm_, v.speed, track.target_speed,
                                              leader != nullptr ? &ahead : nullptr);
  a = std::clamp(a, -idm_.acc_max, idm_.acc_max);
  v.x += v.speed * dt;
  v.speed = std::max(0.0, v.speed + a * dt);
  v.acceleration = a;
}

}  // namespace highd
