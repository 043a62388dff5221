# SPDX-License-Identifier: Apache-2.0
# Shared part of the bare-metal arm-none-eabi toolchain files. Included by
# arm-none-eabi-cortex-m4f.cmake and arm-none-eabi-cortex-m3.cmake after they set
# AUV_ARM_CPU_FLAGS (the -mcpu/-mfpu/-mfloat-abi triple) and CMAKE_SYSTEM_PROCESSOR.
#
# Only compilers, the system description and *_FLAGS_INIT are set here, so that flags given on
# the command line or in a preset (CMAKE_CXX_FLAGS=...) are appended, never overwritten.
# The link-time policy of a firmware image (linker script, startup, no heap) lives in
# toolchain/FirmwareImage.cmake (firmware_target_image), not here.
set(CMAKE_SYSTEM_NAME Generic)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)

# Without an OS the compiler checks cannot link an executable; archive them instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# -ffp-contract=off: no fused multiply-add behind our back, so that target and host round the
# same way. -fstack-usage: one .su file per object for the stack report.
# -fno-threadsafe-statics: single core, no RTOS; libsupc++'s __cxa_guard_* would drag in
# std::terminate and the exception runtime (and with it malloc).
set(_auv_arm_common
  "${AUV_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections -ffp-contract=off -fstack-usage -DAUV_TARGET=1")
set(CMAKE_C_FLAGS_INIT "${_auv_arm_common}")
set(CMAKE_CXX_FLAGS_INIT "${_auv_arm_common} -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${AUV_ARM_CPU_FLAGS}")
# -O3 instead of RelWithDebInfo's -O2: the control step is 12 % shorter on the M4F (inlining and
# unrolling of the five channels; docs/timing.md); with -ffp-contract=off and no fast-math the
# float results are the same bits, so the self-tests stay bit-identical with the host's.
# (A cache entry: CMake would append its own -O2 to an _INIT value.)
set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O3 -g -DNDEBUG" CACHE STRING "C flags of RelWithDebInfo firmware builds")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O3 -g -DNDEBUG" CACHE STRING "C++ flags of RelWithDebInfo firmware builds")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${AUV_ARM_CPU_FLAGS} -Wl,--gc-sections")
# Link-time optimisation of every firmware target (CMake's -flto=auto -fno-fat-lto-objects, with
# arm-none-eabi-gcc-ar for the archives): the step's calls into the core's own translation
# units (the ThrCmd encoder, the E2E protection and check, the sample assembler) inline into the
# task. The control step is 4 % shorter on the M4F and 2 % on the M3 (docs/timing.md); the
# float results are the same bits. OFF builds each object as before, e.g. to step through one
# in a debugger.
option(AUV_FIRMWARE_LTO "Link-time optimisation of the firmware images" ON)
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ${AUV_FIRMWARE_LTO})
unset(_auv_arm_common)
