#pragma once
// The validated configuration of one plugin instance: every declared key has a value (the user's,
// or the declared default), already type- and range-checked. Factories read it with typed getters;
// asking for an undeclared key or the wrong type is a programming error and throws
// std::logic_error.
//
// A plugin that finds a semantic problem the schema cannot express (three lanes cannot hold the
// requested density, say) throws ConfigError at `where(key)` so the user sees the file position:
//
//   if (vc > capacity) throw mthrl::ConfigError(s.where("vc_ratio"), s.path("vc_ratio"), "...");

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "mthrl/config/key_spec.hpp"
#include "mthrl/config/source.hpp"
#include "mthrl/export.hpp"

namespace mthrl {

class MTHRL_API Settings {
 public:
  Settings() = default;
  // `section` is the key path prefix of this plugin's section ("env", "high", ...).
  explicit Settings(std::string section) : section_(std::move(section)) {}

  bool boolean(const std::string& key) const;
  std::int64_t integer(const std::string& key) const;
  double real(const std::string& key) const;
  const std::string& string(const std::string& key) const;  // also for choice keys
  const std::vector<double>& reals(const std::string& key) const;
  const std::vector<std::int64_t>& integers(const std::string& key) const;
  // The value of any type, as KeyTable::read takes it.
  const Value& value(const std::string& key) const;

  // Where the key's value was written; the section's position when it took its default.
  SourceLocation where(const std::string& key) const;
  // "env.lanes" for key "lanes" in section "env".
  std::string path(const std::string& key) const;
  // True when the user wrote the key (not defaulted).
  bool is_set(const std::string& key) const;

  const std::string& section() const { return section_; }

  // Used by the schema validator; plugins only read.
  void put(const std::string& key, Value value, SourceLocation where, bool user_set);
  const std::map<std::string, Value>& values() const { return values_; }

 private:
  struct Origin {
    SourceLocation where;
    bool user_set = false;
  };
  std::string section_;
  std::map<std::string, Value> values_;
  std::map<std::string, Origin> origins_;
};

}  // namespace mthrl
