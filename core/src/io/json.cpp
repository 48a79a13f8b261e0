#include "mthrl/io/json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace mthrl::io {

namespace {

const char* kind_name(JsonValue::Kind k) {
  switch (k) {
    case JsonValue::Kind::kNull:
      return "null";
    case JsonValue::Kind::kBool:
      return "a boolean";
    case JsonValue::Kind::kNumber:
      return "a number";
    case JsonValue::Kind::kString:
      return "a string";
    case JsonValue::Kind::kArray:
      return "an array";
    case JsonValue::Kind::kObject:
      return "an object";
  }
  return "?";
}

// A recursive-descent parser over the text, counting depth and values against the limits.
class Parser {
 public:
  Parser(std::string_view text, std::string_view origin, const JsonLimits& limits)
      : text_(text), origin_(origin), limits_(limits) {}

  JsonValue document() {
    if (text_.size() > limits_.max_bytes) {
      throw std::runtime_error(fmt::format("{}: {} bytes exceeds the limit of {}", origin_,
                                           text_.size(), limits_.max_bytes));
    }
    skip_space();
    JsonValue v = value(0);
    skip_space();
    if (at_ < text_.size()) fail("text after the value");
    return v;
  }

 private:
  [[noreturn]] void fail(std::string_view what) const {
    throw std::runtime_error(fmt::format("{}: byte {}: {}", origin_, at_, what));
  }

  void skip_space() {
    while (at_ < text_.size() &&
           (text_[at_] == ' ' || text_[at_] == '\n' || text_[at_] == '\r' || text_[at_] == '\t')) {
      ++at_;
    }
  }

  char peek() const { return at_ < text_.size() ? text_[at_] : '\0'; }

  void expect_word(std::string_view word) {
    if (text_.substr(at_, word.size()) != word) fail("not a JSON value");
    at_ += word.size();
  }

  JsonValue value(std::size_t depth) {
    if (++values_ > limits_.max_values) {
      throw std::runtime_error(
          fmt::format("{}: more values than the limit of {}", origin_, limits_.max_values));
    }
    switch (peek()) {
      case '{':
        return object(depth + 1);
      case '[':
        return array(depth + 1);
      case '"':
        return JsonValue(string());
      case 't':
        expect_word("true");
        return JsonValue(true);
      case 'f':
        expect_word("false");
        return JsonValue(false);
      case 'n':
        expect_word("null");
        return JsonValue();
      default:
        return JsonValue(number());
    }
  }

  void check_depth(std::size_t depth) const {
    if (depth > limits_.max_depth) {
      throw std::runtime_error(
          fmt::format("{}: nesting deeper than the limit of {}", origin_, limits_.max_depth));
    }
  }

  JsonValue array(std::size_t depth) {
    check_depth(depth);
    ++at_;  // '['
    JsonValue::Array items;
    skip_space();
    if (peek() == ']') {
      ++at_;
      return JsonValue(std::move(items));
    }
    for (;;) {
      skip_space();
      items.push_back(value(depth));
      skip_space();
      if (peek() == ',') {
        ++at_;
      } else if (peek() == ']') {
        ++at_;
        return JsonValue(std::move(items));
      } else {
        fail("expected ',' or ']'");
      }
    }
  }

  JsonValue object(std::size_t depth) {
    check_depth(depth);
    ++at_;  // '{'
    JsonValue::Object members;
    skip_space();
    if (peek() == '}') {
      ++at_;
      return JsonValue(std::move(members));
    }
    for (;;) {
      skip_space();
      if (peek() != '"') fail("expected a member name");
      std::string key = string();
      for (const auto& [name, unused] : members) {
        if (name == key) fail(fmt::format("duplicate member \"{}\"", key));
      }
      skip_space();
      if (peek() != ':') fail("expected ':'");
      ++at_;
      skip_space();
      members.emplace_back(std::move(key), value(depth));
      skip_space();
      if (peek() == ',') {
        ++at_;
      } else if (peek() == '}') {
        ++at_;
        return JsonValue(std::move(members));
      } else {
        fail("expected ',' or '}'");
      }
    }
  }

