#include "episode_progress.hpp"

#include <fmt/format.h>

#include <limits>

#include "mthrl/rl/state_io.hpp"

namespace mthrl::runner {
namespace {

using Table = nn::MatrixR<double>;
constexpr const char* kSource = "episode state";

// A vector of any length as a one-column table, and back.
Table column(const std::vector<double>& values) {
  Table t(static_cast<Eigen::Index>(values.size()), 1);
  for (std::size_t i = 0; i < values.size(); ++i) t(static_cast<Eigen::Index>(i), 0) = values[i];
  return t;
}

std::vector<double> from_column(const Table& t) {
  return std::vector<double>(t.data(), t.data() + t.rows());
}

// PathPoints as rows of x, y, heading, speed, time.
constexpr int kPointColumns = 5;

Table point_rows(const std::vector<PathPoint>& points) {
  Table t(static_cast<Eigen::Index>(points.size()), kPointColumns);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PathPoint& p = points[i];
    t.row(static_cast<Eigen::Index>(i)) << p.x, p.y, p.heading, p.speed, p.time;
  }
  return t;
}

std::vector<PathPoint> points_of(const Table& t) {
  std::vector<PathPoint> points(static_cast<std::size_t>(t.rows()));
  for (Eigen::Index i = 0; i < t.rows(); ++i) {
    points[static_cast<std::size_t>(i)] = {t(i, 0), t(i, 1), t(i, 2), t(i, 3), t(i, 4)};
  }
  return points;
}

// The stored form: the fixed-size fields in place, the others as tables, which read_state
// fills only once every field checked out.
struct Stored {
  EpisodeProgress& p;
  metrics::EpisodeMetrics& metrics;
  std::int64_t seed_high = 0, seed_low = 0;  // the 64-bit seed in two halves
  Table action_params{0, 1}, observed_params{0, 1}, points{0, kPointColumns};
  Table params{0, 1}, mean_params{0, 1}, continuous{0, 1}, q_values{0, 1};
  Table stat_names{0, 1}, stat_name_lengths{0, 1}, stat_sums{0, 1}, stat_counts{0, 1};

  void visit_state(rl::StateVisitor& v) {
    constexpr int kMaxInt = std::numeric_limits<int>::max();
    v.integer("seed_high", seed_high, 0, 0xffffffffLL);
    v.integer("seed_low", seed_low, 0, 0xffffffffLL);
    v.integer("decisions", p.decisions);
    v.real("step/reward", p.step.reward);
    v.flag("step/terminated", p.step.terminated);
    v.flag("step/truncated", p.step.truncated);
    v.integer("step/elapsed", p.step.elapsed_steps);
    v.values("z", p.z);
    v.values("high_state", p.high_state);
    v.flag("segment/open", p.segment_open);
    v.integer("segment/steps", p.segment_steps);
    v.real("segment/reward", p.segment_reward);
    v.integer("guidance/action/option", p.guidance.action.option, -1, kMaxInt);
    v.table("guidance/action/params", action_params);
    v.integer("guidance/observed/option", p.guidance.observed.option, -1, kMaxInt);
    v.table("guidance/observed/params", observed_params);
    v.integer("guidance/target_lane", p.guidance.target_lane);
    v.real("guidance/target/x", p.guidance.target.x);
    v.real("guidance/target/y", p.guidance.target.y);
    v.real("guidance/target/heading", p.guidance.target.heading);
    v.real("guidance/target/speed", p.guidance.target.speed);
    v.real("guidance/target/time", p.guidance.target.time);
    v.table("guidance/points", points);
    v.integer("guidance/frame/lane", p.guidance.frame.lane);
    v.real("guidance/frame/s", p.guidance.frame.s);
    v.real("guidance/frame/r", p.guidance.frame.r);
    v.real("guidance/frame/time", p.guidance.frame.time);
    v.integer("decision/option", p.high_executed.option, -1, kMaxInt);
    v.table("decision/params", params);
    v.table("decision/mean_params", mean_params);
    v.table("decision/continuous", continuous);
    v.table("decision/q_values", q_values);
    v.flag("high_correction_active", p.high_correction_active);
    v.table("stats/names", stat_names);  // the names' characters, one after the other
    v.table("stats/name_lengths", stat_name_lengths);
    v.table("stats/sums", stat_sums);
    v.table("stats/counts", stat_counts);
    v.object("metrics", metrics);
  }
};

}  // namespace

