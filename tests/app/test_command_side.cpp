// SPDX-License-Identifier: Apache-2.0
// The command side of ControlTask through the bus (docs/missions.md, docs/parameters.md,
// docs/protocol.md Telemetry): a mission uploaded, started and flown; what is refused while
// flying; a parameter set applied between two steps, whole; telemetry at its rate.
#include <cstdint>

#include "auv/app/telemetry_source.hpp"
#include "auv/core/param_protocol.hpp"
#include "auv/core/telemetry.hpp"
#include "task_rig.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv;
using namespace auv::testing;
using mission::AckStatus;
using mission::TransferError;
using proto::ArmRefusal;
using proto::ArmState;
using proto::SupCommand;

namespace {

/// A supervised task (the vehicle's configuration) and its supervisor.
struct Flight : Rig {
  Flight() : Rig(app::defaultTaskConfig<double>(LawKind::kNtsm)) {}
  explicit Flight(const app::TaskConfig<double>& c) : Rig(c) {}

  SupSender sup;
  std::uint8_t seq = 0;
  proto::ParamRequestEncoder param_tx;
  proto::ParamAckDecoder param_rx;
  proto::ParamAck param_ack{};
  std::size_t n_param_acks = 0;
  proto::tlm::TelemetryReceiver tlm_rx;

  void command(SupCommand c, std::uint64_t now_us) { feed(sup.frame(c, ++seq), now_us); }
  /// Started, the configured helix uploaded as mission 1 and started, armed with sample 0.
  void armOnTheHelix() {
    CHECK(task.start(0));
    CHECK(AckStatus::Started == upload(helixMission(cfg.reference), 1, 0).status);
    sendSample(sampleAt(0), 0);
    command(SupCommand::Arm, 0);
    CHECK(ArmState::Armed == report.state);
    tick(0);
  }
  void heartbeat(std::uint64_t now_us) { feed(sup.frame(SupCommand::None, seq), now_us); }
  /// Sample k, the heartbeat, the tick; the answers collected.
  void fly(std::uint16_t k) {
    sendSample(sampleAt(k), k * kPeriodUs);
    const bool s = stepped;
    heartbeat(k * kPeriodUs);
    tick(k * kPeriodUs);
    stepped = s;
    drain();
  }
  void param(proto::ParamOp op, std::uint16_t key, std::uint32_t bits, std::uint64_t now_us) {
    CanFrame f;
    param_tx.encode(proto::ParamRequest{static_cast<std::uint8_t>(op), key, bits}, f);
    feed(f, now_us);
    drain();
  }
  /// Reads the param acks and telemetry sets among the frames the rig logged.
  void drain() {
    for (std::size_t i = 0; i < n_seen; ++i) {
      proto::ParamAck a;
      if (param_rx.push(seen[i], a) == proto::FrameStatus::Accepted) {
        param_ack = a;
        ++n_param_acks;
      }
      if (tlm_rx.onFrame(seen[i]) == proto::tlm::TelemetryReceiver::Result::Completed) ++n_tlm_sets;
    }
    n_seen = 0;
  }
  std::size_t n_tlm_sets = 0;
};

std::uint16_t ntsmBetaId(unsigned ch) { return static_cast<std::uint16_t>(0x0100U | (ch << 4U)); }
std::uint16_t ntsmJId(unsigned ch) { return static_cast<std::uint16_t>(0x0102U | (ch << 4U)); }

}  // namespace

TEST_GROUP(MissionOnTheBus){};

TEST(MissionOnTheBus, ArmIsRefusedUntilAMissionIsLoadedAndStarted) {
  Flight s;
  CHECK(s.task.start(0));
  s.sendSample(sampleAt(0), 0);
  s.command(SupCommand::Arm, 0);
  CHECK(ArmRefusal::MissionInvalid == s.report.refusal);
  CHECK((s.report.flags & proto::armflag::kMissionValid) == 0U);
  // Loaded, not started: still refused.
  const mission::MissionAck loaded = s.upload(helixMission(s.cfg.reference), 7, 0, false);
  CHECK(AckStatus::Accepted == loaded.status);
  LONGS_EQUAL(7, loaded.mission_id);
  CHECK(s.task.mission().loaded());
  CHECK_FALSE(s.task.missionValid());
  s.command(SupCommand::Arm, 0);
  CHECK(ArmRefusal::MissionInvalid == s.report.refusal);
  // A start for another id is refused; for this one, started: the arm is taken.
  CanFrame f;
  s.mission_tx.encodeStart(mission::StartCommand{8, 0}, f);
  s.feed(f, 0);
  CHECK(AckStatus::Rejected == s.mission_ack.status);
  LONGS_EQUAL(static_cast<int>(TransferError::UnknownMission), s.mission_ack.code);
  s.mission_tx.encodeStart(mission::StartCommand{7, 0}, f);
  s.feed(f, 0);
  CHECK(AckStatus::Started == s.mission_ack.status);
  CHECK(s.task.missionValid());
  s.command(SupCommand::Arm, 0);
  CHECK(ArmState::Armed == s.report.state);
  CHECK(s.stepped);
}

