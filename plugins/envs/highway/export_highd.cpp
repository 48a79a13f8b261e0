#include "export_highd.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <stdexcept>

#include "command_line.hpp"
#include "mthrl/driving/bicycle.hpp"
#include "mthrl/highd/derive.hpp"
#include "mthrl/highd/io.hpp"
#include "mthrl/rl/rng.hpp"
#include "simulation.hpp"
#include "spawn.hpp"

namespace highway {
namespace {

using mthrl::highd::Recording;
using mthrl::highd::TrackMeta;
using mthrl::highd::TrackRow;

constexpr int kFrameRate = 25;
constexpr double kTopMarking = 8.5, kMedian = 3.0;  // image y of the first marking; median [m]

// Maps the highway frame to the image frame of one carriageway.
struct Placement {
  int direction;
  double x0, length, y0;  // section start on the road; its length; image y of lane 0's centre
  void centre(double x, double y, double* ix, double* iy) const {
    *ix = direction == 2 ? x - x0 : x0 + length - x;
    *iy = direction == 2 ? y0 + y : y0 - y;
  }
  double sign() const { return direction == 2 ? 1.0 : -1.0; }
};

// One simulated carriageway, recorded into `tracks` (per vehicle, per frame) with global frame
// numbers from `first_frame`.
class CarriagewayRecorder {
 public:
  CarriagewayRecorder(const HighdExportOptions& o, Placement placement, std::uint64_t seed)
      : placement_(placement), sim_(Road(o.lanes, o.lane_width, 10000, 30), SimulationParams{}) {
    PaperTraffic traffic;
    traffic.vc_ratio = o.vc_ratio;
    EgoModel ego;
    ego.has_target_speed = true;
    ego.clip_persists = false;
    mthrl::rl::Rng random(seed);
    std::vector<Vehicle> vehicles = spawn_paper(sim_.road(), traffic, ego, random);
    Vehicle& first = vehicles.front();  // the ego drives like the others: IDM + MOBIL
    first.behaviour = Behaviour::kIdm;
    first.target_speed = first.speed;
    first.delta = random.uniform(3.5, 4.5);
    sim_.reset(std::move(vehicles));
    open_.assign(sim_.vehicles().size(), -1);
  }

  void set_first_id(std::size_t id) { first_id_ = id; }
  // Records the current state as frame `frame`, then advances one frame.
  void record_and_step(int frame, Recording& out) {
    for (std::size_t i = 0; i < sim_.vehicles().size(); ++i) record(i, frame, out);
    sim_.frame(1.0 / kFrameRate);
  }
  // Moves the rows, grouped by track, into `out`.
  void flush(Recording& out) {
    for (const std::vector<TrackRow>& rows : rows_) {
      out.rows.insert(out.rows.end(), rows.begin(), rows.end());
    }
    rows_.clear();
  }

 private:
  void record(std::size_t i, int frame, Recording& out) {
    const Vehicle& v = sim_.vehicles()[i];
    const double s = v.x - placement_.x0;
    if (s < 0 || s > placement_.length) {
      open_[i] = -1;  // outside the section: a return is a new track
      return;
    }
    if (open_[i] < 0) {
      TrackMeta t;
      t.id = static_cast<int>(out.tracks.size()) + 1;
      t.width = kLength;
      t.height = kWidth;
      t.driving_direction = placement_.direction;
      out.tracks.push_back(t);
      rows_.emplace_back();
      open_[i] = t.id;
    }
    TrackRow row;
    row.frame = frame;
    row.id = open_[i];
    double cx = 0, cy = 0;
    placement_.centre(v.x, v.y, &cx, &cy);
    row.width = kLength;
    row.height = kWidth;
    row.x = cx - kLength / 2;
    row.y = cy - kWidth / 2;
    const double g = placement_.sign();
    row.x_velocity = g * v.vx();
    row.y_velocity = g * v.vy();
    // The command the last frame integrated: along the heading, and v times the yaw rate across.
    const double along = v.applied.acceleration;
    const double across = v.speed * mthrl::driving::bicycle_yaw_rate(sim_.params().bicycle, v.speed,
                                                                     v.applied.steering);
    row.x_acceleration = g * (along * v.cos_heading - across * v.sin_heading);
    row.y_acceleration = g * (along * v.sin_heading + across * v.cos_heading);
    rows_[static_cast<std::size_t>(row.id) - first_id_].push_back(row);
  }

