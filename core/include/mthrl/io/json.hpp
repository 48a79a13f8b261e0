#pragma once
// A small, bounded JSON reader (RFC 8259) for the files the platform reads back, such as episode
// traces (docs/traces.md). It builds a tree of JsonValue and refuses, with one line naming the
// origin, the byte offset and the reason, any text that is not JSON or that exceeds its limits,
// so that whatever the input, parsing takes bounded time and memory.
//
//   const io::JsonValue root = io::parse_json(text, "episode_0.json");
//   const io::JsonValue& steps = root.member("steps", "episode_0.json");   // throws if absent
//   for (const io::JsonValue& s : steps.items()) double t = s.member("t", where).number();
//
// Numbers are doubles (strtod's reading of the text); strings keep their escapes decoded as
// UTF-8. Duplicate keys in an object are an error.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "mthrl/export.hpp"

namespace mthrl::io {

struct JsonLimits {
  std::size_t max_bytes = std::size_t{64} << 20;   // 64 MiB of text
  std::size_t max_depth = 32;                      // nested arrays and objects
  std::size_t max_values = std::size_t{16} << 20;  // values in the whole tree
};

class MTHRL_API JsonValue {
 public:
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
  using Array = std::vector<JsonValue>;
  using Object = std::vector<std::pair<std::string, JsonValue>>;  // in the text's order

  JsonValue() = default;
  explicit JsonValue(bool b) : value_(b) {}
  explicit JsonValue(double d) : value_(d) {}
  explicit JsonValue(std::string s) : value_(std::move(s)) {}
  explicit JsonValue(Array a) : value_(std::move(a)) {}
  explicit JsonValue(Object o) : value_(std::move(o)) {}

  Kind kind() const { return static_cast<Kind>(value_.index()); }
  bool is_null() const { return kind() == Kind::kNull; }

  // The value as the type asked for; std::runtime_error "<where>: expected <kind>" otherwise.
  bool boolean(std::string_view where = "json") const;
  double number(std::string_view where = "json") const;
  const std::string& string(std::string_view where = "json") const;
  const Array& items(std::string_view where = "json") const;
  const Object& members(std::string_view where = "json") const;
  // An object's member; std::runtime_error "<where>: no member \"key\"" when absent.
  const JsonValue& member(std::string_view key, std::string_view where = "json") const;
  // The member, or null when absent.
  const JsonValue* find(std::string_view key) const;

 private:
  std::variant<std::monostate, bool, double, std::string, Array, Object> value_;
};

// Parses `text`; `origin` (a file name) starts every error message. Throws std::runtime_error
// "<origin>: byte <n>: <reason>" for malformed text, and "<origin>: <what> exceeds <limit>" for
// a limit.
MTHRL_API JsonValue parse_json(std::string_view text, std::string_view origin,
                               const JsonLimits& limits = {});

}  // namespace mthrl::io
