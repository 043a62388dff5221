# SPDX-License-Identifier: Apache-2.0
auv_add_cpputest(NAME test_closed_loop SOURCES test_closed_loop.cpp LIBS auv_sim LABELS closed_loop)
target_compile_definitions(test_closed_loop PRIVATE
  AUV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim_host/scenarios")
