// The calibration of the APF module's threshold K_th (plugins/safety/apf/README.md,
// "Calibration"): the distribution of the risk severity K^l (Eq. 21)
//   (i)  in ordinary driving: every step of IDM + Stanley driving that is not in the last 2 s
//        before a collision (configs/calibration/apf_idm_stanley.yaml), and
//   (ii) in the 2 s before each collision of an untrained policy (the untrained MTHRL-HS
//        hierarchy, configs/calibration/apf_untrained.yaml; the rule drive's own collisions
//        are listed apart),
// and, for several K_th, the share of each that eta K^l >= K_th flags at eta = 0.9 (its value in
// evaluation and after the ramp), and the share of collisions with a flag in their last 2 s.
//
//   build/release/bench/apf_calibration [episodes per config, default 100] > calibration.md
//
// Episodes run greedily on TRAINING seeds (Runner::training_seed), never on the test block, so
// that choosing K_th from them tunes nothing on test episodes. The APF module only measures in
// these configs (every part off), so the drive is what it would be without it.

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "mthrl/config/composer.hpp"
#include "mthrl/config/schema.hpp"
#include "mthrl/registry.hpp"
#include "mthrl/runner/runner.hpp"

namespace {

using mthrl::runner::Runner;

constexpr double kWindow = 2.0;  // [s] before a collision
constexpr double kLead = 0.5;    // [s]: a warning this early leaves time to act
constexpr double kEta = 0.9;
constexpr std::uint64_t kSeed = 1;

struct Step {
  double time, risk;
  bool collision;
};

// K^l of the steps of one group, and the collisions' flags.
struct Group {
  std::vector<double> risks;
  std::vector<double> collision_peaks;  // per collision: the largest K^l of its last 2 s
  std::vector<double> early_peaks;      // the same without its last 0.5 s
};

struct Drive {
  Group ordinary, before_collision;
  std::int64_t episodes = 0, steps = 0;
};

Drive drive(const mthrl::Registry& registry, const std::string& config, int episodes) {
  const std::filesystem::path file =
      std::filesystem::path(MTHRL_SOURCE_DIR) / "configs" / "calibration" / config;
  const mthrl::ExperimentConfig c = mthrl::validate_experiment(
      mthrl::compose_config(file, {fmt::format("runner.seed={}", kSeed)}), registry);
  Runner runner(mthrl::runner::make_hierarchy(c, registry),
                mthrl::runner::read_runner_options(c.runner));
  std::vector<Step> steps;
  runner.set_step_sink([&](const mthrl::metrics::StepSample& s) {
    steps.push_back({s.time_s, s.safety.risk_low, s.collision});
  });
  Drive d;
  for (int k = 0; k < episodes; ++k) {
    steps.clear();
    runner.run_episode(Runner::training_seed(kSeed, k), mthrl::ActMode::kGreedy);
    ++d.episodes;
    d.steps += static_cast<std::int64_t>(steps.size());
    std::vector<bool> near(steps.size(), false);
    for (std::size_t i = 0; i < steps.size(); ++i) {
      if (!steps[i].collision) continue;
      double peak = 0, early = 0;
      for (std::size_t j = i + 1; j-- > 0 && steps[j].time > steps[i].time - kWindow - 1e-9;) {
        near[j] = true;
        peak = std::max(peak, steps[j].risk);
        if (steps[j].time <= steps[i].time - kLead + 1e-9) early = std::max(early, steps[j].risk);
      }
      d.before_collision.collision_peaks.push_back(peak);
      d.before_collision.early_peaks.push_back(early);
    }
    for (std::size_t i = 0; i < steps.size(); ++i) {
      (near[i] ? d.before_collision : d.ordinary).risks.push_back(steps[i].risk);
    }
  }
  return d;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// The percentage of `v` that eta K >= K_th flags.
double flagged(const std::vector<double>& v, double threshold) {
  if (v.empty()) return 0;
  const auto n = std::count_if(v.begin(), v.end(), [&](double k) { return kEta * k >= threshold; });
  return 100.0 * static_cast<double>(n) / static_cast<double>(v.size());
}

void distribution_row(const char* name, const std::vector<double>& v) {
  fmt::print("| {} | {} | {:.4f} | {:.4f} | {:.4f} | {:.4f} | {:.4f} |\n", name, v.size(),
             quantile(v, 0.5), quantile(v, 0.9), quantile(v, 0.95), quantile(v, 0.99),
             quantile(v, 1.0));
}

}  // namespace

int main(int argc, char** argv) {
  const int episodes = argc > 1 ? std::atoi(argv[1]) : 100;
  mthrl::Registry registry(mthrl::Registry::Options{
      .plugin_dirs = {MTHRL_PLUGIN_DIR}, .use_environment = false, .use_default_dir = false});
  registry.discover();
  const Drive rule = drive(registry, "apf_idm_stanley.yaml", episodes);
  const Drive untrained = drive(registry, "apf_untrained.yaml", episodes);

  fmt::print(
      "K^l per step (Eq. 21), {} greedy episodes per config on training seeds of run seed "
      "{}: IDM + Stanley {} steps, {} collisions; untrained MTHRL-HS {} steps, {} "
      "collisions.\n\n",
      episodes, kSeed, rule.steps, rule.before_collision.collision_peaks.size(), untrained.steps,
      untrained.before_collision.collision_peaks.size());
  fmt::print("| steps | n | median | p90 | p95 | p99 | max |\n|---|---|---|---|---|---|---|\n");
  distribution_row("(i) IDM + Stanley, ordinary", rule.ordinary.risks);
  distribution_row("(ii) untrained, 2 s before a collision", untrained.before_collision.risks);
  distribution_row("IDM + Stanley, 2 s before a collision", rule.before_collision.risks);
  distribution_row("untrained, the other steps", untrained.ordinary.risks);

  fmt::print(
      "\nShare flagged by 0.9 K^l >= K_th: of the steps; of the collisions with a flag in their "
      "last 2 s (warned), and in their last 2 s but 0.5 s (early).\n\n");
  fmt::print(
      "| K_th | (i) ordinary steps | (ii) steps before a collision | (ii) collisions warned | "
      "early | IDM + Stanley collisions warned | early |\n|---|---|---|---|---|---|---|\n");
  for (double threshold : {0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.325, 0.35, 0.375, 0.4, 0.45, 0.5}) {
    const Group& u = untrained.before_collision;
    const Group& r = rule.before_collision;
    fmt::print("| {} | {:.2f}% | {:.2f}% | {:.2f}% | {:.2f}% | {:.2f}% | {:.2f}% |\n", threshold,
               flagged(rule.ordinary.risks, threshold), flagged(u.risks, threshold),
               flagged(u.collision_peaks, threshold), flagged(u.early_peaks, threshold),
               flagged(r.collision_peaks, threshold), flagged(r.early_peaks, threshold));
  }
  return 0;
}
