#pragma once
// One place per key: a table that binds each config key of a plugin to the field of its options
// struct that receives the key's value. Each entry holds the key's name, type, range and doc and
// its destination; its default is that field of a default-constructed options struct, so a
// default is written once, in the struct.
//
//   struct BvpOptions { double length_weight = 1.0; Mode mode = Mode::kFast; ... };
//
//   const mthrl::KeyTable<BvpOptions>& bvp_keys() {
//     static const mthrl::KeyTable<BvpOptions> table = {
//         mthrl::KeySpec::real("length_weight", &BvpOptions::length_weight).above(0).doc("..."),
//         mthrl::KeySpec::choice("mode", &BvpOptions::mode,
//                                {{"fast", Mode::kFast}, {"exact", Mode::kExact}}).doc("..."),
//     };
//     return table;
//   }
//
//   descriptor.keys:  bvp_keys().specs()        (the declarations the host validates and prints)
//   factory:          BvpOptions o = bvp_keys().read(settings);   then any semantic checks
//                     (or make_factory<Object>(bvp_keys()) of plugin.hpp when there are none)
//
// read() writes the keys in table order, so a computed key may use a field an earlier key set.
//
// Tables compose: a table over a member struct joins the outer table under a prefix, keeping its
// own checks, and a derived struct takes the table of its base:
//
//   KeyTable<Options> t = {...its own keys...};
//   t.include("bvp", &Options::bvp, bvp_keys());   // bvp.length_weight -> Options::bvp
//   t.include(&Options::replay, rl::replay_keys()); // gamma, ... -> Options::replay, no prefix
//   t.include(rl::actor_critic_keys());             // Options derives from ActorCriticOptions
//
// The default of an included key is the member of the OUTER default-constructed struct
// (Options{}.replay.gamma), so a learner sets its own defaults in its own struct.
//
// Bound keys are made by the member-pointer forms of KeySpec's factories (declared in
// key_spec.hpp, defined here): boolean, integer (any integer member), real, string, real_list,
// int_list (a vector of any integer type) and choice, which maps each choice name to a value of
// the member (an enum, a bool, ...). A key that does not map to one member (a pair of fields, a
// sentinel meaning "unset") gives a getter and a setter instead (`real<T>(name, get, set)`).

#include <concepts>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "mthrl/config/error.hpp"
#include "mthrl/config/key_spec.hpp"
#include "mthrl/config/settings.hpp"

namespace mthrl {

// A KeySpec bound to the options struct T: how to get the key's value from a T (for its default)
// and how to write a validated value into one. The range and doc modifiers are KeySpec's.
template <class T>
class BoundKey {
 public:
  using Getter = std::function<Value(const T&)>;
  using Setter = std::function<void(T&, const Value&)>;

  // `declaration`'s own default is replaced by get(T{}) in KeyTable::specs().
  BoundKey(KeySpec declaration, Getter get, Setter set)
      : spec_(std::move(declaration)), get_(std::move(get)), set_(std::move(set)) {}

  BoundKey& at_least(double bound) {
    spec_.at_least(bound);
    return *this;
  }
  BoundKey& above(double bound) {
    spec_.above(bound);
    return *this;
  }
  BoundKey& at_most(double bound) {
    spec_.at_most(bound);
    return *this;
  }
  BoundKey& below(double bound) {
    spec_.below(bound);
    return *this;
  }
  BoundKey& in_range(double lo, double hi) {
    spec_.in_range(lo, hi);
    return *this;
  }
  BoundKey& length(std::size_t n) {
    spec_.length(n);
    return *this;
  }
  BoundKey& doc(std::string text) {
    spec_.doc(std::move(text));
    return *this;
  }
  BoundKey& omitted_at_default() {
    spec_.omitted_at_default();
    return *this;
  }

  const std::string& name() const { return spec_.name(); }
  // The declaration with the value `defaults` holds as its default.
  KeySpec spec(const T& defaults) const { return spec_.with_default(get_(defaults)); }
  Value get(const T& options) const { return get_(options); }
  // Writes a value of the key's type; throws std::out_of_range when it does not fit the member
  // (an int member given 2^40).
  void set(T& options, const Value& value) const { set_(options, value); }

  // This key under "<prefix>.<name>", reading and writing project(outer) of an Outer.
  template <class Outer, class Project>
  BoundKey<Outer> lifted(const std::string& prefix, Project project) const {
    return BoundKey<Outer>(
        spec_.prefixed(prefix), [get = get_, project](const Outer& o) { return get(project(o)); },
        [set = set_, project](Outer& o, const Value& v) { set(project(o), v); });
  }

