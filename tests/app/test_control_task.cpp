// SPDX-License-Identifier: Apache-2.0
// ControlTask through its public interfaces: navigation frames in over the in-memory bus, thruster
// commands and status frames out, decoded as an ESC and a monitor would (ThrusterCommandAssembler,
// StatusReceiver). The navigation frames are built here byte by byte from the catalogue in
// protocol.hpp (not with NavEncoder), so a bad frame is exactly the one a test means.
//
// Every kind of bad frame is dropped, counted (CtrlErrors and the status fault flags) and never
// acted upon: no step runs on it and no command answers it. Sensor timeout -> Failsafe with zero
// commands; a good sample brings the task back to Running (test_freshness.cpp: how it resumes).
#include <cstdint>

#include "task_rig.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv;
using proto::fault::kCounterErrorSeen;
using proto::fault::kCrcErrorSeen;
using proto::fault::kLengthErrorSeen;
using proto::fault::kMismatchSeen;
using proto::fault::kRangeErrorSeen;
using proto::fault::kSensorTimeout;

using namespace auv::testing;


TEST_GROUP(ControlTaskBadFrames) {
  Rig* rig = nullptr;
  void setup() override {
    rig = new Rig;
    CHECK(rig->start());
    // Samples 0..3: the task runs and answers each.
    for (std::uint16_t k = 0; k < 4; ++k) rig->period(k);
    UNSIGNED_LONGS_EQUAL(4, rig->task.stepsRun());
    CHECK(proto::Mode::Running == rig->task.mode());
  }
  void teardown() override { delete rig; }

  /// Sends sample k with frame `slot` replaced by bad (the other three good), then the tick.
  void sampleWithBadFrame(std::uint16_t k, std::size_t slot, const CanFrame& bad) {
    const proto::NavSampleRaw s = sampleAt(k);
    for (std::size_t i = 0; i < kNav; ++i) rig->feed(i == slot ? bad : rig->nav.frame(i, s), k * kPeriodUs);
    rig->tick(k * kPeriodUs);
  }
  void checkNotActedOn(std::uint16_t k, std::uint32_t steps_before) {
    UNSIGNED_LONGS_EQUAL(steps_before, rig->task.stepsRun());
    CHECK_FALSE(rig->answered(k));
    // The next good sample is answered again.
    rig->period(static_cast<std::uint16_t>(k + 1));
    CHECK(rig->answered(static_cast<std::uint16_t>(k + 1)));
    UNSIGNED_LONGS_EQUAL(steps_before + 1, rig->task.stepsRun());
  }
};

TEST(ControlTaskBadFrames, GoodSamplesAreAnsweredWithCommandsCarryingTheirIndex) {
  for (std::uint16_t k = 0; k < 4; ++k) CHECK(rig->answered(k));
  UNSIGNED_LONGS_EQUAL(4, rig->n_commands);
  UNSIGNED_LONGS_EQUAL(0, rig->faultsSeen() & proto::fault::kDefinedMask & ~proto::fault::kOutputSaturated);
  CHECK(rig->n_statuses >= 1);
  CHECK(proto::Mode::Running == rig->statuses[rig->n_statuses - 1].mode);
}

TEST(ControlTaskBadFrames, FrameWithWrongCrcIsDroppedCountedAndNeverActedOn) {
  CanFrame bad = rig->nav.frame(1, sampleAt(4));
  bad.data[0] = static_cast<std::uint8_t>(bad.data[0] ^ 0x01U);
  const std::uint32_t steps = rig->task.stepsRun();
  sampleWithBadFrame(4, 1, bad);
  UNSIGNED_LONGS_EQUAL(1, rig->task.counters().crc);
  checkNotActedOn(4, steps);
  CHECK((rig->faultsSeen() & kCrcErrorSeen) != 0U);
  rig->tickUntilErrorsFrame(5 * kPeriodUs);
  UNSIGNED_LONGS_EQUAL(1, rig->errors.crc);
}

TEST(ControlTaskBadFrames, CrcErrorSeenIsClearedOnceAStatusFrameCarriedIt) {
  CanFrame bad = rig->nav.frame(1, sampleAt(4));
  bad.data[0] = static_cast<std::uint8_t>(bad.data[0] ^ 0x01U);
  sampleWithBadFrame(4, 1, bad);
  CHECK((rig->faultsSeen() & kCrcErrorSeen) != 0U);
  // Good samples for 300 ms: the status frames after the one that carried the flag are clean.
  const std::size_t before = rig->n_statuses;
  for (std::uint16_t k = 5; k < 11; ++k) rig->period(k);
  CHECK(rig->n_statuses >= before + 2);
  CHECK((rig->statuses[rig->n_statuses - 1].faults & kCrcErrorSeen) == 0U);
  CHECK((rig->task.faults() & kCrcErrorSeen) == 0U);
}

