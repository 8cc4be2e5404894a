// "Did you mean ...?": the nearest of a list of valid words to a misspelt one, for the messages
// about unknown keys, sections, choices, commands and options, and how much of the misspelt word
// such a message repeats. Internal: for the problem-file reader and the command line, not part of
// the library's interface.
#ifndef BOOMERANG_CORE_SPELLING_SUGGESTION_H_
#define BOOMERANG_CORE_SPELLING_SUGGESTION_H_

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace boomerang::internal {

// Optimal string alignment distance: insertions, deletions and substitutions count one each,
// and so does a swapped pair of neighbouring letters (a common typo, two edits otherwise).
// O(|a| |b|) time, O(min(|a|, |b|)) memory.
std::size_t EditDistance(std::string_view a, std::string_view b);

// EditDistance(a, b) when it is at most `bound`, and bound + 1 otherwise. Only the diagonal band
// |i - j| <= bound of the table is computed, and the work stops as soon as the band exceeds the
// bound: O(min(|a|, |b|) bound) time, and O(1) when the lengths differ by more than the bound.
// This is what keeps a key of a megabyte from costing a minute in the search for a suggestion.
std::size_t BoundedEditDistance(std::string_view a, std::string_view b, std::size_t bound);

// How many edits a typo may make and still be suggested against.
inline constexpr std::size_t kMaxTypoDistance = 2;

// The candidate nearest to `word` within max_distance edits, the first listed on ties; nullopt
// when none is that near (a suggestion further away would confuse more than help). A candidate
// whose length differs from the word's by more than max_distance is not even compared.
std::optional<std::string_view> Closest(std::string_view word,
                                        const std::vector<std::string_view>& candidates,
                                        std::size_t max_distance = kMaxTypoDistance);

// How many characters of a word from the user a message quotes.
inline constexpr std::size_t kMaxQuotedCharacters = 60;

// `text` as a message quotes it: whole when it has at most max_characters characters (UTF-8 code
// points), else its first max_characters followed by "…(N characters)". A mistyped key or option
// of a megabyte then gives a message of a line, not of a megabyte. Control characters are shown,
// not obeyed (visible_text.h).
std::string ShortenedForMessage(std::string_view text,
                                std::size_t max_characters = kMaxQuotedCharacters);

}  // namespace boomerang::internal

#endif  // BOOMERANG_CORE_SPELLING_SUGGESTION_H_
