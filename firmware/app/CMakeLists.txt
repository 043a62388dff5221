# SPDX-License-Identifier: Apache-2.0
# The control application (firmware wiring): the same ControlTask on the MCU, in auv-ctl and in
# auv-sim.
add_library(auv_app STATIC src/instantiate.cpp src/param_instantiate.cpp)
add_library(auv::app ALIAS auv_app)
set_target_properties(auv_app PROPERTIES EXPORT_NAME app)
target_include_directories(auv_app PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                          $<INSTALL_INTERFACE:include>)
target_link_libraries(auv_app PUBLIC auv_core auv_hal)
auv_firmware_flags(auv_app)