// The counter stops at 255; the flag does not: every CRC error after the last status frame
// is reported by the next one, however many came before.
TEST(ControlTaskBadFrames, CrcErrorSeenIsSetPastTheCountersSaturation) {
  CanFrame bad = rig->nav.frame(1, sampleAt(4));
  bad.data[0] = static_cast<std::uint8_t>(bad.data[0] ^ 0x01U);
  for (int i = 0; i < 300; ++i) rig->feed(bad, 4 * kPeriodUs);
  UNSIGNED_LONGS_EQUAL(255, rig->task.counters().crc);
  // Good samples until two status frames have left: the last one is clean.
  std::uint16_t k = 5;
  for (const std::size_t before = rig->n_statuses; rig->n_statuses < before + 2; ++k) rig->period(k);
  CHECK((rig->statuses[rig->n_statuses - 1].faults & kCrcErrorSeen) == 0U);
  CHECK((rig->task.faults() & kCrcErrorSeen) == 0U);
  // One more: the counter stays at 255, the flag is set, and the next status frame carries it.
  rig->feed(bad, k * kPeriodUs);
  UNSIGNED_LONGS_EQUAL(255, rig->task.counters().crc);
  CHECK((rig->task.faults() & kCrcErrorSeen) != 0U);
  const std::size_t before = rig->n_statuses;
  for (; rig->n_statuses == before; ++k) rig->period(k);
  CHECK((rig->statuses[rig->n_statuses - 1].faults & kCrcErrorSeen) != 0U);
}

TEST(ControlTaskBadFrames, RepeatedCounterIsDroppedCountedAndNeverActedOn) {
  // Sample 4's NavPosX with the counter of sample 3's NavPosX: valid CRC, counter not advanced.
  const auto last = static_cast<std::uint8_t>((rig->nav.nextCounter(0) + 14U) % 15U);
  CanFrame bad = rig->nav.frame(0, sampleAt(4));
  NavSender::protectWithCounter(0, last, bad);
  const std::uint32_t steps = rig->task.stepsRun();
  sampleWithBadFrame(4, 0, bad);
  UNSIGNED_LONGS_EQUAL(1, rig->task.counters().counter);
  checkNotActedOn(4, steps);
  CHECK((rig->faultsSeen() & kCounterErrorSeen) != 0U);
  rig->tickUntilErrorsFrame(5 * kPeriodUs);
  UNSIGNED_LONGS_EQUAL(1, rig->errors.counter);
}

TEST(ControlTaskBadFrames, StaleCounterIsDroppedCountedAndNeverActedOn) {
  // Sample 4's NavAtt with a counter from three frames back: a replayed old frame's sequence.
  const auto old = static_cast<std::uint8_t>((rig->nav.nextCounter(3) + 12U) % 15U);
  CanFrame bad = rig->nav.frame(3, sampleAt(4));
  NavSender::protectWithCounter(3, old, bad);
  const std::uint32_t steps = rig->task.stepsRun();
  sampleWithBadFrame(4, 3, bad);
  UNSIGNED_LONGS_EQUAL(1, rig->task.counters().counter);
  UNSIGNED_LONGS_EQUAL(steps, rig->task.stepsRun());
  CHECK_FALSE(rig->answered(4));
  CHECK((rig->faultsSeen() & kCounterErrorSeen) != 0U);
  rig->tickUntilErrorsFrame(5 * kPeriodUs);
  UNSIGNED_LONGS_EQUAL(1, rig->errors.counter);
}

TEST(ControlTaskBadFrames, WrongLengthIsDroppedCountedAndNeverActedOn) {
  CanFrame bad = rig->nav.frame(2, sampleAt(4));
  bad.len = 7;
  const std::uint32_t steps = rig->task.stepsRun();
  sampleWithBadFrame(4, 2, bad);
  UNSIGNED_LONGS_EQUAL(1, rig->task.counters().length);
  checkNotActedOn(4, steps);
  CHECK((rig->faultsSeen() & kLengthErrorSeen) != 0U);
  rig->tickUntilErrorsFrame(5 * kPeriodUs);
  UNSIGNED_LONGS_EQUAL(1, rig->errors.length);
}

