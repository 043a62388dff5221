# SPDX-License-Identifier: Apache-2.0
# auv_hal_posix: IMonotonicClock on CLOCK_MONOTONIC. Host (Linux/POSIX) only.
if(CMAKE_CROSSCOMPILING)
  return()
endif()
add_library(auv_hal_posix STATIC src/posix_clock.cpp)
target_include_directories(auv_hal_posix PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(auv_hal_posix PUBLIC auv_hal)
auv_firmware_flags(auv_hal_posix)
