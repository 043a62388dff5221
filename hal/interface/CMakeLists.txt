# SPDX-License-Identifier: Apache-2.0
# auv_hal: the HAL interface headers (hal/include, shared by every port and by firmware/).
# Ports are separate static libraries (auv_hal_memory, auv_hal_socketcan, auv_hal_posix) chosen
# at link time.
add_library(auv_hal INTERFACE)
target_include_directories(auv_hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(auv_hal INTERFACE auv_core)
