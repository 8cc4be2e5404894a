find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary keeps link time low; each file holds one concept's tests.
add_executable(boomerang_tests
  attitude_test.cc
  boomerang_dynamics_test.cc
  cli_test.cc
  integrator_order_test.cc
  optimizer_test.cc
  paper_aerodynamics_test.cc
  paper_reproduction_test.cc
  problem_file_test.cc
  throw_state_test.cc
  two_wing_geometry_test.cc
)
target_link_libraries(boomerang_tests PRIVATE boomerang boomerang_warnings GTest::gtest_main
                      nlohmann_json::nlohmann_json)
# The CLI tests run the real binary.
add_dependencies(boomerang_tests boomerang_cli)
target_compile_definitions(boomerang_tests PRIVATE
  BOOMERANG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BOOMERANG_CLI="$<TARGET_FILE:boomerang_cli>")
gtest_discover_tests(boomerang_tests DISCOVERY_TIMEOUT 60)
