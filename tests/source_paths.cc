// The paths of tests/source_paths.h, from the two definitions this file alone is compiled with.
#include "source_paths.h"

namespace boomerang::testing {

std::string SourceDir() { return BOOMERANG_SOURCE_DIR; }

std::string CliPath() { return BOOMERANG_CLI; }

}  // namespace boomerang::testing
