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
};

}  // namespace auv::app
