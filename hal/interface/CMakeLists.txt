# SPDX-License-Identifier: Apache-2.0
# auv_hal: the HAL interface headers (hal/include, shared by every port and by firmware/).
# Ports are separate static libraries (auv_hal_memory, auv_hal_socketcan, auv_hal_posix) chosen
# at link time.
add_library(auv_hal INTERFACE)
add_library(auv::hal ALIAS auv_hal)
set_target_properties(auv_hal PROPERTIES EXPORT_NAME hal)
target_include_directories(auv_hal INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../include>
                                             $<INSTALL_INTERFACE:include>)
target_link_libraries(auv_hal INTERFACE auv_core)
