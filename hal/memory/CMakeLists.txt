# SPDX-License-Identifier: Apache-2.0
# auv_hal_memory: the in-memory CAN bus and the manual (virtual) clock. No OS dependency: builds
# for every target; used by the unit tests and by in-process simulation.
add_library(auv_hal_memory STATIC src/memory_can.cpp)
add_library(auv::hal_memory ALIAS auv_hal_memory)
set_target_properties(auv_hal_memory PROPERTIES EXPORT_NAME hal_memory)
target_include_directories(auv_hal_memory PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:include>)
target_link_libraries(auv_hal_memory PUBLIC auv_hal)
auv_firmware_flags(auv_hal_memory)
