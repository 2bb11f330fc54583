# The embedded_cortex_m4 test. Run with cmake -P and:
#   SOURCE_DIR    impactgen's source tree;  BUILD_DIR  its build tree (installed from)
#   WORK_DIR      scratch directory (emptied first)
#   COMPARE       the embedded_compare program;  HOST_HEADERS  the headers it was built with
#   LAUNCHER      optional compiler launcher (ccache)
# Installs the build tree into WORK_DIR/prefix, configures examples/cortex_m4 with its toolchain
# file and -Dimpactgen_DIR=<prefix>/lib/cmake/impactgen, builds it (which checks the impact
# object's symbols), runs app.elf under QEMU and compares its output on the host. Prints
# "SKIPPED: ..." (ctest: skipped) when the cross toolchain, newlib or QEMU is missing.
set(install_hint "install them with scripts/install_dependencies.sh --embedded")
find_program(ARM_GXX arm-none-eabi-g++)
find_program(QEMU qemu-system-arm)
if(NOT ARM_GXX OR NOT QEMU)
  message("SKIPPED: the Cortex-M4 test needs arm-none-eabi-g++ and qemu-system-arm; "
          "${install_hint}")
  return()
endif()
# newlib (librdimon for semihosting) and its C++ library come in separate packages
foreach(library IN ITEMS librdimon.a libstdc++.a)
  execute_process(COMMAND "${ARM_GXX}" -mcpu=cortex-m4 -mthumb -mfloat-abi=hard
                          -mfpu=fpv4-sp-d16 -print-file-name=${library}
                  OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT IS_ABSOLUTE "${path}")
    message("SKIPPED: arm-none-eabi-g++ has no ${library} (newlib, libstdc++-arm-none-eabi-newlib); "
            "${install_hint}")
    return()
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
set(firmware "${WORK_DIR}/firmware")

# 1. the package, as an outside user gets it
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}"
                OUTPUT_QUIET COMMAND_ERROR_IS_FATAL ANY)
file(GLOB_RECURSE config "${prefix}/lib*/cmake/impactgen/impactgenConfig.cmake")
if(NOT config)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} installed no impactgenConfig.cmake")
endif()
get_filename_component(package_dir "${config}" DIRECTORY)

# 2. the firmware, cross-compiled with the host generator
set(example "${SOURCE_DIR}/examples/cortex_m4")
set(configure_args -S "${example}" -B "${firmware}"
                   "-DCMAKE_TOOLCHAIN_FILE=${example}/arm-none-eabi.cmake"
                   "-Dimpactgen_DIR=${package_dir}" "-DIMPACTGEN_MODELS_DIR=${SOURCE_DIR}/models"
                   -DCMAKE_BUILD_TYPE=MinSizeRel)
if(LAUNCHER)
  list(APPEND configure_args "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" ${configure_args} OUTPUT_QUIET COMMAND_ERROR_IS_FATAL ANY)
# (the build output is shown: it names what the impact object references)
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${firmware}" -j2 OUTPUT_VARIABLE build_output
                ECHO_OUTPUT_VARIABLE COMMAND_ERROR_IS_FATAL ANY)
if(NOT EXISTS "${firmware}/impact_symbols.ok" OR NOT EXISTS "${firmware}/app.elf")
  message(FATAL_ERROR "the firmware build did not check the impact object or link app.elf:\n"
                      "${build_output}")
endif()
message(STATUS "the impact object references no heap, exception or double-precision symbol")

# the firmware and the host comparison must have compiled the same generated code
file(GLOB headers RELATIVE "${firmware}/generated" "${firmware}/generated/*.hpp")
foreach(header IN LISTS headers)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${firmware}/generated/${header}"
                          "${HOST_HEADERS}/${header}" RESULT_VARIABLE differ)
  if(NOT differ EQUAL 0)
    message(FATAL_ERROR "the installed generator wrote another ${header} than the build tree's "
                        "(${HOST_HEADERS}): rebuild, then rerun")
  endif()
endforeach()

# 3. the firmware under QEMU; it exits through semihosting with main's status
set(log "${WORK_DIR}/firmware.log")
execute_process(COMMAND "${QEMU}" -M mps2-an386 -nographic -semihosting -kernel "${firmware}/app.elf"
                TIMEOUT 60 INPUT_FILE /dev/null OUTPUT_FILE "${log}" ERROR_VARIABLE qemu_err
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(READ "${log}" text)
  message(FATAL_ERROR "qemu-system-arm: ${rc} (128: a fault)\n${text}\n${qemu_err}")
endif()

# 4. the comparison; routines whose model calls sinf, cosf, ... are compared within the bound
# (newlib's and glibc's may differ in the last bit), every other one bit for bit
set(compare_args "")
file(STRINGS "${log}" names REGEX "^result ")
list(TRANSFORM names REPLACE "^result ([^ ]+) .*" "\\1")
list(REMOVE_DUPLICATES names)
foreach(name IN LISTS names)
  string(REGEX REPLACE "\\..*" "" model "${name}")
  file(STRINGS "${firmware}/generated/${model}.hpp" code REGEX "^[^/]")
  if(code MATCHES "[^a-z_.](a?sinh?|a?cosh?|a?tanh?|atan2|exp|log|pow)\\(")
    list(APPEND compare_args --inexact "${name}")
  endif()
endforeach()
execute_process(COMMAND "${COMPARE}" "${log}" ${compare_args} RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the firmware's results disagree with the host's (log: ${log})")
endif()