  unsigned hex4() {
    if (at_ + 4 > text_.size()) fail("a \\u escape needs 4 hex digits");
    unsigned code = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = text_[at_++];
      code <<= 4;
      if (c >= '0' && c <= '9') {
        code |= static_cast<unsigned>(c - '0');
      } else if (c >= 'a' && c <= 'f') {
        code |= static_cast<unsigned>(c - 'a' + 10);
      } else if (c >= 'A' && c <= 'F') {
        code |= static_cast<unsigned>(c - 'A' + 10);
      } else {
        fail("a \\u escape needs 4 hex digits");
      }
    }
    return code;
  }

  static void append_utf8(std::string& out, unsigned code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  std::string string() {
    ++at_;  // '"'
    std::string out;
    for (;;) {
      if (at_ >= text_.size()) fail("unterminated string");
      const char c = text_[at_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("a control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (at_ >= text_.size()) fail("unterminated string");
      switch (text_[at_++]) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          unsigned code = hex4();
          if (code >= 0xD800 && code < 0xDC00) {  // a surrogate pair
            if (text_.substr(at_, 2) != "\\u") fail("an unpaired surrogate");
            at_ += 2;
            const unsigned low = hex4();
            if (low < 0xDC00 || low >= 0xE000) fail("an unpaired surrogate");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          } else if (code >= 0xDC00 && code < 0xE000) {
            fail("an unpaired surrogate");
          }
          append_utf8(out, code);
          break;
        }
        default:
          fail("an unknown escape");
      }
    }
  }

  double number() {
    // The JSON grammar: -? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)?
    const std::size_t start = at_;
    auto digits = [&] {
      const std::size_t from = at_;
      while (at_ < text_.size() && text_[at_] >= '0' && text_[at_] <= '9') ++at_;
      return at_ > from;
    };
    if (peek() == '-') ++at_;
    if (peek() == '0') {
      ++at_;
    } else if (!digits()) {
      fail("not a JSON value");
    }
    if (peek() == '.') {
      ++at_;
      if (!digits()) fail("a digit must follow the decimal point");
    }
    if (peek() == 'e' || peek() == 'E') {
      ++at_;
      if (peek() == '+' || peek() == '-') ++at_;
      if (!digits()) fail("a digit must follow the exponent");
    }
    const std::string literal(text_.substr(start, at_ - start));
    const double v = std::strtod(literal.c_str(), nullptr);
    if (!std::isfinite(v)) fail("a number out of range");
    return v;
  }

  std::string_view text_;
  std::string_view origin_;
  JsonLimits limits_;
  std::size_t at_ = 0;
  std::size_t values_ = 0;
};

[[noreturn]] void wrong_kind(std::string_view where, const char* expected, JsonValue::Kind got) {
  throw std::runtime_error(fmt::format("{}: expected {}, got {}", where, expected, kind_name(got)));
}

}  // namespace

bool JsonValue::boolean(std::string_view where) const {
  if (kind() != Kind::kBool) wrong_kind(where, "a boolean", kind());
  return std::get<bool>(value_);
}

double JsonValue::number(std::string_view where) const {
  if (kind() != Kind::kNumber) wrong_kind(where, "a number", kind());
  return std::get<double>(value_);
}

const std::string& JsonValue::string(std::string_view where) const {
  if (kind() != Kind::kString) wrong_kind(where, "a string", kind());
  return std::get<std::string>(value_);
}

const JsonValue::Array& JsonValue::items(std::string_view where) const {
  if (kind() != Kind::kArray) wrong_kind(where, "an array", kind());
  return std::get<Array>(value_);
}

const JsonValue::Object& JsonValue::members(std::string_view where) const {
  if (kind() != Kind::kObject) wrong_kind(where, "an object", kind());
  return std::get<Object>(value_);
}

const JsonValue* JsonValue::find(std::string_view key) const {
  if (kind() != Kind::kObject) return nullptr;
  for (const auto& [name, v] : std::get<Object>(value_)) {
    if (name == key) return &v;
  }
  return nullptr;
}

const JsonValue& JsonValue::member(std::string_view key, std::string_view where) const {
  members(where);
  if (const JsonValue* v = find(key)) return *v;
  throw std::runtime_error(fmt::format("{}: no member \"{}\"", where, key));
}

JsonValue parse_json(std::string_view text, std::string_view origin, const JsonLimits& limits) {
  return Parser(text, origin, limits).document();
}

}  // namespace mthrl::io
