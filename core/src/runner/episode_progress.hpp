#pragma once
// A training episode in progress, as a checkpoint taken in its middle holds it (a stop on SIGINT
// or SIGTERM ends the current step, not the episode): what Runner keeps between two low-level
// steps that the next step and the episode's end read. The rest of the state in the middle of an
// episode is where it is between episodes too: the env's (its vehicles, clock and last command),
// the policies' and the safety module's (K^h of the guidance being driven, eta).

#include <cstdint>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "mthrl/env.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/metrics/episode_metrics.hpp"
#include "mthrl/policy.hpp"

namespace mthrl::runner {

struct EpisodeProgress {
  std::uint64_t seed = 0;
  std::int64_t decisions = 0;
  StepResult step;                   // the last env step's
  std::vector<float> z, high_state;  // z = (s, G_u) for the next step; s^h of the decision
  bool segment_open = false;         // a decision was made and its segment has not ended
  int segment_steps = 0;             // i
  double segment_reward = 0;         // the sum of the segment's low-level rewards
  MotionGuidance guidance;           // G_u
  PolicyOutput high_executed;        // the decision as D^h stores it
  bool high_correction_active = false;
  std::vector<std::pair<std::string, double>> stat_sums;  // the learners' reports so far
  std::vector<std::int64_t> stat_counts;
};

// One framed state archive (rl::write_state) of `progress` and the episode's metric sums (taken
// by value: the archive visits its fields by reference, so it writes from a copy of its own).
void write_episode_progress(EpisodeProgress progress, metrics::EpisodeMetrics metrics,
                            std::ostream& out);

// Reads what write_episode_progress wrote. `progress.z` and `progress.high_state` must have the
// runner's sizes. All or nothing: nn::ArchiveError naming "episode state" leaves both as they
// were.
void read_episode_progress(std::istream& in, EpisodeProgress& progress,
                           metrics::EpisodeMetrics& metrics);

}  // namespace mthrl::runner
