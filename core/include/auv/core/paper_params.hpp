// SPDX-License-Identifier: Apache-2.0
// Every numeric choice of the controller in one place: the paper's values (Zhang et al. 2023,
// Section 4 and Table 1) and the choices the paper leaves open, each with its reason.
#pragma once

#include "auv/core/tracking_controller.hpp"

namespace auv {

/// Choices the paper leaves open.
struct OpenChoices {
  /// Decoupling guard: B is singular at +-90 deg pitch. 80 deg keeps cos(theta) >= 0.17, so the
  /// yaw thrust stays within 6x its level-flight value, while no sane trajectory gets near it.
  static constexpr double kPitchLimitRad = 80.0 * 3.14159265358979323846 / 180.0;
  /// LADRC baseline bandwidth wc (rad/s) and feedforward; see README "The LADRC baseline".
  static constexpr double kLadrcBandwidthRadS = 0.3;
  static constexpr bool kLadrcFeedRate = true;
  static constexpr bool kLadrcFeedAccel = false;
  /// PID baseline (pid_law.hpp), ArduSub's cascade tuned for the paper's vehicle: each loop of
  /// a channel is a double integrator, so the position P kp and the velocity P kv give
  /// s^2 + kv s + kv kp, damping 0.5 sqrt(kv / kp) = 0.71 with kv = 2 kp; the integrator at
  /// kv / 4 stays below the velocity loop. Translation: kp 1 /s (as ArduSub's PSC_POSXY_P and
  /// PSC_POSZ_P), 1 m/s demand limit; attitude: kp 2 /s, 0.5 rad/s. imax 0.5 m/s^2 (rad/s^2)
  /// holds 12 times the paper's disturbance per unit of inertia.
  static constexpr double kPidPosKp = 1.0, kPidPosVmax = 1.0, kPidPosKv = 2.0, kPidPosKi = 0.5;
  static constexpr double kPidAttKp = 2.0, kPidAttVmax = 0.5, kPidAttKv = 4.0, kPidAttKi = 1.0;
  static constexpr double kPidImax = 0.5;
};

/// Table 1 of the paper: m11, m22, m33 (kg), m55, m66 (kg m^2).
template <class T>
constexpr VehicleInertia<T> paperInertia() {
  return {sc<T>(215.0), sc<T>(265.0), sc<T>(265.0), sc<T>(80.0), sc<T>(80.0)};
}

/// The paper's controller (Section 4): h = 0.05 s, w0 = 15 rad/s, NTSM gains per channel.
template <class T>
constexpr ControllerConfig<T> paperControllerConfig(LawKind law = LawKind::kNtsm) {
  const LadrcGains<T> ladrc{sc<T>(OpenChoices::kLadrcBandwidthRadS), OpenChoices::kLadrcFeedRate,
                            OpenChoices::kLadrcFeedAccel};
  using O = OpenChoices;
  const PidGains<T> pos{sc<T>(O::kPidPosKp), sc<T>(O::kPidPosVmax), sc<T>(O::kPidPosKv), sc<T>(O::kPidPosKi),
                        sc<T>(O::kPidImax)};
  const PidGains<T> att{sc<T>(O::kPidAttKp), sc<T>(O::kPidAttVmax), sc<T>(O::kPidAttKv), sc<T>(O::kPidAttKi),
                        sc<T>(O::kPidImax)};
  return ControllerConfig<T>{
      law,
      Math<T>::coefFromDouble(0.05),
      sc<T>(15.0),
      {
          {sc<T>(0.60), sc<T>(15.0 / 13.0), sc<T>(0.60), sc<T>(1.00)},  // x
          {sc<T>(0.75), sc<T>(13.0 / 11.0), sc<T>(0.65), sc<T>(0.85)},  // y
          {sc<T>(0.55), sc<T>(15.0 / 13.0), sc<T>(0.75), sc<T>(0.80)},  // z
          {sc<T>(0.25), sc<T>(11.0 / 9.0), sc<T>(0.50), sc<T>(0.52)},   // theta
          {sc<T>(0.20), sc<T>(17.0 / 15.0), sc<T>(0.50), sc<T>(0.55)},  // psi
      },
      {ladrc, ladrc, ladrc, ladrc, ladrc},
      {pos, pos, pos, att, att},
      paperInertia<T>(),
      sc<T>(OpenChoices::kPitchLimitRad),
  };
}

}  // namespace auv
