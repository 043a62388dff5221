# SPDX-License-Identifier: Apache-2.0
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME auv_sim_cli
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_auv_sim.py
          $<TARGET_FILE:auv-sim> ${PROJECT_SOURCE_DIR}/sim_host/scenarios
          ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(auv_sim_cli PROPERTIES LABELS "cli;closed_loop" TIMEOUT 300)
add_test(NAME auv_sim_outputs
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.py
          $<TARGET_FILE:auv-sim> ${PROJECT_SOURCE_DIR}/sim_host/scenarios
          ${CMAKE_CURRENT_BINARY_DIR}/outputs)
set_tests_properties(auv_sim_outputs PROPERTIES LABELS "cli" TIMEOUT 300)
