# Headers cut to a scene through impactgen_generate's CONTACTS, IMPACTS and FREEZE compute what the
# full headers compute (test_scene_values.cpp).
impactgen_generate(impactgen_test_scene_pendulum SUFFIX _scene
                   MODELS "${PROJECT_SOURCE_DIR}/models/double_pendulum_wall.toml"
                   CONTACTS wall FREEZE m1 m2=3 l1 l2)
impactgen_generate(impactgen_test_scene_cradle SUFFIX _scene
                   MODELS "${PROJECT_SOURCE_DIR}/models/newtons_cradle.toml"
                   IMPACTS cradle FREEZE m r)
impactgen_generate(impactgen_test_scene_rod SUFFIX _scene
                   MODELS "${PROJECT_SOURCE_DIR}/models/rod_two_supports.toml"
                   CONTACTS left)
add_executable(test_scene_values test_scene_values.cpp)
target_link_libraries(test_scene_values PRIVATE impactgen_example_headers
                      impactgen_test_scene_pendulum impactgen_test_scene_cradle
                      impactgen_test_scene_rod GTest::gtest_main)
gtest_discover_tests(test_scene_values)
