#include "mthrl/config/scalar.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "mthrl/config/error.hpp"

namespace mthrl {

std::string describe_node(const ConfigNode& node) {
  switch (node.kind()) {
    case ConfigNode::Kind::kNull:
      return "nothing";
    case ConfigNode::Kind::kScalar:
      return "'" + node.text() + "'";
    case ConfigNode::Kind::kSequence:
      return "a list";
    case ConfigNode::Kind::kMap:
      return "a map";
  }
  return "?";
}

void throw_type_error(const ConfigNode& node, const std::string& path, const char* expected) {
  throw ConfigError(node.where(), path,
                    fmt::format("expected {}, got {}", expected, describe_node(node)));
}

bool parse_bool(const ConfigNode& node, const std::string& path) {
  if (node.is_scalar() && !node.quoted()) {
    std::string t = node.text();
    std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
    if (t == "true") return true;
    if (t == "false") return false;
  }
  throw_type_error(node, path, "true or false");
}

std::int64_t parse_int(const ConfigNode& node, const std::string& path) {
  if (node.is_scalar() && !node.quoted()) {
    const std::string& t = node.text();
    const char* begin = t.data() + (t.starts_with('+') ? 1 : 0);
    std::int64_t value = 0;
    auto [end, ec] = std::from_chars(begin, t.data() + t.size(), value);
    if (ec == std::errc::result_out_of_range) {
      throw ConfigError(node.where(), path, fmt::format("integer out of range: {}", t));
    }
    if (ec == std::errc() && end == t.data() + t.size() && !t.empty()) return value;
  }
  throw_type_error(node, path, "an integer");
}

double parse_real(const ConfigNode& node, const std::string& path) {
  if (node.is_scalar() && !node.quoted()) {
    const std::string& t = node.text();
    // YAML spells infinity .inf; NaN is never a valid setting.
    if (t == ".inf" || t == "+.inf" || t == ".Inf" || t == ".INF") return HUGE_VAL;
    if (t == "-.inf" || t == "-.Inf" || t == "-.INF") return -HUGE_VAL;
    if (!t.empty() && t.find_first_of("nN") == std::string::npos) {
      char* end = nullptr;
      errno = 0;
      double value = std::strtod(t.c_str(), &end);
      if (end == t.c_str() + t.size() && errno != ERANGE) return value;
    }
  }
  throw_type_error(node, path, "a number");
}

std::string parse_string(const ConfigNode& node, const std::string& path) {
  if (!node.is_scalar()) throw_type_error(node, path, "a string");
  return node.text();
}

}  // namespace mthrl
