// SPDX-License-Identifier: Apache-2.0
// The control task of the vehicle's controller: wait for a complete navigation sample on the
// bus, run one control step, send the thruster commands and, when due, the status frames.
//
// The same class runs everywhere: on the MCU, in auv-ctl over SocketCAN, and in auv-sim over
// the in-memory bus, so there is one path from sensor frame to thruster frame.
//
// Per complete sample (onFrame()):
//   1. freshness (freshness.hpp, the rules in one place): only a sample newer than the last
//      one acted on, consistent with the controller's clock and not late is acted on; the
//      reference step comes from the clock and the index step, never from the index alone.
//      Stale, late and replayed samples are dropped and counted (frames outside the index
//      window by the assembler, counters(); samples by the task, navHealth(); fault bits
//      kStaleSampleSeen / kLateSampleSeen);
//   2. TrackingController::update() -> tau, the observers predicting across any lost samples
//      with the elapsed periods;
//   3. thrust allocation with direction-keeping saturation -> thruster forces;
//   4. quantise to the bus's int16 commands; the forces those commands really produce give
//      tau_applied, reported to the controller so the observers see what the plant gets;
//   5. push the ThrCmd frames (deadline: one period).
// Bad frames are dropped and counted by the assembler (never acted upon).
//
// Failsafe (onTick()): no fresh sample for sensor_timeout_periods periods while running ->
// mode Failsafe, zero commands every period (each set numbered after the last set sent), fault
// kSensorTimeout. The observers are carried across the outage: predicted over the periods the
// thrusters held the last command, then with zero thrust. A fresh sample within
// coast_max_periods of the last continues from that prediction; after a longer outage, or from
// a restarted navigation node, the observers restart from the measurement and the reference
// rate with their disturbance estimates kept (TrackingController::resume): no thrust kick from
// stale estimates. A CtrlStatus frame goes out at once on every mode change.
//
// Supervision (supervisor.hpp, docs/supervision.md): the task drives the thrusters only while
// armed by the supervisor (SupCmd frames, which are also its heartbeat). Until then complete
// samples are only kept: an Arm accepted while the newest one is fresh (at most one period old)
// and not yet acted on runs that sample's step at once, as the first step of the trajectory
// (in lockstep the arm command comes in the same instant as sample 0, so the first command
// still answers sample 0 at t = 0). Disarm, Stop and a heartbeat failsafe send a zero set in
// the same call and every period after (never a held command); Hold flies on the last
// reference with zero rates. Every answer and change goes out at once in CtrlArm, and every
// 100 ms. Mode in CtrlStatus: Init while disarmed, Running / Failsafe (navigation) while armed
// or holding, Stopped for a commanded stop (or a configuration rejected at start), Failsafe for
// a supervisor failsafe.
//
// Missions (mission_link.hpp, docs/missions.md): the reference is the mission uploaded over the
// bus (MisData, answered on MisAck), validated and started by the supervisor; arming is refused
// (MissionInvalid) until then, and a mission or start completed while flying is refused, so the
// reference of a flying vehicle never jumps. The mission's time is the task's step count since
// the accepted Arm (the controller's clock, never a sender's index). A configuration without
// require_mission flies TaskConfig::reference instead (benches and recordings only).
//
// Parameters (param_server.hpp, docs/parameters.md): ParamReq frames are answered at once; a
// committed set is applied in onTick(), which never runs inside a step, so every step sees all
// of a set or none of it; the parts of the task built from the changed fields follow in the same
// call (the laws' gains in flight, the freshness rules, and, disarmed only, the observers and
// the thruster scaling). Telemetry (auv/core/telemetry.hpp): in onTick(), the set of the last
// step every telemetry_period_us while steps run.
//
// Time: every call takes now_us from the caller's clock (the task reads none). In lockstep
// simulation the caller passes the sample's own time, which makes a run deterministic.
// No heap, no exceptions; every call is bounded.
//
// The class and its frame handlers are here; the control step's members are defined in
// control_task_step.hpp and the sending in control_task_send.hpp, both included at the end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>