 private:
  KeySpec spec_;
  Getter get_;
  Setter set_;
};

// The keys of the options struct T, in the order `mthrl plugins NAME` lists them, and the
// semantic rules the schema cannot express.
template <class T>
class KeyTable {
 public:
  // A rule over the read options: "" when they are fine, else the sentence of the ConfigError
  // reported at `key`.
  using Rule = std::function<std::string(const T&)>;

  KeyTable() = default;
  KeyTable(std::initializer_list<BoundKey<T>> keys) : keys_(keys) {}

  // Appends the keys and rules of `sub`, named "<prefix>.<name>" ("<name>" for an empty prefix),
  // bound to the member `member`.
  template <class Sub>
  KeyTable& include(const std::string& prefix, Sub T::*member, const KeyTable<Sub>& sub) {
    const auto project = [member](auto& outer) -> auto& { return outer.*member; };
    for (const BoundKey<Sub>& key : sub.keys())
      keys_.push_back(key.template lifted<T>(prefix, project));
    for (const auto& [key, rule] : sub.rules()) {
      rules_.push_back({join_key(prefix, key),
                        [rule, project](const T& options) { return rule(project(options)); }});
    }
    return *this;
  }
  template <class Sub>
  KeyTable& include(Sub T::*member, const KeyTable<Sub>& sub) {
    return include("", member, sub);
  }
  // Appends a table over T itself or over a base of T (Td3Options : ActorCriticOptions).
  template <class Base>
  requires std::derived_from<T, Base> KeyTable& include(const KeyTable<Base>& base) {
    const auto project = [](auto& derived) -> auto& { return derived; };
    for (const BoundKey<Base>& key : base.keys())
      keys_.push_back(key.template lifted<T>("", project));
    for (const auto& [key, rule] : base.rules()) rules_.push_back({key, rule});
    return *this;
  }
  KeyTable& add(BoundKey<T> key) {
    keys_.push_back(std::move(key));
    return *this;
  }
  // Adds a semantic rule, run by read() after every key is written.
  KeyTable& check(std::string key, Rule rule) {
    rules_.push_back({std::move(key), std::move(rule)});
    return *this;
  }

  // The declarations for PluginDescriptor::keys, each with its default from T{}.
  std::vector<KeySpec> specs() const {
    const T defaults{};
    std::vector<KeySpec> out;
    out.reserve(keys_.size());
    for (const BoundKey<T>& key : keys_) out.push_back(key.spec(defaults));
    return out;
  }

  // T{} with every key's validated value written, then every rule checked. Throws ConfigError at
  // the key for a value that does not fit its member or a rule that fails.
  T read(const Settings& settings) const {
    T options{};
    for (const BoundKey<T>& key : keys_) {
      try {
        key.set(options, settings.value(key.name()));
      } catch (const std::out_of_range& e) {
        throw ConfigError(settings.where(key.name()), settings.path(key.name()), e.what());
      }
    }
    for (const auto& [key, rule] : rules_) {
      const std::string error = rule(options);
      if (!error.empty()) throw ConfigError(settings.where(key), settings.path(key), error);
    }
    return options;
  }

  const std::vector<BoundKey<T>>& keys() const { return keys_; }
  const std::vector<std::pair<std::string, Rule>>& rules() const { return rules_; }

