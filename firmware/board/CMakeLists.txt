# SPDX-License-Identifier: Apache-2.0
# One folder per board port; each decides itself whether it applies to this build (AUV_BOARD).
file(GLOB _auv_boards LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _auv_boards)
foreach(_d ${_auv_boards})
  if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt)
    add_subdirectory(${_d})
  endif()
endforeach()
