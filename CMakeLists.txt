cmake_minimum_required(VERSION 3.25)
project(impactgen VERSION 0.1.0 LANGUAGES CXX)

# The generator and runtime are C++20; generated headers are checked to compile as C++17.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

option(IMPACTGEN_BUILD_TESTS "Build the test suite" ON)
option(IMPACTGEN_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
pkg_check_modules(CLN REQUIRED IMPORTED_TARGET cln)
find_package(toml11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_subdirectory(runtime)
add_subdirectory(generator)
include(cmake/ImpactgenGenerate.cmake)
add_subdirectory(examples)

if(IMPACTGEN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
