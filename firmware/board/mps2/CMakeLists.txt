# SPDX-License-Identifier: Apache-2.0
# The MPS2 board port (QEMU mps2-an386 = Cortex-M4F, mps2-an385 = Cortex-M3): startup, linker
# scripts, the auv/hal implementation, the auv-hello demo image and the board checks.
# Only in a cross build for one of these boards (presets m4f, m3); a host build skips it.
if(NOT CMAKE_CROSSCOMPILING)
  return()
endif()
set(AUV_BOARD "" CACHE STRING "Target board of a cross build: mps2-an386 (M4F) or mps2-an385 (M3)")
if(NOT AUV_BOARD MATCHES "^mps2-")
  return()
endif()
include(FirmwareImage)

# An OBJECT library: the vector table and the reset handler are referenced by nobody, so they
# must not sit in an archive the linker may skip. --gc-sections drops what an image does not use.
add_library(auv_board_mps2 OBJECT
  startup.c board_mps2.cpp console_format.cpp runtime.cpp)
# auv_hal: the interface headers (hal/include) and, through it, auv_core's config.hpp.
target_link_libraries(auv_board_mps2 PUBLIC auv_hal)
target_include_directories(auv_board_mps2 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(auv_board_mps2 PRIVATE AUV_MPS2_BOARD_NAME="${AUV_BOARD}")
auv_firmware_flags(auv_board_mps2)

add_subdirectory(hello)
add_subdirectory(checks)
