# The example models compiled at build time, the README's quick-start program and the demo.
# Only built when impactgen is the top-level project: the project's flags for every target here.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
link_libraries(impactgen_warnings)
file(GLOB example_models CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/models/*.toml")
impactgen_generate(impactgen_example_headers MODELS ${example_models}
                   OUTPUT_DIR "${PROJECT_BINARY_DIR}/generated_models")

# The README's 20-line usage example, on the header generated at build time...
add_executable(quickstart quickstart.cpp)
target_link_libraries(quickstart PRIVATE impactgen_example_headers)
set_target_properties(quickstart PROPERTIES CXX_STANDARD 17)

# ...and on the checked-in header in generated/ (what users without GiNaC use).
add_executable(quickstart_checked_in quickstart.cpp)
target_include_directories(quickstart_checked_in PRIVATE "${PROJECT_SOURCE_DIR}/generated")
target_link_libraries(quickstart_checked_in PRIVATE impactgen::runtime_headers)
set_target_properties(quickstart_checked_in PROPERTIES CXX_STANDARD 17)

add_executable(demo demo.cpp)
target_link_libraries(demo PRIVATE impactgen_example_headers impactgen::generator)
target_compile_definitions(demo PRIVATE IMPACTGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
