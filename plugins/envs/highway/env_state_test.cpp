// Env::save_state/load_state of the highway env: a resumed env continues bit-exactly, and a bad
// state is an error that leaves the env as it was.

#include "env_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "environment.hpp"
#include "mthrl/nn/archive.hpp"
#include "support/state_testing.hpp"
#include "test_scenes.hpp"

namespace highway {
namespace {

using testing::highway_config;

// Paper scenario (dense, lane changes) and highway-env's (IDM/MOBIL traffic, persisting clips).
const char* const kScenarios[] = {"paper: {vc_ratio: 0.9}", "scenario: highway_env"};

// A steering that weaves across lanes and a varying acceleration, so that lane changes, clipping
// and (in dense traffic) collisions occur.
std::vector<double> action(int k) { return {0.08 * std::sin(0.3 * k), 2.0 * std::cos(0.2 * k)}; }

// Everything an episode exposes, step by step: observations, rewards, flags and every vehicle.
std::vector<double> trace(HighwayEnvironment& env, int from, int steps) {
  std::vector<double> out;
  std::vector<double> obs(env.spec().observation_size);
  for (int k = from; k < from + steps; ++k) {
    const mthrl::StepResult r = env.step(action(k));
    env.observe(obs);
    out.insert(out.end(), obs.begin(), obs.end());
    out.insert(out.end(), {r.reward, double(r.terminated), double(r.truncated),
                           double(r.elapsed_steps), env.scene().time()});
    for (const Vehicle& v : env.simulation().vehicles()) {
      Vehicle::for_each_field(v, [&](const char*, const auto& f) { out.push_back(double(f)); });
    }
  }
  return out;
}

std::string saved(const HighwayEnvironment& env) {
  std::ostringstream out;
  env.save_state(out);
  return out.str();
}

void load(HighwayEnvironment& env, const std::string& bytes) {
  std::istringstream in(bytes);
  env.load_state(in);
}

TEST(HighwayEnvState, ResumedEnvContinuesBitExactly) {
  for (const char* yaml : kScenarios) {
    SCOPED_TRACE(yaml);
    HighwayEnvironment original(highway_config(yaml));
    original.reset(5);
    trace(original, 0, 25);
    const std::string state = saved(original);
    const std::vector<double> expected = trace(original, 25, 40);

    HighwayEnvironment resumed(highway_config(yaml));
    resumed.reset(77);  // another episode, a few steps in: load_state must replace all of it
    trace(resumed, 0, 3);
    load(resumed, state);
    EXPECT_EQ(trace(resumed, 25, 40), expected);
  }
}

TEST(HighwayEnvState, EveryFieldRoundTrips) {
  Vehicle v;
  int k = 0;
  // Distinct values of each field's kind: reals, lane indices in range, flags flipped.
  Vehicle::for_each_field(v, [&](const char*, auto& f) {
    using F = std::remove_reference_t<decltype(f)>;
    ++k;
    if constexpr (std::is_same_v<F, double>) {
      f = 0.1 + k;
    } else if constexpr (std::is_same_v<F, bool>) {
      f = !f;
    } else if constexpr (std::is_same_v<F, Behaviour>) {
      f = Behaviour::kIdm;
    } else {
      f = 2;
    }
  });
  const EnvState state{{Vehicle{}, v}, 3.25, 17, 4, {-1.5, 0.25}};
  std::stringstream bytes;
  write_env_state(state, 3, bytes);
  const EnvState back = read_env_state(bytes, 3);
  ASSERT_EQ(back.vehicles.size(), 2u);
  std::vector<double> want, got;
  Vehicle::for_each_field(v, [&](const char*, const auto& f) { want.push_back(double(f)); });
  Vehicle::for_each_field(back.vehicles[1],
                          [&](const char*, const auto& f) { got.push_back(double(f)); });
  EXPECT_EQ(got, want);
  EXPECT_EQ(back.time, 3.25);
  EXPECT_EQ(back.frames, 17);
  EXPECT_EQ(back.steps, 4);
  EXPECT_EQ(back.last_command.acceleration, -1.5);
  EXPECT_EQ(back.last_command.steering, 0.25);
}

std::string load_error(HighwayEnvironment& env, const std::string& bytes) {
  try {
    load(env, bytes);
  } catch (const mthrl::nn::ArchiveError& e) {
    return e.what();
  }
  return "";
}

TEST(HighwayEnvState, BadStatesAreErrorsThatChangeNothing) {
  HighwayEnvironment source(highway_config(""));
  trace(source, 0, 5);
  const std::string good = saved(source);

  HighwayEnvironment env(highway_config(""));
  env.reset(3);
  trace(env, 0, 2);
  const std::string before = saved(env);

  // Cut at every byte, every byte flipped, each entry missing, one entry more: the env's state
  // and observation stay as they were (support/state_testing.hpp).
  EXPECT_TRUE(mthrl::testing::bad_states_change_nothing(env, good, "highway env state", [&] {
    std::vector<double> obs(env.spec().observation_size);
    env.observe(obs);
    return std::string(reinterpret_cast<const char*>(obs.data()), obs.size() * sizeof(double));
  }));
  load(env, before);
  EXPECT_NE(load_error(env, "not a state"), "");

  HighwayEnvironment four_lanes(highway_config("lanes: 4"));
  EXPECT_NE(load_error(four_lanes, good).find("entry 'highway/lanes' is 3 in the state, 4 in"),
            std::string::npos);

  Vehicle off_road;
  off_road.lane = 7;
  std::ostringstream bad_lane;
  write_env_state(EnvState{{off_road}, 0, 0, 0, {}}, 3, bad_lane);
  EXPECT_NE(
      load_error(env, bad_lane.str()).find("vehicle 0 field 'lane' = 7 is off the 3-lane road"),
      std::string::npos);

  EXPECT_EQ(saved(env), before);  // none of the failed loads touched the env
}

}  // namespace
}  // namespace highway
