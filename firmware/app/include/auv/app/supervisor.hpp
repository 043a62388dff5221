// SPDX-License-Identifier: Apache-2.0
// The arming state machine of the controller: what the supervisor (the mission computer,
// SupCmd frames) may command, the pre-arm checks, and the supervision of its heartbeat.
// docs/supervision.md has the same table with the reasons; every transition has a test
// (tests/app/test_supervisor.cpp).
//
// States (proto::ArmState): Disarmed (zero thrust; the start state), Armed (the controller
// flies its trajectory), Hold (the controller holds position at the last reference), Stopped
// (commanded stop, zero thrust, latched), Failsafe (supervisor lost, zero thrust, latched).
//
//   transition         from                        event              guard            to
//   kArm               Disarmed                    Arm                checks pass      Armed
//   kArmRefused        Disarmed                    Arm                a check fails    Disarmed
//   kDisarm            Armed, Hold                 Disarm                              Disarmed
//   kStop              Disarmed, Armed, Hold,      Stop                                Stopped
//                      Failsafe
//   kClearStop         Stopped                     Disarm                              Disarmed
//   kHoldRequest       Armed                       Hold                                Hold
//   kHeartbeatHold     Armed                       heartbeat timeout  action Hold      Hold
//   kHeartbeatFailsafe Armed, Hold                 heartbeat timeout  action Failsafe  Failsafe
//   kClearFailsafe     Failsafe                    Disarm                              Disarmed
//
// Every other (state, command) pair changes no state: Arm while Armed or Hold and Disarm while
// Disarmed are accepted as no-ops; Arm while Stopped or Failsafe is refused (ArmRefusal::Stopped,
// ::Failsafe: disarm first, so a latched stop is never left by a repeated arm); Hold while not
// Armed or Hold is refused (NotArmed). A heartbeat timeout while Disarmed or Stopped only sets
// heartbeatLost(); in Hold with action Hold it changes nothing more. A heartbeat that comes back
// clears heartbeatLost() but never leaves Hold or Failsafe by itself: the supervisor decides.
//
// Pre-arm checks (PreArmChecks, in this order, the first failing one is the reason): a valid
// configuration, fresh navigation, a valid mission. Time is the caller's now_us; the class
// reads no clock. No heap; every call O(1).
#pragma once

#include <cstdint>

#include "auv/core/protocol_sup.hpp"

namespace auv::app {

/// What a heartbeat timeout does while armed (docs/supervision.md, Heartbeat).
enum class HeartbeatAction : std::uint8_t {
  kHold,      ///< hold position at the last reference (stays powered, keeps station)
  kFailsafe,  ///< zero thrust, latched until Disarm
};

struct SupervisorConfig {
  /// False: no supervisor on this bus; the task starts Armed and never checks a heartbeat (a
  /// bench replaying navigation-only recordings). True on a vehicle.
  bool require_arming = true;
  /// Heartbeat timeout: no valid SupCmd frame for this long is a fault. > 0.
  std::uint32_t heartbeat_timeout_us = 2000000;
  HeartbeatAction heartbeat_action = HeartbeatAction::kHold;
};

/// False if the configuration cannot be run: a zero heartbeat timeout.
[[nodiscard]] constexpr bool validSupervisor(const SupervisorConfig& c) {
  return !c.require_arming || c.heartbeat_timeout_us > 0U;
}

struct PreArmChecks {
  bool nav_fresh = false;      ///< a complete navigation sample within the last period
  bool config_valid = false;   ///< the task started with its configuration
  bool mission_valid = false;  ///< a trajectory to fly (the mission hook)
};

enum class Transition : std::uint8_t {
  kNone,  ///< no state change
  kArm,
  kArmRefused,
  kDisarm,
  kStop,
  kClearStop,
  kHoldRequest,
  kHeartbeatHold,
  kHeartbeatFailsafe,
  kClearFailsafe,
};

class Supervisor {
 public:
  using State = proto::ArmState;
  using Command = proto::SupCommand;
  using Refusal = proto::ArmRefusal;

  explicit Supervisor(const SupervisorConfig& c) : c_(c) { reset(0); }

  /// Back to the start state at now_us: Disarmed (Armed without require_arming), no command
  /// answered, the heartbeat counted from now_us.
  void reset(std::uint64_t now_us) {
    state_ = c_.require_arming ? State::Disarmed : State::Armed;
    answered_ = Command::None;
    refusal_ = Refusal::None;
    sequence_ = 0;
    have_sequence_ = false;
    last_heartbeat_us_ = now_us;
    heartbeat_lost_ = false;
  }

  /// How far ahead of the last sequence answered a new command's sequence may be (modulo 256).
  static constexpr std::uint8_t kMaxSequenceAhead = 127;

