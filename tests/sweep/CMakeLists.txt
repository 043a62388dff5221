# SPDX-License-Identifier: Apache-2.0
# auv-sweep (docs/sweep.md): the units (seeds, draws, campaign parser, JSON lines, percentiles)
# and the program on a short campaign (determinism across --jobs, seed ranges, the summary
# recomputed from the JSON lines, a run reproduced by auv-sim, bad input).
auv_add_cpputest(NAME test_sweep
  SOURCES test_sweep.cpp
  LIBS auv_sweep
  LABELS sim)
target_compile_definitions(test_sweep PRIVATE AUV_TEST_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim_host/scenarios")
add_test(NAME sweep_cli
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep.py
          $<TARGET_FILE:auv-sweep> $<TARGET_FILE:auv-sim> ${CMAKE_CURRENT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(sweep_cli PROPERTIES LABELS "sim;cli" TIMEOUT 120)
