// One table per enum of the names problem files and reports use for its values, read both ways
// (Ceres' XToString / StringToX): the schema's list of valid choices, the parser and the reports
// all come from the same table, so they cannot disagree. Internal.
#ifndef BOOMERANG_CORE_ENUM_NAMES_H_
#define BOOMERANG_CORE_ENUM_NAMES_H_

#include <array>
#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

namespace boomerang::internal {

template <typename Enum, std::size_t N>
using EnumNameTable = std::array<std::pair<Enum, std::string_view>, N>;

// The name of `value`, or "unknown" for a value the table lacks.
template <typename Enum, std::size_t N>
constexpr std::string_view NameOf(const EnumNameTable<Enum, N>& table, Enum value) {
  for (const auto& [e, name] : table) {
    if (e == value) return name;
  }
  return "unknown";
}

// False (and *value unchanged) for a name the table lacks.
template <typename Enum, std::size_t N>
constexpr bool ValueOf(const EnumNameTable<Enum, N>& table, std::string_view name, Enum* value) {
  for (const auto& [e, n] : table) {
    if (n == name) {
      *value = e;
      return true;
    }
  }
  return false;
}

template <typename Enum, std::size_t N>
std::vector<std::string_view> NamesOf(const EnumNameTable<Enum, N>& table) {
  std::vector<std::string_view> names;
  names.reserve(N);
  for (const auto& entry : table) names.push_back(entry.second);
  return names;
}

}  // namespace boomerang::internal

#endif  // BOOMERANG_CORE_ENUM_NAMES_H_