TEST(MissionOnTheBus, ARejectedMissionLeavesNoMissionToArmWith) {
  Flight s;
  CHECK(s.task.start(0));
  mission::Mission<double> m = helixMission(s.cfg.reference);
  mission::Segment<double> bad = m[0];
  bad.helix.pitch_rad = 1.5;  // beyond the pitch guard
  mission::Mission<double> rejected;
  CHECK(rejected.push(bad));
  const mission::MissionAck a = s.upload(rejected, 3, 0, false);
  CHECK(AckStatus::Rejected == a.status);
  LONGS_EQUAL(static_cast<int>(mission::MissionError::PitchOutOfGuard), a.code);
  CHECK_FALSE(s.task.mission().loaded());
  s.sendSample(sampleAt(0), 0);
  s.command(SupCommand::Arm, 0);
  CHECK(ArmRefusal::MissionInvalid == s.report.refusal);
}

TEST(MissionOnTheBus, TheUploadedHelixFliesTheCommandsOfTheConfiguredOneBitForBit) {
  Rig fixed;  // no supervisor: flies TaskConfig::reference
  Flight s;
  CHECK(fixed.task.start(0));
  CHECK(s.task.start(0));
  CHECK(AckStatus::Started == s.upload(helixMission(s.cfg.reference), 1, 0).status);
  s.sendSample(sampleAt(0), 0);
  s.command(SupCommand::Arm, 0);
  fixed.period(0);
  s.tick(0);
  for (std::uint16_t k = 1; k < 60; ++k) {
    fixed.period(k);
    s.fly(k);
  }
  UNSIGNED_LONGS_EQUAL(fixed.n_commands, s.n_commands);
  for (std::size_t i = 0; i < s.n_commands; ++i)
    for (std::size_t t = 0; t < kNumThrusters; ++t) LONGS_EQUAL(fixed.commands[i].cmd[t], s.commands[i].cmd[t]);
}

TEST(MissionOnTheBus, BeforeItsStartStepTheMissionIsHeldAtItsTimeZero) {
  Flight s;
  CHECK(s.task.start(0));
  CHECK(AckStatus::Started == s.upload(helixMission(s.cfg.reference), 1, 0, true, 10).status);
  s.sendSample(sampleAt(0), 0);
  s.command(SupCommand::Arm, 0);
  s.tick(0);
  const HelixTrajectory<double> h(s.cfg.reference, s.cfg.reference_period_s);
  for (std::uint16_t k = 1; k < 15; ++k) {
    s.fly(k);
    const std::int32_t mk = k < 10 ? 0 : k - 10;
    for (Eigen::Index i = 0; i < 5; ++i) DOUBLES_EQUAL(h.sampleStep(mk).r(i), s.task.lastStep().reference.r(i), 0.0);
  }
}

TEST(MissionOnTheBus, AMissionOrAStartWhileFlyingIsRefusedAndTheFlownOneKept) {
  Flight s;
  s.armOnTheHelix();
  HelixParams<double> other = s.cfg.reference;
  other.radius_m = 3.0;
  const mission::MissionAck a = s.upload(helixMission(other), 2, 0, false);
  CHECK(AckStatus::Rejected == a.status);
  LONGS_EQUAL(static_cast<int>(TransferError::WhileFlying), a.code);
  CanFrame f;
  s.mission_tx.encodeStart(mission::StartCommand{1, 5}, f);
  s.feed(f, 0);
  CHECK(AckStatus::Rejected == s.mission_ack.status);
  LONGS_EQUAL(static_cast<int>(TransferError::WhileFlying), s.mission_ack.code);
  LONGS_EQUAL(1, s.task.mission().missionId());
  UNSIGNED_LONGS_EQUAL(0, s.task.mission().startStep());
  // Disarmed, the new mission is taken.
  s.command(SupCommand::Disarm, kPeriodUs);
  CHECK(AckStatus::Accepted == s.upload(helixMission(other), 2, kPeriodUs, false).status);
  LONGS_EQUAL(2, s.task.mission().missionId());
  CHECK_FALSE(s.task.missionValid());  // loaded, to be started
}

TEST_GROUP(ParametersOnTheBus){};