TEST(ControlTaskBadFrames, OutOfRangeValueIsDroppedCountedAndNeverActedOn) {
  proto::NavSampleRaw s = sampleAt(4);
  s.z = proto::kDepthRawMax + 1;  // 11000.0001 m: valid E2E, impossible depth
  const CanFrame bad = rig->nav.frame(2, s);
  const std::uint32_t steps = rig->task.stepsRun();
  sampleWithBadFrame(4, 2, bad);
  UNSIGNED_LONGS_EQUAL(1, rig->task.counters().range);
  checkNotActedOn(4, steps);
  CHECK((rig->faultsSeen() & kRangeErrorSeen) != 0U);
  rig->tickUntilErrorsFrame(5 * kPeriodUs);
  UNSIGNED_LONGS_EQUAL(1, rig->errors.range);
}

TEST(ControlTaskBadFrames, FrameOfAnAlreadyUsedSampleIsStaleCountedAndNeverActedOn) {
  // Sample 4 with a NavDepth frame of sample 3 (acted on already; valid E2E): outside the
  // index window, dropped before it touches the pending sample or the E2E sequence.
  const CanFrame bad = rig->nav.frame(2, sampleAt(3));
  const std::uint32_t steps = rig->task.stepsRun();
  sampleWithBadFrame(4, 2, bad);
  UNSIGNED_LONGS_EQUAL(1, rig->task.counters().stale);
  UNSIGNED_LONGS_EQUAL(0, rig->task.counters().counter);
  checkNotActedOn(4, steps);
  UNSIGNED_LONGS_EQUAL(1, rig->task.counters().incomplete);  // sample 4 was abandoned by sample 5
  CHECK((rig->faultsSeen() & proto::fault::kStaleSampleSeen) != 0U);
  rig->tickUntilErrorsFrame(5 * kPeriodUs);
  UNSIGNED_LONGS_EQUAL(1, rig->errors.incomplete);
}

TEST(ControlTaskBadFrames, SecondCopyOfAFrameOfThePendingSampleIsMismatch) {
  const proto::NavSampleRaw s = sampleAt(4);
  const CanFrame first = rig->nav.frame(0, s);
  rig->feed(first, 4 * kPeriodUs);
  rig->feed(rig->nav.frame(0, s), 4 * kPeriodUs);  // same frame again, fresh counter
  UNSIGNED_LONGS_EQUAL(1, rig->task.counters().mismatch);
  CHECK((rig->task.faults() & kMismatchSeen) != 0U);
}

TEST(ControlTaskBadFrames, AnAbandonedSampleAloneSetsMismatchSeen) {
  // Three of sample 4's frames, then sample 5: sample 4 is abandoned (incomplete), nothing else.
  const proto::NavSampleRaw s4 = sampleAt(4);
  for (std::size_t slot = 0; slot < 3; ++slot) rig->feed(rig->nav.frame(slot, s4), 4 * kPeriodUs);
  CHECK((rig->task.faults() & kMismatchSeen) == 0U);
  rig->sendSample(sampleAt(5), 5 * kPeriodUs);
  UNSIGNED_LONGS_EQUAL(1, rig->task.counters().incomplete);
  UNSIGNED_LONGS_EQUAL(0, rig->task.counters().mismatch);
  CHECK((rig->task.faults() & kMismatchSeen) != 0U);
}

TEST(ControlTaskBadFrames, ErrorFrameFromThePortIsIgnored) {
  CanFrame err;
  err.flags = kCanFlagError;
  err.id = 0x40;
  err.len = 8;
  const std::uint32_t steps = rig->task.stepsRun();
  CHECK_FALSE(rig->task.onFrame(err, 4 * kPeriodUs));
  UNSIGNED_LONGS_EQUAL(steps, rig->task.stepsRun());
  rig->period(4);
  CHECK(rig->answered(4));
}

TEST_GROUP(ControlTaskFailsafe) {
  Rig* rig = nullptr;
  void setup() override {
    rig = new Rig;
    CHECK(rig->start());
    for (std::uint16_t k = 0; k < 10; ++k) rig->period(k);
  }
  void teardown() override { delete rig; }

  /// Ticks periods 10.. without samples until Failsafe; returns the first period in Failsafe.
  std::uint16_t starve() {
    for (std::uint16_t k = 10; k < 40; ++k) {
      rig->tick(k * kPeriodUs);
      if (rig->task.mode() == proto::Mode::Failsafe) return k;
    }
    FAIL("no failsafe within 30 periods");
    return 0;
  }
};

