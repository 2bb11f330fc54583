# Tests of the generic multi-contact two-phase impact and its LCP solver (impactgen::runtime).
include(GoogleTest)

add_executable(test_runtime_multi
  test_lcp_solver.cpp
  test_multi_contact.cpp
)
target_link_libraries(test_runtime_multi PRIVATE impactgen::runtime GTest::gtest_main
                                                 nlohmann_json::nlohmann_json)
target_compile_definitions(test_runtime_multi PRIVATE
  IMPACTGEN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
target_include_directories(test_runtime_multi PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../support")
gtest_discover_tests(test_runtime_multi)
