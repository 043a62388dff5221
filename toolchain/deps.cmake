# SPDX-License-Identifier: Apache-2.0
# Dependencies come from Debian's packages (tools/setup.sh installs them), never vendored.
#   libeigen3-dev  -> Eigen3 headers (fixed-size only in the firmware)
#   cpputest       -> CppUTest; Debian's CMake package config is broken, its pkg-config file works
find_path(AUV_EIGEN3_INCLUDE_DIR NAMES Eigen/Core PATH_SUFFIXES eigen3 REQUIRED)
# Build-tree only: an installed auv package uses Eigen's own Eigen3::Eigen instead.
add_library(auv_eigen INTERFACE)
# SYSTEM: Eigen's own headers are not held to our warning set.
target_include_directories(auv_eigen SYSTEM INTERFACE ${AUV_EIGEN3_INCLUDE_DIR})

if(AUV_BUILD_TESTS AND NOT CMAKE_CROSSCOMPILING)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CPPUTEST REQUIRED IMPORTED_TARGET cpputest)
endif()
