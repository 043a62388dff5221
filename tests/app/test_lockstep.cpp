// SPDX-License-Identifier: Apache-2.0
// Lockstep time (firmware/app/include/auv/app/lockstep.hpp): which frames move time, how the
// 16-bit sample index is unwrapped, and when the feeder ticks the task. The ticks are seen
// through the status frames the task sends on them, with a status period of one control period.
#include <cstdint>

#include "auv/app/lockstep.hpp"
#include "task_rig.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv;
using namespace auv::testing;

namespace {

constexpr auto kPeriod = static_cast<std::uint32_t>(kPeriodUs);

CanFrame navFrame(NavSender& nav, std::size_t slot, std::uint16_t k) { return nav.frame(slot, sampleAt(k)); }

/// A task that sends a status frame on every tick at a new period.
app::TaskConfig<double> statusEveryPeriod() {
  app::TaskConfig<double> c = app::withoutSupervisor(app::defaultTaskConfig<double>(LawKind::kNtsm));
  c.status_period_us = kPeriod;
  return c;
}

}  // namespace

TEST_GROUP(LockstepTime) {
  app::LockstepTime time{kPeriod};
  NavSender nav;
};

TEST(LockstepTime, TimeIsZeroUntilTheFirstNavigationFrame) {
  CHECK_FALSE(time.started());
  UNSIGNED_LONGS_EQUAL(0U, time.nowUs());
  CHECK(time.observe(navFrame(nav, 2, 300)));
  CHECK(time.started());
  UNSIGNED_LONGS_EQUAL(300U, time.step());
  UNSIGNED_LONGS_EQUAL(300U * kPeriod, time.nowUs());
}

TEST(LockstepTime, EveryNavigationMessageMovesTime) {
  for (std::size_t slot = 0; slot < kNav; ++slot) {
    const auto k = static_cast<std::uint16_t>(10U + slot);
    CHECK(time.observe(navFrame(nav, slot, k)));
    UNSIGNED_LONGS_EQUAL(k, time.step());
  }
}

TEST(LockstepTime, AnOlderSampleIsValidButTimeNeverGoesBack) {
  CHECK(time.observe(navFrame(nav, 0, 50)));
  CHECK(time.observe(navFrame(nav, 0, 49)));
  UNSIGNED_LONGS_EQUAL(50U, time.step());
  CHECK(time.observe(navFrame(nav, 1, 50)));  // the same sample: no move either
  UNSIGNED_LONGS_EQUAL(50U, time.step());
  CHECK(time.observe(navFrame(nav, 1, 53)));  // a jump of three samples
  UNSIGNED_LONGS_EQUAL(53U, time.step());
}

TEST(LockstepTime, TheSampleIndexIsUnwrappedPastItsSixteenBits) {
  CHECK(time.observe(navFrame(nav, 0, 65534)));
  CHECK(time.observe(navFrame(nav, 0, 65535)));
  CHECK(time.observe(navFrame(nav, 0, 0)));
  CHECK(time.observe(navFrame(nav, 0, 2)));
  UNSIGNED_LONGS_EQUAL(65536U + 2U, time.step());
  UNSIGNED_LONGS_EQUAL((65536ULL + 2U) * kPeriod, time.nowUs());
}

TEST(LockstepTime, AFrameOfAnOldSampleAcrossTheWrapDoesNotMoveTime) {
  CHECK(time.observe(navFrame(nav, 0, 1)));
  CHECK(time.observe(navFrame(nav, 0, 65535)));  // two samples before index 1, not 65534 after
  UNSIGNED_LONGS_EQUAL(1U, time.step());
}

TEST(LockstepTime, OnlyValidNavigationFramesCount) {
  CanFrame bad_crc = navFrame(nav, 0, 7);
  bad_crc.data[0] = static_cast<std::uint8_t>(bad_crc.data[0] ^ 0x01U);
  CHECK_FALSE(time.observe(bad_crc));

  CanFrame short_frame = navFrame(nav, 0, 7);
  short_frame.len = 7;
  CHECK_FALSE(time.observe(short_frame));

  CanFrame extended = navFrame(nav, 0, 7);
  extended.flags = kCanFlagExtended;
  CHECK_FALSE(time.observe(extended));

  // A valid frame of another message (SupCmd) with the index bytes where a sample's would be.
  SupSender sup;
  CanFrame other = sup.frame(proto::SupCommand::Arm, 1);
  le::storeU16(&other.data[6], 7);
  CHECK_FALSE(time.observe(other));

  CanFrame unknown = navFrame(nav, 0, 7);
  unknown.id = 0x7FF;
  CHECK_FALSE(time.observe(unknown));

  CHECK_FALSE(time.started());
  UNSIGNED_LONGS_EQUAL(0U, time.nowUs());
}