// A set of two gains committed mid-run: every step before the tick that applies it runs with
// both old values, every step after with both new ones; the ack comes from that tick, with the
// number of parameters now in force. Checked against a twin task that never gets the set.
TEST(ParametersOnTheBus, ASetIsAppliedWholeBetweenTwoStepsWhileArmed) {
  Flight s;
  Flight twin;
  for (Flight* f : {&s, &twin}) f->armOnTheHelix();
  const double beta0 = s.task.controller().ntsmGains(0).beta;
  const double j0 = s.task.controller().ntsmGains(0).j;
  const float beta1 = static_cast<float>(beta0 * 1.0625);  // within the armed 10 % step
  const float j1 = static_cast<float>(j0 * 0.9375);
  for (std::uint16_t k = 1; k < 40; ++k) {
    if (k == 20) {
      s.param(proto::ParamOp::Set, ntsmBetaId(0), proto::wireBits(beta1), k * kPeriodUs - 1000);
      CHECK(proto::ParamReason::Ok == s.param_ack.reason);
      s.param(proto::ParamOp::Set, ntsmJId(0), proto::wireBits(j1), k * kPeriodUs - 1000);
      const std::size_t acks = s.n_param_acks;
      s.param(proto::ParamOp::Commit, 2, 0, k * kPeriodUs - 1000);
      UNSIGNED_LONGS_EQUAL(acks, s.n_param_acks);  // answered once in force
      DOUBLES_EQUAL(beta0, s.task.controller().ntsmGains(0).beta, 0.0);
      DOUBLES_EQUAL(j0, s.task.controller().ntsmGains(0).j, 0.0);
    }
    s.fly(k);
    twin.fly(k);
    const bool after = k >= 20;
    // The step of sample 20 ran before its tick applied the set: old gains, same commands.
    const proto::ThrusterCommandRaw& a = s.task.lastStep().commands;
    const proto::ThrusterCommandRaw& b = twin.task.lastStep().commands;
    bool commands_differ = false;
    for (std::size_t t = 0; t < kNumThrusters; ++t) commands_differ = commands_differ || a.cmd[t] != b.cmd[t];
    if (k <= 20) CHECK_FALSE(commands_differ);
    DOUBLES_EQUAL(after ? beta1 : beta0, s.task.controller().ntsmGains(0).beta, 0.0);
    DOUBLES_EQUAL(after ? j1 : j0, s.task.controller().ntsmGains(0).j, 0.0);
    DOUBLES_EQUAL(after ? beta1 : beta0, s.task.config().controller.ntsm[0].beta, 0.0);
  }
  CHECK(proto::ParamReason::Ok == s.param_ack.reason);
  LONGS_EQUAL(2, s.param_ack.key);
  UNSIGNED_LONGS_EQUAL(1, s.task.parameters().counters().commits);
  // The new gains reached U: the x commands moved off the twin's.
  bool differ = false;
  for (std::size_t i = 0; i < s.n_commands; ++i) differ = differ || s.commands[i].cmd[0] != twin.commands[i].cmd[0];
  CHECK(differ);
}

TEST(ParametersOnTheBus, ObserverBandwidthAndFullScaleAreRefusedWhileArmedAndTakenDisarmed) {
  Flight s;
  s.armOnTheHelix();
  s.param(proto::ParamOp::Set, 0x0300U, proto::wireBits(12.0F), 0);
  CHECK(proto::ParamReason::RefusedArmed == s.param_ack.reason);
  s.param(proto::ParamOp::Set, 0x0500U, proto::wireBits(2000.0F), 0);
  CHECK(proto::ParamReason::RefusedArmed == s.param_ack.reason);
  s.command(SupCommand::Disarm, kPeriodUs);
  s.param(proto::ParamOp::Set, 0x0300U, proto::wireBits(12.0F), kPeriodUs);
  s.param(proto::ParamOp::Set, 0x0500U, proto::wireBits(2000.0F), kPeriodUs);
  s.param(proto::ParamOp::Commit, 2, 0, kPeriodUs);
  s.tick(2 * kPeriodUs);
  s.drain();
  CHECK(proto::ParamReason::Ok == s.param_ack.reason);
  DOUBLES_EQUAL(12.0, s.task.controller().observerBandwidth(), 0.0);
  DOUBLES_EQUAL(2000.0, s.task.config().thrusters[0].max_force_n, 0.0);
  // Re-armed (the observers restart at an arm), the task flies as one configured so from the
  // start: the new bandwidth in the observers, the new full scale in the commands.
  app::TaskConfig<double> c = app::defaultTaskConfig<double>(LawKind::kNtsm);
  c.controller.observer_bw_rad_s = 12.0;
  c.thrusters[0].max_force_n = 2000.0;
  Flight twin(c);
  CHECK(twin.task.start(0));
  CHECK(AckStatus::Started == twin.upload(helixMission(twin.cfg.reference), 1, 0).status);
  for (Flight* f : {&s, &twin}) {
    f->sendSample(sampleAt(3), 3 * kPeriodUs);
    f->command(SupCommand::Arm, 3 * kPeriodUs);
    CHECK(ArmState::Armed == f->report.state);
  }
  for (std::uint16_t k = 4; k < 10; ++k) {
    s.fly(k);
    twin.fly(k);
    for (std::size_t t = 0; t < kNumThrusters; ++t)
      LONGS_EQUAL(twin.task.lastStep().commands.cmd[t], s.task.lastStep().commands.cmd[t]);
  }
}

