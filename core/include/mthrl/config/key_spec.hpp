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
//
// A plugin declares its keys bound to its options struct, with the member-pointer forms below
// (key_table.hpp, which plugin.hpp includes): the destination of each key and its default (the
// member of a default-constructed struct) then sit in the same table entry as its range and doc.

#include <concepts>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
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

// "<prefix>.<name>", or `name` for an empty prefix.
MTHRL_API std::string join_key(const std::string& prefix, const std::string& name);

template <class T>
class BoundKey;

namespace key_detail {
template <class M>
concept Integer = std::integral<M> && !std::same_as<M, bool>;
}  // namespace key_detail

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

  // Bound forms (key_table.hpp): the key writes the member `member` of T, whose value in T{} is
  // the default. integer and int_list take any integer type (int, std::int64_t, ...); choice maps
  // each name to a value of the member (an enum, a bool), listed in the order shown to users.
  template <class T>
  static BoundKey<T> boolean(std::string name, bool T::*member);
  template <class T, key_detail::Integer M>
  static BoundKey<T> integer(std::string name, M T::*member);
  template <class T>
  static BoundKey<T> real(std::string name, double T::*member);
  template <class T>
  static BoundKey<T> string(std::string name, std::string T::*member);
  template <class T, class M>
  static BoundKey<T> choice(std::string name, M T::*member,
                            std::vector<std::pair<std::string, M>> choices);
  template <class T>
  static BoundKey<T> real_list(std::string name, std::vector<double> T::*member);
  template <class T, key_detail::Integer E>
  static BoundKey<T> int_list(std::string name, std::vector<E> T::*member);
  // For a key that is not one member (a sentinel for "unset", a [low, high] pair of fields):
  // `get` gives its value in a T (the default comes from T{}), `set` writes a validated one.
  template <class T>
  static BoundKey<T> real(std::string name, std::function<double(const T&)> get,
                          std::function<void(T&, double)> set);
  template <class T>
  static BoundKey<T> real_list(std::string name, std::function<std::vector<double>(const T&)> get,
                               std::function<void(T&, std::vector<double>)> set);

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
  // The resolved config (and so a sweep run's identity, sweep.hpp) leaves this key out while it
  // holds its default. For a key added after runs were recorded: at its default it changes
  // nothing, and those runs keep their identities.
  KeySpec& omitted_at_default();

  const std::string& name() const { return name_; }
  KeyType type() const { return type_; }
  const Value& default_value() const { return default_; }
  const std::optional<Bound>& lower() const { return lower_; }
  const std::optional<Bound>& upper() const { return upper_; }
  const std::vector<std::string>& choices() const { return choices_; }
  std::size_t required_length() const { return length_; }
  const std::string& documentation() const { return doc_; }
  bool is_omitted_at_default() const { return omitted_at_default_; }

  // This key named join_key(prefix, name()).
  KeySpec prefixed(const std::string& prefix) const;
  // This key with another default of its type; throws std::logic_error for a choice default that
  // is not among the choices.
  KeySpec with_default(Value default_value) const;

  // "[0, inf)", "(0, 30]", "one of {a, b}", or "" when unconstrained.
  std::string describe_range() const;

  // Returns an empty string when `value` (already of this key's type) satisfies the constraints,
  // else a sentence saying which limit it breaks, e.g. "must be > 0, got -1".
  std::string check(const Value& value) const;

 private:
  KeySpec(std::string name, KeyType type, Value default_value);
  void require_default_among_choices() const;

  std::string name_;
  KeyType type_;
  Value default_;
  std::optional<Bound> lower_;
  std::optional<Bound> upper_;
  std::vector<std::string> choices_;
  std::size_t length_ = 0;
  std::string doc_;
  bool omitted_at_default_ = false;
};

}  // namespace mthrl
