# SPDX-License-Identifier: Apache-2.0
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME auv_sim_cli
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_auv_sim.py
          $<TARGET_FILE:auv-sim> ${PROJECT_SOURCE_DIR}/sim_host/scenarios
          ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(auv_sim_cli PROPERTIES LABELS "cli;closed_loop" TIMEOUT 300)

# Input handling of auv-replay, auv-bench, auv-ctl and auv-plant (no vcan needed: inputs are
# checked before the interface is opened).
set(_host_input_progs $<TARGET_FILE:auv-replay> $<TARGET_FILE:auv-bench>)
if(TARGET auv-ctl AND TARGET auv-plant)
  list(APPEND _host_input_progs $<TARGET_FILE:auv-ctl> $<TARGET_FILE:auv-plant>)
endif()
add_test(NAME host_inputs_cli
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_host_inputs.py
          ${CMAKE_CURRENT_BINARY_DIR}/host_inputs ${_host_input_progs})
set_tests_properties(host_inputs_cli PROPERTIES LABELS "cli" TIMEOUT 300)
add_test(NAME auv_sim_outputs
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.py
          $<TARGET_FILE:auv-sim> ${PROJECT_SOURCE_DIR}/sim_host/scenarios
          ${CMAKE_CURRENT_BINARY_DIR}/outputs)
set_tests_properties(auv_sim_outputs PROPERTIES LABELS "cli" TIMEOUT 300)
# The shared command-line parsing (ArgCursor) at its edges: a flag last without its value, a
# positive-number flag given 0, negatives, non-numbers (a gap the mutation campaign found).
if(TARGET auv-plant AND TARGET auv-replay)
  add_test(NAME cli_arg_edges
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_arg_edges.py
            $<TARGET_FILE:auv-sim> $<TARGET_FILE:auv-plant> $<TARGET_FILE:auv-replay>)
  set_tests_properties(cli_arg_edges PROPERTIES LABELS "cli" TIMEOUT 120)
endif()
# tools/auv-log reads auv-sim's bus log with the DBC alone: same values as auv-sim's CSV, the
# E2E verdict of every planted fault, exit 2 on bad input.
add_test(NAME auv_log_cli
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_auv_log.py
          ${PROJECT_SOURCE_DIR}/tools/auv-log $<TARGET_FILE:auv-sim> ${CMAKE_CURRENT_BINARY_DIR}/auv_log)
set_tests_properties(auv_log_cli PROPERTIES LABELS "cli" TIMEOUT 300)
# The PID baseline flies the paper's cases in every scalar (core/include/auv/core/pid_law.hpp).
add_test(NAME pid_baseline
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_pid_baseline.py
          $<TARGET_FILE:auv-sim> ${PROJECT_SOURCE_DIR}/sim_host/scenarios ${CMAKE_CURRENT_BINARY_DIR}/pid_baseline)
set_tests_properties(pid_baseline PROPERTIES LABELS "cli;closed_loop" TIMEOUT 600)
