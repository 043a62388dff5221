# SPDX-License-Identifier: Apache-2.0
# Suites of the fixed-point scalar (core/include/auv/core/fixed*.hpp): arithmetic and saturation,
# Math<Fixed<F>> against <cmath>, fixed-size Eigen, and Debian's libfixmath as a second oracle.
set(_auv_fixed_sources
  test_fixed_arith.cpp
  test_fixed_math.cpp
  test_fixed_eigen.cpp)

# libfixmath-dev ships a static library named liblibfixmath.a and its headers in libfixmath/.
find_library(AUV_LIBFIXMATH NAMES libfixmath fixmath)
find_path(AUV_LIBFIXMATH_INCLUDE_DIR NAMES fix16.h PATH_SUFFIXES libfixmath)
set(_auv_fixed_libs auv_core)
if(AUV_LIBFIXMATH AND AUV_LIBFIXMATH_INCLUDE_DIR)
  list(APPEND _auv_fixed_sources test_fixed_libfixmath.cpp)
else()
  message(STATUS "libfixmath not found: test_fixed runs without the libfixmath oracle")
endif()

auv_add_cpputest(
  NAME test_fixed
  SOURCES ${_auv_fixed_sources}
  LIBS ${_auv_fixed_libs}
  LABELS fixed)
if(AUV_LIBFIXMATH AND AUV_LIBFIXMATH_INCLUDE_DIR)
  target_link_libraries(test_fixed PRIVATE ${AUV_LIBFIXMATH})
  target_include_directories(test_fixed SYSTEM PRIVATE ${AUV_LIBFIXMATH_INCLUDE_DIR})
endif()

# The fixed-point run-time code must not need soft-float on the FPU-less Cortex-M3: compile
# target_probe.cpp with the cross compiler and fail on any __aeabi_d*/__aeabi_f* reference.
find_program(AUV_ARM_CXX arm-none-eabi-g++)
find_program(AUV_ARM_NM arm-none-eabi-nm)
if(AUV_ARM_CXX AND AUV_ARM_NM)
  add_test(NAME fixed_target_no_soft_float
    COMMAND ${CMAKE_COMMAND}
      -DCXX=${AUV_ARM_CXX} -DNM=${AUV_ARM_NM}
      -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/target_probe.cpp
      -DINC=${PROJECT_SOURCE_DIR}/core/include -DEIGEN_INC=${AUV_EIGEN3_INCLUDE_DIR}
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/target_probe.o
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_target_probe.cmake)
  # Runs on the host (a cross compile and nm, no QEMU): labelled `cross`, not `target`, so that
  # -LE "hil|target" keeps it.
  set_tests_properties(fixed_target_no_soft_float PROPERTIES LABELS "unit;fixed;cross")
endif()
