#include "source_paths.h"

namespace boomerang::testing {

std::string SourceDir() { return BOOMERANG_SOURCE_DIR; }

std::string CliPath() { return BOOMERANG_CLI; }

}  // namespace boomerang::testing
