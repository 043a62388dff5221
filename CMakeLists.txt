# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.21)
project(auv_ntsm_adrdc VERSION 0.1.0 LANGUAGES C CXX)

# The firmware core (core/, hal/, firmware/) is C++17 without heap, exceptions or RTTI.
# sim_host/ and tests/ are ordinary host C++ and may use the standard library freely.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(AUV_BUILD_HOST "Build host programs (sim_host, tests, benchmarks)" ON)
option(AUV_BUILD_TESTS "Build the CppUTest suites and register them with CTest" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/toolchain)
include(warnings)
include(deps)

add_subdirectory(core)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/hal/CMakeLists.txt)
  add_subdirectory(hal)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/firmware/CMakeLists.txt)
  add_subdirectory(firmware)
endif()

if(AUV_BUILD_HOST AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(sim_host)
  if(AUV_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
endif()
