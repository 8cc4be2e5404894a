# An outside project that uses an installed boomerang, as a user would.
cmake_minimum_required(VERSION 3.22)
project(boomerang_consumer LANGUAGES CXX)
find_package(boomerang REQUIRED)
add_executable(hello_optimize ${HELLO_SOURCE})
target_link_libraries(hello_optimize PRIVATE boomerang::boomerang)
