# SPDX-License-Identifier: Apache-2.0
# auv-param: the host tool of the parameter protocol (docs/parameters.md), over SocketCAN or over
# the in-memory bus with the firmware's control task and parameter server in-process.
if(CMAKE_CROSSCOMPILING OR NOT AUV_BUILD_HOST)
  return()
endif()
add_executable(auv-param param_main.cpp)
target_link_libraries(auv-param PRIVATE auv_host auv_sim auv_app auv_hal_memory auv_assert_abort)
if(TARGET auv_hal_socketcan)
  target_link_libraries(auv-param PRIVATE auv_hal_socketcan auv_hal_posix)
  target_compile_definitions(auv-param PRIVATE AUV_PARAM_SOCKETCAN=1)
endif()
auv_host_flags(auv-param)