  /// A valid SupCmd frame at now_us: the heartbeat, and its command if its sequence is ahead of
  /// the last one answered by 1..kMaxSequenceAhead (the first command's always is; a supervisor
  /// that restarts continues from CtrlArm.AnsweredSeq). Returns the transition taken (kNone for a repeat, a
  /// heartbeat only, or a no-op command).
  Transition onFrame(const proto::SupervisorCommand& f, const PreArmChecks& checks, std::uint64_t now_us) {
    last_heartbeat_us_ = now_us;
    heartbeat_lost_ = false;
    if (!c_.require_arming || f.command == Command::None) return Transition::kNone;
    if (have_sequence_) {
      // Only a sequence ahead of the last one answered (1..127 modulo 256): a repeat, or an old
      // frame replayed (whose alive counter any forward step would pass), changes nothing.
      const auto ahead = static_cast<std::uint8_t>(f.sequence - sequence_);
      if (ahead == 0U || ahead > kMaxSequenceAhead) return Transition::kNone;
    }
    have_sequence_ = true;
    ++commands_answered_;
    sequence_ = f.sequence;
    answered_ = f.command;
    refusal_ = Refusal::None;
    return apply(f.command, checks);
  }

  /// Heartbeat supervision; call once per period. Returns the transition taken.
  Transition update(std::uint64_t now_us) {
    if (!c_.require_arming || heartbeat_lost_ || heartbeatAgeUs(now_us) < c_.heartbeat_timeout_us) {
      return Transition::kNone;
    }
    heartbeat_lost_ = true;
    if (c_.heartbeat_action == HeartbeatAction::kFailsafe && (state_ == State::Armed || state_ == State::Hold)) {
      state_ = State::Failsafe;
      return Transition::kHeartbeatFailsafe;
    }
    if (c_.heartbeat_action == HeartbeatAction::kHold && state_ == State::Armed) {
      state_ = State::Hold;
      return Transition::kHeartbeatHold;
    }
    return Transition::kNone;
  }

  State state() const { return state_; }
  /// The controller acts (Armed or Hold).
  bool flying() const { return state_ == State::Armed || state_ == State::Hold; }
  Command answered() const { return answered_; }
  Refusal refusal() const { return refusal_; }
  std::uint8_t sequence() const { return sequence_; }
  /// Commands acted on (new sequence numbers) since construction; wraps.
  std::uint32_t commandsAnswered() const { return commands_answered_; }
  bool heartbeatLost() const { return heartbeat_lost_; }
  std::uint64_t heartbeatAgeUs(std::uint64_t now_us) const {
    return now_us > last_heartbeat_us_ ? now_us - last_heartbeat_us_ : 0U;
  }
  const SupervisorConfig& config() const { return c_; }

 private:
  Transition apply(Command c, const PreArmChecks& checks) {
    switch (c) {
      case Command::Arm: return arm(checks);
      case Command::Disarm:
        switch (state_) {
          case State::Armed:
          case State::Hold: return to(State::Disarmed, Transition::kDisarm);
          case State::Stopped: return to(State::Disarmed, Transition::kClearStop);
          case State::Failsafe: return to(State::Disarmed, Transition::kClearFailsafe);
          case State::Disarmed: break;
        }
        return Transition::kNone;
      case Command::Stop:
        return state_ == State::Stopped ? Transition::kNone : to(State::Stopped, Transition::kStop);
      case Command::Hold:
        if (state_ == State::Armed) return to(State::Hold, Transition::kHoldRequest);
        if (state_ != State::Hold) refusal_ = Refusal::NotArmed;
        return Transition::kNone;
      case Command::None: break;
    }
    return Transition::kNone;
  }

  Transition arm(const PreArmChecks& checks) {
    switch (state_) {
      case State::Armed:
      case State::Hold: return Transition::kNone;
      case State::Stopped: refusal_ = Refusal::Stopped; return Transition::kNone;
      case State::Failsafe: refusal_ = Refusal::Failsafe; return Transition::kNone;
      case State::Disarmed: break;
    }
    if (!checks.config_valid) refusal_ = Refusal::ConfigInvalid;
    else if (!checks.nav_fresh) refusal_ = Refusal::NavNotFresh;
    else if (!checks.mission_valid) refusal_ = Refusal::MissionInvalid;
    else return to(State::Armed, Transition::kArm);
    return Transition::kArmRefused;
  }

  Transition to(State s, Transition t) {
    state_ = s;
    return t;
  }

  SupervisorConfig c_;
  State state_ = State::Disarmed;
  Command answered_ = Command::None;
  Refusal refusal_ = Refusal::None;
  std::uint8_t sequence_ = 0;
  bool have_sequence_ = false;
  std::uint64_t last_heartbeat_us_ = 0;
  bool heartbeat_lost_ = false;
  std::uint32_t commands_answered_ = 0;
};

}  // namespace auv::app
