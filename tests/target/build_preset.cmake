# SPDX-License-Identifier: Apache-2.0
# cmake -DPRESET=m4f -DSRC=<source dir> -P build_preset.cmake
# Fixture setup of the target tests: configures and builds one cross preset (build/<preset>),
# exactly as a developer would: cmake --preset P, then cmake --build --preset P.
foreach(_step "--preset;${PRESET};-S;${SRC}" "--build;--preset;${PRESET}")
  execute_process(COMMAND ${CMAKE_COMMAND} ${_step} WORKING_DIRECTORY ${SRC} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cmake ${_step} failed (${rc})")
  endif()
endforeach()
