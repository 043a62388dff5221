// SPDX-License-Identifier: Apache-2.0
// The control task of the vehicle's controller: wait for a complete navigation sample on the
// bus, run one control step, send the thruster commands and, when due, the status frames.
//
// The same class runs everywhere: on the MCU, in auv-ctl over SocketCAN, and in auv-sim over
// the in-memory bus, so there is one path from sensor frame to thruster frame.
//
// Per complete sample (onFrame()):
//   1. decode to the scalar T; reference time t = (unwrapped sample index) * h;
//   2. TrackingController::update() -> tau;
//   3. thrust allocation with direction-keeping saturation -> thruster forces;
//   4. quantise to the bus's int16 commands; the forces those commands really produce give
//      tau_applied, reported to the controller so the observers see what the plant gets;
//   5. push the ThrCmd frames (deadline: one period).
// Bad frames are dropped and counted by the assembler (never acted upon).
//
// Failsafe (onTick()): no complete sample for sensor_timeout_periods periods while running ->
// mode Failsafe, zero commands every period (each set under a new sample index: the last sample's
// plus the periods since it), fault kSensorTimeout in the status frame. The next
// complete sample re-initialises the observers from its measurement (TrackingController::reset)
// and resumes: no thrust from stale estimates.
//
// Time: every call takes now_us from the caller's clock (the task reads none). In lockstep
// simulation the caller passes the sample's own time, which makes a run deterministic.
// No heap, no exceptions; every call is bounded.
#pragma once

#include <cstdint>

#include "auv/app/app_config.hpp"
#include "auv/app/scalar_io.hpp"
#include "auv/core/paper_params.hpp"
#include "auv/core/protocol.hpp"
#include "auv/core/tracking_controller.hpp"
#include "auv/core/trajectory.hpp"
#include "auv/core/vehicle.hpp"
#include "auv/hal/can.hpp"

namespace auv::app {

template <class T>
struct TaskConfig {
  ControllerConfig<T> controller;
  HelixParams<T> reference;
  /// The control period as a precise coefficient, for the reference's per-step increments.
  typename Math<T>::Coef reference_period_s;
  ThrusterSpec<T> thrusters[kNumThrusters];
  std::uint32_t period_us;
  std::uint16_t sensor_timeout_periods;
  std::uint32_t status_period_us;
  std::uint32_t errors_period_us;
  /// Feed the observers the thrust the quantised, saturated commands really produce (true,
  /// the design) or the controller's own unsaturated demand (false: the observers then wind
  /// up under saturation; kept to show the difference, see README "Thrust saturation").
  bool observe_applied_thrust;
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
  c.status_period_us = AppDefaults::kStatusPeriodUs;
  c.errors_period_us = AppDefaults::kErrorsPeriodUs;
  c.observe_applied_thrust = true;
  return c;
}

/// What the last control step did (for logs and tests).
template <class T>
struct StepInfo {
  std::uint16_t sample_index = 0;
  std::uint32_t step = 0;  ///< unwrapped sample index
  ControlOutput<T> output{};
  Vec5<T> tau_applied = Vec5<T>::Zero();
  proto::ThrusterCommandRaw commands{};
};

template <class T>
class ControlTask {
 public:
  using Allocator = ThrustAllocator<T, kNumThrusters>;

  ControlTask(hal::ICanBus& bus, const TaskConfig<T>& cfg)
      : bus_(bus), cfg_(cfg), ctl_(cfg.controller), traj_(cfg.reference, cfg.reference_period_s) {}

  ControlTask(const ControlTask&) = delete;
  ControlTask& operator=(const ControlTask&) = delete;

  /// Configures the allocator and the bus filters. False if the vehicle description is bad
  /// (the task then stays Stopped and sends zero commands) or the filters cannot be set.
  [[nodiscard]] bool start(std::uint64_t now_us) {
    last_status_us_ = now_us;
    last_errors_us_ = now_us;
    mode_ = proto::Mode::Stopped;
    if (alloc_.configure(cfg_.thrusters) != AllocStatus::kOk) return false;
    for (std::size_t i = 0; i < kNumThrusters; ++i) {
      const T f = cfg_.thrusters[i].max_force_n;
      to_raw_[i] = T(8192) / f;
      from_raw_[i] = f / T(8192);
    }
    const hal::CanFilter nav{proto::info(proto::Message::NavPosX).can_id, 0x7FCU, false};
    if (bus_.setFilters(&nav, 1) != hal::FilterResult::Ok) return false;
    mode_ = proto::Mode::Init;
    return true;
  }

