# Builds tests/package/dotted: impactgen_generate on robot.v1.toml and robot.v2.toml. CMake's
# NAME_WE made both "robot" (refused as a clash, or a header robot.hpp that impactgen never
# wrote); the header of a model file is <stem without its last extension>.hpp, as impactgen
# names it. Run with cmake -P and SOURCE_DIR, WORK_DIR, IMPACTGEN (the built generator).
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/models")
foreach(version IN ITEMS v1 v2)
  file(WRITE "${WORK_DIR}/models/robot.${version}.toml"
       "name = \"robot_${version}\"\n[[point]]\nname = \"p\"\nmass = 1\n"
       "coordinates = [\"x\", \"y\"]\n[contacts]\nfloor = \"y\"\n")
endforeach()
# runs a command; fails the test with its output when it fails
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " shown "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${shown}\n${out}\n${err}")
  endif()
endfunction()
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}/tests/package/dotted" -B "${WORK_DIR}/build"
    -DIMPACTGEN_SOURCE_DIR=${SOURCE_DIR} -DMODELS_DIR=${WORK_DIR}/models
    -DIMPACTGEN_EXECUTABLE=${IMPACTGEN})
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/dotted")
message(STATUS "dotted model file names: ok")
