#pragma once
// `mthrl highway-replay`: replays a highway-env episode from its *_init.csv under a scripted
// ContinuousAction sequence and writes trajectories in the reference formats, for parity checks
// against highway-env 1.12.1.
//
//   mthrl highway-replay --init INIT.csv --lanes N --sim-frequency F --policy-frequency P
//       --actions "a0,s0;a1,s1;..." [--until-terminated] [--duration T] --out SIM.csv
//
// Actions are normalised [acc, steer] in [-1, 1], cast through float32 as highway-env's scripts
// passed them, clipped, and mapped to acc = 5 a, steer = (pi/4) s. The replay stops after the
// script, or at termination (crash) or truncation (time >= duration); with --until-terminated the
// last action repeats until one of those. SIM.csv holds every vehicle after every frame (step 0 =
// the initial state), SIM.policy.csv the reward terms and Kinematics observation per policy step.

#include <array>
#include <string>
#include <vector>

namespace highway {

struct ReplayOptions {
  std::string init_path;
  int lanes = 3;
  int sim_frequency = 5;
  int policy_frequency = 1;
  std::vector<std::array<double, 2>> actions;  // normalised [acc, steer]
  bool until_terminated = false;
  double duration = 30;           // highway-fast-v0's truncation horizon [s]
  int max_policy_steps = 100000;  // guard for --until-terminated
};

struct ReplayOutput {
  std::string sim_csv;
  std::string policy_csv;
};

ReplayOutput run_replay(const ReplayOptions& options);

// Parses "a0,s0;a1,s1;..." (whitespace allowed); throws std::runtime_error on bad syntax or a
// non-finite value.
std::vector<std::array<double, 2>> parse_actions(const std::string& text);

// The host command: parses `args` (after the command name), runs, writes both files atomically.
int replay_command(const std::vector<std::string>& args);

}  // namespace highway
