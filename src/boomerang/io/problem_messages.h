// The reader's wording: the lists, ranges and types its messages name, the did-you-mean
// suggestions for unknown sections and keys (spelling_suggestion.h), and TOML syntax errors said
// plainly. Every message names the key and what is valid; the caller adds where (file:line or
// --set). Internal to the reader.
#ifndef BOOMERANG_IO_PROBLEM_MESSAGES_H_
#define BOOMERANG_IO_PROBLEM_MESSAGES_H_

#include <toml++/toml.h>

#include <string>
#include <string_view>
#include <vector>

#include "boomerang/io/problem_schema.h"

namespace boomerang::internal {

// "a, b, c" (each in quote), or "(none)".
std::string Join(const std::vector<std::string_view>& items, std::string_view quote = "");

// An unknown table, with the valid sections and the nearest one.
std::string UnknownSectionMessage(std::string_view path);
// An unknown key of a section (or the top level), with the section's keys and the nearest one,
// there or in another section.
std::string UnknownKeyMessage(std::string_view section, std::string_view name);

std::string_view TypeName(toml::node_type type);  // "a string", "an array", ...
// "each in [lo, hi]", or each element's own range by name.
std::string VectorRangeText(const KeySpec& spec);
std::string ChoicesText(const KeySpec& spec);  // "\"a\", \"b\""

// "file:line:column: what toml++ says", shortened, and a repeated key or table said plainly.
std::string SyntaxErrorMessage(std::string_view source_name, const toml::parse_error& e);

}  // namespace boomerang::internal

#endif  // BOOMERANG_IO_PROBLEM_MESSAGES_H_
