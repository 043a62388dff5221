# SPDX-License-Identifier: Apache-2.0
# auv-sweep: Monte Carlo robustness campaigns of the closed loop (docs/sweep.md).
find_package(Threads REQUIRED)
add_library(auv_sweep STATIC campaign.cpp draw.cpp record.cpp summary.cpp)
target_include_directories(auv_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auv_sweep PUBLIC auv_sim)
auv_host_flags(auv_sweep)

add_executable(auv-sweep main.cpp)
target_link_libraries(auv-sweep PRIVATE auv_sweep auv_assert_abort Threads::Threads)
auv_host_flags(auv-sweep)