void write_episode_progress(EpisodeProgress progress, metrics::EpisodeMetrics metrics,
                            std::ostream& out) {
  Stored s{.p = progress, .metrics = metrics};
  s.seed_high = static_cast<std::int64_t>(progress.seed >> 32);
  s.seed_low = static_cast<std::int64_t>(progress.seed & 0xffffffffULL);
  s.action_params = column(progress.guidance.action.params);
  s.observed_params = column(progress.guidance.observed.params);
  s.points = point_rows(progress.guidance.points);
  s.params = column(progress.high_executed.params);
  s.mean_params = column(progress.high_executed.mean_params);
  s.continuous = column(progress.high_executed.continuous);
  s.q_values = column(progress.high_executed.q_values);
  std::vector<double> chars, lengths, sums, counts;
  for (std::size_t i = 0; i < progress.stat_sums.size(); ++i) {
    const auto& [name, sum] = progress.stat_sums[i];
    for (const char c : name) chars.push_back(static_cast<unsigned char>(c));
    lengths.push_back(static_cast<double>(name.size()));
    sums.push_back(sum);
    counts.push_back(static_cast<double>(progress.stat_counts.at(i)));
  }
  s.stat_names = column(chars);
  s.stat_name_lengths = column(lengths);
  s.stat_sums = column(sums);
  s.stat_counts = column(counts);
  rl::write_state(s, out);
}

void read_episode_progress(std::istream& in, EpisodeProgress& progress,
                           metrics::EpisodeMetrics& metrics) {
  EpisodeProgress staged;
  staged.z.assign(progress.z.size(), 0.0f);
  staged.high_state.assign(progress.high_state.size(), 0.0f);
  metrics::EpisodeMetrics staged_metrics = metrics;
  Stored s{.p = staged, .metrics = staged_metrics};
  rl::read_state(s, in, kSource);
  staged.seed =
      (static_cast<std::uint64_t>(s.seed_high) << 32) | static_cast<std::uint64_t>(s.seed_low);
  staged.guidance.action.params = from_column(s.action_params);
  staged.guidance.observed.params = from_column(s.observed_params);
  staged.guidance.points = points_of(s.points);
  staged.high_executed.params = from_column(s.params);
  staged.high_executed.mean_params = from_column(s.mean_params);
  staged.high_executed.continuous = from_column(s.continuous);
  staged.high_executed.q_values = from_column(s.q_values);
  const Eigen::Index n = s.stat_name_lengths.rows();
  if (s.stat_sums.rows() != n || s.stat_counts.rows() != n) {
    throw nn::ArchiveError(kSource,
                           "the learners' reports have names, sums and counts of "
                           "different lengths");
  }
  Eigen::Index at = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double length = s.stat_name_lengths(i, 0);
    if (!(length >= 0) || at + static_cast<Eigen::Index>(length) > s.stat_names.rows()) {
      throw nn::ArchiveError(kSource, fmt::format("report {}'s name runs past the names", i));
    }
    std::string name;
    for (Eigen::Index c = 0; c < static_cast<Eigen::Index>(length); ++c) {
      name.push_back(static_cast<char>(static_cast<int>(s.stat_names(at++, 0))));
    }
    staged.stat_sums.emplace_back(std::move(name), s.stat_sums(i, 0));
    staged.stat_counts.push_back(static_cast<std::int64_t>(s.stat_counts(i, 0)));
  }
  progress = std::move(staged);
  metrics = std::move(staged_metrics);
}

}  // namespace mthrl::runner
