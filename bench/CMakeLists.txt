# Benchmarks (IMPACTGEN_BUILD_BENCHMARKS=ON; needs Google Benchmark and sympy, Debian packages
# libbenchmark-dev and python3-sympy). scripts/report.sh builds these in Release and writes
# docs/benchmarks.md.
find_package(benchmark REQUIRED)
# Only built when impactgen is the top-level project: the project's flags for every target here.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
link_libraries(impactgen_warnings)

# The generator's strategies, each benchmarked side by side with the others (namespaces
# <name>_<strategy>) in every table and plot: adding a strategy to this list adds it everywhere.
set(bench_strategies cofactor qr householder)

# The example models and the hard-case models of the accuracy sweep (models/hard/).
file(GLOB bench_models CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/models/*.toml"
     "${PROJECT_SOURCE_DIR}/models/hard/*.toml")

# The sympy peer: sympy/<stem>_sympy.hpp, the paper's closed form of the model's first contact
# as a sympy user writes it (sympy_closed_form.py), and sympy/<stem>_sympy.json, its generation
# time for the report; regenerated when the model or the script changes. A model that sympy
# cannot build within 60 s CPU gets a header defining IMPACTGEN_SYMPY_UNAVAILABLE.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(FATAL_ERROR "bench: no python3 for the sympy peer; run "
                      "scripts/install_dependencies.sh --benchmarks")
endif()
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import sympy; print(sympy.__version__)"
                RESULT_VARIABLE sympy_missing OUTPUT_VARIABLE sympy_version ERROR_QUIET
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(sympy_missing)
  message(FATAL_ERROR "bench: ${Python3_EXECUTABLE} cannot import sympy (the benchmarks' peer); "
                      "run scripts/install_dependencies.sh --benchmarks (Debian python3-sympy)")
endif()
message(STATUS "bench: sympy ${sympy_version} (${Python3_EXECUTABLE})")
set(sympy_dir "${CMAKE_CURRENT_BINARY_DIR}/sympy")
file(MAKE_DIRECTORY "${sympy_dir}")
set(sympy_outputs "")
foreach(model IN LISTS bench_models)
  get_filename_component(stem "${model}" NAME_WE)
  add_custom_command(
    OUTPUT "${sympy_dir}/${stem}_sympy.hpp" "${sympy_dir}/${stem}_sympy.json"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/sympy_closed_form.py" "${model}"
            -o "${sympy_dir}/${stem}_sympy.hpp" --json "${sympy_dir}/${stem}_sympy.json"
            --time-limit 60
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/sympy_closed_form.py" "${model}"
    COMMENT "sympy closed form of ${stem}" VERBATIM)
  list(APPEND sympy_outputs "${sympy_dir}/${stem}_sympy.hpp")
endforeach()
# one target owns the commands (impactgen_bench and impactgen_error_sweep both depend on it, so
# that parallel builds do not run a command twice)
add_custom_target(impactgen_sympy_headers DEPENDS ${sympy_outputs})

# The dynamic-size numerics of the benchmark programs, compiled once for all of them.
add_library(impactgen_bench_support STATIC bench_support.cpp)
target_include_directories(impactgen_bench_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
                                                          "${PROJECT_SOURCE_DIR}/tests/support")
target_link_libraries(impactgen_bench_support PUBLIC impactgen::generator benchmark::benchmark)

# impactgen_bench_executable(<target> SCOPE full|scaling MODELS <toml>... SYMPY_DIR <dir>
#                            SYMPY_TARGET <target>)
# A Google Benchmark program over the model files: every strategy of bench_strategies generated
# at build time into <target>_sources/generated, one translation unit per model
# (bench_model_<stem>.cpp from bench_model.cpp.in: its first contact, its sympy peer
# <stem>_sympy.hpp from SYMPY_DIR and its impact sets, at Scope::SCOPE), and bench_main.cpp with
# <target>_sources/bench_models.inc listing the models. The model files may be written at build
# time (the scaling families).
function(impactgen_bench_executable target)
  cmake_parse_arguments(ARG "" "SCOPE;SYMPY_DIR;SYMPY_TARGET" "MODELS" ${ARGN})
  set(dir "${CMAKE_CURRENT_BINARY_DIR}/${target}_sources")
  set(libraries "")
  set(IMPACTGEN_BENCH_INCLUDES "")
  foreach(strategy IN LISTS bench_strategies)
    impactgen_generate(${target}_${strategy} MODELS ${ARG_MODELS} OUTPUT_DIR "${dir}/generated"
                       STRATEGY ${strategy} SUFFIX _${strategy})
    list(APPEND libraries ${target}_${strategy})
  endforeach()
  list(GET bench_strategies 0 first_strategy)
  set(IMPACTGEN_BENCH_SCOPE "${ARG_SCOPE}")
  set(model_list "")
  set(sources bench_main.cpp)
  foreach(model IN LISTS ARG_MODELS)
    get_filename_component(IMPACTGEN_BENCH_STEM "${model}" NAME_WE)
    string(APPEND model_list "IMPACTGEN_BENCH_MODEL(${IMPACTGEN_BENCH_STEM}, \"${model}\")\n")
    set(IMPACTGEN_BENCH_INCLUDES "")
    set(IMPACTGEN_BENCH_MODELS "")
    foreach(strategy IN LISTS bench_strategies)
      string(APPEND IMPACTGEN_BENCH_INCLUDES
             "#include \"${IMPACTGEN_BENCH_STEM}_${strategy}.hpp\"\n")
      list(APPEND IMPACTGEN_BENCH_MODELS "${IMPACTGEN_BENCH_STEM}_${strategy}::Model")
    endforeach()
    string(REPLACE ";" ", " IMPACTGEN_BENCH_MODELS "${IMPACTGEN_BENCH_MODELS}")
    set(IMPACTGEN_BENCH_FIRST "${IMPACTGEN_BENCH_STEM}_${first_strategy}")
    set(source "${dir}/bench_model_${IMPACTGEN_BENCH_STEM}.cpp")
    configure_file(bench_model.cpp.in "${source}" @ONLY)
    list(APPEND sources "${source}")
  endforeach()
  file(CONFIGURE OUTPUT "${dir}/bench_models.inc"
       CONTENT "// Generated by bench/CMakeLists.txt: the models of ${target}.\n${model_list}"
       @ONLY)
  string(REPLACE ";" " " strategy_names "${bench_strategies}")
  add_executable(${target} ${sources})
  target_include_directories(${target} PRIVATE "${dir}" "${ARG_SYMPY_DIR}")
  add_dependencies(${target} ${ARG_SYMPY_TARGET})
  target_link_libraries(${target} PRIVATE ${libraries} impactgen_bench_support)
  target_compile_definitions(${target} PRIVATE
                             IMPACTGEN_BENCH_STRATEGIES="${strategy_names}"
                             IMPACTGEN_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                             IMPACTGEN_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
endfunction()

impactgen_bench_executable(impactgen_bench SCOPE full MODELS ${bench_models}
                           SYMPY_DIR "${sympy_dir}" SYMPY_TARGET impactgen_sympy_headers)

# The report program (bench/report/: loading, statistics, targets, Markdown, scaling, SVG, main).
add_executable(impactgen_report report/load.cpp report/stats.cpp report/targets.cpp
                                report/markdown.cpp report/scaling.cpp report/svg.cpp
                                report/main.cpp)
target_link_libraries(impactgen_report PRIVATE nlohmann_json::nlohmann_json)

# The accuracy sweep over hard-case families (target impactgen_error_sweep).
include(${CMAKE_CURRENT_SOURCE_DIR}/error_sweep.cmake OPTIONAL)

# The scaling families, written at build time (target impactgen_bench_scaling).
include(${CMAKE_CURRENT_SOURCE_DIR}/scaling.cmake)
