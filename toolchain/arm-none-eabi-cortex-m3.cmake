# SPDX-License-Identifier: Apache-2.0
# Cortex-M3, no FPU, soft-float ABI: the fixed-point build of the firmware
# (QEMU board mps2-an385). Usage: cmake --preset m3
set(CMAKE_SYSTEM_PROCESSOR cortex-m3)
set(AUV_ARM_CPU_FLAGS "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
