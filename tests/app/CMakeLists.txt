# SPDX-License-Identifier: Apache-2.0
# The control application (firmware/app) through its public interfaces over the in-memory bus:
# bad frames, failsafe and recovery, decoded as an ESC and a monitor see them.
auv_add_cpputest(NAME test_app
  SOURCES test_control_task.cpp test_freshness.cpp
  LIBS auv_app auv_hal_memory
  LABELS app)

# Gap-closing suite of the mutation campaign (docs/mutation.md): every status and fault bit set
# and cleared, the designed defaults seen through behaviour.
auv_add_cpputest(NAME test_app_status_bits
  SOURCES test_status_bits.cpp
  LIBS auv_app auv_hal_memory
  LABELS app)

# Gap-closing suite of the mutation campaign: the bus <-> scalar conversions at their edges.
auv_add_cpputest(NAME test_app_scalar_io SOURCES test_scalar_io.cpp LIBS auv_app LABELS app)

# What a telemetry set carries after a step (firmware/app/.../telemetry_source.hpp).
auv_add_cpputest(NAME test_app_telemetry SOURCES test_telemetry_source.cpp LIBS auv_app LABELS app)

# Arming and supervision (docs/supervision.md): every transition of the state machine, and the
# task armed, disarmed, stopped and held through SupCmd frames.
auv_add_cpputest(NAME test_app_supervision
  SOURCES test_supervision.cpp
  LIBS auv_app auv_hal_memory
  LABELS app)

# The command side through the bus: a mission uploaded, started and flown, what is refused while
# flying, a parameter set applied whole between two steps, telemetry at its rate.
auv_add_cpputest(NAME test_app_command_side
  SOURCES test_command_side.cpp
  LIBS auv_app auv_hal_memory
  LABELS app)

# The task with a thruster curve: commands through the inverse, the observers' thrust, the
# reverse limit's saturation flag.
auv_add_cpputest(NAME test_app_thrust_curve
  SOURCES test_thrust_curve_task.cpp
  LIBS auv_app auv_hal_memory
  LABELS app)

# Lockstep time (lockstep.hpp): which frames move it, the index's unwrap, the feeder's ticks.
auv_add_cpputest(NAME test_app_lockstep
  SOURCES test_lockstep.cpp
  LIBS auv_app auv_hal_memory
  LABELS app)
