// SPDX-License-Identifier: Apache-2.0
// The control application's numeric choices, in one place.
#pragma once

#include <cstdint>

namespace auv::app {

struct AppDefaults {
  /// Control period: the paper's h = 0.05 s (20 Hz).
  static constexpr std::uint32_t kPeriodUs = 50000;
  /// Failsafe after this many control periods without a complete navigation sample (150 ms at
  /// 20 Hz): long enough to ride out one lost frame, short enough that the vehicle has moved
  /// less than 5 cm at the paper's 0.3 m/s.
  static constexpr std::uint16_t kSensorTimeoutPeriods = 3;
  /// Freshness (firmware/app/include/auv/app/freshness.hpp has the rules and how these agree
  /// with each other). A sample up to one period late on the controller's clock is acted on
  /// (a frame arriving just after the control instant); an older one is late and dropped.
  /// The bound is at most kSensorTimeoutPeriods - 2 so that failsafe zero sets never outnumber
  /// the samples of a recovered link.
  static constexpr std::uint16_t kMaxLatencyPeriods = 1;
  /// A restarted navigation node is taken after this many consecutive samples in sequence.
  static constexpr std::uint16_t kRestartConfirmSamples = 3;
  /// Outages up to 2 s are bridged by the observers' prediction (last command held until the
  /// timeout, zero thrust after it, disturbance estimate held); longer ones restart the
  /// observers from the measurement and the reference rate. Measured on the fault catalogue
  /// (docs/faults.md): after a 1 s loss the bridged observers give a recovery peak of 3.7x the
  /// steady one where the restart gives 5.3x, for 84 against 60 mm of drift-caused error.
  static constexpr std::uint16_t kCoastMaxPeriods = 40;
  /// Status frame and error-counter frame periods (DBC GenMsgCycleTime of CtrlStatus and
  /// CtrlErrors).
  static constexpr std::uint32_t kStatusPeriodUs = 100000;
  static constexpr std::uint32_t kErrorsPeriodUs = 500000;
  /// Thruster limit of the default vehicle: high enough that the paper's cases never saturate
  /// (their peak demand per thruster is about 1.8 kN), so they give the paper's figures. The
  /// int16 command spans +-limit, so this also sets the command resolution (0.49 N per LSB).
  static constexpr double kDefaultMaxForceN = 4000.0;
  /// Supervisor heartbeat (SupCmd, sent every 100 ms; docs/supervision.md): no valid SupCmd
  /// frame for 2 s is a fault. Twenty lost heartbeats in a row: no single lost frame, burst of
  /// bus errors or supervisor task hiccup trips it, while at the paper's 0.3 m/s the vehicle
  /// covers 0.6 m meanwhile, and with the Hold action below it does not drift at all. It is
  /// also longer than the navigation outages (up to 1 s) the fault catalogue replays over vcan
  /// in lockstep, where the controller's clock stands still while no navigation frame comes
  /// (docs/supervision.md, Lockstep). The same order as ArduSub's GCS heartbeat failsafe
  /// (2.5 s) and below PX4's data-link loss timeout (COM_DL_LOSS_T, 10 s by default), which
  /// both serve slower links.
  static constexpr std::uint32_t kHeartbeatTimeoutUs = 2000000;
  /// What a heartbeat timeout does while armed: hold position at the last reference (true),
  /// or failsafe with zero thrust (false). Hold: an AUV that loses its mission computer keeps
  /// station where it is, powered and controllable, instead of drifting with the current
  /// with zero thrust; a supervisor that comes back finds it where it left it.
  static constexpr bool kHeartbeatHold = true;
  /// Telemetry (auv/core/telemetry.hpp): a set of 15 frames every 100 ms (10 Hz, every second
  /// step at 20 Hz): fast enough to see the observers converge (the paper's w0 = 10 rad/s
  /// settles in about half a second), 150 frames/s, about 4 % of a 500 kbit/s bus
  /// (docs/protocol.md, Bus load).
  static constexpr std::uint32_t kTelemetryPeriodUs = 100000;
};

}  // namespace auv::app
