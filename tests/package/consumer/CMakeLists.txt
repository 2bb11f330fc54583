# An outside project using impactgen three ways (IMPACTGEN_CONSUMER_MODE): find_package from an
# install, add_subdirectory of the source tree, or FetchContent of it. Configured and built by
# tests/package/check_package.cmake.
cmake_minimum_required(VERSION 3.25)
project(impactgen_consumer LANGUAGES CXX)

set(IMPACTGEN_CONSUMER_MODE "find_package" CACHE STRING "find_package, add_subdirectory or fetchcontent")
set(IMPACTGEN_SOURCE_DIR "" CACHE PATH "impactgen's source tree (add_subdirectory, fetchcontent)")
set(CONSUMER_MODEL "" CACHE FILEPATH "the double pendulum model file")

set(build_type_before "${CMAKE_BUILD_TYPE}")
set(cxx_flags_before "${CMAKE_CXX_FLAGS}")
if(IMPACTGEN_CONSUMER_MODE STREQUAL "find_package")
  find_package(impactgen 0.4 REQUIRED COMPONENTS generator runtime)
elseif(IMPACTGEN_CONSUMER_MODE STREQUAL "add_subdirectory")
  add_subdirectory("${IMPACTGEN_SOURCE_DIR}" impactgen)
elseif(IMPACTGEN_CONSUMER_MODE STREQUAL "fetchcontent")
  include(FetchContent)
  FetchContent_Declare(impactgen SOURCE_DIR "${IMPACTGEN_SOURCE_DIR}")
  FetchContent_MakeAvailable(impactgen)
else()
  message(FATAL_ERROR "unknown IMPACTGEN_CONSUMER_MODE ${IMPACTGEN_CONSUMER_MODE}")
endif()

# a subproject leaves the parent's settings alone and adds none of its own demo or test targets
foreach(target IN ITEMS demo quickstart quickstart_checked_in test_models test_generator_analysis
                        test_generator_cli impactgen_example_headers impactgen_bench)
  if(TARGET ${target})
    message(FATAL_ERROR "impactgen added its own target '${target}' to the consumer")
  endif()
endforeach()
if(NOT "${CMAKE_BUILD_TYPE}" STREQUAL "${build_type_before}" OR
   NOT "${CMAKE_CXX_FLAGS}" STREQUAL "${cxx_flags_before}")
  message(FATAL_ERROR "impactgen changed the consumer's CMAKE_BUILD_TYPE or CMAKE_CXX_FLAGS")
endif()
get_directory_property(consumer_options COMPILE_OPTIONS)
if(consumer_options)
  message(FATAL_ERROR "impactgen added compile options to the consumer: ${consumer_options}")
endif()
foreach(target IN ITEMS impactgen::impactgen impactgen::runtime_headers impactgen::runtime)
  if(NOT TARGET ${target} AND NOT (target STREQUAL "impactgen::impactgen" AND IMPACTGEN_EXECUTABLE))
    message(FATAL_ERROR "impactgen did not provide ${target}")
  endif()
endforeach()

impactgen_generate(consumer_models MODELS "${CONSUMER_MODEL}")

# generated headers only: C++17, no Eigen, no GiNaC, no exceptions
add_executable(consumer_generated generated.cpp)
target_link_libraries(consumer_generated PRIVATE consumer_models)
set_target_properties(consumer_generated PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
target_compile_options(consumer_generated PRIVATE -Wall -Wextra -Werror -fno-exceptions)

# the generic Eigen path against the generated routine (C++20)
add_executable(consumer_generic generic.cpp)
target_link_libraries(consumer_generic PRIVATE consumer_models impactgen::runtime)
set_target_properties(consumer_generic PROPERTIES CXX_STANDARD 20 CXX_EXTENSIONS OFF)