 private:
  std::vector<BoundKey<T>> keys_;
  std::vector<std::pair<std::string, Rule>> rules_;
};

namespace key_detail {

// How a member of type M maps to a Value: the key type it declares, and both directions.
template <class M>
struct Codec;

template <>
struct Codec<bool> {
  static KeySpec declare(std::string name) { return KeySpec::boolean(std::move(name), false); }
  static Value encode(bool v) { return v; }
  static bool decode(const Value& v) { return std::get<bool>(v); }
};

template <>
struct Codec<double> {
  static KeySpec declare(std::string name) { return KeySpec::real(std::move(name), 0.0); }
  static Value encode(double v) { return v; }
  static double decode(const Value& v) { return std::get<double>(v); }
};

template <>
struct Codec<std::string> {
  static KeySpec declare(std::string name) { return KeySpec::string(std::move(name), ""); }
  static Value encode(const std::string& v) { return v; }
  static std::string decode(const Value& v) { return std::get<std::string>(v); }
};

template <>
struct Codec<std::vector<double>> {
  static KeySpec declare(std::string name) { return KeySpec::real_list(std::move(name), {}); }
  static Value encode(const std::vector<double>& v) { return v; }
  static std::vector<double> decode(const Value& v) { return std::get<std::vector<double>>(v); }
};

// An integer narrowed to M, or std::out_of_range naming M's limits.
template <Integer M>
M narrow(std::int64_t value) {
  if (!std::in_range<M>(value)) {
    throw std::out_of_range("must lie in [" + std::to_string(std::numeric_limits<M>::min()) + ", " +
                            std::to_string(std::numeric_limits<M>::max()) + "], got " +
                            std::to_string(value));
  }
  return static_cast<M>(value);
}

template <Integer M>
struct Codec<M> {
  static KeySpec declare(std::string name) { return KeySpec::integer(std::move(name), 0); }
  static Value encode(M v) { return static_cast<std::int64_t>(v); }
  static M decode(const Value& v) { return narrow<M>(std::get<std::int64_t>(v)); }
};

template <Integer E>
struct Codec<std::vector<E>> {
  static KeySpec declare(std::string name) { return KeySpec::int_list(std::move(name), {}); }
  static Value encode(const std::vector<E>& v) {
    return std::vector<std::int64_t>(v.begin(), v.end());
  }
  static std::vector<E> decode(const Value& v) {
    std::vector<E> out;
    for (const std::int64_t e : std::get<std::vector<std::int64_t>>(v)) out.push_back(narrow<E>(e));
    return out;
  }
};

template <class T, class M>
BoundKey<T> bind_member(std::string name, M T::*member) {
  return BoundKey<T>(
      Codec<M>::declare(std::move(name)),
      [member](const T& options) { return Codec<M>::encode(options.*member); },
      [member](T& options, const Value& v) { options.*member = Codec<M>::decode(v); });
}

template <class T, class M>
BoundKey<T> bind_accessors(std::string name, std::function<M(const T&)> get,
                           std::function<void(T&, M)> set) {
  return BoundKey<T>(
      Codec<M>::declare(std::move(name)),
      [get = std::move(get)](const T& options) { return Codec<M>::encode(get(options)); },
      [set = std::move(set)](T& options, const Value& v) { set(options, Codec<M>::decode(v)); });
}

}  // namespace key_detail

template <class T>
BoundKey<T> KeySpec::boolean(std::string name, bool T::*member) {
  return key_detail::bind_member(std::move(name), member);
}
template <class T, key_detail::Integer M>
BoundKey<T> KeySpec::integer(std::string name, M T::*member) {
  return key_detail::bind_member(std::move(name), member);
}
template <class T>
BoundKey<T> KeySpec::real(std::string name, double T::*member) {
  return key_detail::bind_member(std::move(name), member);
}
template <class T>
BoundKey<T> KeySpec::string(std::string name, std::string T::*member) {
  return key_detail::bind_member(std::move(name), member);
}
template <class T>
BoundKey<T> KeySpec::real_list(std::string name, std::vector<double> T::*member) {
  return key_detail::bind_member(std::move(name), member);
}
template <class T, key_detail::Integer E>
BoundKey<T> KeySpec::int_list(std::string name, std::vector<E> T::*member) {
  return key_detail::bind_member(std::move(name), member);
}

template <class T, class M>
BoundKey<T> KeySpec::choice(std::string name, M T::*member,
                            std::vector<std::pair<std::string, M>> choices) {
  std::vector<std::string> names;
  for (const auto& choice : choices) {
    for (const std::string& seen : names) {
      if (seen == choice.first) {
        throw std::logic_error("key '" + name + "': choice '" + seen + "' is listed twice");
      }
    }
    names.push_back(choice.first);
  }
  if (names.empty()) throw std::logic_error("key '" + name + "' has no choices");
  KeySpec declaration = KeySpec::choice(name, names.front(), names);
  // The name of a value: the default's must be listed, or the table does not describe its struct.
  auto get = [name, member, choices](const T& options) -> Value {
    for (const auto& [text, value] : choices) {
      if (value == options.*member) return text;
    }
    throw std::logic_error("key '" + name + "': the value of its member is none of its choices");
  };
  auto set = [member, choices](T& options, const Value& v) {
    const std::string& text = std::get<std::string>(v);
    for (const auto& [choice_name, value] : choices) {
      if (choice_name == text) options.*member = value;
    }
  };
  return BoundKey<T>(std::move(declaration), std::move(get), std::move(set));
}

template <class T>
BoundKey<T> KeySpec::real(std::string name, std::function<double(const T&)> get,
                          std::function<void(T&, double)> set) {
  return key_detail::bind_accessors<T, double>(std::move(name), std::move(get), std::move(set));
}
template <class T>
BoundKey<T> KeySpec::real_list(std::string name, std::function<std::vector<double>(const T&)> get,
                               std::function<void(T&, std::vector<double>)> set) {
  return key_detail::bind_accessors<T, std::vector<double>>(std::move(name), std::move(get),
                                                            std::move(set));
}

}  // namespace mthrl
