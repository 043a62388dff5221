# SPDX-License-Identifier: Apache-2.0
# The control application (firmware/app) through its public interfaces over the in-memory bus:
# bad frames, failsafe and recovery, decoded as an ESC and a monitor see them.
auv_add_cpputest(NAME test_app
  SOURCES test_control_task.cpp test_freshness.cpp
  LIBS auv_app auv_hal_memory
  LABELS app)
