# SPDX-License-Identifier: Apache-2.0
# cmake -DSRC=<repo> -DBUILD=<its build dir> -DWORK=<scratch> -DCXX=<compiler> [-DLAUNCHER=ccache]
#       -P run_consumers.cmake
# Stages an install of BUILD, then configures, builds and runs the two consumer projects:
# find_package/ against the staged install (and its pkg-config file), subdir/ with
# add_subdirectory(SRC). Any failure stops with a message naming the step.
foreach(_v SRC BUILD WORK CXX)
  if(NOT DEFINED ${_v})
    message(FATAL_ERROR "run_consumers.cmake: -D${_v}=... missing")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK})
set(_common -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release)
if(LAUNCHER)
  list(APPEND _common -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()

function(step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer step '${name}' failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "ok: ${name}")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

step("stage install" ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/stage)

step("find_package: configure" ${CMAKE_COMMAND} -S ${SRC}/tests/consumer/find_package
     -B ${WORK}/find_package ${_common} -DCMAKE_PREFIX_PATH=${WORK}/stage)
step("find_package: build" ${CMAKE_COMMAND} --build ${WORK}/find_package -j 1)
step("find_package: run" ${WORK}/find_package/consumer)
step("pkg-config: run" ${WORK}/find_package/consumer_pc)

step("add_subdirectory: configure" ${CMAKE_COMMAND} -S ${SRC}/tests/consumer/subdir
     -B ${WORK}/subdir ${_common} -DAUV_SOURCE_DIR=${SRC})
step("add_subdirectory: build" ${CMAKE_COMMAND} --build ${WORK}/subdir -j 1)
step("add_subdirectory: run" ${WORK}/subdir/consumer)
if(NOT step_output MATCHES "consumer: ok" OR NOT step_output MATCHES "2.5")
  message(FATAL_ERROR "the add_subdirectory consumer printed no matrix:\n${step_output}")
endif()
