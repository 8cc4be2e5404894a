// Reading one small input file whole (a problem file, a polar table, an observed track), with a
// size limit checked without stat, so that pipes are read too. Internal to the reader.
#ifndef BOOMERANG_IO_SMALL_FILE_H_
#define BOOMERANG_IO_SMALL_FILE_H_

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace boomerang::internal {

// Reads a whole file of at most max_bytes; *error says "cannot read PATH: why" otherwise (what
// names the kind of file in the size limit's message: "problem files").
bool ReadSmallFile(const std::filesystem::path& path, std::size_t max_bytes, std::string_view what,
                   std::string* text, std::string* error);

}  // namespace boomerang::internal

#endif  // BOOMERANG_IO_SMALL_FILE_H_
