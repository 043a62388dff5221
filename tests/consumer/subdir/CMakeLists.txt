# SPDX-License-Identifier: Apache-2.0
# A consumer that takes the source tree with add_subdirectory(): it gets the libraries, the
# auv:: aliases and the opt-in default hook, and none of the repository's programs or tests.
cmake_minimum_required(VERSION 3.21)
project(auv_consumer_subdir LANGUAGES CXX)

if(NOT AUV_SOURCE_DIR)
  message(FATAL_ERROR "pass -DAUV_SOURCE_DIR=<the auv source tree>")
endif()
add_subdirectory(${AUV_SOURCE_DIR} auv)
foreach(_t auv-sim auv-bench auv_sim test_app auv_test_main auv-can-selftest auv_selftest_data)
  if(TARGET ${_t})
    message(FATAL_ERROR "add_subdirectory(auv) also defined ${_t}: only the libraries are wanted")
  endif()
endforeach()

add_executable(consumer ../consumer_main.cpp)
target_link_libraries(consumer PRIVATE auv::app auv::hal_memory auv::assert_abort)
