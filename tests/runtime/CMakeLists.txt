# Tests of the generic numeric runtime path (impactgen::runtime).
include(GoogleTest)

add_executable(test_runtime
  test_generic_impact.cpp
  test_impact_checks.cpp
  test_mass_matrix_impact.cpp
)
target_link_libraries(test_runtime PRIVATE impactgen::runtime GTest::gtest_main)
target_include_directories(test_runtime PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../support")
gtest_discover_tests(test_runtime)
