#include "sweep_plan.hpp"

#include <fmt/format.h>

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
// where that override is written: the run's own, then runner.seed, then the test's.
ConfigError in_sweep_file(const ConfigError& e, const PlannedRun& run, const SweepEvalSpec& eval) {
  std::vector<SourceLocation> wheres = run.spec.override_wheres;
  wheres.push_back(run.spec.seed_where);
  wheres.insert(wheres.end(), eval.override_wheres.begin(), eval.override_wheres.end());
  const int k = e.where().line;
  if (e.where().file != "--set" || k < 1 || k > static_cast<int>(wheres.size())) return e;
  return ConfigError(
      wheres[static_cast<std::size_t>(k - 1)], e.key_path(),
      fmt::format("{} (in the run {}, seed {})", e.message(), run.spec.method, run.spec.seed));
}

std::string checked_identity(const Registry& registry, const PlannedRun& run,
                             const SweepEvalSpec& eval) {
  const PreparedRun prepared = prepare_run(registry, run.spec.config, run.train_overrides);
  // The test's overrides are checked against the same config, as `mthrl eval` will apply them.
  std::vector<std::string> tested = run.train_overrides;
  tested.insert(tested.end(), eval.overrides.begin(), eval.overrides.end());
  validate_experiment(compose_config(run.spec.config, tested), registry);

  std::uint64_t hash = hash::fnv1a(resolved_config(prepared.config, registry).to_yaml());
  hash = hash::fnv1a(fmt::format("\neval: {} {}", eval.episodes, eval.seed_base), hash);
  for (const std::string& assignment : eval.overrides) hash = hash::fnv1a("\n" + assignment, hash);
  return fmt::format("{}-s{}-{:016x}", run.spec.method, run.spec.seed, hash);
}

std::string identity(const Registry& registry, const PlannedRun& run, const SweepEvalSpec& eval) {
  try {
    return checked_identity(registry, run, eval);
  } catch (const ConfigError& e) {
    throw in_sweep_file(e, run, eval);
  }
}

}  // namespace

SweepPlan plan_sweep(const Registry& registry, const SweepSpec& spec,
                     const std::filesystem::path& dir) {
  SweepPlan plan{.dir = dir, .eval = spec.eval, .runs = {}};
  std::set<std::string> ids;
  for (const SweepRunSpec& run_spec : spec.runs) {
    PlannedRun run{.spec = run_spec, .id = {}, .train_overrides = run_spec.overrides};
    run.train_overrides.push_back(fmt::format("runner.seed={}", run_spec.seed));
    run.id = identity(registry, run, spec.eval);
    if (!ids.insert(run.id).second) {
      throw std::invalid_argument(
          fmt::format("the sweep lists the run {} twice (same method, seed and config)", run.id));
    }
    plan.runs.push_back(std::move(run));
  }
  return plan;
}

}  // namespace mthrl::host