TEST_GROUP(TelemetryOnTheBus){};

TEST(TelemetryOnTheBus, ASetOfTheLastStepEveryPeriodWhileSteppingNoneBefore) {
  Flight s;
  CHECK(s.task.start(0));
  CHECK(AckStatus::Started == s.upload(helixMission(s.cfg.reference), 1, 0).status);
  for (std::uint16_t k = 0; k < 10; ++k) {  // disarmed: no step, no telemetry
    s.sendSample(sampleAt(k), k * kPeriodUs);
    s.heartbeat(k * kPeriodUs);
    s.tick(k * kPeriodUs);
    s.drain();
  }
  UNSIGNED_LONGS_EQUAL(0, s.n_tlm_sets);
  s.sendSample(sampleAt(10), 10 * kPeriodUs);
  s.command(SupCommand::Arm, 10 * kPeriodUs);
  s.tick(10 * kPeriodUs);
  for (std::uint16_t k = 11; k <= 30; ++k) s.fly(k);
  // One at the arming step's tick, then one every 100 ms over the 20 periods of 50 ms after it.
  UNSIGNED_LONGS_EQUAL(1 + 20 * kPeriodUs / app::AppDefaults::kTelemetryPeriodUs, s.n_tlm_sets);
  // The last step's reference, as the task keeps it (lastStep() has the whole sample).
  const app::StepInfo<double>& last = s.task.lastStep();
  const proto::tlm::SetRaw expect = app::telemetrySet(s.task.controller(), last.reference, last.sample_index);
  const proto::tlm::SetRaw& got = s.tlm_rx.set();
  LONGS_EQUAL(expect.sample_index, got.sample_index);
  for (std::size_t i = 0; i < proto::tlm::kChannels; ++i) {
    LONGS_EQUAL(expect.ch[i].z1, got.ch[i].z1);
    LONGS_EQUAL(expect.ch[i].z3, got.ch[i].z3);
    LONGS_EQUAL(expect.ch[i].sigma, got.ch[i].sigma);
  }
  for (std::size_t i = 0; i < proto::tlm::kChannels; ++i) LONGS_EQUAL(expect.ch[i].ref, got.ch[i].ref);
}

TEST(TelemetryOnTheBus, PeriodZeroSendsNone) {
  app::TaskConfig<double> c = app::defaultTaskConfig<double>(LawKind::kNtsm);
  c.telemetry_period_us = 0;
  Flight s(c);
  s.armOnTheHelix();
  for (std::uint16_t k = 1; k <= 20; ++k) s.fly(k);
  UNSIGNED_LONGS_EQUAL(20, s.task.stepsRun() - 1);
  UNSIGNED_LONGS_EQUAL(0, s.n_tlm_sets);
}

TEST(ParametersOnTheBus, ALongerSensorTimeoutSetWhileArmedRidesOutALongerGap) {
  Flight s;
  Flight twin;
  for (Flight* f : {&s, &twin}) {
    f->armOnTheHelix();
    for (std::uint16_t k = 1; k < 5; ++k) f->fly(k);
  }
  s.param(proto::ParamOp::Set, 0x0400U, proto::wireBits(6.0F), 5 * kPeriodUs - 1000);
  s.param(proto::ParamOp::Commit, 1, 0, 5 * kPeriodUs - 1000);
  for (Flight* f : {&s, &twin}) f->fly(5);
  UNSIGNED_LONGS_EQUAL(6, s.task.config().sensor_timeout_periods);
  // Four periods without navigation: past the default 3, within the new 6.
  for (std::uint16_t k = 6; k < 10; ++k) {
    for (Flight* f : {&s, &twin}) {
      f->heartbeat(k * kPeriodUs);
      f->tick(k * kPeriodUs);
    }
  }
  CHECK(proto::Mode::Failsafe == twin.task.mode());
  CHECK(proto::Mode::Running == s.task.mode());
}