#include "auv/app/mission_link.hpp"
#include "auv/app/param_server.hpp"
#include "auv/app/scalar_io.hpp"
#include "auv/app/supervisor.hpp"
#include "auv/app/task_config.hpp"
#include "auv/app/task_store.hpp"
#include "auv/app/telemetry_source.hpp"
#include "auv/core/paper_params.hpp"
#include "auv/core/protocol.hpp"
#include "auv/core/protocol_sup.hpp"
#include "auv/core/tracking_controller.hpp"
#include "auv/core/trajectory.hpp"
#include "auv/core/vehicle.hpp"
#include "auv/hal/can.hpp"

namespace auv::app {

/// What the navigation link did since start (saturating counters), for the samples the task
/// itself drops. A frame whose index the freshness window rejects (stale, replayed or ahead of
/// the clock) never completes a sample: the assembler drops and counts it, per frame, in
/// ErrorCounters::stale; a sample repeating the last index, in ErrorCounters::repeated_index.
struct NavHealth {
  std::uint32_t late_samples = 0;      ///< complete samples dropped as late
  std::uint32_t restart_candidates = 0;///< samples counted towards a navigation restart
  std::uint32_t restarts = 0;          ///< navigation restarts recognised
  /// Samples taken for a stuck source (reject_frozen_data): the same index again, or the last
  /// sample's five values under a fresh index.
  std::uint32_t frozen_samples = 0;
  std::uint32_t lost_samples = 0;      ///< samples never received between two acted on
  std::uint32_t failsafe_entries = 0;
  std::uint32_t failsafe_periods = 0;  ///< zero command sets sent in failsafe
  std::uint16_t last_latency_periods = 0;
  std::uint16_t max_latency_periods = 0;  ///< of the samples acted on or dropped as late
};

/// What the last control step did (for logs and tests).
template <class T>
struct StepInfo {
  std::uint16_t sample_index = 0;
  std::uint16_t latency_periods = 0;  ///< how late the sample was on the controller's clock
  std::uint32_t step = 0;  ///< reference step: reference time = step * period from the first sample
  std::uint32_t gap_periods = 0;      ///< steps since the step before (1 when none was lost)
  ControlOutput<T> output{};
  /// The step's reference: r (the held point in Hold, with no rate and no acceleration), rd,
  /// rdd. Before the first step, the trajectory's first sample.
  ReferenceSample<T> reference{};
  Vec5<T> tau_applied = Vec5<T>::Zero();
  proto::ThrusterCommandRaw commands{};
};

template <class T>
class ControlTask {
 public:
  using Allocator = typename ThrusterStage<T>::Allocator;

  /// store: the task's cold storage (task_store.hpp), built from the configuration the task
  /// starts with; it must outlive the task and serve no other task.
  ControlTask(hal::ICanBus& bus, TaskStore<T>& store)
      : bus_(bus),
        fresh_(freshnessOf(store.cfg)),
        assembler_(maxCounterStep(freshnessOf(store.cfg))),
        params_(store.params),
        sup_(store.cfg.supervision),
        ctl_(store.cfg.controller),
        cfg_(store.cfg),
        thr_(store.thrusters),
        traj_(store.traj),
        mission_(store.mission) {
    last_.reference = traj_.sampleStep(0);
  }

  ControlTask(const ControlTask&) = delete;
  ControlTask& operator=(const ControlTask&) = delete;