TEST_GROUP(LockstepFeeder) {
  Rig* rig = nullptr;
  app::LockstepFeeder<double>* feeder = nullptr;
  void setup() override {
    rig = new Rig(statusEveryPeriod());
    CHECK(rig->start());
    feeder = new app::LockstepFeeder<double>(rig->task, kPeriod);
  }
  void teardown() override {
    delete feeder;
    delete rig;
  }
  /// Feeds frame slot of sample k through the feeder; true if a step ran.
  bool feed(std::size_t slot, std::uint16_t k) {
    const bool stepped = feeder->feed(rig->nav.frame(slot, sampleAt(k)));
    rig->collect();
    return stepped;
  }
  /// All of sample k's frames; true if the last one ran a step.
  bool sample(std::uint16_t k) {
    bool stepped = false;
    for (std::size_t slot = 0; slot < kNav; ++slot) stepped = feed(slot, k);
    return stepped;
  }
};

TEST(LockstepFeeder, ACompleteSampleStepsOnItsOwnTimeAndIsAnswered) {
  CHECK_FALSE(feed(0, 20));
  CHECK_FALSE(feed(1, 20));
  CHECK_FALSE(feed(2, 20));
  CHECK(feed(3, 20));
  CHECK(rig->answered(20));
  UNSIGNED_LONGS_EQUAL(20U * kPeriod, feeder->callTimeUs());
  UNSIGNED_LONGS_EQUAL(20U * kPeriod, feeder->time().nowUs());
}

TEST(LockstepFeeder, TheStepsTimeIsTickedRightAfterItsStepAndOnlyOnce) {
  CHECK(sample(20));
  const std::size_t after_step = rig->n_statuses;
  CHECK(after_step >= 1U);  // the tick of time 20 sent its status
  UNSIGNED_LONGS_EQUAL(20U, rig->statuses[after_step - 1U].sample_index);
  feeder->finish();  // time 20 is ticked already
  rig->collect();
  UNSIGNED_LONGS_EQUAL(after_step, rig->n_statuses);
}

TEST(LockstepFeeder, ATimeWithoutAStepIsTickedWhenALaterSampleBegins) {
  CHECK(sample(20));
  const std::size_t n = rig->n_statuses;
  CHECK_FALSE(feed(0, 21));  // time 21 begins; its sample never completes
  rig->collect();
  UNSIGNED_LONGS_EQUAL(n, rig->n_statuses);
  CHECK_FALSE(feed(0, 22));  // time 22 begins: 21 is ticked first, one period after 20's step
  UNSIGNED_LONGS_EQUAL(n + 1U, rig->n_statuses);
  UNSIGNED_LONGS_EQUAL(1U, rig->statuses[n].sample_age);
  UNSIGNED_LONGS_EQUAL(20U, rig->statuses[n].sample_index);
}

TEST(LockstepFeeder, FinishTicksATimeThatHadNoStep) {
  CHECK(sample(20));
  CHECK_FALSE(feed(0, 21));
  const std::size_t n = rig->n_statuses;
  feeder->finish();
  rig->collect();
  UNSIGNED_LONGS_EQUAL(n + 1U, rig->n_statuses);
  UNSIGNED_LONGS_EQUAL(21U * kPeriod, feeder->callTimeUs());
  feeder->finish();  // idempotent
  rig->collect();
  UNSIGNED_LONGS_EQUAL(n + 1U, rig->n_statuses);
}

TEST(LockstepFeeder, AFrameThatDoesNotMoveTimeIsFedAtTheCurrentTime) {
  CHECK(sample(20));
  CanFrame bad = rig->nav.frame(0, sampleAt(25));
  bad.data[0] = static_cast<std::uint8_t>(bad.data[0] ^ 0x10U);
  CHECK_FALSE(feeder->feed(bad));  // the task sees it at time 20 and counts a CRC error
  rig->collect();
  UNSIGNED_LONGS_EQUAL(20U * kPeriod, feeder->callTimeUs());
  UNSIGNED_LONGS_EQUAL(1U, rig->task.counters().crc);
  CHECK(sample(21));  // and the next sample steps on its own time
  UNSIGNED_LONGS_EQUAL(21U * kPeriod, feeder->callTimeUs());
}

TEST(LockstepFeeder, ConsecutiveSamplesStepOncePerPeriod) {
  for (std::uint16_t k = 30; k < 40; ++k) CHECK(sample(k));
  UNSIGNED_LONGS_EQUAL(10U, rig->task.stepsRun());
  for (std::uint16_t k = 30; k < 40; ++k) CHECK(rig->answered(k));
}

TEST(LockstepFeeder, OutOfRunningEveryFrameIsFollowedByItsTimesTick) {
  CHECK(sample(20));
  const std::size_t n = rig->n_commands;
  CHECK_FALSE(feed(0, 30));  // ten periods without a sample: not seen until a tick
  UNSIGNED_LONGS_EQUAL(n, rig->n_commands);
  CHECK(proto::Mode::Running == rig->task.mode());
  CHECK_FALSE(feed(0, 31));  // time 30 ticked: the timeout; the task is out of Running, so
                             // time 31 is ticked right after the frame, not when 32 begins
  CHECK(proto::Mode::Failsafe == rig->task.mode());
  UNSIGNED_LONGS_EQUAL(n + 2U, rig->n_commands);  // the zero sets of times 30 and 31
  CHECK_FALSE(feed(1, 31));  // a tick again, within the same period: no further zero set
  UNSIGNED_LONGS_EQUAL(n + 2U, rig->n_commands);
}
