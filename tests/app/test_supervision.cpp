// SPDX-License-Identifier: Apache-2.0
// Arming and supervision (firmware/app supervisor.hpp, docs/supervision.md): the state machine
// transition by transition, then ControlTask armed, disarmed, stopped and held through SupCmd
// frames built byte by byte from the catalogue, its answers decoded from CtrlArm as a
// supervisor would (CtrlArmReceiver), its commands as an ESC would.
#include <cstdint>

#include "auv/app/supervisor.hpp"
#include "auv/core/protocol_sup.hpp"
#include "task_rig.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv;
using namespace auv::testing;
using app::HeartbeatAction;
using app::PreArmChecks;
using app::Supervisor;
using app::SupervisorConfig;
using app::Transition;
using proto::ArmRefusal;
using proto::ArmState;
using proto::SupCommand;

namespace {

constexpr std::uint64_t kTimeoutUs = 1000000;

SupervisorConfig cfgWith(HeartbeatAction a) {
  SupervisorConfig c;
  c.require_arming = true;
  c.heartbeat_timeout_us = kTimeoutUs;
  c.heartbeat_action = a;
  return c;
}

PreArmChecks allPass() { return PreArmChecks{true, true, true}; }

/// A machine in state s, reached through the named transitions, at t = 0.
struct Machine {
  explicit Machine(HeartbeatAction a = HeartbeatAction::kHold) : sup(cfgWith(a)) {}
  Transition cmd(SupCommand c, const PreArmChecks& checks = allPass(), std::uint64_t now_us = 0) {
    return sup.onFrame(proto::SupervisorCommand{c, ++seq}, checks, now_us);
  }
  Supervisor sup;
  std::uint8_t seq = 0;
};

}  // namespace

TEST_GROUP(SupervisorMachine){};

TEST(SupervisorMachine, StartsDisarmedWithNothingAnswered) {
  Machine m;
  CHECK(ArmState::Disarmed == m.sup.state());
  CHECK_FALSE(m.sup.flying());
  CHECK(SupCommand::None == m.sup.answered());
  CHECK(ArmRefusal::None == m.sup.refusal());
}

TEST(SupervisorMachine, WithoutRequireArmingStartsArmedAndIgnoresCommands) {
  SupervisorConfig c = cfgWith(HeartbeatAction::kFailsafe);
  c.require_arming = false;
  Supervisor s(c);
  CHECK(ArmState::Armed == s.state());
  CHECK(Transition::kNone == s.onFrame({SupCommand::Stop, 1}, allPass(), 0));
  CHECK(Transition::kNone == s.update(10 * kTimeoutUs));
  CHECK(ArmState::Armed == s.state());
}

TEST(SupervisorMachine, ArmWithChecksPassingArms) {
  Machine m;
  CHECK(Transition::kArm == m.cmd(SupCommand::Arm));
  CHECK(ArmState::Armed == m.sup.state());
  CHECK(m.sup.flying());
  CHECK(ArmRefusal::None == m.sup.refusal());
}

TEST(SupervisorMachine, ArmRefusedForTheFirstFailingCheckInOrder) {
  Machine m;
  CHECK(Transition::kArmRefused == m.cmd(SupCommand::Arm, PreArmChecks{false, false, false}));
  CHECK(ArmRefusal::ConfigInvalid == m.sup.refusal());
  CHECK(Transition::kArmRefused == m.cmd(SupCommand::Arm, PreArmChecks{false, true, false}));
  CHECK(ArmRefusal::NavNotFresh == m.sup.refusal());
  CHECK(Transition::kArmRefused == m.cmd(SupCommand::Arm, PreArmChecks{true, true, false}));
  CHECK(ArmRefusal::MissionInvalid == m.sup.refusal());
  CHECK(ArmState::Disarmed == m.sup.state());
  CHECK(Transition::kArm == m.cmd(SupCommand::Arm));
  CHECK(ArmRefusal::None == m.sup.refusal());
}