  /// Configures the allocator and the bus filters. False if the vehicle description, the
  /// freshness or the supervision parameters are bad (the task then stays Stopped, sends zero
  /// commands and refuses to arm with ConfigInvalid) or the filters cannot be set.
  [[nodiscard]] bool start(std::uint64_t now_us) {
    last_status_us_ = now_us;
    last_errors_us_ = now_us;
    last_arm_us_ = now_us;
    last_tlm_us_ = now_us;
    mode_ = proto::Mode::Stopped;
    config_valid_ = false;
    sup_.reset(now_us);
    if (validate(freshnessOf(cfg_)) != FreshnessError::kOk) return false;
    if (!validSupervisor(cfg_.supervision)) return false;
    // Without a supervisor nobody could upload the mission arming would wait for.
    if (cfg_.require_mission && !cfg_.supervision.require_arming) return false;
    if (!configureThrusters()) return false;
    const hal::CanFilter nav{proto::info(proto::Message::NavPosX).can_id, 0x7FCU, false};
    const hal::CanFilter sup{proto::info(proto::Message::SupCmd).can_id, 0x7FFU, false};
    const hal::CanFilter mis{mission::kMisDataCanId, 0x7FFU, false};
    const hal::CanFilter par{proto::kParamReqCanId, 0x7FFU, false};
    const hal::CanFilter filters[4] = {nav, sup, mis, par};
    if (bus_.setFilters(filters, 4) != hal::FilterResult::Ok) return false;
    mode_ = proto::Mode::Init;
    config_valid_ = true;
    return true;
  }

  /// Feeds one received frame. Returns true if a step ran: the frame completed a fresh sample
  /// while armed, or it was an accepted Arm that ran the newest sample's step at once.
  bool onFrame(const CanFrame& frame, std::uint64_t now_us) {
    if (frame.id == proto::info(proto::Message::SupCmd).can_id) {
      if (!onSupervisorFrame(frame, now_us)) return false;
      runArmStep(now_us);
      return true;
    }
    if (MissionLink<T>::handles(frame.id) || frame.id == proto::kParamReqCanId) {
      onLinkFrame(frame, now_us);
      return false;
    }
    if (!config_valid_) return false;
    std::uint16_t base = 0;
    std::uint16_t ahead = 0;
    // One reading of the clock for the window and the classification: nothing between them
    // accepts a sample.
    const SampleFreshness::ClockReading clock = fresh_.read(now_us);
    if (sup_.flying() && fresh_.indexWindow(clock, base, ahead)) {
      assembler_.setIndexWindow(base, ahead);
    } else {
      assembler_.clearIndexWindow();
    }
    (void)assembler_.push(frame);
    if (assembler_.takeRepeatedSample() && cfg_.reject_frozen_data) stuckSource(now_us);
    proto::NavSampleRaw s;
    if (!assembler_.popSample(s)) return false;
    if (!sup_.flying()) {
      // Kept for the pre-arm check and for the first step at arming.
      pending_ = s;
      pending_us_ = now_us;
      have_pending_ = true;
      return false;
    }
    const SampleDecision d = fresh_.classify(s.sample_index, clock);
    if (cfg_.reject_frozen_data && !d.first && sameValues(s, last_raw_) &&
        (d.verdict == SampleVerdict::kFresh || d.verdict == SampleVerdict::kLate)) {
      health_seen_ |= proto::fault::kStaleSampleSeen;
      stuckSource(now_us);
      return false;
    }
    switch (d.verdict) {
      case SampleVerdict::kStale:
        // Not reached while the window is set (freshness.hpp, rule 2): its frames were dropped
        // in push(). Kept so that every verdict drops its sample.
        health_seen_ |= proto::fault::kStaleSampleSeen;
        return false;
      case SampleVerdict::kLate:
        saturatingAdd(health_.late_samples, 1U);
        health_seen_ |= proto::fault::kLateSampleSeen;
        noteLatency(d.latency_periods);
        return false;
      case SampleVerdict::kRestartPending:
        saturatingAdd(health_.restart_candidates, 1U);
        health_seen_ |= proto::fault::kStaleSampleSeen;
        return false;
      case SampleVerdict::kFresh:
      case SampleVerdict::kRestarted:
        break;
    }
    runStep(s, d, now_us);
    return true;
  }

