# impactgen from an outside project: installed (find_package), as a subdirectory with a given
# generator, and through FetchContent building its own (tests/package/check_package.cmake).
find_program(IMPACTGEN_TEST_CCACHE ccache)
foreach(mode IN ITEMS find_package add_subdirectory fetchcontent)
  add_test(NAME package_${mode}
           COMMAND "${CMAKE_COMMAND}" -DMODE=${mode} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${mode}
                   -DIMPACTGEN=$<TARGET_FILE:impactgen> -DLAUNCHER=${IMPACTGEN_TEST_CCACHE}
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/check_package.cmake")
endforeach()
# model files with dots in their stems (robot.v2.toml -> robot.v2.hpp), through the cmake
# function alone: quick, no install
add_test(NAME package_dotted_model_names
         COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/dotted
                 -DIMPACTGEN=$<TARGET_FILE:impactgen>
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/check_dotted_names.cmake")
# the install reads the whole build tree; the FetchContent build compiles the generator again
set_tests_properties(package_find_package PROPERTIES RESOURCE_LOCK impactgen_build_tree)
set_tests_properties(package_fetchcontent PROPERTIES TIMEOUT 1500 RUN_SERIAL TRUE)
