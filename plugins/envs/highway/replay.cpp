#include "replay.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <stdexcept>

#include "command_line.hpp"
#include "highway_env_reward.hpp"
#include "init_csv.hpp"
#include "kinematics_observation.hpp"
#include "mthrl/driving/math.hpp"
#include "mthrl/io/atomic_file.hpp"
#include "policy_clock.hpp"

namespace highway {
namespace {

using mthrl::driving::kPi;

// highway-env's ContinuousAction.act with its default ranges, on a float32 action.
mthrl::driving::BicycleCommand continuous_action(const std::array<double, 2>& action) {
  using mthrl::driving::clip;
  using mthrl::driving::lmap;
  const double acc = clip(static_cast<double>(static_cast<float>(action[0])), -1, 1);
  const double steer = clip(static_cast<double>(static_cast<float>(action[1])), -1, 1);
  return {lmap(acc, -1, 1, -5, 5), lmap(steer, -1, 1, -kPi / 4, kPi / 4)};
}

std::string g17(double v) { return fmt::format("{:.17g}", v); }

void append_frame(std::string& out, std::int64_t step, double dt, const Simulation& sim,
                  bool with_command) {
  for (std::size_t i = 0; i < sim.vehicles().size(); ++i) {
    const Vehicle& v = sim.vehicles()[i];
    out += fmt::format("{},{},{},{},{},{},{},{},", step, g17(static_cast<double>(step) * dt), i,
                       g17(v.x), g17(v.y), g17(v.heading), g17(v.speed), v.lane);
    out += v.is_idm() ? std::to_string(v.target_lane) : std::string();
    out += fmt::format(",{},", v.crashed ? 1 : 0);
    out += with_command ? fmt::format("{},{}", g17(v.applied.acceleration), g17(v.applied.steering))
                        : std::string(",");
    out += "\n";
  }
}

std::string policy_header() {
  std::string h =
      "policy_step,time,a_acc,a_steer,reward,terminated,truncated,r_collision,r_right_lane,"
      "r_high_speed,r_on_road";
  for (int row = 0; row < kKinematicsRows; ++row) {
    for (const char* f : {"presence", "x", "y", "vx", "vy"}) h += fmt::format(",obs_{}_{}", row, f);
  }
  return h + "\n";
}

std::string policy_path(const std::string& out) {
  const std::string ext = ".csv";
  if (out.size() > ext.size() && out.compare(out.size() - ext.size(), ext.size(), ext) == 0) {
    return out.substr(0, out.size() - ext.size()) + ".policy.csv";
  }
  return out + ".policy.csv";
}

}  // namespace

std::vector<std::array<double, 2>> parse_actions(const std::string& text) {
  std::vector<std::array<double, 2>> actions;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(';', start), text.size());
    const std::string item = text.substr(start, end - start);
    start = end + 1;
    if (item.find_first_not_of(" \t") == std::string::npos) continue;
    std::array<double, 2> a{};
    char tail = 0;
    if (std::sscanf(item.c_str(), " %lf , %lf %c", &a[0], &a[1], &tail) != 2 ||
        !std::isfinite(a[0]) || !std::isfinite(a[1])) {
      throw std::runtime_error(
          fmt::format("--actions: item {} '{}' is not 'acc,steer' with two finite numbers",
                      actions.size(), item));
    }
    actions.push_back(a);
  }
  if (actions.empty()) throw std::runtime_error("--actions: no action given");
  return actions;
}

ReplayOutput run_replay(const ReplayOptions& o) {
  if (o.lanes < 1) throw std::runtime_error("--lanes must be >= 1");
  if (o.policy_frequency < 1 || o.sim_frequency < o.policy_frequency) {
    throw std::runtime_error("--sim-frequency must be >= --policy-frequency >= 1");
  }
  if (o.actions.empty()) throw std::runtime_error("--actions: no action given");
  Simulation sim(Road(o.lanes, 4.0, 10000.0, 30.0), SimulationParams{});
  sim.reset(read_init_csv(o.init_path, sim.road()));
  PolicyClock clock(o.sim_frequency, o.policy_frequency);

  ReplayOutput out;
  out.sim_csv =
      "step,t,vehicle,x,y,heading,speed,lane_id,target_lane_id,crashed,acc_cmd,steer_cmd\n";
  out.policy_csv = policy_header();
  append_frame(out.sim_csv, 0, clock.dt(), sim, false);
  const HighwayEnvRewardParams reward_params;
  for (int step = 0; step < o.max_policy_steps; ++step) {
    if (step >= static_cast<int>(o.actions.size()) && !o.until_terminated) break;
    const auto& action = o.actions[std::min<std::size_t>(step, o.actions.size() - 1)];
    clock.step(sim, continuous_action(action),
               [&] { append_frame(out.sim_csv, clock.frames(), clock.dt(), sim, true); });
    const HighwayEnvReward r = highway_env_reward(sim, reward_params);
    const bool terminated = sim.vehicle(0).crashed;
    const bool truncated = clock.time() >= o.duration;
    out.policy_csv +=
        fmt::format("{},{},{},{},{},{},{},{},{},{},{}", step + 1, g17(clock.time()), g17(action[0]),
                    g17(action[1]), g17(r.reward), terminated ? 1 : 0, truncated ? 1 : 0,
                    g17(r.collision), g17(r.right_lane), g17(r.high_speed), g17(r.on_road));
    for (float f : kinematics_observation(sim)) {
      out.policy_csv += ',';
      out.policy_csv += g17(f);
    }
    out.policy_csv += "\n";
    if (terminated || truncated) break;
  }
  return out;
}

int replay_command(const std::vector<std::string>& args) {
  CLI::App app{"Replay a highway-env episode from its *_init.csv for parity checks",
               "mthrl highway-replay"};
  ReplayOptions o;
  std::string actions, out_path;
  app.add_option("--init", o.init_path, "highway-env *_init.csv")->required();
  app.add_option("--lanes", o.lanes, "number of lanes")->required();
  app.add_option("--sim-frequency", o.sim_frequency, "simulation frequency [Hz]")->required();
  app.add_option("--policy-frequency", o.policy_frequency, "policy frequency [Hz]")->required();
  app.add_option("--actions", actions, "normalised actions \"a0,s0;a1,s1;...\"")->required();
  app.add_flag("--until-terminated", o.until_terminated, "repeat the last action until the end");
  app.add_option("--duration", o.duration, "truncation horizon [s] (default 30)");
  app.add_option("--out", out_path, "output SIM.csv (SIM.policy.csv is written beside it)")
      ->required();
  if (!parse_command_line(app, "highway-replay", args)) return 0;
  o.actions = parse_actions(actions);
  const ReplayOutput result = run_replay(o);
  mthrl::write_file_atomically(out_path, result.sim_csv);
  mthrl::write_file_atomically(policy_path(out_path), result.policy_csv);
  return 0;
}

}  // namespace highway