  /// Housekeeping; call at least once per period. Detects the sensor timeout, keeps sending
  /// zero commands in failsafe, and sends the status frames when due.
  void onTick(std::uint64_t now_us) {
    applyParameters(now_us);
    CanFrame ack;
    if (mission_.poll(now_us, ack)) (void)push(ack, now_us);
    const Transition t = sup_.update(now_us);
    if (t != Transition::kNone && afterTransition(t, now_us)) runArmStep(now_us);
    if (mode_ == proto::Mode::Running && fresh_.timedOut(now_us)) enterFailsafe(now_us);
    // Zero sets every period in failsafe and stop, and once disarmed after flying (the
    // thrusters would otherwise hold the last command).
    const bool zeroing = mode_ == proto::Mode::Failsafe || mode_ == proto::Mode::Stopped;
    const bool disarmed_after_flying = mode_ == proto::Mode::Init && armed_once_ && !sup_.flying();
    if ((zeroing && now_us - last_zero_us_ >= cfg_.period_us) ||
        (disarmed_after_flying && now_us >= last_zero_us_ + cfg_.period_us)) {
      sendZero(now_us);
    }
    if (now_us - last_status_us_ >= cfg_.status_period_us) sendStatus(now_us);
    if (now_us - last_errors_us_ >= cfg_.errors_period_us) {
      last_errors_us_ = now_us;
      CanFrame f;
      status_enc_.encodeErrors(assembler_.counters(), f);
      push(f, now_us);
    }
    if (cfg_.supervision.require_arming && now_us - last_arm_us_ >= cfg_.status_period_us) sendArm(now_us);
    if (cfg_.telemetry_period_us != 0U && steps_run_ != telemetry_steps_ &&
        now_us - last_tlm_us_ >= cfg_.telemetry_period_us) {
      sendTelemetry(now_us);
    }
  }

  proto::Mode mode() const { return mode_; }
  const Supervisor& supervisor() const { return sup_; }
  /// The pre-arm checks as they stand at now_us.
  PreArmChecks preArmChecks(std::uint64_t now_us) const {
    PreArmChecks c;
    c.nav_fresh = have_pending_ && now_us - pending_us_ <= cfg_.period_us;
    c.config_valid = config_valid_;
    c.mission_valid = missionValid();
    return c;
  }
  /// The mission pre-arm check: a mission uploaded, validated and started (mission_link.hpp);
  /// always true when the task flies its configured helix (require_mission false).
  bool missionValid() const { return !cfg_.require_mission || mission_.ready(); }
  const MissionLink<T>& mission() const { return mission_; }
  const ParamServer<T>& parameters() const { return params_; }
  /// The configuration in force (parameters applied so far included).
  const TaskConfig<T>& config() const { return cfg_; }
  std::uint16_t faults() const { return faults_ | errorFaults(); }
  const proto::ErrorCounters& counters() const { return assembler_.counters(); }
  const StepInfo<T>& lastStep() const { return last_; }
  const NavHealth& navHealth() const { return health_; }
  const SampleFreshness& freshness() const { return fresh_; }
  std::uint32_t stepsRun() const { return steps_run_; }
  std::uint32_t txFailures() const { return tx_failures_; }
  const TrackingController<T>& controller() const { return ctl_; }

 private:
  /// A mission or parameter frame, answered when it asks for it. Kept out of line: its
  /// handlers' locals (a mission's validation, a parameter's answer) would otherwise sit in
  /// onFrame's frame under every control step.
  [[gnu::noinline]] void onLinkFrame(const CanFrame& frame, std::uint64_t now_us) {
    CanFrame ack;
    if (MissionLink<T>::handles(frame.id)) {
      if (mission_.onFrame(frame, sup_.flying(), now_us, ack)) (void)push(ack, now_us);
    } else if (params_.onFrame(frame, cfg_, sup_.flying(), now_us, ack)) {
      (void)push(ack, now_us);
    }
  }

