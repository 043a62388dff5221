# SPDX-License-Identifier: Apache-2.0
# Two tiny projects that take the core the two ways another project would (run_consumers.cmake):
# by find_package(auv) against a staged install of this build, and by add_subdirectory() of the
# source tree; both use dynamic Eigen and iostream next to the core.
set(_launcher "")
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(_launcher -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
add_test(NAME consumer_packages
         COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -DCXX=${CMAKE_CXX_COMPILER} ${_launcher}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumers.cmake)
set_tests_properties(consumer_packages PROPERTIES LABELS "package" TIMEOUT 900)