TEST(SupervisorMachine, DisarmFromArmedAndFromHold) {
  Machine m;
  (void)m.cmd(SupCommand::Arm);
  CHECK(Transition::kDisarm == m.cmd(SupCommand::Disarm));
  CHECK(ArmState::Disarmed == m.sup.state());
  (void)m.cmd(SupCommand::Arm);
  CHECK(Transition::kHoldRequest == m.cmd(SupCommand::Hold));
  CHECK(ArmState::Hold == m.sup.state());
  CHECK(Transition::kDisarm == m.cmd(SupCommand::Disarm));
  CHECK(ArmState::Disarmed == m.sup.state());
}

TEST(SupervisorMachine, StopFromEveryOtherStateAndLatchesUntilDisarm) {
  for (int from = 0; from < 4; ++from) {
    Machine m(HeartbeatAction::kFailsafe);
    if (from >= 1) (void)m.cmd(SupCommand::Arm);
    if (from == 2) (void)m.cmd(SupCommand::Hold);
    if (from == 3) CHECK(Transition::kHeartbeatFailsafe == m.sup.update(kTimeoutUs));
    CHECK(Transition::kStop == m.cmd(SupCommand::Stop, allPass(), kTimeoutUs));
    CHECK(ArmState::Stopped == m.sup.state());
    CHECK(Transition::kNone == m.cmd(SupCommand::Stop, allPass(), kTimeoutUs));
    CHECK(Transition::kNone == m.cmd(SupCommand::Arm, allPass(), kTimeoutUs));
    CHECK(ArmRefusal::Stopped == m.sup.refusal());
    CHECK(Transition::kNone == m.cmd(SupCommand::Hold, allPass(), kTimeoutUs));
    CHECK(ArmRefusal::NotArmed == m.sup.refusal());
    CHECK(ArmState::Stopped == m.sup.state());
    CHECK(Transition::kClearStop == m.cmd(SupCommand::Disarm, allPass(), kTimeoutUs));
    CHECK(ArmState::Disarmed == m.sup.state());
  }
}

TEST(SupervisorMachine, HoldOnlyWhileArmed) {
  Machine m;
  CHECK(Transition::kNone == m.cmd(SupCommand::Hold));
  CHECK(ArmRefusal::NotArmed == m.sup.refusal());
  CHECK(ArmState::Disarmed == m.sup.state());
  (void)m.cmd(SupCommand::Arm);
  CHECK(Transition::kHoldRequest == m.cmd(SupCommand::Hold));
  CHECK(Transition::kNone == m.cmd(SupCommand::Hold));  // already holding: accepted, no change
  CHECK(ArmRefusal::None == m.sup.refusal());
}

TEST(SupervisorMachine, ArmWhileFlyingAndDisarmWhileDisarmedAreNoOps) {
  Machine m;
  CHECK(Transition::kNone == m.cmd(SupCommand::Disarm));
  CHECK(ArmState::Disarmed == m.sup.state());
  (void)m.cmd(SupCommand::Arm);
  CHECK(Transition::kNone == m.cmd(SupCommand::Arm, PreArmChecks{false, false, false}));
  CHECK(ArmState::Armed == m.sup.state());
  CHECK(ArmRefusal::None == m.sup.refusal());
}

TEST(SupervisorMachine, OnlyASequenceAheadOfTheLastAnsweredIsActedOn) {
  Machine m;
  CHECK(Transition::kArm == m.sup.onFrame({SupCommand::Arm, 250}, allPass(), 0));  // first: any
  CHECK(Transition::kNone == m.sup.onFrame({SupCommand::Disarm, 249}, allPass(), 0));  // behind
  CHECK(Transition::kNone == m.sup.onFrame({SupCommand::Disarm, 123}, allPass(), 0));  // 129 ahead
  CHECK(ArmState::Armed == m.sup.state());
  CHECK(Transition::kDisarm == m.sup.onFrame({SupCommand::Disarm, 121}, allPass(), 0));  // 127 ahead
  CHECK(Transition::kArm == m.sup.onFrame({SupCommand::Arm, 122}, allPass(), 0));  // +1
}

