#include "mthrl/rl/schedule.hpp"

#include <gtest/gtest.h>

#include <string>

#include "mthrl/config/error.hpp"
#include "support/read_keys.hpp"

namespace mthrl::rl {
namespace {

TEST(RlSchedule, ConstantLinearExponentialByHand) {
  EXPECT_EQ(Schedule::constant(0.3).at(0), 0.3);
  EXPECT_EQ(Schedule::constant(0.3).at(1'000'000), 0.3);
  const Schedule lin = Schedule::linear(0.5, 0.01, 100);
  EXPECT_DOUBLE_EQ(lin.at(0), 0.5);
  EXPECT_DOUBLE_EQ(lin.at(50), 0.255);
  EXPECT_DOUBLE_EQ(lin.at(100), 0.01);
  EXPECT_DOUBLE_EQ(lin.at(5000), 0.01);
  const Schedule exp = Schedule::exponential(0.2, 0.002, 100);
  EXPECT_DOUBLE_EQ(exp.at(0), 0.2);
  EXPECT_NEAR(exp.at(50), 0.02, 1e-15);  // geometric mean
  EXPECT_NEAR(exp.at(100), 0.002, 1e-15);
  EXPECT_NEAR(exp.at(200), 0.002, 1e-15);
  EXPECT_DOUBLE_EQ(Schedule::linear(1, 0, 0).at(0), 0);  // no decay steps: final at once
}

TEST(RlSchedule, Validity) {
  std::string error;
  EXPECT_TRUE(Schedule::linear(1, 0, 10).is_valid(&error));
  EXPECT_FALSE(Schedule::exponential(1, 0, 10).is_valid(&error));
  EXPECT_NE(error.find("exponential"), std::string::npos);
  EXPECT_FALSE(Schedule::linear(1, 0, -1).is_valid(&error));
  EXPECT_NE(error.find("decay_steps"), std::string::npos);
}

// A learner's options with a schedule, and its key table.
struct Explorer {
  Schedule epsilon = Schedule::linear(0.5, 0.01, 1000);
};

KeyTable<Explorer> explorer_keys() {
  KeyTable<Explorer> table;
  table.include("epsilon", &Explorer::epsilon, schedule_keys("epsilon", 0, 1));
  return table;
}

Schedule read_epsilon(const std::string& yaml) {
  return testing::read_keys(explorer_keys(), yaml).epsilon;
}

TEST(RlSchedule, KeysRoundTripThroughSettings) {
  const Schedule defaults = read_epsilon("{}");
  EXPECT_EQ(defaults.kind, ScheduleKind::kLinear);
  EXPECT_EQ(defaults.initial, 0.5);
  EXPECT_EQ(defaults.final, 0.01);
  EXPECT_EQ(defaults.decay_steps, 1000);
  const Schedule set = read_epsilon("epsilon: {schedule: exponential, initial: 0.4, final: 0.1}");
  EXPECT_EQ(set.kind, ScheduleKind::kExponential);
  EXPECT_EQ(set.initial, 0.4);
  try {
    read_epsilon("epsilon: {schedule: exponential, final: 0}");
    FAIL() << "an exponential schedule to 0 was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "test.epsilon.initial");
  }
}

}  // namespace
}  // namespace mthrl::rl
