# SPDX-License-Identifier: Apache-2.0
# 3.21: PROJECT_IS_TOP_LEVEL. The presets (CMakePresets.json) need 3.25, Debian 12's CMake.
cmake_minimum_required(VERSION 3.21)
project(auv_ntsm_adrdc VERSION 0.1.0 LANGUAGES C CXX)

# The firmware core (core/, hal/, firmware/) is C++17 without heap, exceptions or RTTI; its
# targets carry cxx_std_17 as a usage requirement. sim_host/ and tests/ are ordinary host C++.
# Taken with add_subdirectory(), the project builds its libraries only (docs/architecture.md,
# "Using the core in another project"); the host programs and the tests are for this repository.
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

option(AUV_BUILD_SIM "Build the host programs (auv-sim, auv-bench, auv-plant, auv-ctl, auv-replay)"
       ${PROJECT_IS_TOP_LEVEL})
option(AUV_BUILD_TESTS "Build the CppUTest suites and scripted checks and register them with CTest"
       ${PROJECT_IS_TOP_LEVEL})
option(AUV_INSTALL "Generate the install rules (libraries, headers, CMake package, pkg-config file)"
       ${PROJECT_IS_TOP_LEVEL})
option(AUV_WARNINGS_AS_ERRORS "Build the firmware libraries with -Werror" ${PROJECT_IS_TOP_LEVEL})
if(AUV_BUILD_TESTS AND NOT AUV_BUILD_SIM AND NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "AUV_BUILD_TESTS needs AUV_BUILD_SIM (the tests run the simulator)")
endif()
# The former name of AUV_BUILD_SIM, still read by the sim_host and test folders.
set(AUV_BUILD_HOST ${AUV_BUILD_SIM})

include(GNUInstallDirs)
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

if(AUV_BUILD_SIM AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(sim_host)
  if(AUV_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
endif()

if(AUV_INSTALL)
  include(AuvInstall)
endif()
