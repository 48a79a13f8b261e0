#include "sweep_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <string_view>
#include <utility>

#include "mthrl/config/composer.hpp"
#include "mthrl/config/error.hpp"
#include "mthrl/config/key_spec.hpp"
#include "mthrl/config/scalar.hpp"
#include "mthrl/config/suggest.hpp"

namespace mthrl::host {
namespace {

void expect(bool ok, const ConfigNode& node, const std::string& path, const char* what) {
  if (!ok) throw_type_error(node, path, what);
}

// Refuses any key of `map` not in `known`, at the key's own position.
void check_keys(const ConfigNode& map, const std::string& path,
                const std::vector<std::string>& known) {
  expect(map.is_map(), map, path, "a map");
  for (const auto& [key, value] : map.entries()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      throw ConfigError(map.key_where(key), join_key(path, key),
                        fmt::format("unknown key of {}{}", path.empty() ? "a sweep file" : path,
                                    suggestion(key, known)));
    }
  }
}

const ConfigNode& required(const ConfigNode& map, const std::string& key, const std::string& path) {
  const ConfigNode* node = map.find(key);
  if (node == nullptr) throw ConfigError(map.where(), path, fmt::format("needs '{}'", key));
  return *node;
}

const std::vector<ConfigNode>& list(const ConfigNode& node, const std::string& path) {
  expect(node.is_sequence() && !node.items().empty(), node, path, "a non-empty list");
  return node.items();
}

// An integer of at least `least` that fits T, written as a config's integers are.
template <class T>
T natural(const ConfigNode& node, const std::string& path, T least) {
  const std::int64_t value = parse_int(node, path);
  if (value < static_cast<std::int64_t>(least)) {
    throw ConfigError(node.where(), path, fmt::format("must be >= {}, got {}", least, value));
  }
  if (!std::in_range<T>(value)) {
    throw ConfigError(node.where(), path, fmt::format("integer out of range: {}", value));
  }
  return static_cast<T>(value);
}

// A row of the aggregate and part of a directory name: letters, digits and "._+-" only.
std::string name(const ConfigNode& node, const std::string& path) {
  const std::string t = parse_string(node, path);
  const bool ok = !t.empty() && std::all_of(t.begin(), t.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) ||
           std::string_view("._+-").find(c) != std::string_view::npos;
  });
  if (!ok) throw ConfigError(node.where(), path, "expected a name of letters, digits and ._+-");
  return t;
}

// A config path, relative to the file the path is written in (which may be an included one).
std::filesystem::path config_path(const ConfigNode& node, const std::string& path) {
  const std::filesystem::path written = parse_string(node, path);
  return (std::filesystem::path(node.where().file).parent_path() / written).lexically_normal();
}

// --set assignments and where each is written.
struct Overrides {
  std::vector<std::string> assignments;
  std::vector<SourceLocation> wheres;
};

// runner.seed is the seeds axis and no override's to make.
Overrides overrides(const ConfigNode* node, const std::string& path) {
  Overrides out;
  if (node == nullptr) return out;
  expect(node->is_sequence(), *node, path, "a list");
  for (const ConfigNode& item : node->items()) {
    std::string assignment = parse_string(item, path);
    if (assignment.starts_with("runner.seed=")) {
      throw ConfigError(item.where(), path, "runner.seed is the sweep's seeds axis, not a --set");
    }
    out.assignments.push_back(std::move(assignment));
    out.wheres.push_back(item.where());
  }
  return out;
}

// A run of `config` at `seed` with the overrides `first`, then `second`.
SweepRunSpec make_run(std::string method, std::filesystem::path config, const ConfigNode& seed,
                      const std::string& seed_path, Overrides first, const Overrides& second) {
  first.assignments.insert(first.assignments.end(), second.assignments.begin(),
                           second.assignments.end());
  first.wheres.insert(first.wheres.end(), second.wheres.begin(), second.wheres.end());
  return {.method = std::move(method),
          .config = std::move(config),
          .seed = natural<std::uint64_t>(seed, seed_path, 0),
          .overrides = std::move(first.assignments),
          .override_wheres = std::move(first.wheres),
          .seed_where = seed.where()};
}

std::vector<SweepEnvTest> env_tests(const ConfigNode* node, int episodes) {
  std::vector<SweepEnvTest> tests;
  if (node == nullptr) return tests;
  expect(node->is_map() && !node->entries().empty(), *node, "eval.envs", "a non-empty map");
  for (const auto& [key, value] : node->entries()) {
    const std::string path = join_key("eval.envs", key);
    check_keys(value, path, {"episodes", "set"});
    SweepEnvTest test{.env = name(ConfigNode::scalar(key, node->key_where(key)), path),
                      .episodes = episodes,
                      .overrides = {},
                      .override_wheres = {},
                      .where = node->key_where(key)};
    if (const ConfigNode* n = value.find("episodes")) {
      test.episodes = natural(*n, join_key(path, "episodes"), 1);
    }
    Overrides set = overrides(value.find("set"), join_key(path, "set"));
    test.overrides = std::move(set.assignments);
    test.override_wheres = std::move(set.wheres);
    tests.push_back(std::move(test));
  }
  return tests;
}

