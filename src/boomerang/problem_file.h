// Reading problem files: TOML text (docs/problem-files.md) plus "--set section.key=value"
// overrides, validated and converted into a Problem (SI units, radians). Every key a file may
// contain is declared once, in the schema table in problem_file.cc.
#ifndef BOOMERANG_PROBLEM_FILE_H_
#define BOOMERANG_PROBLEM_FILE_H_

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "boomerang/problem.h"

namespace boomerang {

// Problem files are small text files; anything larger is refused unread.
inline constexpr std::size_t kMaxProblemFileBytes = std::size_t{1} << 20;

// Reads a problem file, applies the overrides ("section.key=value", as from --set) on top of it,
// validates everything and fills *problem. Keys the file leaves out take their defaults (those of
// a default-constructed Problem), whatever *problem held before; problem->name becomes the file's
// stem. Returns false with one message in *error ("file:line: ..." or "--set KEY=VALUE: ...") on
// any problem, and then leaves *problem untouched. Never throws for bad input; never prints.
// problem and error must not be null.
bool LoadProblemFile(const std::filesystem::path& path, const std::vector<std::string>& overrides,
                     Problem* problem, std::string* error);

// The same from text; source_name is what messages call the file, and its stem is the name.
bool ParseProblemText(std::string_view toml_text, std::string_view source_name,
                      const std::vector<std::string>& overrides, Problem* problem,
                      std::string* error);

}  // namespace boomerang

#endif  // BOOMERANG_PROBLEM_FILE_H_
