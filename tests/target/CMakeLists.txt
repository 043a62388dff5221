# Target checks: the portable float math, and (with the cross toolchain and QEMU) the self-test
# and benchmark images of the m4f / m3 presets run under QEMU against a host reference.
auv_add_cpputest(NAME test_portable_math SOURCES test_portable_math.cpp LIBS auv_core
  LABELS target_math)

# Host reference of the self-test images: the same selftest_main.cpp, built by the host
# compiler with the contraction and vectorisation choices of the target (no FMA, Eigen's scalar
# reduction order), printing to stdout.
set(_auv_selftest_src ${PROJECT_SOURCE_DIR}/firmware/selftest/selftest_main.cpp)
foreach(_v float fixed)
  set(_t auv-selftest-host-${_v})
  add_executable(${_t} ${_auv_selftest_src} host_board.cpp)
  target_link_libraries(${_t} PRIVATE auv_selftest_data auv_app auv_hal_memory auv_core)
  target_compile_options(${_t} PRIVATE -ffp-contract=off)
  target_compile_definitions(${_t} PRIVATE EIGEN_DONT_VECTORIZE)
  auv_firmware_flags(${_t})
  if(_v STREQUAL "fixed")
    target_compile_definitions(${_t} PRIVATE AUV_SELFTEST_FIXED)
  endif()
endforeach()
