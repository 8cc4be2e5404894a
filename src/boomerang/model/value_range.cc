#include "boomerang/model/value_range.h"

#include <fmt/format.h>

namespace boomerang {

std::string RangeText(const ValueRange& range, std::string_view unit) {
  std::string text = fmt::format("{}{}, {}{}", range.lo_open ? '(' : '[', range.lo, range.hi,
                                 range.hi_open ? ')' : ']');
  if (!unit.empty()) {
    text += fmt::format(" ({})", unit);
  }
  return text;
}

}  // namespace boomerang
