// SPDX-License-Identifier: Apache-2.0
// The controller side of a scenario: the firmware's TaskConfig built from a scenario's
// reference, tuning, period and vehicle limits. Shared by auv-sim and auv-ctl so that both run
// the same controller.
#pragma once

#include <cmath>
#include <cstdint>

#include "auv/app/control_task.hpp"
#include "auv/sim/scenario.hpp"

namespace auv::sim {

template <class T>
app::TaskConfig<T> taskConfigFromScenario(const Scenario& sc, LawKind law) {
  using M = Math<T>;
  app::TaskConfig<T> cfg = app::defaultTaskConfig<T>(law, M::fromDouble(sc.thruster_max_force_n));
  cfg.controller.period_s = M::coefFromDouble(sc.control_period_s);
  cfg.controller.observer_bw_rad_s = M::fromDouble(sc.observer_bandwidth_rad_s);
  for (std::size_t i = 0; i < kNumChannels; ++i) {
    const Tuning::Ntsm& n = sc.tuning.ntsm[i];
    cfg.controller.ntsm[i] = {M::fromDouble(n.beta), M::fromDouble(n.lambda), M::fromDouble(n.j),
                              M::fromDouble(n.sigma)};
    cfg.controller.ladrc[i] = {M::fromDouble(sc.tuning.ladrc_bandwidth_rad_s),
                               sc.tuning.ladrc_feed_rate, sc.tuning.ladrc_feed_accel};
  }
  cfg.reference = HelixParams<T>{
      M::fromDouble(sc.ref_center_x_m),      M::fromDouble(sc.ref_center_y_m),
      M::fromDouble(sc.ref_radius_m),        M::coefFromDouble(sc.ref_rate_rad_s),
      M::fromDouble(sc.ref_z0_m),            M::coefFromDouble(sc.ref_descent_m_s),
      M::fromDouble(sc.ref_pitch_rad),       M::fromDouble(sc.ref_yaw0_rad),
      M::coefFromDouble(sc.ref_yaw_rate_rad_s)};
  cfg.reference_period_s = M::coefFromDouble(sc.control_period_s);
  // The vehicle's thruster curve, which the controller inverts (thruster_model.hpp).
  const ThrustCurveSpec<double>& curve = sc.thruster_model.curve;
  cfg.thrust_curve.conversion = curve.conversion;
  cfg.thrust_curve.dead_band = M::fromDouble(curve.dead_band);
  cfg.thrust_curve.reverse_ratio = M::fromDouble(curve.reverse_ratio);
  cfg.thrust_curve.table_points = curve.table_points;
  for (std::size_t i = 0; i < kThrustTableMaxPoints; ++i) cfg.thrust_curve.table[i] = M::fromDouble(curve.table[i]);
  cfg.period_us = static_cast<std::uint32_t>(std::lround(sc.control_period_s * 1e6));
  cfg.sensor_timeout_periods = static_cast<std::uint16_t>(sc.sensor_timeout_periods);
  cfg.observe_applied_thrust = sc.observe_applied_thrust;
  cfg.max_latency_periods = static_cast<std::uint16_t>(sc.max_latency_periods);
  cfg.restart_confirm_samples = static_cast<std::uint16_t>(sc.restart_confirm_samples);
  cfg.coast_max_periods = static_cast<std::uint16_t>(sc.coast_max_periods);
  cfg.reject_frozen_data = sc.reject_frozen_data;
  cfg.supervision.heartbeat_timeout_us = static_cast<std::uint32_t>(std::llround(sc.heartbeat_timeout_s * 1e6));
  cfg.supervision.heartbeat_action = sc.heartbeat_failsafe ? app::HeartbeatAction::kFailsafe : app::HeartbeatAction::kHold;
  return cfg;
}


}  // namespace auv::sim