  /// Feeds one received frame. Returns true if it completed a sample and a step ran.
  bool onFrame(const CanFrame& frame, std::uint64_t now_us) {
    if (mode_ == proto::Mode::Stopped) return false;
    (void)assembler_.push(frame);
    proto::NavSampleRaw s;
    if (!assembler_.popSample(s)) return false;
    if (mode_ != proto::Mode::Running) {
      ctl_.reset();
      have_index_ = false;
      faults_ &= static_cast<std::uint16_t>(~proto::fault::kSensorTimeout);
      mode_ = proto::Mode::Running;
    }
    runStep(s, now_us);
    return true;
  }

  /// Housekeeping; call at least once per period. Detects the sensor timeout, keeps sending
  /// zero commands in failsafe, and sends the status frames when due.
  void onTick(std::uint64_t now_us) {
    const std::uint64_t timeout_us =
        static_cast<std::uint64_t>(cfg_.sensor_timeout_periods) * cfg_.period_us;
    if (mode_ == proto::Mode::Running && now_us - last_sample_us_ >= timeout_us) {
      mode_ = proto::Mode::Failsafe;
      faults_ |= proto::fault::kSensorTimeout;
      assembler_.reset();
      last_zero_us_ = now_us - cfg_.period_us;
    }
    if ((mode_ == proto::Mode::Failsafe || mode_ == proto::Mode::Stopped) &&
        now_us - last_zero_us_ >= cfg_.period_us) {
      last_zero_us_ = now_us;
      proto::ThrusterCommandRaw zero{};
      // A fresh index per zero set: receivers drop a command set under an index they have
      // already completed (ThrusterCommandAssembler, as every ESC on this bus), so zero sets
      // repeating the last sample's index never reached the thrusters. The index is the sample
      // the navigation would be at now: the last one plus the whole periods since it.
      const std::uint64_t periods = cfg_.period_us == 0 ? 1U : (now_us - last_sample_us_) / cfg_.period_us;
      zero.sample_index = static_cast<std::uint16_t>(last_.sample_index + periods);
      zero.count = static_cast<std::uint8_t>(kNumThrusters);
      sendCommands(zero, now_us);
    }
    if (now_us - last_status_us_ >= cfg_.status_period_us) {
      last_status_us_ = now_us;
      sendStatus(now_us);
    }
    if (now_us - last_errors_us_ >= cfg_.errors_period_us) {
      last_errors_us_ = now_us;
      CanFrame f;
      status_enc_.encodeErrors(assembler_.counters(), f);
      push(f, now_us);
    }
  }

  proto::Mode mode() const { return mode_; }
  std::uint16_t faults() const { return faults_ | errorFaults(); }
  const proto::ErrorCounters& counters() const { return assembler_.counters(); }
  const StepInfo<T>& lastStep() const { return last_; }
  std::uint32_t stepsRun() const { return steps_run_; }
  std::uint32_t txFailures() const { return tx_failures_; }
  const TrackingController<T>& controller() const { return ctl_; }

