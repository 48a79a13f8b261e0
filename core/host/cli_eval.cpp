// `mthrl eval RUN_DIR|CONFIG [--episodes 100] [--model final|best] [--env NAME]
// [--set KEY=VALUE]... [--out DIR] [--seed-base N] [--record N]`:
// the paper's test protocol. Greedy episodes of at most 100 s at V/C 0.3 on the fixed block of
// test seeds base, base + 1, ... (Runner::test_seed), never seen in training or validation; a
// Markdown table laid out like Table II on stdout; episodes.csv, steps.csv, distributions.csv
// (Figs. 4-6 binned) and table.{md,csv,tex} in DIR (default RUN_DIR/test, or
// runs/<config>-<time>/test for a config); with --record N, the first N episodes as traces in
// DIR/traces/episode_<k>.json.
// `--env NAME` replaces the env section with that env plugin's defaults before the --set apply
// (a policy trained on highway evaluated on highD replay: --env highd --set env.path=DIR), and
// the default output directory becomes RUN_DIR/test-NAME. `--model best` tests the best-validated
// policy, RUN_DIR/model-best (runner/training.hpp), into RUN_DIR/test-best (test-best-NAME with
// --env) instead of the final one, RUN_DIR/model. A config is evaluated as it is, so only
// one whose policies learn nothing (IDM + Stanley) makes sense without a run directory.

#include <fmt/format.h>

#include "mthrl/config/composer.hpp"
#include "mthrl/metrics/episode_log.hpp"
#include "mthrl/metrics/result_table.hpp"
#include "mthrl/metrics/step_distributions.hpp"
#include "mthrl/metrics/step_log.hpp"
#include "mthrl/runner/training.hpp"
#include "mthrl/trace/trace_recorder.hpp"
#include "run_setup.hpp"
#include "verbs.hpp"

namespace mthrl::host {
namespace {

struct EvalArgs {
  std::string target;
  int episodes = 100;
  std::vector<std::string> overrides;
  std::string model = "final";  // or "best": RUN_DIR/model-best
  std::string env;              // replaces the env section when set
  std::string out;
  std::uint64_t seed_base = 0;
  int record = 0;
};

// The test protocol (the paper's Sec. V): episodes of at most 100 s at V/C 0.3, applied to the
// env keys that say so where the env declares them; the user's --set come after.
std::vector<std::string> protocol_overrides(const Registry& registry,
                                            const std::filesystem::path& config,
                                            const std::vector<std::string>& user) {
  const ExperimentConfig plain = validate_experiment(compose_config(config, user), registry);
  std::vector<std::string> overrides;
  if (const SectionConfig* env = plain.find("env")) {
    const PluginDescriptor& d = *registry.find(PluginKind::kEnv, env->plugin).descriptor;
    for (const auto& [key, value] : {std::pair{"duration", "100"}, {"paper.vc_ratio", "0.3"}}) {
      for (const KeySpec& spec : d.keys) {
        if (spec.name() == key) overrides.push_back(fmt::format("env.{}={}", key, value));
      }
    }
  }
  overrides.insert(overrides.end(), user.begin(), user.end());
  return overrides;
}

int eval_verb(const Registry& registry, const EvalArgs& args) {
  const std::filesystem::path target = args.target;
  const bool run_dir = std::filesystem::is_directory(target);
  const std::filesystem::path config = run_dir ? target / "config.yaml" : target;
  const std::string method = run_dir ? read_run_method(target) : target.stem().string();
  std::vector<std::string> overrides = args.overrides;
  if (!args.env.empty()) {
    overrides.insert(overrides.begin(), fmt::format("env={{plugin: {}}}", args.env));
  }
  const bool best = args.model == "best";
  if (best && !run_dir) {
    throw std::invalid_argument("--model best: evaluate a run directory, not a config");
  }
  const std::filesystem::path model = target / (best ? "model-best" : "model");
  if (best && !std::filesystem::is_directory(model)) {
    throw std::invalid_argument(fmt::format(
        "{}: no best-validated model (the run has validated nothing yet, or was trained by an "
        "mthrl without model-best)",
        model.string()));
  }
  PreparedRun run = prepare_run(registry, config, protocol_overrides(registry, config, overrides));
  if (run_dir) {
    try {
      run.runner->load_model(model);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(e.what());  // a missing or mismatched model is bad input
    }
  } else if (run.runner->learns()) {
    throw std::invalid_argument(fmt::format(
        "{}: its policies learn; train it first (mthrl train {}) and evaluate the run directory",
        target.string(), target.string()));
  }
  if (args.episodes < 1) throw std::invalid_argument("--episodes must be at least 1");
  if (args.record < 0) throw std::invalid_argument("--record must be at least 0");
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < args.episodes; ++k)
    seeds.push_back(runner::Runner::test_seed(args.seed_base, k));
  const std::string test_dir =
      std::string(best ? "test-best" : "test") + (args.env.empty() ? "" : "-" + args.env);
  const std::filesystem::path out = !args.out.empty()
                                        ? std::filesystem::path(args.out)
                                        : (run_dir ? target : default_run_dir(target)) / test_dir;

