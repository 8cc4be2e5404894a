cmake_minimum_required(VERSION 3.22)
project(boomerang VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the simulator is a numerical kernel and tests assert on physics, not on
# debug-only behaviour.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BOOMERANG_BUILD_TESTS "Build the tests" ON)
option(BOOMERANG_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(BOOMERANG_WERROR "Treat warnings in boomerang's own code as errors" ON)
include(cmake/BoomerangCcache.cmake)
# The blade elements' station loops and the Jet right-hand side are compiled once per instruction
# set (GCC's target_clones; the processor's best is chosen at start-up). A clone for a processor
# with FMA could contract a * b + c into one instruction, which rounds once instead of twice, and
# the results would depend on the processor: nothing is contracted anywhere (no effect on
# baseline x86-64, which has no FMA). GCC 12's vectoriser still formed fused add-subtracts in an
# x86-64-v3 clone of the right-hand side, which is therefore cloned for AVX2 without FMA; a test
# (tests/CMakeLists.txt) checks that the library holds no fused instruction at all.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-ffp-contract=off)
endif()
# Nothing reads errno after a math function (only after stdio's, strtod's and POSIX calls, which
# set it regardless), so std::sqrt need not keep a test and a library call for a negative
# argument beside its one instruction: a branch on the right-hand side's path, and a barrier to
# vectorising (the results are the same bits; docs/performance.md, issue 13's fifth round).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-fno-math-errno)
endif()
# e.g. -DBOOMERANG_SANITIZE=address,undefined: every target of this tree is built and linked with
# those sanitizers, and undefined behaviour aborts instead of being reported and ignored.
set(BOOMERANG_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list (empty: none)")
if(BOOMERANG_SANITIZE)
  # -O1 -g1: fast enough to build on two cores, with line numbers in the reports.
  add_compile_options(-fsanitize=${BOOMERANG_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=${BOOMERANG_SANITIZE})
endif()

# Every dependency is a Debian 12 package (scripts/install-deps); nothing is fetched.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt 9 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Ceres 2.1 REQUIRED)
# Debian ships two NLopt package configs under the same name (nlopt, nlopt_cxx); take the C++
# one (libnlopt-cxx-dev), which provides nlopt.hpp and NLopt::nlopt_cxx.
find_path(BOOMERANG_NLOPT_CXX_DIR NLoptConfig.cmake
          PATH_SUFFIXES lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx lib/cmake/nlopt_cxx)
find_package(NLopt 2.7 REQUIRED CONFIG PATHS ${BOOMERANG_NLOPT_CXX_DIR} NO_DEFAULT_PATH)
find_package(Threads REQUIRED)

# Warnings for our own targets only.
add_library(boomerang_warnings INTERFACE)
target_compile_options(boomerang_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion)
if(BOOMERANG_WERROR)
  target_compile_options(boomerang_warnings INTERFACE -Werror)
endif()

add_subdirectory(src)

# The source tree's and the command line's paths for the tests and benchmarks
# (tests/source_paths.h), compiled into this one object only: the others stay path-free.
if(BOOMERANG_BUILD_TESTS OR BOOMERANG_BUILD_BENCHMARKS)
  add_library(boomerang_source_paths STATIC tests/source_paths.cc)
  target_include_directories(boomerang_source_paths PUBLIC ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(boomerang_source_paths PRIVATE
    BOOMERANG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BOOMERANG_CLI="$<TARGET_FILE:boomerang_cli>")
endif()

if(BOOMERANG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BOOMERANG_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
