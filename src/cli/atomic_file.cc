#include "cli/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

namespace boomerang::cli {

bool WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write, std::string* error) {
  namespace fs = std::filesystem;
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  // The process id keeps two concurrent runs from sharing a temporary file.
  std::string temporary_name = path.filename().string();
  temporary_name.insert(0, 1, '.');
  temporary_name.append(".tmp-").append(std::to_string(::getpid()));
  const fs::path temporary = parent / temporary_name;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      *error = "cannot write " + path.string() + ": " + std::strerror(errno);
      return false;
    }
    write(out);
    out.flush();
    if (!out) {
      *error = "cannot write " + path.string() + ": write failed";
      out.close();
      std::error_code ignored;
      fs::remove(temporary, ignored);
      return false;
    }
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) {
    *error = "cannot write " + path.string() + ": " + ec.message();
    std::error_code ignored;
    fs::remove(temporary, ignored);
    return false;
  }
  return true;
}

}  // namespace boomerang::cli
