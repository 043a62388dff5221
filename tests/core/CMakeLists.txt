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
  LIBS auv_core
  LABELS core)
