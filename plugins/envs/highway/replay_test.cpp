// The highway-env full-episode fixtures (highway-fast-v0, reset(seed=0), ContinuousAction)
// replayed through run_replay: every vehicle, every frame, every policy step.

#include "replay.hpp"

#include <gtest/gtest.h>

#include "reference_test_support.hpp"

namespace highway {
namespace {

using testing::expect_tables_near;
using testing::reference_file;

constexpr double kTolerance = 1e-9;

const std::vector<std::string> kSimColumns = {
    "step",  "t",       "vehicle",        "x",       "y",       "heading",
    "speed", "lane_id", "target_lane_id", "crashed", "acc_cmd", "steer_cmd"};

std::vector<std::string> policy_columns() {
  std::vector<std::string> c = {"policy_step",  "time",         "a_acc",     "a_steer",
                                "reward",       "terminated",   "truncated", "r_collision",
                                "r_right_lane", "r_high_speed", "r_on_road"};
  for (int row = 0; row < 5; ++row) {
    for (const char* f : {"presence", "x", "y", "vx", "vy"}) {
      c.push_back("obs_" + std::to_string(row) + "_" + f);
    }
  }
  return c;
}

void check_episode(const std::string& name, const ReplayOptions& options) {
  const ReplayOutput out = run_replay(options);
  const CsvTable sim = CsvTable::parse(out.sim_csv, "replay sim");
  const CsvTable policy = CsvTable::parse(out.policy_csv, "replay policy");
  testing::print_errors(name + " sim",
                        expect_tables_near(CsvTable::read(reference_file(name + "_sim.csv")), sim,
                                           kSimColumns, kTolerance));
  testing::print_errors(name + " policy",
                        expect_tables_near(CsvTable::read(reference_file(name + "_policy.csv")),
                                           policy, policy_columns(), kTolerance));
}

ReplayOptions fast_v0(const std::string& name) {
  ReplayOptions o;
  o.init_path = reference_file(name + "_init.csv");
  o.lanes = 3;
  o.sim_frequency = 5;
  o.policy_frequency = 1;
  return o;
}

TEST(HighwayReplay, FastV0Seed0MatchesHighwayEnv) {
  ReplayOptions o = fast_v0("env_highway_fast_v0_seed0");
  o.actions = parse_actions(
      "0.2,0;0.2,0;0.2,0;0.2,0;0.2,0;0,0.02;0,0.02;0,0.02;"
      "-0.2,-0.02;-0.2,-0.02;-0.2,-0.02;-0.2,-0.02");
  check_episode("env_highway_fast_v0_seed0", o);
}

TEST(HighwayReplay, FastV0Seed0CrashMatchesHighwayEnv) {
  ReplayOptions o = fast_v0("env_highway_fast_v0_seed0_crash");
  o.actions = parse_actions("1,0");
  o.until_terminated = true;
  check_episode("env_highway_fast_v0_seed0_crash", o);
}

}  // namespace
}  // namespace highway
