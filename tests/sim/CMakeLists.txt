# SPDX-License-Identifier: Apache-2.0
# Unit suites of the host simulator (sim_host/: plant, scenario parser and limits, metrics).
auv_add_cpputest(
  NAME test_sim
  SOURCES
    test_plant.cpp
    test_scenario.cpp
    test_metrics.cpp
    test_scenario_limits.cpp
  LIBS auv_sim auv_core
  LABELS sim)
target_compile_definitions(test_sim PRIVATE
  AUV_TEST_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim_host/scenarios")
