#include <fmt/format.h>

#include "mthrl/config/error.hpp"
#include "mthrl/config/schema.hpp"
#include "mthrl/registry.hpp"
#include "mthrl/runner/runner.hpp"

namespace mthrl::runner {

namespace {

// Where a section was written: the position of its first key (a defaulted key reports the
// section's own position).
SourceLocation where(const SectionConfig& section) {
  const auto& values = section.settings.values();
  return values.empty() ? SourceLocation{} : section.settings.where(values.begin()->first);
}

}  // namespace

Hierarchy make_hierarchy(const ExperimentConfig& config, const Registry& registry) {
  auto section = [&](const char* name) { return config.find(name); };
  const SectionConfig* env = section("env");
  const SectionConfig* low = section("low");
  const SectionConfig* high = section("high");
  const SectionConfig* guidance = section("guidance");
  const SourceLocation top = config.runner.where("episodes");
  if (env == nullptr) throw ConfigError(top, "env", "missing: a run needs an env section");
  if (low == nullptr) throw ConfigError(top, "low", "missing: a run needs a low-level policy");
  if (high != nullptr && guidance == nullptr) {
    throw ConfigError(where(*high), "guidance",
                      "missing: a high level acts through a guidance section");
  }
  Hierarchy h;
  h.env = registry.create<Env>(env->plugin, env->settings);
  h.low = registry.create<Policy>(low->plugin, low->settings);
  if (guidance != nullptr)
    h.guidance = registry.create<Guidance>(guidance->plugin, guidance->settings);
  if (high != nullptr) h.high = registry.create<Policy>(high->plugin, high->settings);
  if (const SectionConfig* safety = section("safety")) {
    h.safety = registry.create<Safety>(safety->plugin, safety->settings);
  }
  return h;
}

}  // namespace mthrl::runner
