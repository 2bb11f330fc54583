# The printer oracle (docs/reliability.md, "Printer oracle"), included by tests/CMakeLists.txt:
# write_oracle_cases prints random expressions and those of tests/data/printer_oracle/
# regressions.txt with compile_routine at build time, into translation units that
# test_printer_oracle compiles and runs in double and long double against the 50-digit reference.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(printer_oracle_default_cases 150)  # the sanitizer build: the printer is the same
else()
  set(printer_oracle_default_cases 1500)
endif()
set(IMPACTGEN_PRINTER_ORACLE_CASES "${printer_oracle_default_cases}" CACHE STRING
    "Random expressions of the printer oracle (1500 in Release, 150 under sanitizers)")
set(IMPACTGEN_PRINTER_ORACLE_SEED "20" CACHE STRING "Seed of the printer oracle's expressions")
set(printer_oracle_chunks 4)  # translation units, compiled in parallel

set(printer_oracle_dir "${CMAKE_CURRENT_LIST_DIR}")
set(printer_oracle_out "${CMAKE_CURRENT_BINARY_DIR}/printer_oracle")
set(printer_oracle_regressions "${PROJECT_SOURCE_DIR}/tests/data/printer_oracle/regressions.txt")
add_executable(write_oracle_cases "${printer_oracle_dir}/write_oracle_cases.cpp"
                                  "${printer_oracle_dir}/random_expression.cpp"
                                  "${printer_oracle_dir}/reference_bound.cpp")
target_link_libraries(write_oracle_cases PRIVATE impactgen::codegen impactgen::model)

set(printer_oracle_sources "${printer_oracle_out}/printer_oracle_index.cpp")
math(EXPR printer_oracle_last "${printer_oracle_chunks} - 1")
foreach(k RANGE ${printer_oracle_last})
  list(APPEND printer_oracle_sources "${printer_oracle_out}/printer_oracle_chunk${k}.cpp")
endforeach()
add_custom_command(
  OUTPUT ${printer_oracle_sources}
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${printer_oracle_out}"
  COMMAND write_oracle_cases --cases ${IMPACTGEN_PRINTER_ORACLE_CASES}
          --seed ${IMPACTGEN_PRINTER_ORACLE_SEED} --chunks ${printer_oracle_chunks}
          --regressions "${printer_oracle_regressions}" --out "${printer_oracle_out}"
  DEPENDS write_oracle_cases "${printer_oracle_regressions}"
  COMMENT "Printing the printer oracle's cases (${IMPACTGEN_PRINTER_ORACLE_CASES} random, seed "
          "${IMPACTGEN_PRINTER_ORACLE_SEED})"
  VERBATIM)
# -O1: the values do not depend on the optimisation level (no -ffast-math; SSE double and x87
# long double round every operation), and it bounds the compile time of the large units
set_source_files_properties(${printer_oracle_sources} PROPERTIES COMPILE_OPTIONS "-O1")
add_executable(test_printer_oracle "${printer_oracle_dir}/test_printer_oracle.cpp"
                                   ${printer_oracle_sources})
target_include_directories(test_printer_oracle PRIVATE "${printer_oracle_dir}")
target_compile_definitions(test_printer_oracle PRIVATE
  IMPACTGEN_PRINTER_ORACLE_REGRESSIONS="${printer_oracle_regressions}")
target_link_libraries(test_printer_oracle PRIVATE GTest::gtest_main)
gtest_discover_tests(test_printer_oracle DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
