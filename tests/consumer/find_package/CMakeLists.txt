# SPDX-License-Identifier: Apache-2.0
# A consumer of an installed auv package: find_package(auv CONFIG), and the same program once
# more through the pkg-config file.
cmake_minimum_required(VERSION 3.21)
project(auv_consumer_find_package LANGUAGES CXX)

find_package(auv 0.1 CONFIG REQUIRED)
foreach(_t auv::core auv::hal auv::app auv::hal_memory)
  if(NOT TARGET ${_t})
    message(FATAL_ERROR "the auv package has no target ${_t}")
  endif()
endforeach()

add_executable(consumer ../consumer_main.cpp own_hook.cpp)
target_link_libraries(consumer PRIVATE auv::app auv::hal_memory)

find_package(PkgConfig REQUIRED)
pkg_check_modules(AUVPC REQUIRED IMPORTED_TARGET auv)
add_executable(consumer_pc ../consumer_main.cpp own_hook.cpp)
target_link_libraries(consumer_pc PRIVATE PkgConfig::AUVPC)
set_target_properties(consumer_pc PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
