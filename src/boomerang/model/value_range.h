// The valid range of a numeric key, closed or open at either end, in the unit the problem file
// writes the key in (key registry, problem_key_registry.h; the reader's messages print an open
// end with ( and a closed one with [).
#ifndef BOOMERANG_MODEL_VALUE_RANGE_H_
#define BOOMERANG_MODEL_VALUE_RANGE_H_

#include <cstdint>
#include <string>
#include <string_view>

namespace boomerang {

struct ValueRange {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
  bool hi_open = false;

  static constexpr ValueRange Closed(double lo, double hi) { return {lo, hi, false, false}; }
  // For sizes and steps where zero would divide by zero or never advance.
  static constexpr ValueRange AboveZero(double hi) { return {0.0, hi, true, false}; }

  // False for NaN, whose comparisons all fail.
  constexpr bool Contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  // For an integer key: compared as integers, since converting 2^53 + 1 to a double would round
  // it onto the bound 2^53. The bounds of integer ranges are whole and at most 2^53 in size, so
  // they convert exactly.
  constexpr bool ContainsInteger(std::int64_t v) const {
    const auto lo_int = static_cast<std::int64_t>(lo);
    const auto hi_int = static_cast<std::int64_t>(hi);
    return (lo_open ? v > lo_int : v >= lo_int) && (hi_open ? v < hi_int : v <= hi_int);
  }

  friend constexpr bool operator==(const ValueRange&, const ValueRange&) = default;
};

// "[lo, hi] (unit)", an open end with ( or ), no unit when it is "": how messages show a range.
std::string RangeText(const ValueRange& range, std::string_view unit);

}  // namespace boomerang

#endif  // BOOMERANG_MODEL_VALUE_RANGE_H_
