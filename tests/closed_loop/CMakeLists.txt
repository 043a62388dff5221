# SPDX-License-Identifier: Apache-2.0
auv_add_cpputest(NAME test_closed_loop SOURCES test_closed_loop.cpp LIBS auv_sim LABELS closed_loop)
target_compile_definitions(test_closed_loop PRIVATE
  AUV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim_host/scenarios")

# A mission of three segments uploaded over the bus and flown (docs/missions.md).
auv_add_cpputest(NAME test_mission_flight SOURCES test_mission_flight.cpp LIBS auv_sim LABELS closed_loop)
target_compile_definitions(test_mission_flight PRIVATE
  AUV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim_host/scenarios")
