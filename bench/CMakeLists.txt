find_package(benchmark REQUIRED)

add_executable(simulation_benchmark simulation_benchmark.cc)
target_link_libraries(simulation_benchmark PRIVATE boomerang boomerang_warnings
                      benchmark::benchmark_main)

add_executable(optimizer_benchmark optimizer_benchmark.cc)
target_link_libraries(optimizer_benchmark PRIVATE boomerang boomerang_warnings
                      benchmark::benchmark_main)
target_compile_definitions(optimizer_benchmark PRIVATE BOOMERANG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
