# The built-in section polars (src/boomerang/aero/builtin_polars.h): each shipped polars/*.csv it
# names is compiled in as text. Included by the library's and the fuzz build's CMakeLists, so
# both compile the same table; the generated source goes to ${CMAKE_CURRENT_BINARY_DIR}.
set(_boomerang_root ${CMAKE_CURRENT_LIST_DIR}/..)

# Appends the generated source to the list named by `sources`.
function(boomerang_add_builtin_polars sources)
  set(BOOMERANG_BUILTIN_POLAR_SOURCE ${_boomerang_root}/polars/azuma2004_fig5.csv)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BOOMERANG_BUILTIN_POLAR_SOURCE})
  file(READ ${BOOMERANG_BUILTIN_POLAR_SOURCE} BOOMERANG_BUILTIN_POLAR_TEXT)
  set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_polar_text.cc)
  configure_file(${_boomerang_root}/src/boomerang/aero/builtin_polar_text.cc.in ${generated} @ONLY)
  set(${sources} ${${sources}} ${generated} PARENT_SCOPE)
endfunction()
