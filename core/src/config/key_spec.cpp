#include "mthrl/config/key_spec.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace mthrl {
namespace {

std::string format_number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}

template <class T>
std::string format_list(const std::vector<T>& values) {
  return fmt::format("[{}]", fmt::join(values, ", "));
}

// The numbers a range check applies to: the value, or every element of a numeric list.
std::vector<double> numbers_of(const Value& value) {
  if (const auto* i = std::get_if<std::int64_t>(&value)) return {static_cast<double>(*i)};
  if (const auto* d = std::get_if<double>(&value)) return {*d};
  if (const auto* l = std::get_if<std::vector<double>>(&value)) return *l;
  if (const auto* l = std::get_if<std::vector<std::int64_t>>(&value)) {
    return std::vector<double>(l->begin(), l->end());
  }
  return {};
}

std::size_t list_size(const Value& value) {
  if (const auto* l = std::get_if<std::vector<double>>(&value)) return l->size();
  if (const auto* l = std::get_if<std::vector<std::int64_t>>(&value)) return l->size();
  return 0;
}

bool is_list(KeyType type) { return type == KeyType::kRealList || type == KeyType::kIntList; }

}  // namespace

const char* to_string(KeyType type) {
  switch (type) {
    case KeyType::kBool:
      return "bool";
    case KeyType::kInt:
      return "int";
    case KeyType::kReal:
      return "real";
    case KeyType::kString:
      return "string";
    case KeyType::kChoice:
      return "choice";
    case KeyType::kRealList:
      return "list of real";
    case KeyType::kIntList:
      return "list of int";
  }
  return "?";
}

std::string format_value(const Value& value) {
  struct Formatter {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return format_number(d); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const std::vector<double>& l) const { return format_list(l); }
    std::string operator()(const std::vector<std::int64_t>& l) const { return format_list(l); }
  };
  return std::visit(Formatter{}, value);
}

KeySpec::KeySpec(std::string name, KeyType type, Value default_value)
    : name_(std::move(name)), type_(type), default_(std::move(default_value)) {}

KeySpec KeySpec::boolean(std::string name, bool default_value) {
  return KeySpec(std::move(name), KeyType::kBool, default_value);
}
KeySpec KeySpec::integer(std::string name, std::int64_t default_value) {
  return KeySpec(std::move(name), KeyType::kInt, default_value);
}
KeySpec KeySpec::real(std::string name, double default_value) {
  return KeySpec(std::move(name), KeyType::kReal, default_value);
}
KeySpec KeySpec::string(std::string name, std::string default_value) {
  return KeySpec(std::move(name), KeyType::kString, std::move(default_value));
}
KeySpec KeySpec::choice(std::string name, std::string default_value,
                        std::vector<std::string> choices) {
  KeySpec spec(std::move(name), KeyType::kChoice, std::move(default_value));
  spec.choices_ = std::move(choices);
  spec.require_default_among_choices();
  return spec;
}

void KeySpec::require_default_among_choices() const {
  const std::string& value = std::get<std::string>(default_);
  for (const auto& c : choices_) {
    if (c == value) return;
  }
  throw std::logic_error(
      fmt::format("key '{}': default '{}' is not among its choices", name_, value));
}
KeySpec KeySpec::real_list(std::string name, std::vector<double> default_value) {
  return KeySpec(std::move(name), KeyType::kRealList, std::move(default_value));
}
KeySpec KeySpec::int_list(std::string name, std::vector<std::int64_t> default_value) {
  return KeySpec(std::move(name), KeyType::kIntList, std::move(default_value));
}

KeySpec& KeySpec::at_least(double bound) {
  lower_ = Bound{bound, false};
  return *this;
}
KeySpec& KeySpec::above(double bound) {
  lower_ = Bound{bound, true};
  return *this;
}
KeySpec& KeySpec::at_most(double bound) {
  upper_ = Bound{bound, false};
  return *this;
}
KeySpec& KeySpec::below(double bound) {
  upper_ = Bound{bound, true};
  return *this;
}
KeySpec& KeySpec::length(std::size_t n) {
  length_ = n;
  return *this;
}
KeySpec& KeySpec::doc(std::string text) {
  doc_ = std::move(text);
  return *this;
}
KeySpec& KeySpec::omitted_at_default() {
  omitted_at_default_ = true;
  return *this;
}

std::string join_key(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

KeySpec KeySpec::prefixed(const std::string& prefix) const {
  KeySpec copy = *this;
  copy.name_ = join_key(prefix, name_);
  return copy;
}

KeySpec KeySpec::with_default(Value default_value) const {
  KeySpec copy = *this;
  copy.default_ = std::move(default_value);
  if (type_ == KeyType::kChoice) copy.require_default_among_choices();
  return copy;
}

std::string KeySpec::describe_range() const {
  if (type_ == KeyType::kChoice) return fmt::format("one of {{{}}}", fmt::join(choices_, ", "));
  if (!lower_ && !upper_) return "";
  std::string lo = lower_ ? format_number(lower_->value) : "-inf";
  std::string hi = upper_ ? format_number(upper_->value) : "inf";
  char open = (!lower_ || lower_->exclusive) ? '(' : '[';
  char close = (!upper_ || upper_->exclusive) ? ')' : ']';
  return fmt::format("{}{}, {}{}", open, lo, hi, close);
}

std::string KeySpec::check(const Value& value) const {
  if (type_ == KeyType::kChoice) {
    const auto& text = std::get<std::string>(value);
    for (const auto& c : choices_) {
      if (c == text) return "";
    }
    return fmt::format("must be one of {{{}}}, got '{}'", fmt::join(choices_, ", "), text);
  }
  if (is_list(type_)) {
    std::size_t n = list_size(value);
    if (n == 0) return "must be a non-empty list";
    if (length_ != 0 && n != length_) {
      return fmt::format("must have {} elements, got {}", length_, n);
    }
  }
  for (double v : numbers_of(value)) {
    if (std::isnan(v)) return "must be a number, got nan";
    if (lower_ && (lower_->exclusive ? !(v > lower_->value) : !(v >= lower_->value))) {
      return fmt::format("must be {} {}, got {}",
                         lower_->exclusive ? ">" : ">=", format_number(lower_->value),
                         format_number(v));
    }
    if (upper_ && (upper_->exclusive ? !(v < upper_->value) : !(v <= upper_->value))) {
      return fmt::format("must be {} {}, got {}",
                         upper_->exclusive ? "<" : "<=", format_number(upper_->value),
                         format_number(v));
    }
  }
  return "";
}

}  // namespace mthrl