  /// A SupCmd frame: the heartbeat, and a new command acted on and answered in CtrlArm.
  /// Returns true for an accepted Arm that owes the newest sample its step: the caller then
  /// runs runArmStep(), which also sends the answer.
  [[gnu::noinline]] bool onSupervisorFrame(const CanFrame& frame, std::uint64_t now_us) {
    if (sup_rx_.push(frame) != proto::FrameStatus::Accepted) return false;
    proto::SupervisorCommand c;
    (void)sup_rx_.pop(c);
    const std::uint32_t answered = sup_.commandsAnswered();
    const Transition t = sup_.onFrame(c, preArmChecks(now_us), now_us);
    const bool step_owed = afterTransition(t, now_us);
    if (sup_.commandsAnswered() != answered && t == Transition::kNone) sendArm(now_us);
    return step_owed;
  }

  /// Carries out a transition of the supervisor: the mode, the outputs, the answer. Returns true
  /// if a step is owed (arming on a fresh sample): the answer is then left to runArmStep(),
  /// which must follow, so that the bus sees the step's frames before the answer.
  bool afterTransition(Transition t, std::uint64_t now_us) {
    if (t == Transition::kNone) return false;
    bool step_owed = false;
    const proto::Mode before = mode_;
    switch (sup_.state()) {
      case proto::ArmState::Armed:
        if (t == Transition::kArm) step_owed = arm(now_us);
        break;
      case proto::ArmState::Hold:
        hold_r_ = last_.reference.r;
        break;
      case proto::ArmState::Disarmed:
      case proto::ArmState::Stopped:
      case proto::ArmState::Failsafe:
        if (config_valid_) {
          mode_ = sup_.state() == proto::ArmState::Disarmed
                      ? proto::Mode::Init
                      : (sup_.state() == proto::ArmState::Stopped ? proto::Mode::Stopped : proto::Mode::Failsafe);
        }
        faults_ = static_cast<std::uint16_t>(faults_ & ~proto::fault::kSensorTimeout);
        // Zero thrust within this call, and every period after (onTick); never armed: the
        // thrusters have had no command to hold.
        if (armed_once_) sendZero(now_us);
        break;
    }
    if (step_owed) return true;
    sendArm(now_us);
    if (mode_ != before) sendStatus(now_us);
    return false;
  }

  /// Accepted Arm: the trajectory starts again from its beginning on the newest sample (owed a
  /// step at once when it is fresh and not yet acted on: true), the observers from a reset.
  bool arm(std::uint64_t now_us) {
    armed_once_ = true;
    fresh_.reset();
    assembler_.clearIndexWindow();
    faults_ = static_cast<std::uint16_t>(faults_ & ~proto::fault::kSensorTimeout);
    mode_ = proto::Mode::Init;
    if (!preArmChecks(now_us).nav_fresh) return false;
    have_pending_ = false;
    return true;
  }

  /// The step an accepted Arm owes the newest sample, then the CtrlArm answer. It runs in the
  /// caller of the frame's handler, not inside it: the handler's frame is then never under the
  /// step's, and an Arm's step needs no more stack than any other.
  void runArmStep(std::uint64_t now_us) {
    const SampleDecision d = fresh_.classify(pending_.sample_index, pending_us_);
    runStep(pending_, d, now_us, pending_us_);
    sendArm(now_us);
  }

  void runStep(const proto::NavSampleRaw& s, const SampleDecision& d, std::uint64_t now_us);

  /// acted_us: the time the sample came (now_us, or earlier for the sample an Arm acts on).
  void runStep(const proto::NavSampleRaw& s, const SampleDecision& d, std::uint64_t now_us,
               std::uint64_t acted_us);

  // The step in three parts out of line, and sendStatus() after them rather than inside: the
  // observers' and the law's frames, the allocation's, the frames' encoding and sending, and
  // the status frame's are then never on the stack together.

