# SPDX-License-Identifier: Apache-2.0
# cmake -DCXX=... -DNM=... -DSRC=... -DINC=... -DEIGEN_INC=... -DOUT=... -P check_target_probe.cmake
# Compiles the probe for Cortex-M3 (no FPU) under the firmware warning set, fails if the object
# references a soft-float helper, and prints the size of every probe function.
execute_process(
  COMMAND ${CXX} -std=c++17 -mcpu=cortex-m3 -mthumb -O2 -ffunction-sections
    -Wall -Wextra -Werror -pedantic -Wconversion -Wsign-conversion -Wdouble-promotion -Wshadow
    -Wundef -Wold-style-cast -Wno-psabi -fno-exceptions -fno-rtti
    -DEIGEN_NO_MALLOC -DEIGEN_NO_IO -I${INC} -isystem ${EIGEN_INC} -c ${SRC} -o ${OUT}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cross-compiling the fixed-point probe failed")
endif()
execute_process(COMMAND ${NM} -u ${OUT} OUTPUT_VARIABLE undefined RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed")
endif()
message(STATUS "undefined symbols of the probe:\n${undefined}")
if(undefined MATCHES "__aeabi_[df]|__(add|sub|mul|div|fix|float|extend|trunc)[sd]f")
  message(FATAL_ERROR "fixed-point code references soft-float helpers:\n${undefined}")
endif()
execute_process(COMMAND ${NM} -S -C --size-sort ${OUT} OUTPUT_VARIABLE sizes)
message(STATUS "code size (hex bytes) of each symbol:\n${sizes}")
