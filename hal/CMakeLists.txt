# SPDX-License-Identifier: Apache-2.0
# Each component keeps its own CMakeLists.txt in a subfolder; they are added in name order.
file(GLOB _auv_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _auv_dirs)
foreach(_d ${_auv_dirs})
  if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt)
    add_subdirectory(${_d})
  endif()
endforeach()
