// Output files are written whole or not at all: the content goes to a temporary file beside the
// target, which is renamed over it only once everything is written and flushed. A failed or
// interrupted run leaves any existing file as it was and no partial file behind.
#ifndef BOOMERANG_CLI_ATOMIC_FILE_H_
#define BOOMERANG_CLI_ATOMIC_FILE_H_

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>

namespace boomerang::cli {

// Calls write(stream) on a temporary file and renames it to path. Returns false with a message
// naming the path when the file cannot be created, written or renamed; nothing is left behind.
bool WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write, std::string* error);

// Checked before any work, so that a mistyped output path does not cost a whole search: the
// target's directory exists and can be written to, and the target is not itself a directory.
// `option` ("--csv") names the option in the message. An empty path passes (no output asked).
bool CheckOutputPath(std::string_view option, const std::filesystem::path& path,
                     std::string* error);

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_ATOMIC_FILE_H_