SweepEvalSpec eval_spec(const ConfigNode* node) {
  SweepEvalSpec eval;
  if (node == nullptr) return eval;
  check_keys(*node, "eval", {"episodes", "seed_base", "set", "record", "envs", "best"});
  if (const ConfigNode* n = node->find("episodes")) eval.episodes = natural(*n, "eval.episodes", 1);
  if (const ConfigNode* n = node->find("seed_base")) {
    eval.seed_base = natural<std::uint64_t>(*n, "eval.seed_base", 0);
  }
  if (const ConfigNode* n = node->find("record")) eval.record = natural(*n, "eval.record", 0);
  if (const ConfigNode* n = node->find("best")) {
    eval.best = parse_bool(*n, "eval.best");
    eval.best_where = node->key_where("best");
  }
  Overrides set = overrides(node->find("set"), "eval.set");
  eval.overrides = std::move(set.assignments);
  eval.override_wheres = std::move(set.wheres);
  eval.envs = env_tests(node->find("envs"), eval.episodes);
  return eval;
}

enum class GridOrder { kMethodsFirst, kSeedsFirst };

GridOrder grid_order(const ConfigNode* node) {
  if (node == nullptr) return GridOrder::kMethodsFirst;
  const std::string value = parse_string(*node, "order");
  if (value == "methods_first") return GridOrder::kMethodsFirst;
  if (value == "seeds_first") return GridOrder::kSeedsFirst;
  throw ConfigError(node->where(), "order",
                    fmt::format("expected methods_first or seeds_first, got '{}'{}", value,
                                suggestion(value, {"methods_first", "seeds_first"})));
}

// configs x variants x seeds, seeds innermost unless `order: seeds_first`.
void add_grid(const ConfigNode& root, const Overrides& common, std::vector<SweepRunSpec>& runs) {
  const std::size_t first = runs.size();
  const ConfigNode* configs = root.find("configs");
  const ConfigNode* seeds = root.find("seeds");
  const ConfigNode* variants = root.find("variants");
  if (configs == nullptr) {
    for (const ConfigNode* stray : {seeds, variants, root.find("order")}) {
      if (stray != nullptr) throw ConfigError(stray->where(), "", "a grid needs 'configs'");
    }
    return;
  }
  if (seeds == nullptr) throw ConfigError(configs->where(), "configs", "a grid needs 'seeds'");
  const std::vector<ConfigNode>& seed_nodes = list(*seeds, "seeds");
  // No variants: one unnamed variant without overrides.
  std::vector<std::pair<std::string, Overrides>> variant_sets = {{"", {}}};
  if (variants != nullptr) {
    expect(variants->is_map() && !variants->entries().empty(), *variants, "variants",
           "a non-empty map");
    variant_sets.clear();
    for (const auto& [key, value] : variants->entries()) {
      const std::string path = join_key("variants", key);
      variant_sets.emplace_back(name(ConfigNode::scalar(key, variants->key_where(key)), path),
                                overrides(&value, path));
    }
  }
  std::vector<std::size_t> seed_index;  // of each grid run, for order: seeds_first
  for (const ConfigNode& config : list(*configs, "configs")) {
    const std::filesystem::path file = config_path(config, "configs");
    for (const auto& [variant, variant_overrides] : variant_sets) {
      const std::string method =
          variant.empty() ? file.stem().string() : file.stem().string() + "-" + variant;
      for (std::size_t s = 0; s < seed_nodes.size(); ++s) {
        runs.push_back(make_run(method, file, seed_nodes[s], "seeds", common, variant_overrides));
        seed_index.push_back(s);
      }
    }
  }
  if (grid_order(root.find("order")) == GridOrder::kSeedsFirst) {
    // Every method at the first seed, then at the next: a long sweep stopped early still has
    // whole rows of the table at its first seeds.
    std::vector<std::size_t> order(seed_index.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return seed_index[a] < seed_index[b]; });
    std::vector<SweepRunSpec> grid;
    for (std::size_t i : order) grid.push_back(std::move(runs[first + i]));
    std::move(grid.begin(), grid.end(), runs.begin() + static_cast<std::ptrdiff_t>(first));
  }
}

void add_list(const ConfigNode& root, const Overrides& common, std::vector<SweepRunSpec>& runs) {
  const ConfigNode* entries = root.find("runs");
  if (entries == nullptr) return;
  for (const ConfigNode& entry : list(*entries, "runs")) {
    check_keys(entry, "runs", {"config", "seed", "set", "name"});
    const std::filesystem::path file =
        config_path(required(entry, "config", "runs"), "runs.config");
    const ConfigNode* method = entry.find("name");
    runs.push_back(make_run(method != nullptr ? name(*method, "runs.name") : file.stem().string(),
                            file, required(entry, "seed", "runs"), "runs.seed", common,
                            overrides(entry.find("set"), "runs.set")));
  }
}

}  // namespace

SweepSpec read_sweep_file(const std::filesystem::path& file) {
  const ConfigNode root = load_config(file);
  check_keys(root, "", {"configs", "seeds", "variants", "order", "runs", "set", "eval"});
  const Overrides common = overrides(root.find("set"), "set");
  SweepSpec spec;
  add_grid(root, common, spec.runs);
  add_list(root, common, spec.runs);
  if (spec.runs.empty()) {
    throw ConfigError(root.where(), "", "no runs: give 'configs' and 'seeds', or 'runs'");
  }
  spec.eval = eval_spec(root.find("eval"));
  return spec;
}

}  // namespace mthrl::host
