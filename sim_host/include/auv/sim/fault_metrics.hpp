// SPDX-License-Identifier: Apache-2.0
// What a fault did to the closed loop, measured on the plant's side of the bus (docs/faults.md
// "Metrics"): the controller's CtrlStatus / CtrlErrors frames and its thruster commands as it
// sent them (before command-side faults), the plant's E(t), and, in-process only, the
// controller's reference step. Used by auv-sim and auv-plant alike, so both report the same
// figures for the same run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "auv/core/can_frame.hpp"
#include "auv/core/protocol.hpp"
#include "auv/sim/fault.hpp"
#include "auv/sim/run.hpp"

namespace auv::sim {

/// The numeric choices of the metrics, in one place.
struct FaultMetricParams {
  /// The steady peak command is the max |raw| over this long before the first fault window.
  static constexpr double kSteadyWindowS = 5.0;
  /// The recovery peak is the max |raw| over this many periods from each recovery on.
  static constexpr long kRecoveryPeriods = 5;
};

class FaultMonitor {
 public:
  /// inj: the run's injector (its windows and frozen samples); period_us > 0.
  FaultMonitor(const FaultInjector& inj, std::uint64_t period_us);

  /// A frame the controller sent, as it reached the plant's side before any command-side fault
  /// (ThrCmd, CtrlStatus, CtrlErrors; others are ignored), during period k.
  void onControllerFrame(long k, const CanFrame& f);

  /// In-process runs only: the controller's reference step after period k and its step count
  /// (ControlTask::lastStep().step, stepsRun()).
  void onControllerStep(long k, std::uint32_t reference_step, std::uint32_t steps_run);

  /// End of period k: fresh = the plant got a command set answering sample k (after faults).
  void endPeriod(long k, bool fresh);

  /// The metrics as JSON fields, each ", \"key\": value" (null where a figure does not exist);
  /// rows give E(t) (the plant's).
  std::string jsonFields(const std::vector<SampleRow>& rows) const;

 private:
  const FaultInjector& inj_;
  std::uint64_t period_us_;
  proto::StatusReceiver status_rx_;
  bool have_mode_ = false;
  proto::Mode mode_ = proto::Mode::Init;
  bool have_errors_ = false;
  proto::ErrorCounters errors_{};
  std::uint32_t fault_bits_ = 0;
  long failsafe_entries_ = 0, failsafe_periods_ = 0, stale_periods_ = 0;
  long running_in_freeze_ = 0;  ///< status frames with mode Running during a freeze window
  long frozen_acted_on_ = 0;    ///< periods with non-zero commands answering a frozen sample
  long acted_period_ = -1;
  long max_answer_lag_ = 0;     ///< periods between a sample and a command set answering it
  bool have_step_ = false;
  long max_ref_shift_ = 0;
  std::uint32_t steps_run_ = 0;
  std::vector<long> recoveries_;  ///< periods in which Failsafe -> Running was reported
  std::vector<int> peak_;         ///< per period: max |raw| of the command sets sent in it
};

}  // namespace auv::sim
