// libFuzzer target: any bytes as --set overrides, one per line, on top of an empty problem file.
// The reader must accept or refuse each combination with a message, never crash or throw, and
// the message shows the control characters it quotes (boomerang/core/visible_text.h).
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "boomerang/core/visible_text.h"
#include "boomerang/io/problem_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> overrides;
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n') {
      overrides.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) overrides.push_back(current);
  boomerang::ProblemFile file;
  std::string error;
  if (!boomerang::ParseProblemText("", "fuzz.toml", overrides, &file, &error) &&
      (error.empty() || boomerang::internal::WithControlCharactersShown(error) != error)) {
    std::abort();
  }
  return 0;
}
