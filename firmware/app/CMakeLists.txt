# SPDX-License-Identifier: Apache-2.0
# The control application (firmware wiring): the same ControlTask on the MCU, in auv-ctl and in
# auv-sim.
add_library(auv_app STATIC src/instantiate.cpp)
target_include_directories(auv_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(auv_app PUBLIC auv_core auv_hal)
auv_firmware_flags(auv_app)
