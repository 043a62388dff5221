# SPDX-License-Identifier: Apache-2.0
# Unit suites of the host simulator (sim_host/: plant, scenario parser and limits, metrics).
auv_add_cpputest(
  NAME test_sim
  SOURCES
    test_plant.cpp
    test_scenario.cpp
    test_metrics.cpp
    test_scenario_limits.cpp
    test_supervision_sim.cpp
    test_mission_keys.cpp
  LIBS auv_sim auv_core
  LABELS sim)
target_compile_definitions(test_sim PRIVATE
  AUV_TEST_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim_host/scenarios")

# Gap-closing suite of the mutation campaign (docs/mutation.md): the scenario parser at every
# edge of its documented contract.
auv_add_cpputest(NAME test_sim_parser_bounds
  SOURCES test_parser_bounds.cpp
  LIBS auv_sim auv_core
  LABELS sim)

# Gap-closing suite of the mutation campaign: the candump -L parser at every edge of its format.
auv_add_cpputest(NAME test_sim_candump
  SOURCES test_candump_parser.cpp
  LIBS auv_host_candump auv_core
  LABELS sim)

# Sensor models of the plant node: statistics, rates, latency, dropouts, seeds.
auv_add_cpputest(NAME test_sim_sensors
  SOURCES test_sensors.cpp
  LIBS auv_sim_sensors
  LABELS sim)

# The observer columns of auv-sim's CSV: the plant's truth in channel coordinates, and z3
# following it on the disturbed case within a bound derived from the observer (docs/usage.md).
auv_add_cpputest(NAME test_sim_observer
  SOURCES test_observer_truth.cpp
  LIBS auv_sim auv_core
  LABELS sim)
target_compile_definitions(test_sim_observer PRIVATE
  AUV_TEST_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim_host/scenarios")
# The same columns as auv-sim writes them, and its summary's observer table against the CSV.
add_test(NAME sim_observer_csv
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_observer_csv.py
          $<TARGET_FILE:auv-sim> ${PROJECT_SOURCE_DIR}/sim_host/scenarios
          ${CMAKE_CURRENT_BINARY_DIR}/observer_csv)
set_tests_properties(sim_observer_csv PROPERTIES LABELS "sim;cli" TIMEOUT 120)

# The realistic vehicle in the simulator: sensor, plant and thruster keys, thruster dynamics,
# the ideal fragment's bit-identity, seeded noise, mismatch, the controller's inverse curve.
auv_add_cpputest(NAME test_sim_vehicle
  SOURCES test_vehicle_models.cpp
  LIBS auv_sim auv_core
  LABELS sim)
target_compile_definitions(test_sim_vehicle PRIVATE AUV_TEST_SIM_DIR="${PROJECT_SOURCE_DIR}/sim_host")

# auv-ctl's lockstep bus: a frame waits for a full queue within a wall-clock bound, whatever
# the task's (sample-time) deadline; a queue that stays full or a failing port still refuses.
if(TARGET auv_hal_posix)
  auv_add_cpputest(NAME test_sim_lockstep_bus
    SOURCES test_lockstep_push_bus.cpp
    LIBS auv_sim auv_hal_posix
    LABELS sim)
endif()