TEST(ControlTaskFailsafe, NoSampleForTheConfiguredPeriodsGivesFailsafeWithZeroCommands) {
  const std::uint16_t k_fs = starve();
  // Last sample at period 9; the timeout is sensor_timeout_periods (3) periods after it.
  UNSIGNED_LONGS_EQUAL(9 + rig->cfg.sensor_timeout_periods, k_fs);
  CHECK((rig->task.faults() & kSensorTimeout) != 0U);
  // One zero command set per period from the failsafe tick on, each one accepted by an ESC that
  // follows the protocol (a set under an index it has already completed would be dropped).
  const std::size_t before = rig->n_commands;
  for (std::uint16_t k = static_cast<std::uint16_t>(k_fs + 1); k <= k_fs + 4; ++k) rig->tick(k * kPeriodUs);
  UNSIGNED_LONGS_EQUAL(0, rig->esc.counters().mismatch);
  UNSIGNED_LONGS_EQUAL(10 + 5, rig->n_commands);  // samples 0..9, then periods k_fs..k_fs+4
  for (std::size_t i = before - 1; i < rig->n_commands; ++i) {
    for (std::size_t j = 0; j < kNumThrusters; ++j) LONGS_EQUAL(0, rig->commands[i].cmd[j]);
  }
  const proto::ControllerStatus& st = rig->statuses[rig->n_statuses - 1];
  CHECK(proto::Mode::Failsafe == st.mode);
  CHECK((st.faults & kSensorTimeout) != 0U);
  CHECK(st.sample_age >= rig->cfg.sensor_timeout_periods);
}

TEST(ControlTaskFailsafe, GoodSampleAfterFailsafeResumesRunningAndIsAnswered) {
  const std::uint16_t k_fs = starve();
  const std::uint16_t k = static_cast<std::uint16_t>(k_fs + 2);
  rig->tick(static_cast<std::uint16_t>(k_fs + 1) * kPeriodUs);
  const std::uint32_t steps = rig->task.stepsRun();
  rig->period(k);
  UNSIGNED_LONGS_EQUAL(steps + 1, rig->task.stepsRun());
  CHECK(proto::Mode::Running == rig->task.mode());
  CHECK((rig->task.faults() & kSensorTimeout) == 0U);
  // Answered, and taken by an ESC that saw the zero sets before (numbered below it).
  CHECK(rig->answered(k));
  UNSIGNED_LONGS_EQUAL(0, rig->esc.counters().mismatch);
  // The reference step is the sample's: 9 periods of track plus the outage, no more.
  UNSIGNED_LONGS_EQUAL(k, rig->task.lastStep().step);
  UNSIGNED_LONGS_EQUAL(k - 9U, rig->task.lastStep().gap_periods);
  // A status frame left at the mode change, saying Running without the timeout flag.
  const proto::ControllerStatus& st = rig->statuses[rig->n_statuses - 1];
  CHECK(proto::Mode::Running == st.mode);
  CHECK((st.faults & kSensorTimeout) == 0U);
  UNSIGNED_LONGS_EQUAL(1, rig->task.navHealth().failsafe_entries);
}

TEST(ControlTaskFailsafe, FramesOfAnIncompleteSampleNeverEndTheFailsafe) {
  (void)starve();
  const std::uint32_t steps = rig->task.stepsRun();
  const proto::NavSampleRaw s = sampleAt(20);
  for (std::size_t i = 0; i < kNav - 1; ++i) rig->feed(rig->nav.frame(i, s), 20 * kPeriodUs);
  rig->tick(20 * kPeriodUs);
  CHECK(proto::Mode::Failsafe == rig->task.mode());
  UNSIGNED_LONGS_EQUAL(steps, rig->task.stepsRun());
}

