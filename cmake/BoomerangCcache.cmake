# Included right after project() by the main tree and the fuzz tree, before any target exists.
# Compiling through ccache (Debian's package, scripts/install-deps) makes a rebuild of unchanged
# sources, in this tree or another clone of it, take seconds instead of minutes: scripts/test
# builds the tree three times (plain, sanitized, fuzz) and Ceres' templates are heavy. Paths
# below the source tree are hashed relative to it, so clones in different directories share
# the cache. Off, or without ccache, the compiler is called directly.
option(BOOMERANG_USE_CCACHE "Compile through ccache when it is installed" ON)
find_program(BOOMERANG_CCACHE_PROGRAM ccache)
get_filename_component(boomerang_ccache_base_dir "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
if(BOOMERANG_USE_CCACHE AND BOOMERANG_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${boomerang_ccache_base_dir}
      CCACHE_NOHASHDIR=1 ${BOOMERANG_CCACHE_PROGRAM})
endif()
