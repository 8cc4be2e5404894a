// Where the tests and benchmarks find the source tree (problems/, polars/) and the command-line
// binary. Only source_paths.cc is compiled with these paths, so every other test and benchmark
// source compiles to the same object in any clone of the tree, and ccache shares it.
#ifndef BOOMERANG_TESTS_SOURCE_PATHS_H_
#define BOOMERANG_TESTS_SOURCE_PATHS_H_

#include <string>

namespace boomerang::testing {

// The source tree's root, without a trailing slash.
std::string SourceDir();

// The built `boomerang` command line.
std::string CliPath();

}  // namespace boomerang::testing

#endif  // BOOMERANG_TESTS_SOURCE_PATHS_H_
