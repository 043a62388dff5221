# SPDX-License-Identifier: Apache-2.0
# Target checks: the portable float math, and (with the cross toolchain and QEMU) the self-test
# and benchmark images of the m4f / m3 presets run under QEMU against a host reference.
# Labels say where a test runs: test_portable_math runs on the host, so it is not `target`
# (which -LE "hil|target" leaves out) but in the fast set.
auv_add_cpputest(NAME test_portable_math SOURCES test_portable_math.cpp LIBS auv_core
  LABELS core)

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

# QEMU tests, label `target`: fixtures build the m4f and m3 presets into build/m4f and build/m3
# (cmake --preset P; cmake --build --preset P), then the images run under QEMU. Without
# qemu-system-arm or arm-none-eabi-g++ one test reports the skip (exit 77).
find_program(AUV_QEMU_ARM qemu-system-arm)
find_program(AUV_ARM_GXX arm-none-eabi-g++)
if(NOT AUV_QEMU_ARM OR NOT AUV_ARM_GXX)
  add_test(NAME target.qemu_images
    COMMAND sh -c "echo 'skipped: qemu-system-arm or arm-none-eabi-g++ not installed (tools/setup.sh --all)'; exit 77")
  set_tests_properties(target.qemu_images PROPERTIES SKIP_RETURN_CODE 77 LABELS target)
  return()
endif()

set(_chk ${CMAKE_CURRENT_SOURCE_DIR}/run_target_check.sh)
set(_work ${CMAKE_CURRENT_BINARY_DIR})
foreach(_p m4f m3)
  add_test(NAME target.build_${_p}
    COMMAND ${CMAKE_COMMAND} -DPRESET=${_p} -DSRC=${PROJECT_SOURCE_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/build_preset.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(target.build_${_p} PROPERTIES
    FIXTURES_SETUP target_${_p} LABELS target TIMEOUT 900)
endforeach()

set(_m4f ${PROJECT_SOURCE_DIR}/build/m4f/firmware)
set(_m3 ${PROJECT_SOURCE_DIR}/build/m3/firmware)
add_test(NAME target.selftest_m4f_float_matches_host
  COMMAND ${_chk} selftest an386 ${_m4f}/selftest/auv-selftest.elf
          $<TARGET_FILE:auv-selftest-host-float> ${_work}/selftest_m4f --float)
add_test(NAME target.selftest_m3_fixed_matches_host
  COMMAND ${_chk} selftest an385 ${_m3}/selftest/auv-selftest.elf
          $<TARGET_FILE:auv-selftest-host-fixed> ${_work}/selftest_m3)
add_test(NAME target.bench_m4f_float
  COMMAND ${_chk} bench an386 ${_m4f}/bench/auv-bench.elf ${_work}/bench_m4f m4f)
add_test(NAME target.bench_m4f_float_libm
  COMMAND ${_chk} bench an386 ${_m4f}/bench/auv-bench-libm.elf ${_work}/bench_m4f_libm)
add_test(NAME target.bench_m3_fixed
  COMMAND ${_chk} bench an385 ${_m3}/bench/auv-bench.elf ${_work}/bench_m3 m3)
set_tests_properties(target.selftest_m4f_float_matches_host target.bench_m4f_float
  target.bench_m4f_float_libm PROPERTIES FIXTURES_REQUIRED target_m4f)
set_tests_properties(target.selftest_m3_fixed_matches_host target.bench_m3_fixed PROPERTIES
  FIXTURES_REQUIRED target_m3)
set_tests_properties(target.selftest_m4f_float_matches_host target.selftest_m3_fixed_matches_host
  PROPERTIES LABELS target FAIL_REGULAR_EXPRESSION "FAIL:|FAULT" TIMEOUT 300)
set_tests_properties(target.bench_m4f_float target.bench_m4f_float_libm target.bench_m3_fixed
  PROPERTIES LABELS target FAIL_REGULAR_EXPRESSION "FAIL:|FAULT" TIMEOUT 300)

# The board port's own checks (exit code through semihosting, HardFault report, the links that
# must fail on malloc and operator new, the image check that must fail on double arithmetic,
# deterministic instruction counts), run in each cross build's tree.
foreach(_p m4f m3)
  add_test(NAME target.board_checks_${_p}
    COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${PROJECT_SOURCE_DIR}/build/${_p}/firmware/board/mps2/checks
            --output-on-failure --no-tests=error)
  set_tests_properties(target.board_checks_${_p} PROPERTIES
    FIXTURES_REQUIRED target_${_p} LABELS target TIMEOUT 600)
endforeach()

# The Cortex-R5F port (firmware/board/zynqmp-r5, docs/fil.md): the r5f preset built, then its
# board checks under qemu-system-aarch64 (the UART console, the exit code, the CANPS driver on
# the two emulated controllers). The firmware image in the loop over vcan is label `fil`.
find_program(AUV_QEMU_AARCH64 qemu-system-aarch64)
if(AUV_QEMU_AARCH64)
  add_test(NAME target.build_r5f
    COMMAND ${CMAKE_COMMAND} -DPRESET=r5f -DSRC=${PROJECT_SOURCE_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/build_preset.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(target.build_r5f PROPERTIES FIXTURES_SETUP target_r5f LABELS target TIMEOUT 900)
  add_test(NAME target.board_checks_r5f
    COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${PROJECT_SOURCE_DIR}/build/r5f/firmware/board/zynqmp-r5/checks
            --output-on-failure --no-tests=error)
  set_tests_properties(target.board_checks_r5f PROPERTIES
    FIXTURES_REQUIRED target_r5f LABELS target TIMEOUT 600)
endif()
