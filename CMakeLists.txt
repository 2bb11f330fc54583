cmake_minimum_required(VERSION 3.25)
project(impactgen VERSION 0.4.0 LANGUAGES CXX)

# Built on its own, impactgen builds everything; as a subproject (add_subdirectory or
# FetchContent) it adds only the generator, the runtime and impactgen_generate(): no build type,
# no demo or test targets, no global flags. Cross-compiling, it builds no generator and runs a
# host one (IMPACTGEN_EXECUTABLE, or impactgen found on the host PATH).
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(IMPACTGEN_EXECUTABLE "" CACHE FILEPATH
    "A host impactgen for impactgen_generate(), instead of the one built here")
set(impactgen_build_generator_default ON)
if(CMAKE_CROSSCOMPILING OR IMPACTGEN_EXECUTABLE)
  set(impactgen_build_generator_default OFF)
endif()
option(IMPACTGEN_BUILD_GENERATOR "Build the generator (needs GiNaC, CLN, toml11, nlohmann_json)"
       ${impactgen_build_generator_default})
set(impactgen_build_runtime_default ON)
if(CMAKE_CROSSCOMPILING)
  set(impactgen_build_runtime_default OFF)
endif()
option(IMPACTGEN_BUILD_RUNTIME "Build the generic Eigen runtime library impactgen::runtime"
       ${impactgen_build_runtime_default})
option(IMPACTGEN_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(IMPACTGEN_BUILD_EXAMPLES "Build the demo and the quick-start example" ${PROJECT_IS_TOP_LEVEL})
option(IMPACTGEN_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" OFF)
option(IMPACTGEN_INSTALL "Add install rules and the CMake package" ${PROJECT_IS_TOP_LEVEL})
option(IMPACTGEN_FUZZ "Build the libFuzzer target fuzz/ (clang; see docs/reliability.md)" OFF)
if((IMPACTGEN_BUILD_TESTS OR IMPACTGEN_BUILD_EXAMPLES OR IMPACTGEN_BUILD_BENCHMARKS OR
    IMPACTGEN_FUZZ) AND
   NOT (IMPACTGEN_BUILD_GENERATOR AND IMPACTGEN_BUILD_RUNTIME))
  message(FATAL_ERROR "impactgen: tests, examples, benchmarks and fuzzing need "
                      "IMPACTGEN_BUILD_GENERATOR and IMPACTGEN_BUILD_RUNTIME")
endif()

include(GNUInstallDirs)  # before any target names an install directory
include(cmake/ImpactgenWarnings.cmake)
if(IMPACTGEN_BUILD_RUNTIME)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)  # the runtime's, and the tests'
endif()
add_subdirectory(runtime)
if(IMPACTGEN_BUILD_GENERATOR)
  # the generator's dependencies (the tests use them too)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
  pkg_check_modules(CLN REQUIRED IMPORTED_TARGET cln)
  find_package(toml11 REQUIRED)
  find_package(nlohmann_json 3.10 REQUIRED)
  add_subdirectory(generator)
endif()
include(cmake/ImpactgenGenerate.cmake)

if(IMPACTGEN_BUILD_EXAMPLES OR IMPACTGEN_BUILD_TESTS OR IMPACTGEN_BUILD_BENCHMARKS)
  add_subdirectory(examples)
endif()
if(IMPACTGEN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(IMPACTGEN_BUILD_TESTS OR IMPACTGEN_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)  # the fuzzer (IMPACTGEN_FUZZ) or, in a test build, its replay
endif()
if(IMPACTGEN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(IMPACTGEN_INSTALL)
  include(cmake/ImpactgenInstall.cmake)
endif()

# one version everywhere: the project, the generator's banner and the runtime headers' check
file(STRINGS "${PROJECT_SOURCE_DIR}/generator/support/include/impactgen/support/version.hpp" impactgen_version_line
     REGEX "#define IMPACTGEN_VERSION_STRING")
file(STRINGS "${PROJECT_SOURCE_DIR}/runtime/include/impactgen/impact_types.hpp"
     impactgen_runtime_line REGEX "#define IMPACTGEN_RUNTIME_VERSION")
math(EXPR impactgen_runtime_number "${PROJECT_VERSION_MAJOR} * 10000 + ${PROJECT_VERSION_MINOR} * 100 + ${PROJECT_VERSION_PATCH}")
if(NOT impactgen_version_line MATCHES "\"${PROJECT_VERSION}\"" OR
   NOT impactgen_runtime_line MATCHES " ${impactgen_runtime_number} ")
  message(FATAL_ERROR "impactgen ${PROJECT_VERSION}: generator/support/.../version.hpp or "
                      "runtime/include/impactgen/impact_types.hpp carries another version")
endif()
