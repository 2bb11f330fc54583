# Fuzzing of the model reader, the checker, the generate path (fuzz_generate.cpp) and eval's
# state reader (fuzz_entry.cpp), and the replay of its corpora as ordinary tests. docs/reliability.md, "Fuzzing", says how to run it.
#
# - Every build with tests: impactgen_fuzz_replay (any compiler) feeds the seed corpus and each
#   saved crash or timeout (regressions/) to the entry point: tests fuzz_seed_corpus and
#   fuzz_regression_<file>; fuzz_seed_headers_compile compiles the headers of the accepted seeds
#   (compile_headers.sh).
# - IMPACTGEN_FUZZ=ON (clang only): impactgen_fuzz, libFuzzer over the same entry point, with the
#   generator and the runtime compiled -fsanitize=fuzzer-no-link,address,undefined. Its tests
#   replay regressions/ with the fuzzer itself (-runs=0) and run a bounded fuzzing session
#   (fuzz_bounded, fuzz/run_fuzz.sh) that writes fuzz_stats.json into the build directory and
#   then compiles the last headers the session generated.

# The per-input limits of the fuzzer and of the replay, the refusal bounds of docs/model-format.md
# ("Limits") with room for the sanitizers' slowdown (about 3x): bad input must end within
# seconds, and no model file of the fuzzer's size may need more memory than this.
set(IMPACTGEN_FUZZ_TIMEOUT 10 CACHE STRING "Seconds one fuzz input may take")
set(IMPACTGEN_FUZZ_RSS_LIMIT_MB 2048 CACHE STRING "Resident memory (MB) one fuzz input may take")
set(IMPACTGEN_FUZZ_MAX_LEN 16384 CACHE STRING "Largest input (bytes) the fuzzer generates")
set(IMPACTGEN_FUZZ_SECONDS 90 CACHE STRING "Length (seconds) of the bounded session fuzz_bounded")

set(corpus_dir "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
set(regressions_dir "${CMAKE_CURRENT_SOURCE_DIR}/regressions")
file(GLOB regression_files CONFIGURE_DEPENDS "${regressions_dir}/*")
list(FILTER regression_files EXCLUDE REGEX "/README\\.md$")

if(IMPACTGEN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "IMPACTGEN_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++ (Debian: clang, libclang-rt-14-dev)")
  endif()
  set(sanitizers address,undefined)
  get_property(stage_targets GLOBAL PROPERTY IMPACTGEN_STAGE_TARGETS)
  foreach(target IN LISTS stage_targets ITEMS impactgen_runtime)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,${sanitizers}
                                             -fno-sanitize-recover=all -fno-omit-frame-pointer)
  endforeach()
  add_executable(impactgen_fuzz fuzz_entry.cpp fuzz_generate.cpp)
  target_compile_options(impactgen_fuzz PRIVATE -fsanitize=fuzzer,${sanitizers}
                                                -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(impactgen_fuzz PRIVATE -fsanitize=fuzzer,${sanitizers})
  target_link_libraries(impactgen_fuzz PRIVATE impactgen::generator impactgen_warnings)
  set(limits -timeout=${IMPACTGEN_FUZZ_TIMEOUT} -rss_limit_mb=${IMPACTGEN_FUZZ_RSS_LIMIT_MB})
  foreach(file IN LISTS regression_files)
    get_filename_component(name "${file}" NAME)
    add_test(NAME fuzz_regression_${name} COMMAND impactgen_fuzz ${limits} -runs=0 "${file}")
  endforeach()
  add_test(NAME fuzz_bounded
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh" $<TARGET_FILE:impactgen_fuzz>
                   "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}" ${IMPACTGEN_FUZZ_SECONDS}
                   ${IMPACTGEN_FUZZ_TIMEOUT} ${IMPACTGEN_FUZZ_RSS_LIMIT_MB} ${IMPACTGEN_FUZZ_MAX_LEN})
  math(EXPR bounded_timeout "${IMPACTGEN_FUZZ_SECONDS} + 3 * ${IMPACTGEN_FUZZ_TIMEOUT} + 120")
  # alone on the cores: the executions per second it reports are then comparable across runs
  set_tests_properties(fuzz_bounded PROPERTIES TIMEOUT ${bounded_timeout} RUN_SERIAL TRUE)
elseif(IMPACTGEN_BUILD_TESTS)
  add_executable(impactgen_fuzz_replay replay_main.cpp fuzz_entry.cpp fuzz_generate.cpp)
  set_target_properties(impactgen_fuzz_replay PROPERTIES CXX_EXTENSIONS OFF)
  target_link_libraries(impactgen_fuzz_replay PRIVATE impactgen::generator impactgen_warnings)
  set(limits --timeout ${IMPACTGEN_FUZZ_TIMEOUT} --rss-limit-mb ${IMPACTGEN_FUZZ_RSS_LIMIT_MB})
  # ctest's own bound, in case the driver's alarm cannot fire (it does, with a clearer message)
  math(EXPR replay_timeout "2 * ${IMPACTGEN_FUZZ_TIMEOUT} + 30")
  add_test(NAME fuzz_seed_corpus COMMAND impactgen_fuzz_replay ${limits} "${corpus_dir}")
  # the headers of the accepted seeds (fuzz_generate.cpp), each compiled as a user would; not in
  # the sanitizer build, whose generator writes the same bytes (the Release run compiles them)
  if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    set(seed_headers "${CMAKE_CURRENT_BINARY_DIR}/seed_headers")
    add_test(NAME fuzz_seed_headers_clean COMMAND "${CMAKE_COMMAND}" -E rm -rf "${seed_headers}")
    add_test(NAME fuzz_seed_headers_compile
             COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/compile_headers.sh" "${CMAKE_CXX_COMPILER}"
                     "${PROJECT_SOURCE_DIR}/runtime/include" "${seed_headers}")
    set_tests_properties(fuzz_seed_headers_clean PROPERTIES FIXTURES_SETUP
                                                            fuzz_seed_headers_clean)
    set_tests_properties(fuzz_seed_corpus PROPERTIES
                         ENVIRONMENT "IMPACTGEN_FUZZ_HEADERS=${seed_headers}"
                         FIXTURES_REQUIRED fuzz_seed_headers_clean FIXTURES_SETUP fuzz_seed_headers)
    set_tests_properties(fuzz_seed_headers_compile PROPERTIES FIXTURES_REQUIRED fuzz_seed_headers)
  endif()
  foreach(file IN LISTS regression_files)
    get_filename_component(name "${file}" NAME)
    add_test(NAME fuzz_regression_${name} COMMAND impactgen_fuzz_replay ${limits} "${file}")
    set_tests_properties(fuzz_regression_${name} PROPERTIES TIMEOUT ${replay_timeout})
  endforeach()
endif()
