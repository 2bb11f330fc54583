# Benchmarks (IMPACTGEN_BUILD_BENCHMARKS=ON; needs Google Benchmark, Debian package
# libbenchmark-dev). scripts/report.sh builds these in Release and writes docs/benchmarks.md.
find_package(benchmark REQUIRED)

file(GLOB bench_models CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/models/*.toml")

# Every example model in both strategies, side by side (namespaces <name>_cofactor, <name>_qr).
impactgen_generate(impactgen_bench_cofactor MODELS ${bench_models}
                   OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/generated" STRATEGY cofactor
                   SUFFIX _cofactor)
impactgen_generate(impactgen_bench_qr MODELS ${bench_models}
                   OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/generated" STRATEGY qr SUFFIX _qr)

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench_impact.cpp")
  add_executable(impactgen_bench bench_impact.cpp)
  target_link_libraries(impactgen_bench PRIVATE impactgen_bench_cofactor impactgen_bench_qr
                                                impactgen_core benchmark::benchmark)
  target_compile_definitions(impactgen_bench PRIVATE
                             IMPACTGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             IMPACTGEN_BENCH_GENERATED_DIR="${CMAKE_CURRENT_BINARY_DIR}/generated")
endif()

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/report.cpp")
  add_executable(impactgen_report report.cpp)
  target_link_libraries(impactgen_report PRIVATE nlohmann_json::nlohmann_json)
endif()

# The accuracy sweep over hard-case families (target impactgen_error_sweep).
include(${CMAKE_CURRENT_SOURCE_DIR}/error_sweep.cmake OPTIONAL)