TEST(SupervisorMachine, ACommandIsActedOnOncePerSequenceNumber) {
  Machine m;
  CHECK(Transition::kArm == m.sup.onFrame({SupCommand::Arm, 7}, allPass(), 0));
  CHECK(Transition::kNone == m.sup.onFrame({SupCommand::Disarm, 7}, allPass(), 0));  // a repeat
  CHECK(ArmState::Armed == m.sup.state());
  CHECK(Transition::kDisarm == m.sup.onFrame({SupCommand::Disarm, 8}, allPass(), 0));
  UNSIGNED_LONGS_EQUAL(2, m.sup.commandsAnswered());
  // A heartbeat (None) is never an answer, whatever its sequence.
  CHECK(Transition::kNone == m.sup.onFrame({SupCommand::None, 9}, allPass(), 0));
  UNSIGNED_LONGS_EQUAL(2, m.sup.commandsAnswered());
  CHECK(Transition::kArm == m.sup.onFrame({SupCommand::Arm, 9}, allPass(), 0));
}

TEST(SupervisorMachine, HeartbeatTimeoutWithHoldActionHoldsAndLatches) {
  Machine m(HeartbeatAction::kHold);
  (void)m.cmd(SupCommand::Arm);
  CHECK(Transition::kNone == m.sup.update(kTimeoutUs - 1));
  CHECK_FALSE(m.sup.heartbeatLost());
  CHECK(Transition::kHeartbeatHold == m.sup.update(kTimeoutUs));
  CHECK(ArmState::Hold == m.sup.state());
  CHECK(m.sup.heartbeatLost());
  CHECK(Transition::kNone == m.sup.update(2 * kTimeoutUs));
  // The heartbeat comes back: the flag clears, the state stays until the supervisor decides.
  CHECK(Transition::kNone == m.sup.onFrame({SupCommand::None, m.seq}, allPass(), 2 * kTimeoutUs));
  CHECK_FALSE(m.sup.heartbeatLost());
  CHECK(ArmState::Hold == m.sup.state());
}

TEST(SupervisorMachine, HeartbeatTimeoutWithFailsafeActionFromArmedAndHold) {
  for (int from = 0; from < 2; ++from) {
    Machine m(HeartbeatAction::kFailsafe);
    (void)m.cmd(SupCommand::Arm);
    if (from == 1) (void)m.cmd(SupCommand::Hold);
    CHECK(Transition::kHeartbeatFailsafe == m.sup.update(kTimeoutUs));
    CHECK(ArmState::Failsafe == m.sup.state());
    CHECK_FALSE(m.sup.flying());
    CHECK(Transition::kNone == m.cmd(SupCommand::Arm, allPass(), kTimeoutUs));
    CHECK(ArmRefusal::Failsafe == m.sup.refusal());
    CHECK(Transition::kNone == m.cmd(SupCommand::Hold, allPass(), kTimeoutUs));
    CHECK(ArmRefusal::NotArmed == m.sup.refusal());
    CHECK(Transition::kClearFailsafe == m.cmd(SupCommand::Disarm, allPass(), kTimeoutUs));
    CHECK(ArmState::Disarmed == m.sup.state());
  }
}

TEST(SupervisorMachine, HeartbeatTimeoutWhileDisarmedOnlyFlagsIt) {
  Machine m(HeartbeatAction::kFailsafe);
  CHECK(Transition::kNone == m.sup.update(kTimeoutUs));
  CHECK(m.sup.heartbeatLost());
  CHECK(ArmState::Disarmed == m.sup.state());
}

