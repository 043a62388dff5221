# SPDX-License-Identifier: Apache-2.0
# auv-sweep (docs/sweep.md): the units (seeds, draws, campaign parser, JSON lines, percentiles)
# and the program on a short campaign (determinism across --jobs, seed ranges, the summary
# recomputed from the JSON lines, a run reproduced by auv-sim, bad input).
auv_add_cpputest(NAME test_sweep
  SOURCES test_sweep.cpp
  LIBS auv_sweep
  LABELS sim)
target_compile_definitions(test_sweep PRIVATE AUV_TEST_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim_host/scenarios"
                                              AUV_TEST_SWEEPS_DIR="${PROJECT_SOURCE_DIR}/sim_host/sweeps")
add_test(NAME sweep_cli
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep.py
          $<TARGET_FILE:auv-sweep> $<TARGET_FILE:auv-sim> ${CMAKE_CURRENT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(sweep_cli PROPERTIES LABELS "sim;cli" TIMEOUT 120)

# The shipped campaigns in full (docs/sweep.md; tens of minutes on 2 cores), only on request:
#   ctest --test-dir build/host -C sweep -L sweep_campaign
# Each writes its runs, summary and figures into this folder's campaigns/ and fails if the
# campaign does not run to its end (bad input, an output not written) or a figure is not drawn.
foreach(_campaign robustness bandwidth)
  set(_dir ${CMAKE_CURRENT_BINARY_DIR}/campaigns)
  add_test(NAME sweep.${_campaign}
    COMMAND sh -c "mkdir -p '${_dir}' && '$<TARGET_FILE:auv-sweep>' --out '${_dir}/${_campaign}.jsonl' --summary '${_dir}/${_campaign}-summary.json' '${PROJECT_SOURCE_DIR}/sim_host/sweeps/${_campaign}.sweep' && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/tools/plot_sweep.py' --out '${_dir}' --name ${_campaign} '${_dir}/${_campaign}.jsonl'"
    CONFIGURATIONS sweep)
  set_tests_properties(sweep.${_campaign} PROPERTIES LABELS "sweep_campaign" TIMEOUT 7200)
endforeach()
