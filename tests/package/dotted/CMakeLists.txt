# impactgen_generate on model files with dots in their stems (robot.v1.toml, robot.v2.toml):
# each gives <stem>.hpp, the name impactgen writes (the last extension only). Configured and
# built by tests/package/check_dotted_names.cmake, with the built generator and the runtime
# headers of the source tree, and nothing else of the project.
cmake_minimum_required(VERSION 3.25)
project(impactgen_dotted_names LANGUAGES CXX)

set(IMPACTGEN_SOURCE_DIR "" CACHE PATH "impactgen's source tree")
set(MODELS_DIR "" CACHE PATH "where robot.v1.toml and robot.v2.toml are")
add_library(impactgen_runtime_headers INTERFACE)
target_include_directories(impactgen_runtime_headers INTERFACE
                           "${IMPACTGEN_SOURCE_DIR}/runtime/include")
add_library(impactgen::runtime_headers ALIAS impactgen_runtime_headers)
include("${IMPACTGEN_SOURCE_DIR}/cmake/ImpactgenGenerate.cmake")

impactgen_generate(robots MODELS "${MODELS_DIR}/robot.v1.toml" "${MODELS_DIR}/robot.v2.toml")
add_executable(dotted main.cpp)
target_link_libraries(dotted PRIVATE robots)
set_target_properties(dotted PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