TEST(SupervisorMachine, HeartbeatWithHoldActionWhileHoldingChangesNothing) {
  Machine m(HeartbeatAction::kHold);
  (void)m.cmd(SupCommand::Arm);
  (void)m.cmd(SupCommand::Hold);
  CHECK(Transition::kNone == m.sup.update(kTimeoutUs));
  CHECK(m.sup.heartbeatLost());
  CHECK(ArmState::Hold == m.sup.state());
}

TEST(SupervisorMachine, ZeroTimeoutIsAnInvalidConfiguration) {
  SupervisorConfig c = cfgWith(HeartbeatAction::kHold);
  CHECK(app::validSupervisor(c));
  c.heartbeat_timeout_us = 0;
  CHECK_FALSE(app::validSupervisor(c));
  c.require_arming = false;
  CHECK(app::validSupervisor(c));
}

// ---------------------------------------------------------------------------------------------
// ControlTask under supervision

namespace {

/// The rig with a supervised task, and a supervisor.
struct Supervised : Rig {
  /// with_mission: the supervisor uploads and starts the configured helix as mission 1 first.
  explicit Supervised(HeartbeatAction a = HeartbeatAction::kHold, bool valid = true, bool with_mission = true)
      : Rig(config(a, valid)) {
    if (with_mission) {
      const mission::MissionAck ack = upload(helixMission(cfg.reference), 1, 0);
      CHECK(mission::AckStatus::Started == ack.status);
    }
  }
  static app::TaskConfig<double> config(HeartbeatAction a, bool valid) {
    app::TaskConfig<double> c = app::defaultTaskConfig<double>(LawKind::kNtsm);
    c.supervision.heartbeat_timeout_us = kTimeoutUs;
    c.supervision.heartbeat_action = a;
    if (!valid) c.sensor_timeout_periods = 1;  // rejected by the freshness rules at start
    return c;
  }

  SupSender sup;
  std::uint8_t seq = 0;

  void sample(std::uint16_t k) { sendSample(sampleAt(k), k * kPeriodUs); }
  void command(SupCommand c, std::uint64_t now_us) { feed(sup.frame(c, ++seq), now_us); }
  void heartbeat(std::uint64_t now_us) { feed(sup.frame(SupCommand::None, seq), now_us); }
  const proto::ThrusterCommandRaw& lastCmd() const { return commands[n_commands - 1]; }
  bool lastSetIsZero() const {
    CHECK(n_commands > 0U);
    for (std::size_t i = 0; i < kNumThrusters; ++i)
      if (lastCmd().cmd[i] != 0) return false;
    return true;
  }
  /// Samples 0..n-1 with a heartbeat in each period, armed with sample 0.
  void flyTo(std::uint16_t n) {
    CHECK(task.start(0));
    sample(0);
    command(SupCommand::Arm, 0);
    CHECK(stepped);
    tick(0);
    for (std::uint16_t k = 1; k < n; ++k) {
      sample(k);
      heartbeat(k * kPeriodUs);
      tick(k * kPeriodUs);
    }
  }
};

}  // namespace

TEST_GROUP(SupervisedTask){};

TEST(SupervisedTask, DisarmedTaskNeverDrivesTheThrusters) {
  Supervised s;
  CHECK(s.task.start(0));
  for (std::uint16_t k = 0; k < 40; ++k) {
    s.sample(k);
    CHECK_FALSE(s.stepped);
    s.heartbeat(k * kPeriodUs);
    s.tick(k * kPeriodUs);
  }
  UNSIGNED_LONGS_EQUAL(0, s.task.stepsRun());
  UNSIGNED_LONGS_EQUAL(0, s.n_commands);
  CHECK(proto::Mode::Init == s.task.mode());
  CHECK(s.n_reports >= 19);  // every 100 ms
  CHECK(ArmState::Disarmed == s.report.state);
  CHECK((s.report.flags & proto::armflag::kNavFresh) != 0U);
}