// An "error seen" flag is cleared only once a status frame carrying it has left: a status
// frame lost to a full transmit queue must not swallow it.
TEST(ControlTaskBadFrames, ErrorSeenFlagSurvivesAStatusFrameThatCouldNotBeSent) {
  // Every transmission of the task fails from before the bad frame to after several status
  // periods.
  rig->bus.endpoint(1).setTxBlocked(true);
  const std::size_t statuses_before = rig->n_statuses;
  CanFrame bad = rig->nav.frame(2, sampleAt(4));
  bad.data[3] = static_cast<std::uint8_t>(bad.data[3] ^ 0x10U);  // payload change: CRC fails
  sampleWithBadFrame(4, 2, bad);
  UNSIGNED_LONGS_EQUAL(1, rig->task.counters().crc);
  for (std::uint64_t t = 5 * kPeriodUs; t <= 9 * kPeriodUs; t += kPeriodUs) rig->tick(t);
  UNSIGNED_LONGS_EQUAL(statuses_before, rig->n_statuses);
  CHECK((rig->task.faults() & proto::fault::kTxOverflow) != 0U);
  rig->bus.endpoint(1).setTxBlocked(false);
  // The first status frame that leaves must carry the flag. Read it straight off the bus with a
  // fresh receiver (the rig's monitor would drop it: the frames that could not leave still
  // advanced the E2E alive counter, a jump beyond its max delta).
  proto::StatusReceiver fresh;
  bool got = false;
  proto::ControllerStatus st;
  for (std::uint64_t t = 10 * kPeriodUs; !got && t <= 14 * kPeriodUs; t += kPeriodUs) {
    rig->task.onTick(t);
    CanFrame f;
    while (!got && rig->bus.endpoint(0).pop(f) == hal::PopResult::Received) {
      if (f.id != proto::info(proto::Message::CtrlStatus).can_id) continue;
      CHECK(proto::FrameStatus::Accepted == fresh.push(f));
      got = fresh.popStatus(st);
    }
  }
  CHECK(got);
  CHECK((st.faults & kCrcErrorSeen) != 0U);
}

TEST(ControlTaskFailsafe, TheRecoveryIsReportedInTheSameCallAsItsStep) {
  const std::uint16_t k = starve();
  CHECK(proto::Mode::Failsafe == rig->statuses[rig->n_statuses - 1].mode);
  // A fresh sample a few ms after the last tick: no periodic status is due, yet the change to
  // Running goes out with the step that made it.
  const std::size_t before = rig->n_statuses;
  rig->sendSample(sampleAt(k), k * kPeriodUs + 1000);
  CHECK(rig->stepped);
  CHECK(proto::Mode::Running == rig->task.mode());
  CHECK(rig->n_statuses == before + 1);
  CHECK(proto::Mode::Running == rig->statuses[rig->n_statuses - 1].mode);
}

// The deadline every frame of a step is pushed with: one control period after the step's time
// (control_task.hpp, step 5). A bus whose clock reads exactly that instant still takes the
// commands; one microsecond later it refuses them, and the task counts each refusal.
namespace {
class SetClock final : public hal::IMonotonicClock {
 public:
  std::uint64_t nowUs() const noexcept override { return now_us; }
  void sleepUntilUs(std::uint64_t deadline_us) noexcept override {
    if (now_us < deadline_us) now_us = deadline_us;
  }
  std::uint64_t now_us = 0;
};
}  // namespace

TEST_GROUP(ControlTaskDeadline) {
  SetClock clock;
  hal::MemoryCanBus<2, 64>* bus = nullptr;
  app::TaskConfig<double> cfg = app::withoutSupervisor(app::defaultTaskConfig<double>(LawKind::kNtsm));
  app::TaskStore<double>* store = nullptr;
  app::ControlTask<double>* task = nullptr;
  NavSender nav;
  void setup() override {
    bus = new hal::MemoryCanBus<2, 64>(&clock);
    store = new app::TaskStore<double>(cfg);
    task = new app::ControlTask<double>(bus->endpoint(1), *store);
    CHECK(task->start(0));
  }
  void teardown() override {
    delete task;
    delete store;
    delete bus;
  }
  /// Sample k at the task's time k periods, with the bus's clock reading late_us after it.
  void sample(std::uint16_t k, std::uint64_t late_us) {
    const std::uint64_t t_us = k * kPeriodUs;
    clock.now_us = t_us + late_us;
    for (std::size_t i = 0; i < kNav; ++i) (void)task->onFrame(nav.frame(i, sampleAt(k)), t_us);
    CanFrame f;
    while (bus->endpoint(0).pop(f) == hal::PopResult::Received) {
    }
  }
};

TEST(ControlTaskDeadline, CommandsAreTakenUpToOnePeriodAfterTheStepAndRefusedAfterIt) {
  sample(0, kPeriodUs);  // the first step (and its status frame) at the deadline itself
  UNSIGNED_LONGS_EQUAL(1, task->stepsRun());
  UNSIGNED_LONGS_EQUAL(0, task->txFailures());
  sample(1, kPeriodUs);
  UNSIGNED_LONGS_EQUAL(0, task->txFailures());
  sample(2, kPeriodUs + 1U);  // one microsecond past it: all three ThrCmd frames refused
  UNSIGNED_LONGS_EQUAL(3, task->stepsRun());
  UNSIGNED_LONGS_EQUAL(proto::ThrusterCommandEncoder::frameCount(task->lastStep().commands), task->txFailures());
  CHECK((task->faults() & proto::fault::kTxOverflow) != 0U);
}
