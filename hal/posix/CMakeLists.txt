# SPDX-License-Identifier: Apache-2.0
# auv_hal_posix: IMonotonicClock on CLOCK_MONOTONIC. Host (Linux/POSIX) only.
if(CMAKE_CROSSCOMPILING)
  return()
endif()
add_library(auv_hal_posix STATIC src/posix_clock.cpp)
add_library(auv::hal_posix ALIAS auv_hal_posix)
set_target_properties(auv_hal_posix PROPERTIES EXPORT_NAME hal_posix)
target_include_directories(auv_hal_posix PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:include>)
target_link_libraries(auv_hal_posix PUBLIC auv_hal)
auv_firmware_flags(auv_hal_posix)

# auv_assert_abort (auv::assert_abort): the default contract-violation hook for hosted programs,
# opt-in: auvAssertFailed() prints "file:line: contract violated: expr" to stderr and aborts.
# An OBJECT library, so that linking it always provides the hook, whatever the order of the
# static libraries on the link line; a program that defines its own hook does not link it.
add_library(auv_assert_abort OBJECT src/assert_abort.cpp)
add_library(auv::assert_abort ALIAS auv_assert_abort)
set_target_properties(auv_assert_abort PROPERTIES EXPORT_NAME assert_abort)
target_link_libraries(auv_assert_abort PUBLIC auv_core)
auv_host_flags(auv_assert_abort)