  /// The first part: the sample taken, the reference, the controller (last_.output).
  [[gnu::noinline]] void controlStep(const proto::NavSampleRaw& s, const SampleDecision& d,
                                     proto::Mode before, std::uint64_t acted_us);

  /// The second part: last_.output.tau allocated and quantised into last_.commands.
  [[gnu::noinline]] void actuateStep(const proto::NavSampleRaw& s, const SampleDecision& d,
                                     proto::Mode before);

  /// Built in place from the returned sample (C++17's guaranteed copy elision): an assignment
  /// would pass its 60 bytes through a temporary in the step's frame.
  void referenceAt(std::uint32_t step, ReferenceSample<T>& out) const;

  /// A committed parameter set, between two steps: written into cfg_ whole (or refused whole)
  /// by the server, then every part of the task built from those fields follows.
  void applyParameters(std::uint64_t now_us) {
    CanFrame ack;
    const ParamApplyResult r = params_.applyPending(cfg_, sup_.flying(), ack);
    if (!r.ack) return;
    if ((r.changed & param_change::kLaws) != 0U) ctl_.setLawGains(cfg_.controller);
    // Refused while flying (parameters.hpp): new observer gains restart the observers, which
    // the next Arm does anyway.
    if ((r.changed & param_change::kObserver) != 0U) ctl_.reconfigure(cfg_.controller);
    if ((r.changed & param_change::kFreshness) != 0U) {
      fresh_.reconfigure(freshnessOf(cfg_));
      assembler_.setMaxDeltaCounter(maxCounterStep(freshnessOf(cfg_)));
    }
    if ((r.changed & param_change::kThrusters) != 0U) configureThrusters();
    (void)push(ack, now_us);
  }

  /// The allocator and the command scaling from cfg_.thrusters. False for a bad description.
  bool configureThrusters() { return thr_.configure(cfg_.thrusters, cfg_.thrust_curve); }

  /// The telemetry set of the last step (its reference, the observers and U after it).
  void sendTelemetry(std::uint64_t now_us);

  [[gnu::noinline]] void enterFailsafe(std::uint64_t now_us) {
    mode_ = proto::Mode::Failsafe;
    faults_ |= proto::fault::kSensorTimeout;
    saturatingAdd(health_.failsafe_entries, 1U);
    // The thrusters held the last command until now; from now on they get zero.
    held_periods_ = fresh_.periodsSinceLast(now_us);
    ctl_.coast(held_periods_);
    ctl_.setAppliedThrust(Vec5<T>::Zero());
    assembler_.resetSequences();
    last_zero_us_ = now_us - cfg_.period_us;
    sendStatus(now_us);
  }

  /// A stuck navigation source's sample (counted): failsafe now rather than after the timeout.
  [[gnu::noinline]] void stuckSource(std::uint64_t now_us) {
    saturatingAdd(health_.frozen_samples, 1U);
    if (mode_ == proto::Mode::Running) enterFailsafe(now_us);
  }

  static bool sameValues(const proto::NavSampleRaw& a, const proto::NavSampleRaw& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z && a.theta == b.theta && a.psi == b.psi;
  }

  void noteLatency(std::uint16_t latency_periods) {
    health_.last_latency_periods = latency_periods;
    if (latency_periods > health_.max_latency_periods) health_.max_latency_periods = latency_periods;
  }

  static void saturatingAdd(std::uint32_t& c, std::uint32_t n) {
    c = c > 0xFFFFFFFFU - n ? 0xFFFFFFFFU : c + n;
  }

  /// One zero set (the numbering rule of onTick).
  [[gnu::noinline]] void sendZero(std::uint64_t now_us);

  [[gnu::noinline]] void sendArm(std::uint64_t now_us);

  /// The third part: the commands as ThrCmd frames.
  [[gnu::noinline]] void sendCommands(const proto::ThrusterCommandRaw& cmd, std::uint64_t now_us);

