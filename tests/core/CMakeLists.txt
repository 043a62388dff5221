# SPDX-License-Identifier: Apache-2.0
# Unit suites of the firmware core (core/). One executable, one suite file per module.
auv_add_cpputest(
  NAME test_core
  SOURCES
    test_leso.cpp
    test_decoupling.cpp
    test_control_laws.cpp
    test_heading.cpp
    test_trajectory.cpp
    test_tracking_controller.cpp
    test_pid_law.cpp
    test_thrust_curve.cpp
  LIBS auv_core
  LABELS core)

# Gap-closing suites of the mutation campaign (docs/mutation.md): the decoupling with an inertia
# whose entries all differ, the step-indexed reference against the sampled one, the designed
# constants of the paper and of the vehicle.
auv_add_cpputest(
  NAME test_core_contracts
  SOURCES
    test_distinct_inertia.cpp
    test_reference_steps.cpp
    test_designed_constants.cpp
  LIBS auv_core
  LABELS core)

# Missions (core/include/auv/core/mission.hpp): the reference generator and every validation
# rule at its edge, in double, float and Q16.16.
auv_add_cpputest(
  NAME test_mission
  SOURCES
    test_mission.cpp
    test_mission_validation.cpp
  LIBS auv_core
  LABELS core fixed)
