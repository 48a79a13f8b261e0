#include "sweep_plan.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <set>
#include <stdexcept>

#include "mthrl/config/composer.hpp"
#include "mthrl/config/error.hpp"
#include "mthrl/config/resolved.hpp"
#include "mthrl/config/schema.hpp"
#include "mthrl/hash/fnv1a.hpp"
#include "run_setup.hpp"

namespace mthrl::host {
namespace {

// An error of the k-th (1-based) override, "--set:k:column", at the place of the sweep file
// where that override is written (`wheres`, in the order the overrides were applied).
ConfigError in_sweep_file(const ConfigError& e, const PlannedRun& run,
                          const std::vector<SourceLocation>& wheres) {
  const int k = e.where().line;
  if (e.where().file != "--set" || k < 1 || k > static_cast<int>(wheres.size())) return e;
  return ConfigError(
      wheres[static_cast<std::size_t>(k - 1)], e.key_path(),
      fmt::format("{} (in the run {}, seed {})", e.message(), run.spec.method, run.spec.seed));
}

// Checks `more` applied after the run's own overrides, as `mthrl eval` will apply them; an
// error points at its place: the run's overrides, runner.seed, then `more_wheres`.
// Returns the validated config.
ExperimentConfig check_overrides(const Registry& registry, const PlannedRun& run,
                                 const std::vector<std::string>& more,
                                 const std::vector<SourceLocation>& more_wheres) {
  std::vector<std::string> tested = run.train_overrides;
  tested.insert(tested.end(), more.begin(), more.end());
  std::vector<SourceLocation> wheres = run.spec.override_wheres;
  wheres.push_back(run.spec.seed_where);
  wheres.insert(wheres.end(), more_wheres.begin(), more_wheres.end());
  try {
    return validate_experiment(compose_config(run.spec.config, tested), registry);
  } catch (const ConfigError& e) {
    throw in_sweep_file(e, run, wheres);
  }
}

// The env sections of the env tests already built, by config file and overrides: the runs of a
// sweep share a few, and building one can mean reading a whole recording.
using BuiltEnvs = std::set<std::string>;

// Whether the runner validates at least once in its training.
bool validates(const runner::RunnerOptions& o) {
  return o.eval_every > 0 && o.eval_episodes > 0 && o.episodes >= o.eval_every;
}

// Names `run` and sets run.learns.
std::string checked_identity(const Registry& registry, PlannedRun& run, const SweepEvalSpec& eval,
                             BuiltEnvs& built) {
  const PreparedRun prepared = prepare_run(registry, run.spec.config, run.train_overrides);
  run.learns = prepared.runner->learns();
  if (eval.best && run.learns && !validates(prepared.runner->options())) {
    throw ConfigError(eval.best_where, "eval.best",
                      fmt::format("the run {}-s{} validates nothing (runner.eval_every, "
                                  "eval_episodes, episodes), so it has no best-validated model",
                                  run.spec.method, run.spec.seed));
  }
  check_overrides(registry, run, eval.overrides, eval.override_wheres);
  for (const SweepEnvTest& test : eval.envs) {
    // `mthrl eval --env NAME` swaps the env section in before the test's own overrides.
    std::vector<std::string> more = {fmt::format("env={{plugin: {}}}", test.env)};
    more.insert(more.end(), test.overrides.begin(), test.overrides.end());
    std::vector<SourceLocation> wheres = {test.where};
    wheres.insert(wheres.end(), test.override_wheres.begin(), test.override_wheres.end());
    const ExperimentConfig config = check_overrides(registry, run, more, wheres);
    // The env is built too, as `mthrl eval` will build it: a recording that is not there fails
    // now, not after the training.
    const std::string key = fmt::format("{}\n{}\n{}", run.spec.config.string(),
                                        fmt::join(run.spec.overrides, "\n"), fmt::join(more, "\n"));
    if (built.insert(key).second) {
      const SectionConfig& env = *config.find("env");
      registry.create<Env>(env.plugin, env.settings);
    }
  }

  std::uint64_t hash = hash::fnv1a(resolved_config(prepared.config, registry).to_yaml());
  hash = hash::fnv1a(fmt::format("\neval: {} {}", eval.episodes, eval.seed_base), hash);
  for (const std::string& assignment : eval.overrides) hash = hash::fnv1a("\n" + assignment, hash);
  return fmt::format("{}-s{}-{:016x}", run.spec.method, run.spec.seed, hash);
}

std::string identity(const Registry& registry, PlannedRun& run, const SweepEvalSpec& eval,
                     BuiltEnvs& built) {
  std::vector<SourceLocation> wheres = run.spec.override_wheres;
  wheres.push_back(run.spec.seed_where);
  try {
    return checked_identity(registry, run, eval, built);
  } catch (const ConfigError& e) {
    throw in_sweep_file(e, run, wheres);
  }
}

}  // namespace

SweepPlan plan_sweep(const Registry& registry, const SweepSpec& spec,
                     const std::filesystem::path& dir) {
  SweepPlan plan{.dir = dir, .eval = spec.eval, .runs = {}};
  std::set<std::string> ids;
  BuiltEnvs built;
  for (const SweepRunSpec& run_spec : spec.runs) {
    PlannedRun run{.spec = run_spec, .id = {}, .train_overrides = run_spec.overrides};
    run.train_overrides.push_back(fmt::format("runner.seed={}", run_spec.seed));
    run.id = identity(registry, run, spec.eval, built);
    if (!ids.insert(run.id).second) {
      throw std::invalid_argument(
          fmt::format("the sweep lists the run {} twice (same method, seed and config)", run.id));
    }
    plan.runs.push_back(std::move(run));
  }
  return plan;
}

}  // namespace mthrl::host
