#include "boomerang/io/small_file.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <memory>
#include <system_error>
#include <utility>

namespace boomerang::internal {

bool ReadSmallFile(const std::filesystem::path& path, std::size_t max_bytes, std::string_view what,
                   std::string* text, std::string* error) {
  const std::string source_name = path.string();
  const auto cannot_read = [&](int error_number) {
    *error = fmt::format("cannot read {}: {}", source_name,
                         std::generic_category().message(error_number));
    return false;
  };
  // C stdio because it reliably sets errno, which gives the "No such file or directory" text.
  errno = 0;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                       &std::fclose);
  if (!file) {
    return cannot_read(errno);
  }
  // Read one byte past the limit to tell "exactly at the limit" from "over it" without stat,
  // which would not see through pipes.
  std::string buffer(max_bytes + 1, '\0');
  const std::size_t size = std::fread(buffer.data(), 1, buffer.size(), file.get());
  if (std::ferror(file.get())) {
    return cannot_read(errno);
  }
  if (size > max_bytes) {
    *error = fmt::format("cannot read {}: larger than the {} bytes ({} MiB) limit for {}",
                         source_name, max_bytes, static_cast<double>(max_bytes) / (1 << 20), what);
    return false;
  }
  buffer.resize(size);
  *text = std::move(buffer);
  return true;
}

}  // namespace boomerang::internal
