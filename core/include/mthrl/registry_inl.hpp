#pragma once
// Template parts of registry.hpp.

#include <stdexcept>

#include "mthrl/env.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/policy.hpp"
#include "mthrl/safety.hpp"

namespace mthrl {

template <PluginInterface T>
constexpr PluginKind kind_of() {
  if constexpr (std::same_as<T, Env>) return PluginKind::kEnv;
  if constexpr (std::same_as<T, Policy>) return PluginKind::kPolicy;
  if constexpr (std::same_as<T, Guidance>) return PluginKind::kGuidance;
  if constexpr (std::same_as<T, Safety>) return PluginKind::kSafety;
}

template <PluginInterface T>
std::shared_ptr<T> Registry::create(const std::string& name, const Settings& settings) const {
  std::shared_ptr<PluginObject> object = create_object(kind_of<T>(), name, settings);
  std::shared_ptr<T> typed = std::dynamic_pointer_cast<T>(object);
  if (!typed) {
    throw PluginError(
        find(kind_of<T>(), name).file,
        std::string("factory made an object that is not a ") + to_string(kind_of<T>()));
  }
  return typed;
}

}  // namespace mthrl
