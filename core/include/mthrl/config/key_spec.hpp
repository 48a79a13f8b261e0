#pragma once
// The declaration of one configuration key of a plugin: its name, type, default, allowed range
// and documentation. The host builds the strict config schema from these declarations, prints them
// in `mthrl plugins NAME`, and fills in defaults before a plugin's factory sees its Settings.
//
// Declaring keys reads like a table:
//
//   const mthrl::KeySpec kKeys[] = {
//       mthrl::KeySpec::integer("lanes", 3).at_least(1).doc("number of lanes"),
//       mthrl::KeySpec::real("speed_limit", 30.0).above(0).doc("speed limit [m/s]"),
//       mthrl::KeySpec::choice("scenario", "paper", {"paper", "highway_env"}).doc("spawn model"),
//   };
//
// Dotted names ("reward.collision") are nested YAML maps (reward: {collision: ...}).

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "mthrl/export.hpp"

namespace mthrl {

enum class KeyType { kBool, kInt, kReal, kString, kChoice, kRealList, kIntList };

// A config value after validation. Integers are 64-bit; lists are homogeneous.
using Value = std::variant<bool, std::int64_t, double, std::string, std::vector<double>,
                           std::vector<std::int64_t>>;

// Human-readable type name: "bool", "int", "real", "string", "choice", "list of real", ...
MTHRL_API const char* to_string(KeyType type);

// Formats a value the way a user would write it in YAML ("3", "0.5", "[256, 128]", "true").
MTHRL_API std::string format_value(const Value& value);

// Numeric bound: the value (or every list element) must be >= / > the bound.
struct Bound {
  double value = 0;
  bool exclusive = false;
};

class MTHRL_API KeySpec {
 public:
  static KeySpec boolean(std::string name, bool default_value);
  static KeySpec integer(std::string name, std::int64_t default_value);
  static KeySpec real(std::string name, double default_value);
  static KeySpec string(std::string name, std::string default_value);
  // One of `choices`; the default must be among them.
  static KeySpec choice(std::string name, std::string default_value,
                        std::vector<std::string> choices);
  static KeySpec real_list(std::string name, std::vector<double> default_value);
  static KeySpec int_list(std::string name, std::vector<std::int64_t> default_value);

  // Range constraints for numbers and numeric lists (each element). Inclusive unless "above" or
  // "below".
  KeySpec& at_least(double bound);
  KeySpec& above(double bound);
  KeySpec& at_most(double bound);
  KeySpec& below(double bound);
  KeySpec& in_range(double lo, double hi) { return at_least(lo).at_most(hi); }
  // Required list length (for lists); 0 means any non-empty length.
  KeySpec& length(std::size_t n);
  KeySpec& doc(std::string text);

  const std::string& name() const { return name_; }
  KeyType type() const { return type_; }
  const Value& default_value() const { return default_; }
  const std::optional<Bound>& lower() const { return lower_; }
  const std::optional<Bound>& upper() const { return upper_; }
  const std::vector<std::string>& choices() const { return choices_; }
  std::size_t required_length() const { return length_; }
  const std::string& documentation() const { return doc_; }

  // "[0, inf)", "(0, 30]", "one of {a, b}", or "" when unconstrained.
  std::string describe_range() const;

  // Returns an empty string when `value` (already of this key's type) satisfies the constraints,
  // else a sentence saying which limit it breaks, e.g. "must be > 0, got -1".
  std::string check(const Value& value) const;

 private:
  KeySpec(std::string name, KeyType type, Value default_value);

  std::string name_;
  KeyType type_;
  Value default_;
  std::optional<Bound> lower_;
  std::optional<Bound> upper_;
  std::vector<std::string> choices_;
  std::size_t length_ = 0;
  std::string doc_;
};

}  // namespace mthrl
