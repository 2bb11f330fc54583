# Toolchain file for a bare-metal Cortex-M4F (arm-none-eabi GCC, newlib): single-precision FPU,
# hard-float calling convention, as on the QEMU board mps2-an386.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)

# The compiler checks cannot link a program without a linker script: build a library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(cortex_m4_flags "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(CMAKE_C_FLAGS_INIT "${cortex_m4_flags}")
set(CMAKE_CXX_FLAGS_INIT "${cortex_m4_flags}")
set(CMAKE_ASM_FLAGS_INIT "${cortex_m4_flags}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${cortex_m4_flags}")

# Programs (the host generator among them) come from the host; libraries and headers would
# come from a target sysroot if one were set. Packages are searched on the host too, so that
# find_package(impactgen) finds the host installation (impactgen_DIR points at it anyway).
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