 private:
  void runStep(const proto::NavSampleRaw& s, std::uint64_t now_us) {
    using Io = ScalarIo<T>;
    if (!have_index_) {
      step_ = s.sample_index;
      have_index_ = true;
    } else {
      step_ += static_cast<std::uint16_t>(s.sample_index - last_.sample_index);
    }
    last_sample_us_ = now_us;
    const Measurement<T> m{Io::fromTenThousandths(s.x), Io::fromTenThousandths(s.y),
                           Io::fromTenThousandths(s.z), Io::fromTenThousandths(s.theta),
                           Io::fromTenThousandths(s.psi)};
    const ControlOutput<T> out = ctl_.update(m, traj_.sampleStep(static_cast<std::int32_t>(step_)));
    // tau_applied comes from the quantised commands below, not from the allocator's forces.
    typename Allocator::Result a;
    (void)alloc_.allocateForces(out.tau, a);

    proto::ThrusterCommandRaw cmd{};
    cmd.sample_index = s.sample_index;
    cmd.count = static_cast<std::uint8_t>(kNumThrusters);
    typename Allocator::Forces applied;
    for (std::size_t i = 0; i < kNumThrusters; ++i) {
      const auto k = Eigen::Index(i);
      const std::int32_t raw = Io::roundClamp(a.force_n(k) * to_raw_[i], proto::kThrusterRawMin,
                                              proto::kThrusterRawMax);
      cmd.cmd[i] = static_cast<std::int16_t>(raw);
      applied(k) = Io::fromInt(raw) * from_raw_[i];
    }
    const Vec5<T> tau_applied = alloc_.produced(applied);
    if (cfg_.observe_applied_thrust) ctl_.setAppliedThrust(tau_applied);

    std::uint16_t f = faults_ & static_cast<std::uint16_t>(
                                    ~(proto::fault::kDecouplingGuard | proto::fault::kOutputSaturated |
                                      proto::fault::kNonFiniteOutput));
    if (out.status & kStatusPitchGuarded) f |= proto::fault::kDecouplingGuard;
    if (out.status & kStatusNonFinite) f |= proto::fault::kNonFiniteOutput;
    if (a.scale < T(1)) f |= proto::fault::kOutputSaturated;
    faults_ = f;

    last_.sample_index = s.sample_index;
    last_.step = step_;
    last_.output = out;
    last_.tau_applied = tau_applied;
    last_.commands = cmd;
    ++steps_run_;
    sendCommands(cmd, now_us);
  }

  void sendCommands(const proto::ThrusterCommandRaw& cmd, std::uint64_t now_us) {
    CanFrame frames[proto::kThrusterFrameMax];
    const std::size_t n = thr_enc_.encode(cmd, frames);
    for (std::size_t i = 0; i < n; ++i) push(frames[i], now_us);
  }

  void sendStatus(std::uint64_t now_us) {
    proto::ControllerStatus st;
    st.mode = mode_;
    st.faults = faults();
    st.sample_index = last_.sample_index;
    const std::uint64_t age = cfg_.period_us == 0 ? 0 : (now_us - last_sample_us_) / cfg_.period_us;
    st.sample_age = static_cast<std::uint8_t>(age > 255 ? 255 : age);
    CanFrame f;
    status_enc_.encodeStatus(st, f);
    // The "error seen" flags are cleared only once a status frame carrying them has left.
    if (push(f, now_us)) reported_ = assembler_.counters();
  }

  bool push(const CanFrame& f, std::uint64_t now_us) {
    if (bus_.push(now_us + cfg_.period_us, f) == hal::PushResult::Accepted) return true;
    ++tx_failures_;
    faults_ |= proto::fault::kTxOverflow;
    return false;
  }

  /// Error kinds whose counters moved since the last status frame.
  std::uint16_t errorFaults() const {
    const proto::ErrorCounters& c = assembler_.counters();
    std::uint16_t f = 0;
    if (c.crc != reported_.crc) f |= proto::fault::kCrcErrorSeen;
    if (c.counter != reported_.counter) f |= proto::fault::kCounterErrorSeen;
    if (c.length != reported_.length) f |= proto::fault::kLengthErrorSeen;
    if (c.range != reported_.range) f |= proto::fault::kRangeErrorSeen;
    if (c.mismatch != reported_.mismatch || c.incomplete != reported_.incomplete)
      f |= proto::fault::kMismatchSeen;
    return f;
  }

  hal::ICanBus& bus_;
  TaskConfig<T> cfg_;
  TrackingController<T> ctl_;
  HelixTrajectory<T> traj_;
  Allocator alloc_;
  T to_raw_[kNumThrusters]{};
  T from_raw_[kNumThrusters]{};
  proto::SensorSampleAssembler assembler_;
  proto::ThrusterCommandEncoder thr_enc_;
  proto::StatusEncoder status_enc_;
  proto::ErrorCounters reported_{};
  proto::Mode mode_ = proto::Mode::Stopped;
  std::uint16_t faults_ = 0;
  StepInfo<T> last_{};
  std::uint32_t step_ = 0;
  bool have_index_ = false;
  std::uint64_t last_sample_us_ = 0;
  std::uint64_t last_zero_us_ = 0;
  std::uint64_t last_status_us_ = 0;
  std::uint64_t last_errors_us_ = 0;
  std::uint32_t steps_run_ = 0;
  std::uint32_t tx_failures_ = 0;
};

}  // namespace auv::app
