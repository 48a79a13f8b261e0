// Throughput of the highway env on one core.
//   (a) highway-fast-v0: 3 lanes, 20 + 1 vehicles, 5 Hz frames, 1 Hz policy  -> frames/s
//   (b) highway-v0:      4 lanes, 50 + 1 vehicles, 15 Hz frames, 1 Hz policy -> frames/s
//   (c) the paper scenario at 10 Hz, resets included                         -> steps/s
//   (d) frames/s for 20, 50, 200, 1000 vehicles, sorted index + sweep vs the quadratic
//       highway-env-style scan and pair loop (same results, see traffic_test.cpp).
// highway-env 1.12.1 on this machine class: (a) 223 frames/s, (b) 56.7 frames/s.

#include <benchmark/benchmark.h>

#include "environment.hpp"
#include "mthrl/rl/rng.hpp"
#include "simulation.hpp"

namespace {

using highway::HighwayConfig;
using highway::HighwayEnvironment;

HighwayConfig highway_env_config(int lanes, int vehicles, int sim_frequency, bool others_collide,
                                 double duration) {
  HighwayConfig c;
  c.scenario = highway::Scenario::kHighwayEnv;
  c.parity = highway::Parity::kOn;
  c.ego.has_target_speed = false;
  c.ego.clip_persists = true;
  c.lanes = lanes;
  c.simulation_frequency = sim_frequency;
  c.policy_frequency = 1;
  c.duration = duration;
  c.terminate_off_road = false;
  c.observation = highway::ObservationModel::kKinematics;
  c.reward = highway::RewardModel::kHighwayEnv;
  c.highway_env_traffic.vehicles_count = vehicles;
  c.highway_env_traffic.others_check_collisions = others_collide;
  return c;
}

// Every benchmark reports the same rates (the CSV reporter needs one set of columns).
void report(benchmark::State& state, double steps, double frames, double resets,
            double vehicle_frames) {
  const auto rate = benchmark::Counter::kIsRate;
  state.counters["steps_per_s"] = benchmark::Counter(steps, rate);
  state.counters["frames_per_s"] = benchmark::Counter(frames, rate);
  state.counters["resets_per_s"] = benchmark::Counter(resets, rate);
  state.counters["vehicle_frames_per_s"] = benchmark::Counter(vehicle_frames, rate);
}

// Policy steps with an idle action, resetting (seed + 1) at the end of each episode.
void run_env(benchmark::State& state, const HighwayConfig& config, double frames_per_step) {
  HighwayEnvironment env(config);
  std::vector<double> obs(env.spec().observation_size);
  const double action[2] = {0.0, 0.0};
  std::uint64_t seed = 0;
  double steps = 0, vehicle_frames = 0;
  for (auto _ : state) {
    const mthrl::StepResult r = env.step(action);
    env.observe(obs);
    benchmark::DoNotOptimize(obs.data());
    ++steps;
    vehicle_frames += frames_per_step * static_cast<double>(env.simulation().vehicles().size());
    if (r.done()) env.reset(++seed);
  }
  report(state, steps, steps * frames_per_step, static_cast<double>(seed), vehicle_frames);
}

void BM_a_HighwayFastV0(benchmark::State& state) {
  run_env(state, highway_env_config(3, 20, 5, false, 30), 5);
}
BENCHMARK(BM_a_HighwayFastV0);

void BM_b_HighwayV0(benchmark::State& state) {
  run_env(state, highway_env_config(4, 50, 15, true, 40), 15);
}
BENCHMARK(BM_b_HighwayV0);

void BM_c_PaperScenario10Hz(benchmark::State& state) { run_env(state, HighwayConfig{}, 1); }
BENCHMARK(BM_c_PaperScenario10Hz);

void BM_c_PaperScenarioResetOnly(benchmark::State& state) {
  HighwayEnvironment env(HighwayConfig{});
  std::uint64_t seed = 0;
  for (auto _ : state) env.reset(++seed);
  report(state, 0, 0, static_cast<double>(seed), 0);
}
BENCHMARK(BM_c_PaperScenarioResetOnly);

// N IDM vehicles (vehicle 0 plain) on 3 lanes, ~40 m apart per lane, mixed speeds so they
// interact, change lanes and occasionally collide; every vehicle checks collisions.
void run_scaling(benchmark::State& state, bool brute_force) {
  const int n = static_cast<int>(state.range(0));
  const highway::Road road(3, 4.0, 1e6, 30.0);
  mthrl::rl::Rng random(1);
  std::vector<highway::Vehicle> vehicles;
  for (int i = 0; i < n; ++i) {
    highway::Vehicle v;
    road.lane(i % 3).position(40.0 * (i / 3) + random.uniform(0, 10), 0, &v.x, &v.y);
    v.speed = random.uniform(20, 30);
    highway::place_vehicle(road, &v);
    if (i > 0) {
      v.behaviour = highway::Behaviour::kIdm;
      v.has_target_speed = true;
      v.target_speed = v.speed;
      v.delta = random.uniform(3.5, 4.5);
      v.timer = random.uniform(0, 1);
    }
    vehicles.push_back(v);
  }
  highway::SimulationParams params;
  params.brute_force = brute_force;
  highway::Simulation sim(road, params);
  sim.reset(vehicles);
  std::int64_t frames = 0, resets = 0;
  for (auto _ : state) {
    // Restart every 300 frames (20 s) so the traffic stays dense.
    if (frames % 300 == 0) sim.reset(vehicles), ++resets;
    sim.frame(1.0 / 15);
    ++frames;
  }
  const double f = static_cast<double>(frames);
  report(state, f, f, static_cast<double>(resets), f * n);
}

void BM_d_Scaling(benchmark::State& state) { run_scaling(state, false); }
void BM_d_ScalingQuadraticBaseline(benchmark::State& state) { run_scaling(state, true); }
BENCHMARK(BM_d_Scaling)->Arg(20)->Arg(50)->Arg(200)->Arg(1000);
BENCHMARK(BM_d_ScalingQuadraticBaseline)->Arg(20)->Arg(50)->Arg(200)->Arg(1000);

}  // namespace

BENCHMARK_MAIN();
