# SPDX-License-Identifier: Apache-2.0
# Every suite is a CppUTest executable registered with CTest through auv_add_cpputest().
# Each area keeps its suites in its own subfolder with its own CMakeLists.txt.

# The firmware's own Eigen settings (fixed-size only, no I/O) for every test; test_main.cpp
# refuses to build without them.
add_compile_definitions(${AUV_FIRMWARE_EIGEN_DEFINITIONS})
add_library(auv_test_main STATIC support/test_main.cpp)
target_link_libraries(auv_test_main PUBLIC PkgConfig::CPPUTEST auv_core)
target_include_directories(auv_test_main PUBLIC support)
auv_host_flags(auv_test_main)

# auv_add_cpputest(NAME <name> SOURCES <files...> [LIBS <targets...>] [LABELS <labels...>])
function(auv_add_cpputest)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE auv_test_main ${T_LIBS})
  auv_host_flags(${T_NAME})
  # -v lists each test; -c colours off for logs. CppUTest exits non-zero on any failure.
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} -v)
  set_tests_properties(${T_NAME} PROPERTIES LABELS "unit;${T_LABELS}")
endfunction()

file(GLOB _auv_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_d ${_auv_test_dirs})
  if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt)
    add_subdirectory(${_d})
  endif()
endforeach()
