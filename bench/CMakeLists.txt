find_package(benchmark REQUIRED)

add_executable(simulation_benchmark simulation_benchmark.cc)
target_link_libraries(simulation_benchmark PRIVATE boomerang boomerang_warnings
                      benchmark::benchmark_main)
