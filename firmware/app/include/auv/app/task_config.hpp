// SPDX-License-Identifier: Apache-2.0
// The control task's configuration (TaskConfig) and the configurations it starts from: the
// paper's controller, the default vehicle and AppDefaults' timing. Everything in it can be
// changed at run time only through the parameter server (parameters.hpp says which fields,
// their ranges and when), and only between two steps.
#pragma once

#include <cstdint>

#include "auv/app/app_config.hpp"
#include "auv/app/freshness.hpp"
#include "auv/app/supervisor.hpp"
#include "auv/core/paper_params.hpp"
#include "auv/core/thrust_curve.hpp"
#include "auv/core/tracking_controller.hpp"
#include "auv/core/trajectory.hpp"
#include "auv/core/vehicle.hpp"

namespace auv::app {

template <class T>
struct TaskConfig {
  ControllerConfig<T> controller;
  HelixParams<T> reference;
  /// The control period as a precise coefficient, for the reference's per-step increments.
  typename Math<T>::Coef reference_period_s;
  ThrusterSpec<T> thrusters[kNumThrusters];
  /// Every thruster's steady command-to-thrust curve (thrust_curve.hpp), relative to its
  /// max_force_n: the task sends the command whose thrust is the allocated force. The default
  /// is the identity (the command is the force over max_force_n, the paper's ideal thruster).
  /// A curve validate() refuses makes start() fail.
  ThrustCurveSpec<T> thrust_curve;
  std::uint32_t period_us;
  std::uint16_t sensor_timeout_periods;
  std::uint16_t max_latency_periods;      ///< freshness.hpp, rule 3
  std::uint16_t restart_confirm_samples;  ///< freshness.hpp, rule 4
  std::uint16_t coast_max_periods;        ///< outages bridged by prediction
  /// A stuck navigation source is failsafe at once: a sample with the same five raw values as
  /// the last one acted on (no real sensor repeats all of them to 0.1 mm / 0.1 mrad), or the
  /// last sample's index again under fresh alive counters. Off only for noise-free simulation
  /// of a vehicle at rest.
  bool reject_frozen_data;

  std::uint32_t status_period_us;
  std::uint32_t errors_period_us;
  /// Feed the observers the thrust the quantised, saturated commands really produce (true,
  /// the design) or the controller's own unsaturated demand (false: the observers then wind
  /// up under saturation; kept to show the difference, see README "Thrust saturation").
  bool observe_applied_thrust;
  /// Arming and heartbeat supervision (supervisor.hpp).
  SupervisorConfig supervision;
  /// Arming needs a mission uploaded over the bus and started (MisData, mission_link.hpp);
  /// the reference is then the mission's. False: the task flies `reference` (the helix above)
  /// from its first step, for benches and recordings without a supervisor; never on a vehicle.
  bool require_mission;
  /// Telemetry sets (auv/core/telemetry.hpp: z1, z2, z3, r, sigma, U per channel) of the last
  /// step, one every telemetry_period_us while a step has run since the last set; 0 sends none.
  std::uint32_t telemetry_period_us;
};

/// The paper's controller and helix, the default vehicle with limits max_force_n.
template <class T>
TaskConfig<T> defaultTaskConfig(LawKind law, T max_force_n = sc<T>(AppDefaults::kDefaultMaxForceN)) {
  TaskConfig<T> c{};
  c.controller = paperControllerConfig<T>(law);
  using M = Math<T>;
  c.reference = HelixParams<T>{sc<T>(5),  sc<T>(5),    sc<T>(10),
                               M::coefFromDouble(0.03), sc<T>(0), M::coefFromDouble(0.05),
                               sc<T>(0.03), sc<T>(0), M::coefFromDouble(0.03)};
  c.reference_period_s = M::coefFromDouble(AppDefaults::kPeriodUs * 1e-6);
  defaultThrusterLayout(c.thrusters, max_force_n);
  c.period_us = AppDefaults::kPeriodUs;
  c.sensor_timeout_periods = AppDefaults::kSensorTimeoutPeriods;
  c.max_latency_periods = AppDefaults::kMaxLatencyPeriods;
  c.restart_confirm_samples = AppDefaults::kRestartConfirmSamples;
  c.coast_max_periods = AppDefaults::kCoastMaxPeriods;
  c.reject_frozen_data = true;
  c.status_period_us = AppDefaults::kStatusPeriodUs;
  c.errors_period_us = AppDefaults::kErrorsPeriodUs;
  c.observe_applied_thrust = true;
  c.supervision.require_arming = true;
  c.supervision.heartbeat_timeout_us = AppDefaults::kHeartbeatTimeoutUs;
  c.supervision.heartbeat_action = AppDefaults::kHeartbeatHold ? HeartbeatAction::kHold : HeartbeatAction::kFailsafe;
  c.require_mission = true;
  c.telemetry_period_us = AppDefaults::kTelemetryPeriodUs;
  return c;
}

/// c for a bus without a supervisor: the task starts armed, ignores SupCmd commands, checks
/// no heartbeat and flies c.reference (no mission is uploaded). For benches and self-tests that replay navigation-only recordings; never on a
/// vehicle.
template <class T>
TaskConfig<T> withoutSupervisor(TaskConfig<T> c) {
  c.supervision.require_arming = false;
  c.require_mission = false;
  return c;
}

/// The freshness rules of a task configuration.
template <class T>
FreshnessConfig freshnessOf(const TaskConfig<T>& c) {
  FreshnessConfig f;
  f.period_us = c.period_us;
  f.timeout_periods = c.sensor_timeout_periods;
  f.max_latency_periods = c.max_latency_periods;
  f.restart_confirm_samples = c.restart_confirm_samples;
  f.coast_max_periods = c.coast_max_periods;
  return f;
}

}  // namespace auv::app
