// `mthrl plot`: the paper's Figs. 3-6 of a trained and evaluated run, and of a sweep directory,
// as PNG and SVG through gnuplot (Debian's gnuplot-nox, which tools/install-deps.sh installs).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "mthrl/io/csv_columns.hpp"
#include "mthrl/metrics/step_distributions.hpp"
#include "support/host_run.hpp"
#include "support/test_paths.hpp"

namespace mthrl {
namespace {

using ::testing::HasSubstr;
using testing::HostRun;
using testing::lines;
using testing::read;
using testing::run_host;
using testing::shipped_config;
using Ttc = metrics::StepDistributions::Ttc;

constexpr bool kAllPlugins = MTHRL_ALL_PLUGINS;

// A run of MTHRL-H trained for 3 short episodes and tested on 1.
std::filesystem::path evaluated_run(const std::filesystem::path& dir, const std::string& seed) {
  const HostRun train = run_host({"train", shipped_config("mthrl_h"), "--run-dir", dir.string(),
                                  "--set", "runner.episodes=3", "--set", "runner.eval_every=0",
                                  "--set", "env.duration=10", "--set", "runner.seed=" + seed});
  EXPECT_EQ(train.status, 0) << train.err;
  const HostRun eval =
      run_host({"eval", dir.string(), "--episodes", "1", "--set", "env.duration=10"});
  EXPECT_EQ(eval.status, 0) << eval.err;
  return dir;
}

const std::vector<std::string> kFigures = {"fig3_training", "fig4_acceleration_speed",
                                           "fig5_steering_cdd", "fig6_ttc"};

void expect_figures(const std::filesystem::path& plots, std::vector<std::string> names = kFigures) {
  for (const std::string& name : names) {
    const std::string png = read(plots / (name + ".png"));
    ASSERT_GT(png.size(), 1000u) << name;
    EXPECT_EQ(png.substr(1, 3), "PNG") << name;
    EXPECT_THAT(read(plots / (name + ".svg")), HasSubstr("<svg")) << name;
    EXPECT_TRUE(std::filesystem::exists(plots / "data" / (name + ".gp"))) << name;
  }
}

TEST(Plot, DrawsFigs3To6OfARun) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const std::filesystem::path run = evaluated_run(testing::scratch_dir("run") / "run", "1");
  const HostRun plot = run_host({"plot", run.string(), "--window", "2"});
  ASSERT_EQ(plot.status, 0) << plot.err;
  expect_figures(run / "plots");
  // The TTC boxes below the cap: drawn where a test step had a neighbour closing in.
  const metrics::StepDistributions test =
      metrics::StepDistributions::read_csv(run / "test" / "distributions.csv");
  if (test.percent_below_cap(Ttc::kCurrent) > 0 || test.percent_below_cap(Ttc::kTarget) > 0) {
    EXPECT_EQ(lines(plot.out).size(), 10u) << plot.out;
    expect_figures(run / "plots", {"fig6_ttc_closing"});
  } else {
    EXPECT_EQ(lines(plot.out).size(), 9u) << plot.out;
    EXPECT_THAT(plot.out, HasSubstr("(fig6_ttc_closing without mthrl_h: no test step with a TTC "
                                    "below the 10 s cap)"));
  }
  // The training curve: a moving average of 2 over the 3 episodes, one run, so no band.
  const std::vector<std::string> curve = lines(read(run / "plots" / "data" / "training_0.dat"));
  ASSERT_EQ(curve.size(), 4u);
  std::istringstream row(curve[2]);
  double episode = 0, mean = 0, lo = 0, hi = 0;
  row >> episode >> mean >> lo >> hi;
  EXPECT_EQ(episode, 2);
  EXPECT_EQ(lo, mean);
  EXPECT_EQ(hi, mean);
}

TEST(Plot, DrawsOneCurveWithASeedBandPerMethodOfASweep) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const std::filesystem::path sweep = testing::scratch_dir("sweep");
  evaluated_run(sweep / "runs" / "mthrl_h-s0", "0");
  evaluated_run(sweep / "runs" / "mthrl_h-s1", "1");
  evaluated_run(sweep / "runs" / "mthrl_h-s2", "2");
  // A run under way is not drawn, and a method without a training (the rule reference) is
  // left out of Fig. 3 only.
  evaluated_run(sweep / "runs" / "ppo-s0.partial", "0");
  const std::filesystem::path rule = sweep / "runs" / "idm_stanley-s0";
  ASSERT_EQ(run_host({"train", shipped_config("idm_stanley"), "--run-dir", rule.string(), "--set",
                      "runner.episodes=0"})
                .status,
            0);
  ASSERT_EQ(run_host({"eval", rule.string(), "--episodes", "1", "--set", "env.duration=10"}).status,
            0);
  // The rule's test steps replaced by five known ones: TTC-C 2, 4, 6 s and twice the cap, TTC-T
  // always at the cap.
  metrics::StepDistributions known;
  for (const double ttc : {2.0, 4.0, 6.0, 10.0, 10.0}) {
    metrics::StepSample step;
    step.speed = 20;
    step.ttc_current = ttc;
    step.ttc_target = 10;
    known.add(step);
  }
  known.write_csv(rule / "test" / "distributions.csv");
  // A run kept as a results directory keeps: no weights, no steps.csv.
  std::filesystem::remove_all(sweep / "runs" / "mthrl_h-s1" / "model");
  std::filesystem::remove(sweep / "runs" / "mthrl_h-s1" / "test" / "steps.csv");
  const std::filesystem::path out = testing::scratch_dir("plots") / "figures";
  const HostRun plot = run_host({"plot", sweep.string(), "--out", out.string()});
  ASSERT_EQ(plot.status, 0) << plot.err;
  expect_figures(out);
  expect_figures(out, {"fig6_ttc_closing"});
  // Below the cap: the rule's TTC-C box of 2, 4 and 6 s (the bins' centres), no TTC-T box, and
  // the shares in the labels.
  EXPECT_EQ(read(out / "data" / "ttc_closing_0.dat"),
            "# k whisker_low q1 median q3 whisker_high [s]; k 0: TTC-C, 1: TTC-T; the test steps "
            "below the 10 s cap\n0 2.005 4.005 4.005 6.005 6.005\n");
  const std::string closing = read(out / "data" / "fig6_ttc_closing.gp");
  EXPECT_THAT(closing, HasSubstr("\"idm_stanley C 60.0%%\" 1, \"idm_stanley T 0.0%%\" 2"));
  EXPECT_THAT(plot.out, HasSubstr("(Fig. 3 without idm_stanley: no progress.csv rows)"));
  const std::string fig3 = read(out / "data" / "fig3_training.gp");
  EXPECT_THAT(fig3, HasSubstr("title \"mthrl_h\""));
  EXPECT_THAT(fig3, ::testing::Not(HasSubstr("idm_stanley")));
  EXPECT_THAT(fig3, ::testing::Not(HasSubstr("ppo")));
  EXPECT_THAT(read(out / "data" / "fig6_ttc.gp"), HasSubstr("idm_stanley T"));
  // Fig. 3's band: at episode 1 the moving average is each run's own TR, so the row holds the
  // three seeds' mean and mean +- their population std (narrower than their range).
  std::vector<double> first;
  for (const char* run : {"mthrl_h-s0", "mthrl_h-s1", "mthrl_h-s2"}) {
    first.push_back(
        io::read_csv_columns(sweep / "runs" / run / "progress.csv", {"TR"}).at("TR").front());
  }
  const double expected_mean = (first[0] + first[1] + first[2]) / 3;
  double squares = 0;
  for (const double tr : first) squares += (tr - expected_mean) * (tr - expected_mean);
  const double expected_std = std::sqrt(squares / 3);
  ASSERT_GT(expected_std, 0);
  const std::vector<std::string> curve = lines(read(out / "data" / "training_1.dat"));  // k 1
  ASSERT_EQ(curve.size(), 4u);  // the header and episodes 1-3
  std::istringstream row(curve[1]);
  double episode = 0, mean = 0, lower = 0, upper = 0;
  row >> episode >> mean >> lower >> upper;
  EXPECT_EQ(episode, 1);
  EXPECT_NEAR(mean, expected_mean, 1e-9);
  EXPECT_NEAR(lower, expected_mean - expected_std, 1e-9);
  EXPECT_NEAR(upper, expected_mean + expected_std, 1e-9);
  // Fig. 6: one box of TTC-C and one of TTC-T, ordered whisker <= q1 <= median <= q3 <= whisker.
  const std::vector<std::string> boxes = lines(read(out / "data" / "ttc_0.dat"));
  ASSERT_EQ(boxes.size(), 3u);
  for (std::size_t k = 1; k < 3; ++k) {
    std::istringstream row(boxes[k]);
    double index = 0, low = 0, q1 = 0, median = 0, q3 = 0, high = 0;
    row >> index >> low >> q1 >> median >> q3 >> high;
    EXPECT_EQ(index, static_cast<double>(k - 1));
    EXPECT_LE(low, q1);
    EXPECT_LE(q1, median);
    EXPECT_LE(median, q3);
    EXPECT_LE(q3, high);
    EXPECT_GE(low, 0);
    EXPECT_LE(high, 10);
  }
}

TEST(Plot, RefusesADirectoryWithNothingToPlot) {
  const std::filesystem::path dir = testing::scratch_dir("empty");
  const HostRun plot = run_host({"plot", dir.string()});
  EXPECT_EQ(plot.status, 2);
  EXPECT_THAT(plot.err, HasSubstr("neither a run directory (run.yaml) nor a sweep directory"));
  EXPECT_EQ(lines(plot.err).size(), 1u);
}

}  // namespace
}  // namespace mthrl