 private:
  Placement placement_;
  Simulation sim_;
  std::vector<int> open_;  // per vehicle: its open track id, -1 when outside
  std::vector<std::vector<TrackRow>> rows_;
  std::size_t first_id_ = 1;
};

}  // namespace

HighdLayout highd_layout(const HighdExportOptions& o) {
  HighdLayout layout;
  for (int k = 0; k <= o.lanes; ++k) layout.upper.push_back(kTopMarking + k * o.lane_width);
  const double lower_top = layout.upper.back() + kMedian;
  for (int k = 0; k <= o.lanes; ++k) layout.lower.push_back(lower_top + k * o.lane_width);
  return layout;
}

Recording export_highd(const HighdExportOptions& o) {
  Recording r;
  const HighdLayout layout = highd_layout(o);
  r.meta.id = o.recording_id;
  r.meta.frame_rate = kFrameRate;
  r.meta.upper_lane_markings = layout.upper;
  r.meta.lower_lane_markings = layout.lower;
  const int frames_per_episode = static_cast<int>(std::lround(o.duration * kFrameRate));
  r.meta.duration = static_cast<double>(frames_per_episode * o.episodes) / kFrameRate;
  const double w = o.lane_width;
  // Lane 0 (next to the median) centre: the upper carriageway's last lane, the lower's first.
  const Placement lower{2, o.section_start, o.section_length, layout.lower.front() + w / 2};
  const Placement upper{1, o.section_start, o.section_length, layout.upper.back() - w / 2};
  for (int e = 0; e < o.episodes; ++e) {
    const std::uint64_t base = mthrl::rl::derive_seed(o.seed, fmt::format("episode {}", e));
    for (const Placement& placement : {lower, upper}) {
      CarriagewayRecorder recorder(
          o, placement, mthrl::rl::derive_seed(base, placement.direction == 2 ? "lower" : "upper"));
      recorder.set_first_id(r.tracks.size() + 1);
      for (int f = 1; f <= frames_per_episode; ++f) {
        recorder.record_and_step(e * frames_per_episode + f, r);
      }
      recorder.flush(r);
    }
  }
  mthrl::highd::complete_recording(r, 0 - kLength / 2, o.section_length + kLength / 2);
  return r;
}

int export_highd_command(const std::vector<std::string>& args) {
  CLI::App app{
      "Write episodes of the highway simulator as a highD-format recording (synthetic "
      "data for the highd env)",
      "mthrl export-highd"};
  HighdExportOptions o;
  std::string out;
  app.add_option("--out", out, "output directory (DIR/XX_tracks.csv, ...)")->required();
  app.add_option("--id", o.recording_id, "recording id XX (default 1)")->check(CLI::Range(1, 99));
  app.add_option("--episodes", o.episodes, "episodes, one after the other (default 1)")
      ->check(CLI::PositiveNumber);
  app.add_option("--seed", o.seed, "seed (default 0)");
  app.add_option("--duration", o.duration, "seconds per episode (default 60)")
      ->check(CLI::PositiveNumber);
  app.add_option("--lanes", o.lanes, "lanes per direction (default 3)")->check(CLI::Range(1, 6));
  app.add_option("--vc-ratio", o.vc_ratio, "traffic density as a V/C ratio (default 0.3)")
      ->check(CLI::PositiveNumber);
  if (!parse_command_line(app, "export-highd", args)) return 0;
  const Recording r = export_highd(o);
  mthrl::highd::write_recording(r, out);
  fmt::print(
      "{}: recording {} (synthetic, from the highway simulator): {} tracks, {} rows, "
      "{:.0f} s\n",
      out, o.recording_id, r.tracks.size(), r.rows.size(), r.meta.duration);
  return 0;
}

}  // namespace highway
