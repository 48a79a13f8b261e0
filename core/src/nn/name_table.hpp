#pragma once
// Config names of an enum, both ways, from one table.

#include <optional>
#include <string_view>
#include <utility>

namespace mthrl::nn::detail {

template <typename Enum, typename Table>
std::string_view name_in(const Table& table, Enum value) {
  for (const auto& [kind, name] : table) {
    if (kind == value) return name;
  }
  return "unknown";
}

template <typename Enum, typename Table>
std::optional<Enum> value_in(const Table& table, std::string_view name) {
  for (const auto& [kind, known] : table) {
    if (known == name) return kind;
  }
  return std::nullopt;
}

}  // namespace mthrl::nn::detail
