# The test suite: per-stage generator tests, runtime tests, per-model property and exact tests,
# and the command-line checks (determinism, stale generated/, atomic failure).
include(GoogleTest)
# Only built when impactgen is the top-level project: the project's flags for every target here.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
link_libraries(impactgen_warnings)

file(GLOB example_models CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/models/*.toml")

add_subdirectory(runtime)
add_subdirectory(runtime_multi)
add_subdirectory(package)
add_subdirectory(embedded)
add_subdirectory(names)
add_subdirectory(scene)

# The generator's unit tests, one folder and one executable per stage (tests/generator/<stage>/
# mirrors generator/<stage>/): test_generator_<stage> links impactgen::<stage> and, listed below,
# only the stages its tests use as loaders or independent oracles, so a test that reaches up the
# pipeline fails to build. hostile/ has its own executable (below).
function(impactgen_generator_tests stage)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/generator/${stage}/*.cpp")
  if(NOT sources)
    return()  # a stage without tests of its own (yet)
  endif()
  add_executable(test_generator_${stage} ${sources})
  target_include_directories(test_generator_${stage}
                             PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/support")
  target_link_libraries(test_generator_${stage} PRIVATE impactgen::${stage} ${ARGN}
                                                        GTest::gtest_main)
  target_compile_definitions(test_generator_${stage} PRIVATE
    IMPACTGEN_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
    IMPACTGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    IMPACTGEN_BINARY="$<TARGET_FILE:impactgen>")
  add_dependencies(test_generator_${stage} impactgen)
  gtest_discover_tests(test_generator_${stage} DISCOVERY_TIMEOUT 60)
endfunction()
impactgen_generator_tests(support)
impactgen_generator_tests(model)
impactgen_generator_tests(analysis)
# the symbolic stage's impact maps on models loaded by the front end (analysis), checked against
# the reference's exact KKT solution, through the strategy choice and the emitter that use them
impactgen_generator_tests(symbolic impactgen::analysis impactgen::codegen impactgen::reference)
impactgen_generator_tests(codegen)
# the printer oracle: printed random expressions against the 50-digit reference
include("${CMAKE_CURRENT_SOURCE_DIR}/generator/codegen/printer_oracle/printer_oracle.cmake")
# the reference on models loaded (and rank-checked) by the front end
impactgen_generator_tests(reference impactgen::analysis)
impactgen_generator_tests(cli)
# a new folder of tests/generator/ must be a stage listed above (or hostile/)
file(GLOB generator_test_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/generator/*")
foreach(dir IN LISTS generator_test_dirs)
  get_filename_component(stage "${dir}" NAME)
  if(IS_DIRECTORY "${dir}" AND NOT stage STREQUAL "hostile" AND NOT TARGET test_generator_${stage})
    message(FATAL_ERROR "tests/generator/${stage}/: not a stage with tests (tests/CMakeLists.txt)")
  endif()
endforeach()
# One test per model of tests/data/diagnostics/ (analysis/test_model_diagnostics.cpp lists the
# folder when it starts): a file that comes or goes rewrites the list below, which rebuilds it,
# whose tests ctest then lists again (editing a file needs no rebuild: the test reads it).
file(GLOB diagnostics_models CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/data/diagnostics/*.toml")
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/diagnostics_models.txt"
     CONTENT "${diagnostics_models}")
set_property(SOURCE generator/analysis/test_model_diagnostics.cpp APPEND PROPERTY
             OBJECT_DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/diagnostics_models.txt")

# Hostile inputs (issue 10): reproducers of crashes, hangs and silent acceptance, each expected
# to end within seconds; the TIMEOUT is their only time bound.
file(GLOB hostile_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/generator/hostile/*.cpp")
add_executable(test_hostile_inputs ${hostile_tests})
target_include_directories(test_hostile_inputs PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_link_libraries(test_hostile_inputs PRIVATE impactgen::generator GTest::gtest_main)
target_compile_definitions(test_hostile_inputs PRIVATE
  IMPACTGEN_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  IMPACTGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IMPACTGEN_RUNTIME_INCLUDE="${PROJECT_SOURCE_DIR}/runtime/include"
  IMPACTGEN_BINARY="$<TARGET_FILE:impactgen>")
add_dependencies(test_hostile_inputs impactgen)
gtest_discover_tests(test_hostile_inputs DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 30)

# Generated code against the generic path, the reference and exact answers.
file(GLOB scene_models CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/models/scenes/*.toml")
impactgen_generate(impactgen_test_scene_headers MODELS ${scene_models}
                   OUTPUT_DIR "${PROJECT_BINARY_DIR}/generated_scenes")
# The hard-case families (test_hard_cases.cpp; also used by bench/error_sweep.cpp).
include("${CMAKE_CURRENT_SOURCE_DIR}/support/hard_cases.cmake")
# The pendulum chains to 30 links (issue 20, 7): the generated conditioning estimate of a dense
# M(q) against the 80-digit cond(H) (models/chains/).
include("${CMAKE_CURRENT_SOURCE_DIR}/models/chains/pendulum_chains.cmake")
# The typed suites' model lists, from the folders: model_lists.hpp (support/model_lists.cmake).
include("${CMAKE_CURRENT_SOURCE_DIR}/support/model_lists.cmake")
impactgen_test_model_lists("${CMAKE_CURRENT_BINARY_DIR}/model_lists/model_lists.hpp"
                           EXAMPLES ${example_models} SCENES ${scene_models})
file(GLOB model_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/models/*.cpp")
add_executable(test_models ${model_tests})
target_include_directories(test_models PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/support"
                                               "${CMAKE_CURRENT_BINARY_DIR}/model_lists")
target_link_libraries(test_models PRIVATE impactgen_example_headers impactgen_test_scene_headers
                                          impactgen::runtime impactgen_hard_cases
                                          impactgen::generator GTest::gtest_main)
target_compile_definitions(test_models PRIVATE
  IMPACTGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IMPACTGEN_BINARY="$<TARGET_FILE:impactgen>")
add_dependencies(test_models impactgen)
gtest_discover_tests(test_models DISCOVERY_TIMEOUT 60)

# Every limit of impactgen/support/input_limits.hpp documented in docs/model-format.md, "Limits".
add_test(NAME limits_documented
         COMMAND ${CMAKE_COMMAND} -DLIMITS_HEADER=${PROJECT_SOURCE_DIR}/generator/support/include/impactgen/support/input_limits.hpp
                 -DFORMAT_DOC=${PROJECT_SOURCE_DIR}/docs/model-format.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_limits_documented.cmake)

# Random and hostile inputs (NaN, inf, huge, tiny, subnormal) through every generated impact
# routine of models/ and of the fixtures in models/random_inputs/: the status contract, and the
# calls per model and status written to random_inputs.json in this build directory.
file(GLOB random_input_fixtures CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/models/random_inputs/*.toml")
impactgen_generate(impactgen_random_input_fixtures MODELS ${random_input_fixtures}
                   OUTPUT_DIR "${PROJECT_BINARY_DIR}/generated_random_inputs")
impactgen_test_fixture_list("${CMAKE_CURRENT_BINARY_DIR}/model_lists/random_input_fixtures.hpp"
                            ${random_input_fixtures})
add_executable(test_random_inputs models/random_inputs/test_random_inputs.cpp)
target_include_directories(test_random_inputs PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/support"
                                                      "${CMAKE_CURRENT_BINARY_DIR}/model_lists")
target_link_libraries(test_random_inputs PRIVATE impactgen_example_headers
                                                 impactgen_test_scene_headers
                                                 impactgen_random_input_fixtures
                                                 nlohmann_json::nlohmann_json GTest::gtest_main)
add_test(NAME random_inputs COMMAND test_random_inputs)
set_tests_properties(random_inputs PROPERTIES
  ENVIRONMENT "IMPACTGEN_RANDOM_INPUTS_JSON=${CMAKE_CURRENT_BINARY_DIR}/random_inputs.json"
  TIMEOUT 300)

# Random models (issue 20): IMPACTGEN_RANDOM_MODEL_COUNT model files written at build time by
# write_random_models from IMPACTGEN_RANDOM_MODEL_SEED (formats v1 and v2, random products,
# quotients, powers and functions), generated by the real `impactgen generate`, compiled, and
# every routine of each held against the high-precision reference of its file
# (random_models/random_model_check.hpp); with the saved failures of
# tests/models/random_models/regressions/, replayed by every run. The models are split over
# kRandomModelShards translation units (one per core: Eigen's and GiNaC's templates are
# instantiated once per unit, the models' checks in parallel).
set(IMPACTGEN_RANDOM_MODEL_COUNT 12 CACHE STRING
    "random models written, generated and compared with the reference by test_random_models")
set(IMPACTGEN_RANDOM_MODEL_SEED 20 CACHE STRING "the seed of the random models")
set(random_model_shards 2)
add_executable(write_random_models models/random_models/write_random_models.cpp)
set(random_model_dir "${CMAKE_CURRENT_BINARY_DIR}/random_models")
set(random_model_failures "${CMAKE_CURRENT_BINARY_DIR}/random_model_failures")
set(random_model_files "")
set(random_model_entries "")  # suite|name|file
if(IMPACTGEN_RANDOM_MODEL_COUNT GREATER 0)
  math(EXPR last_random_model "${IMPACTGEN_RANDOM_MODEL_COUNT} - 1")
  foreach(i RANGE ${last_random_model})
    set(file "${random_model_dir}/random_model_${i}.toml")
    list(APPEND random_model_files "${file}")
    list(APPEND random_model_entries "RandomModels|random_model_${i}|${file}")
  endforeach()
  add_custom_command(
    OUTPUT ${random_model_files}
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${random_model_dir}"
    COMMAND write_random_models "${random_model_dir}" ${IMPACTGEN_RANDOM_MODEL_COUNT}
            ${IMPACTGEN_RANDOM_MODEL_SEED}
    DEPENDS write_random_models
    COMMENT "write_random_models: ${IMPACTGEN_RANDOM_MODEL_COUNT} models, seed ${IMPACTGEN_RANDOM_MODEL_SEED}"
    VERBATIM)
endif()
file(GLOB random_model_regressions CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/models/random_models/regressions/*.toml")
foreach(file IN LISTS random_model_regressions)
  _impactgen_test_model_name(name "${file}")
  list(APPEND random_model_entries "RandomModelRegressions|${name}|${file}")
endforeach()
# the shards' sources: each includes its models' headers and has one TEST per model
set(random_model_tests "")
math(EXPR last_shard "${random_model_shards} - 1")
foreach(shard RANGE ${last_shard})
  string(CONCAT text_${shard}
         "// Generated at configure time by tests/CMakeLists.txt: do not edit. One shard of\n"
         "// test_random_models (random_model_check.hpp).\n"
         "#include <gtest/gtest.h>\n\n#include \"random_model_check.hpp\"\n")
endforeach()
set(index 0)
foreach(entry IN LISTS random_model_entries)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 suite)
  list(GET fields 1 name)
  list(GET fields 2 file)
  get_filename_component(stem "${file}" NAME_WE)
  math(EXPR shard "${index} % ${random_model_shards}")
  math(EXPR index "${index} + 1")
  string(APPEND text_${shard}
         "\n#include \"${stem}.hpp\"\n"
         "// the generated header of ${file} against its model file\n"
         "TEST(${suite}, ${name}) {\n"
         "  impactgen_test::check_random_model<::${name}::Model>(\"${file}\",\n"
         "                                                      \"${random_model_failures}\");\n"
         "}\n")
endforeach()
foreach(shard RANGE ${last_shard})
  set(source "${CMAKE_CURRENT_BINARY_DIR}/random_model_tests/random_models_${shard}.cpp")
  file(CONFIGURE OUTPUT "${source}" CONTENT "${text_${shard}}")
  list(APPEND random_model_tests "${source}")
endforeach()
impactgen_generate(impactgen_random_model_headers
                   MODELS ${random_model_files} ${random_model_regressions}
                   OUTPUT_DIR "${PROJECT_BINARY_DIR}/generated_random_models")
add_executable(test_random_models ${random_model_tests})
# -O1: each unit instantiates the admissible states (Eigen) and the checks for its models, which
# -O3 takes several times longer to build; IEEE semantics (no -ffast-math) are the same at every
# level
target_compile_options(test_random_models PRIVATE -O1)
target_include_directories(test_random_models PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/support"
                                                      "${CMAKE_CURRENT_SOURCE_DIR}/models/random_models")
target_link_libraries(test_random_models PRIVATE impactgen_random_model_headers impactgen::runtime
                                                 impactgen::generator GTest::gtest_main)
add_dependencies(test_random_models impactgen)
gtest_discover_tests(test_random_models DISCOVERY_TIMEOUT 60)

# Every generated header compiles as strict C++17 without exceptions or RTTI.
set(cxx17_source "${CMAKE_CURRENT_BINARY_DIR}/all_generated_headers.cpp")
set(cxx17_text "// Includes every generated example header (C++17, -fno-exceptions, -fno-rtti).\n")
foreach(model IN LISTS example_models)
  get_filename_component(stem "${model}" NAME_WE)
  string(APPEND cxx17_text "#include \"${stem}.hpp\"\n")
endforeach()
string(APPEND cxx17_text "int main() { return 0; }\n")
file(CONFIGURE OUTPUT "${cxx17_source}" CONTENT "${cxx17_text}")
add_executable(generated_headers_cxx17 "${cxx17_source}")
target_link_libraries(generated_headers_cxx17 PRIVATE impactgen_example_headers)
set_target_properties(generated_headers_cxx17 PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
target_compile_options(generated_headers_cxx17 PRIVATE -Wpedantic -Wshadow -Wconversion
                                                       -Werror -fno-exceptions -fno-rtti)

# generated/ must match what the current generator writes for models/.
add_test(NAME generated_headers_up_to_date
         COMMAND "${CMAKE_COMMAND}"
                 -DIMPACTGEN=$<TARGET_FILE:impactgen>
                 -DMODELS_DIR=${PROJECT_SOURCE_DIR}/models
                 -DGENERATED_DIR=${PROJECT_SOURCE_DIR}/generated
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/stale_check
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/check_generated_up_to_date.cmake")

# The README's usage example and the demo run as tests.
add_test(NAME quickstart_example COMMAND quickstart)
set_tests_properties(quickstart_example PROPERTIES PASS_REGULAR_EXPRESSION "status ok")
add_test(NAME quickstart_example_checked_in COMMAND quickstart_checked_in)
set_tests_properties(quickstart_example_checked_in PROPERTIES PASS_REGULAR_EXPRESSION "status ok")
add_test(NAME demo COMMAND demo)

# docs/architecture.svg must be what scripts/architecture_svg.py draws from generator/CMakeLists.txt
# (docs/architecture.md): a stage added or a dependency changed without redrawing fails here.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME architecture_svg_up_to_date
           COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/architecture_svg.py" --check)
else()
  message(WARNING "python3 not found: the test architecture_svg_up_to_date is not added")
endif()
