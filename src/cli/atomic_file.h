// Output files are written whole or not at all: the content goes to a temporary file beside the
// target, which is renamed over it only once everything is written and flushed. A failed or
// interrupted run leaves any existing file as it was and no partial file behind.
#ifndef BOOMERANG_CLI_ATOMIC_FILE_H_
#define BOOMERANG_CLI_ATOMIC_FILE_H_

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace boomerang::cli {

// Calls write(stream) on a temporary file and renames it to path. Returns false with a message
// naming the path when the file cannot be created, written or renamed; nothing is left behind.
bool WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write, std::string* error);

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_ATOMIC_FILE_H_
