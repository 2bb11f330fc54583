# The pendulum chains of test_chain_conditioning.cpp (included by tests/CMakeLists.txt): an
# N-link planar pendulum in absolute angles th1..thN (format v2, dense M(q)), point masses m_i at
# the link ends, lengths l_i, the tip striking the wall x = d. The model files are written here,
# at configure time, into the build tree; their headers are generated and compiled into the test.
set(pendulum_chain_dir "${CMAKE_CURRENT_BINARY_DIR}/pendulum_chains")
set(pendulum_chain_sizes 4 12 20 30)

# writes <dir>/pendulum_chain_<links>.toml and appends its path to <out_list>
function(_impactgen_pendulum_chain out_list links)
  set(coordinates "")
  set(parameters "")
  foreach(i RANGE 1 ${links})
    list(APPEND coordinates "\"th${i}\"")
    string(APPEND parameters "m${i} = 1.0\n")
  endforeach()
  foreach(i RANGE 1 ${links})
    string(APPEND parameters "l${i} = 1.0\n")
  endforeach()
  list(JOIN coordinates ", " coordinates)
  set(text "name = \"pendulum_chain_${links}\"\n")
  string(APPEND text "description = \"${links}-link planar pendulum in absolute angles, the tip "
                     "strikes the wall x = d (tests/models/chains/pendulum_chains.cmake)\"\n")
  string(APPEND text "coordinates = [${coordinates}]\n\n[parameters]\n${parameters}d = 1.0\n")
  set(x "")
  set(y "")
  foreach(p RANGE 1 ${links})
    if(p GREATER 1)
      string(APPEND x " + ")
      string(APPEND y " - ")
    endif()
    string(APPEND x "l${p}*sin(th${p})")
    string(APPEND y "l${p}*cos(th${p})")
    string(APPEND text "\n[[point]]\nname = \"bob${p}\"\nmass = \"m${p}\"\n"
                       "position = [\"${x}\", \"-${y}\"]\n")
  endforeach()
  string(APPEND text "\n[contacts]\nwall = \"d - (${x})\"\n")
  set(file "${pendulum_chain_dir}/pendulum_chain_${links}.toml")
  file(CONFIGURE OUTPUT "${file}" CONTENT "${text}")
  set(${out_list} ${${out_list}} "${file}" PARENT_SCOPE)
endfunction()

set(pendulum_chain_models "")
foreach(links IN LISTS pendulum_chain_sizes)
  _impactgen_pendulum_chain(pendulum_chain_models ${links})
endforeach()
impactgen_generate(impactgen_pendulum_chain_headers MODELS ${pendulum_chain_models}
                   OUTPUT_DIR "${pendulum_chain_dir}")

add_executable(test_chain_conditioning
               "${CMAKE_CURRENT_SOURCE_DIR}/models/chains/test_chain_conditioning.cpp")
target_include_directories(test_chain_conditioning PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_link_libraries(test_chain_conditioning PRIVATE impactgen_pendulum_chain_headers
                                                      impactgen_hard_cases impactgen::generator
                                                      impactgen::runtime GTest::gtest_main)
# -O1: the 30-link impact routine (~80,000 ops) compiles about 5x faster than at -O3 (30 s of
# CPU instead of 140 s for the whole test); the test measures estimates, not speed, and the
# rounding is the same at every level (IEEE operations, no -ffast-math)
target_compile_options(test_chain_conditioning PRIVATE -O1)
gtest_discover_tests(test_chain_conditioning DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