TEST(SupervisedTask, ArmInTheSampleInstantRunsThatStepAtOnce) {
  Supervised s;
  CHECK(s.task.start(0));
  s.sample(0);
  UNSIGNED_LONGS_EQUAL(0, s.n_commands);
  s.command(SupCommand::Arm, 0);
  CHECK(s.stepped);
  UNSIGNED_LONGS_EQUAL(1, s.task.stepsRun());
  UNSIGNED_LONGS_EQUAL(1, s.n_commands);
  UNSIGNED_LONGS_EQUAL(0, s.lastCmd().sample_index);
  UNSIGNED_LONGS_EQUAL(0, s.task.lastStep().step);
  CHECK(proto::Mode::Running == s.task.mode());
  CHECK(ArmState::Armed == s.report.state);
  CHECK(SupCommand::Arm == s.report.answered);
  CHECK(ArmRefusal::None == s.report.refusal);
  UNSIGNED_LONGS_EQUAL(s.seq, s.report.sequence);
  s.sample(1);
  CHECK(s.stepped);
  UNSIGNED_LONGS_EQUAL(1, s.task.lastStep().step);
}

TEST(SupervisedTask, ArmWithoutFreshNavigationIsRefusedWithItsReason) {
  Supervised s;
  CHECK(s.task.start(0));
  s.command(SupCommand::Arm, 0);
  CHECK_FALSE(s.stepped);
  CHECK(ArmState::Disarmed == s.report.state);
  CHECK(ArmRefusal::NavNotFresh == s.report.refusal);
  // A sample older than one period is not fresh either.
  s.sample(0);
  s.command(SupCommand::Arm, kPeriodUs + 1);
  CHECK(ArmRefusal::NavNotFresh == s.report.refusal);
  UNSIGNED_LONGS_EQUAL(0, s.n_commands);
  s.command(SupCommand::Arm, kPeriodUs);
  CHECK(ArmState::Armed == s.report.state);
}

TEST(SupervisedTask, ArmWithARejectedConfigurationIsRefusedAsConfigInvalid) {
  Supervised s(HeartbeatAction::kHold, false);
  CHECK_FALSE(s.task.start(0));
  s.sample(0);
  s.command(SupCommand::Arm, 0);
  CHECK(ArmState::Disarmed == s.report.state);
  CHECK(ArmRefusal::ConfigInvalid == s.report.refusal);
  UNSIGNED_LONGS_EQUAL(0, s.task.stepsRun());
  CHECK(proto::Mode::Stopped == s.task.mode());
  CHECK((s.report.flags & proto::armflag::kConfigValid) == 0U);
}

TEST(SupervisedTask, MissionIsValidOnceUploadedAndStarted) {
  Supervised s;
  CHECK(s.task.start(0));
  CHECK(s.task.missionValid());
  s.tick(kTimeoutUs / 10);
  CHECK((s.report.flags & proto::armflag::kMissionValid) != 0U);
  CHECK((s.report.flags & proto::armflag::kConfigValid) != 0U);
}

TEST(SupervisedTask, DisarmSendsZeroInTheSameCallAndNoStepAfter) {
  Supervised s;
  s.flyTo(10);
  const std::uint32_t steps = s.task.stepsRun();
  const std::size_t sets = s.n_commands;
  s.command(SupCommand::Disarm, 9 * kPeriodUs + 1000);
  UNSIGNED_LONGS_EQUAL(sets + 1, s.n_commands);
  CHECK(s.lastSetIsZero());
  CHECK(proto::Mode::Init == s.task.mode());
  CHECK(ArmState::Disarmed == s.report.state);
  for (std::uint16_t k = 10; k < 14; ++k) {
    s.sample(k);
    CHECK_FALSE(s.stepped);
    s.heartbeat(k * kPeriodUs);
    s.tick(k * kPeriodUs);
    CHECK(s.lastSetIsZero());  // every period: the thrusters never hold a real command
  }
  UNSIGNED_LONGS_EQUAL(steps, s.task.stepsRun());
  // One period after the disarm set: at 11, 12 and 13 (the tick at 10 is 49 ms after it).
  UNSIGNED_LONGS_EQUAL(sets + 4, s.n_commands);
}

