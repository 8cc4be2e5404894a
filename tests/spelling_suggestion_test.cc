// The did-you-mean search: the banded, two-row edit distance gives exactly the full table's
// answer, and Closest the same suggestion as comparing with every candidate in full; a word of a
// megabyte costs nothing, and a message quotes only its start.
#include "boomerang/core/spelling_suggestion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace boomerang::internal {
namespace {

// The textbook optimal string alignment distance on the whole (|a| + 1) x (|b| + 1) table: the
// reference the bounded version must agree with.
std::size_t ReferenceDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

std::optional<std::string_view> ReferenceClosest(std::string_view word,
                                                 const std::vector<std::string_view>& candidates,
                                                 std::size_t max_distance) {
  std::optional<std::string_view> best;
  std::size_t best_distance = max_distance + 1;
  for (std::string_view candidate : candidates) {
    const std::size_t distance = ReferenceDistance(word, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

// Short words over a three-letter alphabet, so that matches, near misses and swapped pairs are
// all common.
std::string RandomWord(std::mt19937& rng, std::size_t max_length) {
  std::uniform_int_distribution<std::size_t> length(0, max_length);
  std::uniform_int_distribution<int> letter(0, 2);
  std::string word(length(rng), 'a');
  for (char& c : word) c = static_cast<char>('a' + letter(rng));
  return word;
}

TEST(SpellingSuggestion, EditDistanceEqualsTheFullTableOnRandomWords) {
  std::mt19937 rng(20261215);
  for (int trial = 0; trial < 20000; ++trial) {
    const std::string a = RandomWord(rng, 9);
    const std::string b = RandomWord(rng, 9);
    ASSERT_EQ(EditDistance(a, b), ReferenceDistance(a, b)) << "'" << a << "' '" << b << "'";
  }
}

// Within the bound the band gives the exact distance; beyond it, bound + 1: never a different
// answer, whatever the bound.
TEST(SpellingSuggestion, TheBandNeverChangesTheAnswerWithinTheBound) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20000; ++trial) {
    const std::string a = RandomWord(rng, 10);
    const std::string b = RandomWord(rng, 10);
    const std::size_t exact = ReferenceDistance(a, b);
    for (std::size_t bound = 0; bound <= 6; ++bound) {
      ASSERT_EQ(BoundedEditDistance(a, b, bound), std::min(exact, bound + 1))
          << "'" << a << "' '" << b << "' bound " << bound;
    }
  }
}

TEST(SpellingSuggestion, KnownDistances) {
  EXPECT_EQ(EditDistance("", ""), 0u);
  EXPECT_EQ(EditDistance("speed", ""), 5u);
  EXPECT_EQ(EditDistance("", "speed"), 5u);
  EXPECT_EQ(EditDistance("sped", "speed"), 1u);
  EXPECT_EQ(EditDistance("seped", "speed"), 1u) << "a swapped pair is one edit";
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(BoundedEditDistance("kitten", "sitting", 2), 3u);
  EXPECT_EQ(BoundedEditDistance("kitten", "sitting", 3), 3u);
}

TEST(SpellingSuggestion, ClosestAgreesWithComparingEveryCandidateInFull) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<std::string> words;
    for (int k = 0; k < 6; ++k) words.push_back(RandomWord(rng, 8));
    const std::vector<std::string_view> candidates(words.begin(), words.end());
    const std::string word = RandomWord(rng, 8);
    for (std::size_t max_distance = 0; max_distance <= 3; ++max_distance) {
      const auto expected = ReferenceClosest(word, candidates, max_distance);
      const auto got = Closest(word, candidates, max_distance);
      ASSERT_EQ(got.has_value(), expected.has_value()) << word;
      // The same candidate, not just an equally near one: the first listed wins ties.
      if (got) {
        ASSERT_EQ(got->data(), expected->data()) << word;
      }
    }
  }
}

// A word of a megabyte against a list: answered from the lengths alone, and against a word as
// long but unlike it after a few rows of the band. Checked by the answers only: the end-to-end
// test (Cli.AMegabyteKeyIsRefusedWithAShortMessage) is the one that would run for a minute.
TEST(SpellingSuggestion, AHugeWordIsComparedByItsLength) {
  const std::string huge(1'000'000, 'k');
  const std::vector<std::string_view> candidates = {"speed", "spin_rev_per_s", "release_height"};
  EXPECT_FALSE(Closest(huge, candidates).has_value());
  EXPECT_EQ(BoundedEditDistance(huge, "speed", kMaxTypoDistance), kMaxTypoDistance + 1);
  // Equal lengths and far apart: the band's rows exceed the bound at once.
  const std::string other(1'000'000, 'z');
  EXPECT_EQ(BoundedEditDistance(huge, other, 2), 3u);
  EXPECT_EQ(BoundedEditDistance(huge, huge, 2), 0u);
}

TEST(SpellingSuggestion, MessagesQuoteOnlyTheStartOfALongWord) {
  EXPECT_EQ(ShortenedForMessage("speed"), "speed");
  EXPECT_EQ(ShortenedForMessage(std::string(60, 'x')), std::string(60, 'x'));
  EXPECT_EQ(ShortenedForMessage(std::string(61, 'x')), std::string(60, 'x') + "…(61 characters)");
  EXPECT_EQ(ShortenedForMessage(std::string(1'000'000, 'k')),
            std::string(60, 'k') + "…(1000000 characters)");
  // Characters, not bytes: a UTF-8 letter is never cut in half.
  std::string accented;
  for (int k = 0; k < 61; ++k) accented += "é";
  std::string first;
  for (int k = 0; k < 60; ++k) first += "é";
  EXPECT_EQ(ShortenedForMessage(accented), first + "…(61 characters)");
}

}  // namespace
}  // namespace boomerang::internal
