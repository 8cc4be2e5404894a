// Text from the user (a key, a value, a path) as a message shows it: control characters written
// out, so that a terminal shows them instead of obeying them. A key holding ESC [ 2 J would
// otherwise clear the screen of whoever reads the message, and a carriage return would let one
// line overwrite another.
#ifndef BOOMERANG_CORE_VISIBLE_TEXT_H_
#define BOOMERANG_CORE_VISIBLE_TEXT_H_

#include <string>
#include <string_view>

namespace boomerang::internal {

// `text` with every C0 control byte but the newline and the tab, and DEL, written as \xHH
// ("\x1B" for ESC), and every C1 control (U+0080 to U+009F, UTF-8 C2 80 to C2 9F, which some
// terminals obey as ESC sequences too) as \u00HH. Everything else, other UTF-8 and invalid bytes
// alike, is left as it is.
std::string WithControlCharactersShown(std::string_view text);

}  // namespace boomerang::internal

#endif  // BOOMERANG_CORE_VISIBLE_TEXT_H_
