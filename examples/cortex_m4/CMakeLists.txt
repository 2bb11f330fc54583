# Bare-metal firmware for a Cortex-M4F (the QEMU board mps2-an386) that runs impactgen-generated
# impact routines in float and prints their results over semihosting. A standalone project: it
# finds impactgen as an installed package, as any outside user would.
#
#   cmake -S examples/cortex_m4 -B build-m4 -DCMAKE_TOOLCHAIN_FILE=examples/cortex_m4/arm-none-eabi.cmake \
#         -Dimpactgen_DIR=<host prefix>/lib/cmake/impactgen
#   cmake --build build-m4 -j2
#   qemu-system-arm -M mps2-an386 -nographic -semihosting -kernel build-m4/app.elf
#
# The generator runs on the host while the build cross-compiles: impactgen_DIR is the host
# installation's package folder (IMPACTGEN_EXECUTABLE may name another impactgen binary).
cmake_minimum_required(VERSION 3.25)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE MinSizeRel CACHE STRING "Build type" FORCE)
endif()
project(impactgen_cortex_m4 LANGUAGES CXX)

find_package(impactgen REQUIRED)

set(IMPACTGEN_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../models"
    CACHE PATH "The models/ folder of the impactgen source tree")

# One model per kind of generated routine: qr with several bilateral rows, cofactor, an impact
# set (the two-phase law), a velocity constraint, a moving contact; and format v2 (generalized
# coordinates, a mass matrix M(q)): a one-contact routine and a legged robot's impact set.
impactgen_generate(cortex_m4_models
  MODELS
    "${IMPACTGEN_MODELS_DIR}/double_pendulum_wall.toml"
    "${IMPACTGEN_MODELS_DIR}/pendulum_slanted_wall.toml"
    "${IMPACTGEN_MODELS_DIR}/newtons_cradle.toml"
    "${IMPACTGEN_MODELS_DIR}/skate_wall.toml"
    "${IMPACTGEN_MODELS_DIR}/paddle_ball.toml"
    "${IMPACTGEN_MODELS_DIR}/compass_gait_angles.toml"
    "${IMPACTGEN_MODELS_DIR}/rabbit_biped.toml"
  OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/generated")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# -ffp-contract=off: no fused multiply-adds (the FPv4 has VFMA), so that every float operation
# rounds as on an x86-64 float build and the host can compare the results bit for bit.
add_compile_options(-Wall -Wextra -Wdouble-promotion -Werror -fno-exceptions -fno-rtti
                    -ffp-contract=off -ffunction-sections -fdata-sections)

# All impact code in one object, checked below.
add_library(impacts OBJECT impacts.cpp)
target_link_libraries(impacts PRIVATE cortex_m4_models)

add_executable(app main.cpp startup.cpp)
target_link_libraries(app PRIVATE impacts impactgen::runtime_headers)
set_target_properties(app PROPERTIES SUFFIX ".elf"
                                     LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld")
# rdimon: newlib's semihosting I/O; -nostartfiles: startup.cpp is the reset handler.
target_link_options(app PRIVATE "-T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld"
                    --specs=rdimon.specs -nostartfiles -Wl,--gc-sections
                    "-Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/app.map")

# The impact object must reference no heap (malloc, operator new/delete), no exception support
# (__cxa_*, _Unwind_*) and no double-precision soft float (__aeabi_d*): the build fails if it
# does, before app.elf is linked.
add_custom_command(
  OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/impact_symbols.ok"
  COMMAND "${CMAKE_COMMAND}" "-DNM=${CMAKE_NM}" "-DOBJECTS=$<TARGET_OBJECTS:impacts>"
          "-DSTAMP=${CMAKE_CURRENT_BINARY_DIR}/impact_symbols.ok"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/check_impact_symbols.cmake"
  DEPENDS $<TARGET_OBJECTS:impacts> "${CMAKE_CURRENT_SOURCE_DIR}/check_impact_symbols.cmake"
  COMMENT "Checking the impact object's undefined symbols"
  VERBATIM)
add_custom_target(check_impact_symbols ALL DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/impact_symbols.ok")
add_dependencies(check_impact_symbols impacts)
add_dependencies(app check_impact_symbols)
