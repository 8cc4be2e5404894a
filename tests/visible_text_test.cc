// Control characters from the user are shown, not obeyed (core/visible_text.h), in every message
// that quotes them (ShortenedForMessage).
#include "boomerang/core/visible_text.h"

#include <gtest/gtest.h>

#include <string>

#include "boomerang/core/spelling_suggestion.h"

namespace boomerang::internal {
namespace {

TEST(VisibleText, ControlCharactersAreWrittenOut) {
  EXPECT_EQ(WithControlCharactersShown("\x1b[2J"), "\\x1B[2J");
  EXPECT_EQ(WithControlCharactersShown(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(WithControlCharactersShown("a\rb\x7f"), "a\\x0Db\\x7F");
  // C1 controls in UTF-8 (CSI, U+009B, is C2 9B): a terminal may obey them as ESC [.
  EXPECT_EQ(WithControlCharactersShown("x\xc2\x9b"
                                       "2J"),
            "x\\u009B2J");
}

TEST(VisibleText, EverythingElseIsLeftAsItIs) {
  const std::string text =
      "line one\n\tline two: 30 \xc2\xb0, \xc3\xa9t\xc3\xa9, \xe2\x80\xa6 \xff";
  EXPECT_EQ(WithControlCharactersShown(text), text);
  EXPECT_EQ(WithControlCharactersShown("\xc2"), "\xc2") << "a lone lead byte at the end";
}

TEST(VisibleText, MessagesShowWhatTheyQuote) {
  EXPECT_EQ(ShortenedForMessage("throw.\x1b[2Jspeed"), "throw.\\x1B[2Jspeed");
  // Shortened by characters of the user's word, then shown.
  const std::string long_word = "\x1b" + std::string(100, 'a');
  const std::string shown = ShortenedForMessage(long_word, 10);
  EXPECT_EQ(shown.rfind("\\x1Baaaaaaaaa", 0), 0u) << shown;
  EXPECT_NE(shown.find("(101 characters)"), std::string::npos) << shown;
}

}  // namespace
}  // namespace boomerang::internal
