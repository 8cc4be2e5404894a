#include "boomerang/core/spelling_suggestion.h"

#include <fmt/format.h>

#include <algorithm>

#include "boomerang/core/visible_text.h"

namespace boomerang::internal {

std::size_t BoundedEditDistance(std::string_view a, std::string_view b, std::size_t bound) {
  // The shorter word indexes the columns, so that the three rows kept are short.
  if (a.size() < b.size()) std::swap(a, b);
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  // d[i][j] >= |i - j|: a length difference above the bound decides at once, and every cell off
  // the band |i - j| <= k is above the bound. Capping k at n keeps k + 1 from overflowing.
  if (n - m > bound) return bound + 1;
  const std::size_t k = std::min(bound, n);
  const std::size_t above = k + 1;  // Every value over the bound is stored as k + 1.
  // Rows i - 2, i - 1 and i of the table (the transposition reaches back two rows).
  std::vector<std::size_t> before(m + 1, above), previous(m + 1, above), current(m + 1, above);
  for (std::size_t j = 0; j <= std::min(m, k); ++j) previous[j] = j;
  bool previous_row_above = false;  // Row 0 starts at 0.
  for (std::size_t i = 1; i <= n; ++i) {
    const std::size_t lo = i > k ? i - k : 1;
    const std::size_t hi = std::min(m, i + k);
    // The cells just off the band that this row's and the next row's cells read.
    current[0] = i <= k ? i : above;
    if (lo > 1) current[lo - 1] = above;
    std::size_t row_minimum = current[0];
    for (std::size_t j = lo; j <= hi; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      std::size_t d = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d = std::min(d, before[j - 2] + 1);
      }
      current[j] = std::min(d, above);
      row_minimum = std::min(row_minimum, current[j]);
    }
    if (hi < m) current[hi + 1] = above;
    // Every alignment passes through row i or row i - 1 (a transposition skips one row at
    // most), and costs never decrease along it: two rows above the bound settle the answer.
    const bool row_above = row_minimum > k;
    if (row_above && previous_row_above) return bound + 1;
    previous_row_above = row_above;
    std::swap(before, previous);
    std::swap(previous, current);
  }
  const std::size_t distance = previous[m];
  return distance > k ? bound + 1 : distance;
}

std::size_t EditDistance(std::string_view a, std::string_view b) {
  // A bound of the longer length is never reached: the band is the whole table.
  return BoundedEditDistance(a, b, std::max(a.size(), b.size()));
}

std::optional<std::string_view> Closest(std::string_view word,
                                        const std::vector<std::string_view>& candidates,
                                        std::size_t max_distance) {
  std::optional<std::string_view> best;
  std::size_t best_distance = max_distance + 1;
  for (std::string_view candidate : candidates) {
    if (best_distance == 0) break;  // An exact match: nothing comes nearer.
    const std::size_t length_difference = word.size() > candidate.size()
                                              ? word.size() - candidate.size()
                                              : candidate.size() - word.size();
    // The length difference is a lower bound of the distance.
    if (length_difference >= best_distance) continue;
    // Only a distance below the best so far matters (the first listed wins ties).
    const std::size_t distance = BoundedEditDistance(word, candidate, best_distance - 1);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

std::string ShortenedForMessage(std::string_view text, std::size_t max_characters) {
  // UTF-8: every byte but a continuation byte (10xxxxxx) starts a character.
  const auto starts_character = [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  };
  std::size_t characters = 0;
  std::size_t cut = text.size();  // Where character max_characters + 1 begins.
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (!starts_character(text[i])) continue;
    if (characters == max_characters) cut = i;
    ++characters;
  }
  if (characters <= max_characters) return WithControlCharactersShown(text);
  return fmt::format("{}…({} characters)", WithControlCharactersShown(text.substr(0, cut)),
                     characters);
}

}  // namespace boomerang::internal
