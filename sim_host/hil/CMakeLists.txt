# SPDX-License-Identifier: Apache-2.0
# Host programs around the firmware's control task (Linux only, never in an MCU image; here in
# sim_host/ because they use the standard library's heap, which firmware/ does not):
#   auv-ctl     the controller on a SocketCAN interface (auv_app + auv_hal_socketcan + auv_hal_posix)
#   auv-replay  a candump log replayed into the controller offline, over the in-memory bus
# Both read the controller side of a scenario with the host simulator's parser (auv_sim): that is
# host-only wiring; the MCU images get their configuration at build time.
# auv_host_candump: the candump -L log format, shared with auv-sim --log and auv-plant.
if(CMAKE_CROSSCOMPILING OR NOT AUV_BUILD_HOST)
  return()
endif()

add_library(auv_host_candump STATIC src/candump.cpp)
target_include_directories(auv_host_candump PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(auv_host_candump PUBLIC auv_core)
auv_host_flags(auv_host_candump)

# Header-only: lockstep time and the shared scenario options.
add_library(auv_host INTERFACE)
target_include_directories(auv_host INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(auv_host INTERFACE auv_app auv_host_candump)

add_executable(auv-replay src/replay_main.cpp)
target_link_libraries(auv-replay PRIVATE auv_host auv_sim auv_hal_memory auv_assert_abort)
auv_host_flags(auv-replay)

if(TARGET auv_hal_socketcan)
  add_executable(auv-ctl src/ctl_main.cpp)
  target_link_libraries(auv-ctl PRIVATE auv_host auv_app auv_hal_socketcan auv_hal_posix auv_sim
                                        auv_assert_abort)
  auv_host_flags(auv-ctl)
endif()