TEST(SupervisedTask, StopIsZeroAtOnceLatchedUntilDisarmThenReArmRestartsTheTrajectory) {
  Supervised s;
  s.flyTo(10);
  const std::size_t sets = s.n_commands;
  s.command(SupCommand::Stop, 9 * kPeriodUs + 1000);
  UNSIGNED_LONGS_EQUAL(sets + 1, s.n_commands);
  CHECK(s.lastSetIsZero());
  CHECK(proto::Mode::Stopped == s.task.mode());
  s.sample(10);
  CHECK_FALSE(s.stepped);
  s.command(SupCommand::Arm, 10 * kPeriodUs);
  CHECK(ArmRefusal::Stopped == s.report.refusal);
  CHECK(ArmState::Stopped == s.report.state);
  s.command(SupCommand::Disarm, 10 * kPeriodUs);
  CHECK(ArmState::Disarmed == s.report.state);
  s.command(SupCommand::Arm, 10 * kPeriodUs);
  CHECK(s.stepped);
  CHECK(ArmState::Armed == s.report.state);
  UNSIGNED_LONGS_EQUAL(0, s.task.lastStep().step);  // the trajectory starts again
  CHECK_FALSE(s.lastSetIsZero());
}

TEST(SupervisedTask, HeartbeatLossWithHoldActionHoldsTheLastReference) {
  Supervised s(HeartbeatAction::kHold);
  s.flyTo(10);
  // No heartbeat from t = 9 periods on: lost at 9 periods + 1 s.
  const std::uint64_t lost_us = 9 * kPeriodUs + kTimeoutUs;
  std::uint16_t k = 10;
  for (; k * kPeriodUs < lost_us; ++k) {
    s.sample(k);
    s.tick(k * kPeriodUs);
    CHECK(ArmState::Armed == s.task.supervisor().state());
  }
  s.sample(k);
  const Vec5<double> held = s.task.lastStep().reference.r;  // of the last step before the loss
  s.tick(k * kPeriodUs);
  CHECK(ArmState::Hold == s.report.state);
  CHECK((s.report.flags & proto::armflag::kHeartbeatLost) != 0U);
  CHECK(proto::Mode::Running == s.task.mode());
  const std::uint32_t steps = s.task.stepsRun();
  for (std::uint16_t j = 1; j <= 5; ++j) {
    s.sample(static_cast<std::uint16_t>(k + j));
    CHECK(s.stepped);
    for (int i = 0; i < 5; ++i) DOUBLES_EQUAL(held(i), s.task.lastStep().reference.r(i), 0.0);
  }
  UNSIGNED_LONGS_EQUAL(steps + 5, s.task.stepsRun());
}

TEST(SupervisedTask, HeartbeatLossWithFailsafeActionIsZeroThrustWithinThePeriod) {
  Supervised s(HeartbeatAction::kFailsafe);
  s.flyTo(10);
  const std::uint64_t lost_us = 9 * kPeriodUs + kTimeoutUs;
  std::uint16_t k = 10;
  for (; k * kPeriodUs < lost_us; ++k) {
    s.sample(k);
    s.tick(k * kPeriodUs);
  }
  const std::uint32_t steps = s.task.stepsRun();
  s.tick(k * kPeriodUs);  // the tick of the instant the timeout runs out
  CHECK(ArmState::Failsafe == s.report.state);
  CHECK(proto::Mode::Failsafe == s.task.mode());
  CHECK(s.lastSetIsZero());
  s.sample(static_cast<std::uint16_t>(k + 1));
  CHECK_FALSE(s.stepped);
  UNSIGNED_LONGS_EQUAL(steps, s.task.stepsRun());
  s.command(SupCommand::Arm, (k + 1) * kPeriodUs);
  CHECK(ArmRefusal::Failsafe == s.report.refusal);
}

