#include "mthrl/config/settings.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace mthrl {
namespace {

template <class T>
const T& get_as(const Value& value, const std::string& key, const char* type) {
  const T* typed = std::get_if<T>(&value);
  if (!typed) throw std::logic_error(fmt::format("setting '{}' is not of type {}", key, type));
  return *typed;
}

}  // namespace

const Value& Settings::value(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) {
    throw std::logic_error(fmt::format("setting '{}' was not declared", path(key)));
  }
  return it->second;
}

bool Settings::boolean(const std::string& key) const {
  return get_as<bool>(value(key), key, "bool");
}
std::int64_t Settings::integer(const std::string& key) const {
  return get_as<std::int64_t>(value(key), key, "int");
}
double Settings::real(const std::string& key) const {
  return get_as<double>(value(key), key, "real");
}
const std::string& Settings::string(const std::string& key) const {
  return get_as<std::string>(value(key), key, "string");
}
const std::vector<double>& Settings::reals(const std::string& key) const {
  return get_as<std::vector<double>>(value(key), key, "list of real");
}
const std::vector<std::int64_t>& Settings::integers(const std::string& key) const {
  return get_as<std::vector<std::int64_t>>(value(key), key, "list of int");
}

SourceLocation Settings::where(const std::string& key) const {
  auto it = origins_.find(key);
  return it == origins_.end() ? SourceLocation{} : it->second.where;
}

std::string Settings::path(const std::string& key) const {
  return section_.empty() ? key : section_ + "." + key;
}

bool Settings::is_set(const std::string& key) const {
  auto it = origins_.find(key);
  return it != origins_.end() && it->second.user_set;
}

void Settings::put(const std::string& key, Value value, SourceLocation where, bool user_set) {
  values_[key] = std::move(value);
  origins_[key] = Origin{std::move(where), user_set};
}

}  // namespace mthrl
