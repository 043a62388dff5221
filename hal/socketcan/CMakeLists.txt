# SPDX-License-Identifier: Apache-2.0
# auv_hal_socketcan: ICanBus on Linux SocketCAN, and the auv-can-selftest program. Host only.
if(CMAKE_CROSSCOMPILING OR NOT CMAKE_SYSTEM_NAME STREQUAL "Linux")
  return()
endif()
add_library(auv_hal_socketcan STATIC src/socketcan.cpp)
add_library(auv::hal_socketcan ALIAS auv_hal_socketcan)
set_target_properties(auv_hal_socketcan PROPERTIES EXPORT_NAME hal_socketcan)
target_include_directories(auv_hal_socketcan PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:include>)
target_link_libraries(auv_hal_socketcan PUBLIC auv_hal auv_hal_posix)
auv_firmware_flags(auv_hal_socketcan)

if(NOT AUV_BUILD_TESTS)
  return()
endif()
# auv-can-selftest --can IFACE: exercises the port against a second raw socket on a real (v)can
# interface. Exit 0 pass, 1 fail, 2 bad arguments, 77 interface missing or CAN unsupported.
add_executable(auv-can-selftest src/selftest_main.cpp)
target_link_libraries(auv-can-selftest PRIVATE auv_hal_socketcan auv_core)
auv_host_flags(auv-can-selftest)
