# SPDX-License-Identifier: Apache-2.0
# The self-test image of each target (m4f: float, m3: Q16.16 fixed point): the recorded disturbed
# case through the whole control path, printing per-step commands and digests. The host
# reference program built from the same sources is in tests/target.
# On the host only the tests use it (tests/target).
if(NOT CMAKE_CROSSCOMPILING AND NOT AUV_BUILD_TESTS)
  return()
endif()
add_library(auv_selftest_data STATIC recorded.cpp)
target_include_directories(auv_selftest_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(auv_selftest_data PUBLIC auv_core)
auv_firmware_flags(auv_selftest_data)

if(CMAKE_CROSSCOMPILING AND AUV_BOARD MATCHES "^mps2-")
  include(FirmwareImage)
  set(_libs auv_selftest_data auv_app auv_hal_memory auv_core)
  firmware_target_image(auv-selftest SOURCES selftest_main.cpp LIBS ${_libs})
  if(AUV_BOARD STREQUAL "mps2-an385")
    target_compile_definitions(auv-selftest PRIVATE AUV_SELFTEST_FIXED)
  endif()
endif()