  // Out of line: a step sends status only when the mode changes, and its locals would
  // otherwise sit in runStep's frame on every step.
  [[gnu::noinline]] void sendStatus(std::uint64_t now_us);

  bool push(const CanFrame& f, std::uint64_t now_us);
  /// push() with the deadline already computed (now + one period).
  bool pushBy(const CanFrame& f, std::uint64_t deadline_us);

  /// The "seen" bits of every drop counted since the last status frame left: the frames'
  /// (the assembler's counters().seen) and the samples' (health_seen_). Kept as bits where the
  /// drop is counted: a counter at its limit still raises its bit.
  std::uint16_t errorFaults() const;

  // Member order: what every step touches first, so that it lies within the short load/store
  // offsets of the target (Thumb-2 VLDR/VSTR reach 1020 bytes); the references into the
  // cold storage last.
  hal::ICanBus& bus_;
  StepInfo<T> last_{};
  proto::Mode mode_ = proto::Mode::Stopped;
  std::uint16_t faults_ = 0;
  std::uint16_t last_sent_index_ = 0;
  /// The fault::k*Seen bits of the samples health_ counted as dropped (stale, late, restart
  /// candidates, frozen) since the last status frame left; the frames' are the assembler's.
  std::uint16_t health_seen_ = 0;
  bool have_pending_ = false;         ///< pending_ is there and not acted on
  bool config_valid_ = false;         ///< start() accepted the configuration
  bool armed_once_ = false;           ///< zero sets are due when not flying (the ESCs hold)
  proto::CtrlArmEncoder arm_enc_;
  std::uint32_t steps_run_ = 0;
  std::uint32_t tx_failures_ = 0;
  std::uint32_t held_periods_ = 0;
  std::uint32_t telemetry_steps_ = 0;  ///< steps_run_ at the last telemetry set
  std::uint64_t last_zero_us_ = 0;
  std::uint64_t last_status_us_ = 0;
  std::uint64_t last_errors_us_ = 0;
  std::uint64_t last_arm_us_ = 0;
  std::uint64_t last_tlm_us_ = 0;
  std::uint64_t pending_us_ = 0;
  SampleFreshness fresh_;
  proto::SensorSampleAssembler assembler_;
  proto::ThrusterCommandEncoder thr_enc_;
  NavHealth health_{};
  proto::NavSampleRaw last_raw_{};
  // One word of the cold storage's references here, where the Supervisor's 8-byte alignment
  // would leave four bytes of padding (the task is at its 1 KiB budget,
  // kControlTaskBudgetBytes).
  ParamServer<T>& params_;
  Supervisor sup_;
  TrackingController<T> ctl_;
  proto::StatusEncoder status_enc_;
  proto::SupCmdReceiver sup_rx_;
  proto::tlm::TelemetryEncoder tlm_enc_;  // bytes beside bytes: no padding before pending_
  proto::NavSampleRaw pending_{};     ///< newest complete sample while not flying (at pending_us_)
  Vec5<T> hold_r_ = Vec5<T>::Zero();  ///< the held position in Hold
  // The cold storage (task_store.hpp), through references: a step reads a few of its words
  // (the parameter server's reference is above, before sup_).
  TaskConfig<T>& cfg_;
  ThrusterStage<T>& thr_;
  const HelixTrajectory<T>& traj_;
  MissionLink<T>& mission_;
};

/// The task's own RAM on a 32-bit target (float or Q16.16), in bytes: the hot state a step
/// touches, meant to fit a small core-coupled RAM beside the stack (docs/architecture.md,
/// porting); what is constant between two configurations lives in the TaskStore. Checked at
/// compile time for every 32-bit build (instantiate.cpp); a 64-bit host's references are wider.
inline constexpr std::size_t kControlTaskBudgetBytes = 1024;

}  // namespace auv::app

// The member definitions of the step and of the sending, one concern a file.
#include "auv/app/control_task_send.hpp"
#include "auv/app/control_task_step.hpp"
