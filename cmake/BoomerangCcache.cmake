# Included right after project() by the main tree and the fuzz tree, before any target exists.
# Compiling through ccache (Debian's package, scripts/install-deps) makes a rebuild of unchanged
# sources, in this tree or another clone of it, take seconds instead of minutes: scripts/test
# builds the tree three times (plain, sanitized, fuzz) and Ceres' templates are heavy. Paths
# below the source tree are hashed relative to it, so clones in different directories share
# the cache. Off, without ccache, or when its cache directory cannot be written (a read-only
# home), the compiler is called directly. A debug build (the sanitized and fuzz trees' -g) hit
# in another clone's cache keeps that clone's compilation directory in its debug information,
# so a report's absolute paths may name the other clone; the relative ones are the same.
option(BOOMERANG_USE_CCACHE "Compile through ccache when it is installed" ON)
find_program(BOOMERANG_CCACHE_PROGRAM ccache)
get_filename_component(boomerang_ccache_base_dir "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
if(BOOMERANG_USE_CCACHE AND BOOMERANG_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # ccache fails a compile when it cannot write its cache: try one before trusting it.
  file(WRITE "${CMAKE_BINARY_DIR}/boomerang_ccache_probe.cc" "int boomerang_ccache_probe;\n")
  execute_process(COMMAND "${BOOMERANG_CCACHE_PROGRAM}" "${CMAKE_CXX_COMPILER}" -c
                          "${CMAKE_BINARY_DIR}/boomerang_ccache_probe.cc" -o
                          "${CMAKE_BINARY_DIR}/boomerang_ccache_probe.o"
                  RESULT_VARIABLE boomerang_ccache_status OUTPUT_QUIET ERROR_QUIET)
  if(boomerang_ccache_status EQUAL 0)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${CMAKE_COMMAND}" -E env
        "CCACHE_BASEDIR=${boomerang_ccache_base_dir}" CCACHE_NOHASHDIR=1
        "${BOOMERANG_CCACHE_PROGRAM}")
  endif()
endif()