  metrics::StepLog steps;
  metrics::StepDistributions distributions;
  trace::TraceRecorder recorder;
  std::int64_t episode = 0;
  const DrivingScene& scene = run.runner->hierarchy().env->scene();
  run.runner->set_step_sink([&](const metrics::StepSample& s) {
    steps.add(episode, s);
    distributions.add(s);
    if (episode >= args.record) return;
    if (s.step == 0) recorder.begin(scene, seeds[static_cast<std::size_t>(episode)]);
    recorder.add_step(scene, run.runner->current_guidance(), s);
  });
  metrics::EpisodeLog log;
  if (args.record > 0) std::filesystem::create_directories(out / "traces");
  for (std::uint64_t seed : seeds) {
    const runner::EpisodeResult r = run.runner->run_episode(seed, ActMode::kGreedy);
    log.add(episode, seed, r.metrics);
    if (episode < args.record) {
      recorder.write(out / "traces" / fmt::format("episode_{}.json", episode), scene, r.metrics);
    }
    ++episode;
  }
  metrics::ResultTable table;
  table.add(method, log.summaries());
  std::filesystem::create_directories(out);
  log.write_csv(out / "episodes.csv");
  steps.write_csv(out / "steps.csv");
  distributions.write_csv(out / "distributions.csv");
  table.write(out);
  fmt::print("{}\n{} test episodes (seeds {}..{}) -> {}\n", table.markdown(), seeds.size(),
             seeds.front(), seeds.back(), out.string());
  return kExitOk;
}

}  // namespace

Handler add_eval_verb(CLI::App& app, HostContext& context) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* verb =
      app.add_subcommand("eval", "Evaluate a trained run (or a rule config) on the test protocol");
  verb->add_option("TARGET", args->target, "A run directory of `mthrl train`, or a config")
      ->required();
  verb->add_option("--episodes", args->episodes, "Test episodes (default 100)");
  verb->add_option("--model", args->model,
                   "final (default): RUN_DIR/model; best: the best-validated RUN_DIR/model-best")
      ->check(CLI::IsMember({"final", "best"}));
  verb->add_option("--env", args->env,
                   "Evaluate on this env plugin, with its defaults (then --set), e.g. highd")
      ->type_name("NAME");
  verb->add_option("--set", args->overrides, "Override a key (repeatable)")->type_name("KEY=VALUE");
  verb->add_option("--out", args->out,
                   "Output directory (default RUN_DIR/test, test-best with --model best, "
                   "then -NAME with --env)")
      ->type_name("DIR");
  verb->add_option("--seed-base", args->seed_base,
                   "First test seed (default 0): move the block for a check on unseen seeds")
      ->type_name("N");
  verb->add_option("--record", args->record,
                   "Save the first N episodes as traces in DIR/traces (default 0)")
      ->type_name("N");
  return [&context, args] { return eval_verb(context.registry, *args); };
}

}  // namespace mthrl::host