TEST(SupervisedTask, HoldCommandFliesOnTheHeldReference) {
  Supervised s;
  s.flyTo(10);
  const Vec5<double> held = s.task.lastStep().reference.r;
  s.command(SupCommand::Hold, 9 * kPeriodUs + 1000);
  CHECK(ArmState::Hold == s.report.state);
  s.sample(10);
  CHECK(s.stepped);
  // At rest on the held point: the helix's rate and acceleration are not fed forward.
  const ReferenceSample<double>& ref = s.task.lastStep().reference;
  for (int i = 0; i < 5; ++i) {
    DOUBLES_EQUAL(held(i), ref.r(i), 0.0);
    DOUBLES_EQUAL(0.0, ref.rd(i), 0.0);
    DOUBLES_EQUAL(0.0, ref.rdd(i), 0.0);
  }
}

TEST(SupervisedTask, BadSupCmdFramesAreNeverActedOn) {
  Supervised s;
  CHECK(s.task.start(0));
  s.sample(0);
  CanFrame bad = s.sup.frame(SupCommand::Arm, 1);
  bad.data[0] = static_cast<std::uint8_t>(bad.data[0] ^ 0x10U);
  s.feed(bad, 0);
  CanFrame range = s.sup.frame(static_cast<SupCommand>(9), 2);
  s.feed(range, 0);
  CHECK_FALSE(s.stepped);
  CHECK(ArmState::Disarmed == s.task.supervisor().state());
  UNSIGNED_LONGS_EQUAL(0, s.n_commands);
}

TEST(SupervisedTask, TheFirstSupCmdAfterLostOnesIsTakenAndAReplayedOneIsNotActedOn) {
  Supervised s;
  CHECK(s.task.start(0));
  s.sample(0);
  s.command(SupCommand::None, 0);
  for (int lost = 0; lost < 13; ++lost) (void)s.sup.frame(SupCommand::None, s.seq);  // never sent
  s.command(SupCommand::Arm, 0);  // alive counter 14 ahead of the last frame taken
  CHECK(s.stepped);
  CHECK(ArmState::Armed == s.report.state);
  // A Disarm, then replayed after a newer Arm: any forward alive-counter step passes E2E, but its
  // sequence is behind the last one answered, so it is not acted on again.
  const CanFrame disarm = s.sup.frame(SupCommand::Disarm, ++s.seq);
  s.feed(disarm, 0);
  CHECK(ArmState::Disarmed == s.task.supervisor().state());
  s.sample(1);
  s.command(SupCommand::Arm, kPeriodUs);
  CHECK(ArmState::Armed == s.task.supervisor().state());
  s.feed(disarm, kPeriodUs);
  UNSIGNED_LONGS_EQUAL(3, s.task.supervisor().commandsAnswered());
  CHECK(ArmState::Armed == s.task.supervisor().state());
}

TEST(SupervisedTask, AModeChangeBySupCmdIsReportedInTheSameCall) {
  // Stop between two periods: the status frame saying Stopped leaves with the CtrlArm answer,
  // not at the next periodic status.
  Supervised s;
  s.flyTo(10);
  CHECK(proto::Mode::Running == s.task.mode());
  const std::size_t statuses = s.n_statuses;
  s.command(SupCommand::Stop, 9 * kPeriodUs + 1);
  CHECK(proto::Mode::Stopped == s.task.mode());
  CHECK(ArmState::Stopped == s.report.state);
  UNSIGNED_LONGS_EQUAL(statuses + 1, s.n_statuses);
  CHECK(proto::Mode::Stopped == s.statuses[s.n_statuses - 1].mode);
}
