// "Did you mean ...?": the nearest of a list of valid words to a misspelt one, for the messages
// about unknown keys, sections, choices, commands and options. Internal: for the problem-file
// reader and the command line, not part of the library's interface.
#ifndef BOOMERANG_SPELLING_SUGGESTION_H_
#define BOOMERANG_SPELLING_SUGGESTION_H_

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

namespace boomerang::internal {

// Optimal string alignment distance: insertions, deletions and substitutions count one each,
// and so does a swapped pair of neighbouring letters (a common typo, two edits otherwise).
std::size_t EditDistance(std::string_view a, std::string_view b);

// How many edits a typo may make and still be suggested against.
inline constexpr std::size_t kMaxTypoDistance = 2;

// The candidate nearest to `word` within max_distance edits, the first listed on ties; nullopt
// when none is that near (a suggestion further away would confuse more than help).
std::optional<std::string_view> Closest(std::string_view word,
                                        const std::vector<std::string_view>& candidates,
                                        std::size_t max_distance = kMaxTypoDistance);

}  // namespace boomerang::internal

#endif  // BOOMERANG_SPELLING_SUGGESTION_H_
