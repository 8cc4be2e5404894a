# An outside project that uses an installed boomerang, as a user would.
cmake_minimum_required(VERSION 3.22)
project(boomerang_consumer LANGUAGES CXX)
find_package(boomerang REQUIRED)
add_executable(hello_optimize ${HELLO_SOURCE})
target_link_libraries(hello_optimize PRIVATE boomerang::boomerang)

# Each installed header compiles on its own, against the installed tree only: the install holds
# the public headers alone (src/boomerang/sources.cmake), so a public header that included one
# of the library's own would fail here.
# The headers keep their folders (boomerang/<folder>/<name>.h), as the sources include them.
file(GLOB_RECURSE installed_headers RELATIVE "${BOOMERANG_INCLUDE_DIR}"
     "${BOOMERANG_INCLUDE_DIR}/boomerang/*.h")
list(LENGTH installed_headers header_count)
if(header_count EQUAL 0)
  message(FATAL_ERROR "no headers under ${BOOMERANG_INCLUDE_DIR}/boomerang")
endif()
foreach(header ${installed_headers})
  string(REGEX REPLACE "\\.h$" "" stem ${header})
  string(REPLACE "/" "_" stem ${stem})
  set(check_source ${CMAKE_CURRENT_BINARY_DIR}/header_check/${stem}.cc)
  file(WRITE ${check_source} "#include <${header}>\n#include <${header}>\n")
  list(APPEND header_check_sources ${check_source})
endforeach()
add_library(header_check OBJECT ${header_check_sources})
target_link_libraries(header_check PRIVATE boomerang::boomerang)
