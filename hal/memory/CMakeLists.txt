# SPDX-License-Identifier: Apache-2.0
# auv_hal_memory: the in-memory CAN bus and the manual (virtual) clock. No OS dependency: builds
# for every target; used by the unit tests and by in-process simulation.
add_library(auv_hal_memory STATIC src/memory_can.cpp)
target_include_directories(auv_hal_memory PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(auv_hal_memory PUBLIC auv_hal)
auv_firmware_flags(auv_hal_memory)
