# SPDX-License-Identifier: Apache-2.0
# Cortex-M4F, single-precision FPU, hard-float ABI: the float build of the firmware
# (QEMU board mps2-an386). Usage: cmake --preset m4f
set(CMAKE_SYSTEM_PROCESSOR cortex-m4)
set(AUV_ARM_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
