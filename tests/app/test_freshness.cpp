// SPDX-License-Identifier: Apache-2.0
// The freshness rules (firmware/app/include/auv/app/freshness.hpp) through ControlTask's public
// interface, over the bus: replayed, repeated, delayed and frozen samples, lost samples, a
// restarted navigation node, and the relation between the rules' parameters. Each test states
// the rule it checks.
#include <cstdint>

#include "auv/app/freshness.hpp"
#include "task_rig.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv;
using namespace auv::testing;

namespace {

/// Frames of sample k exactly as a sender emitted them (captured for a later replay).
struct Captured {
  CanFrame f[kNav];
};

Captured capture(Rig& r, std::uint16_t k) {
  Captured c;
  const proto::NavSampleRaw s = sampleAt(k);
  for (std::size_t i = 0; i < kNav; ++i) c.f[i] = r.nav.frame(i, s);
  return c;
}

}  // namespace

TEST_GROUP(Freshness) {
  Rig* rig = nullptr;
  void setup() override {
    rig = new Rig;
    CHECK(rig->start());
  }
  void teardown() override { delete rig; }
  void run(std::uint16_t from, std::uint16_t to) {
    for (std::uint16_t k = from; k < to; ++k) rig->period(k);
  }
};

// Rule 2: a sample replayed any number of periods later (its own frames, valid CRC and
// counters that the 4-bit alive counter cannot tell from new ones) is never acted on and never
// moves the reference.
TEST(Freshness, ReplayedSampleIsNeverActedOnWhateverItsAge) {
  Captured old[41];
  for (std::uint16_t k = 0; k <= 40; ++k) {
    old[k] = capture(*rig, k);
    for (const CanFrame& f : old[k].f) rig->feed(f, k * kPeriodUs);
    rig->tick(k * kPeriodUs);
  }
  std::uint16_t k = 41;
  for (std::uint16_t age = 1; age <= 40; ++age, ++k) {
    const std::uint32_t steps = rig->task.stepsRun();
    const Captured& replay = old[41 - age];
    for (const CanFrame& f : replay.f) rig->feed(f, k * kPeriodUs);
    UNSIGNED_LONGS_EQUAL(steps, rig->task.stepsRun());
    UNSIGNED_LONGS_EQUAL(k - 1U, rig->task.lastStep().step);
    rig->period(k);  // the real sample of this period still goes through
    UNSIGNED_LONGS_EQUAL(steps + 1, rig->task.stepsRun());
    UNSIGNED_LONGS_EQUAL(k, rig->task.lastStep().step);
    UNSIGNED_LONGS_EQUAL(1, rig->task.lastStep().gap_periods);
  }
  CHECK(rig->task.counters().stale > 0U);
  CHECK((rig->faultsSeen() & proto::fault::kStaleSampleSeen) != 0U);
  CHECK(proto::Mode::Running == rig->task.mode());
}

// The exact frames: sample 27's four frames after sample 40.
TEST(Freshness, SampleTwentySevenAfterFortyDoesNotMoveTheStepCount) {
  Captured c27;
  for (std::uint16_t k = 0; k <= 40; ++k) {
    const Captured c = capture(*rig, k);
    if (k == 27) c27 = c;
    for (const CanFrame& f : c.f) rig->feed(f, k * kPeriodUs);
    rig->tick(k * kPeriodUs);
  }
  for (const CanFrame& f : c27.f) rig->feed(f, 41 * kPeriodUs);
  UNSIGNED_LONGS_EQUAL(40, rig->task.lastStep().step);
  UNSIGNED_LONGS_EQUAL(41, rig->task.stepsRun());
}

// Rule 2 and the tracker: a source stuck on one index with fresh counters is acted on once,
// then never again, and after the timeout the task stays in Failsafe however long it lasts.
TEST(Freshness, FrozenIndexIsNeverActedOnAgainNorReportedRunning) {
  run(0, 10);
  const proto::NavSampleRaw stuck = sampleAt(9);
  for (std::uint16_t k = 10; k < 30; ++k) {
    rig->sendSample(stuck, k * kPeriodUs);
    rig->tick(k * kPeriodUs);
    UNSIGNED_LONGS_EQUAL(10, rig->task.stepsRun());
    if (k >= 12) CHECK(proto::Mode::Failsafe == rig->task.mode());
  }
  for (std::size_t i = 0; i < rig->n_statuses; ++i) {
    if (rig->statuses[i].sample_index == 9 && rig->statuses[i].sample_age >= 3)
      CHECK(proto::Mode::Running != rig->statuses[i].mode);
  }
  // The source recovers: the next real sample is taken.
  rig->period(30);
  CHECK(proto::Mode::Running == rig->task.mode());
  UNSIGNED_LONGS_EQUAL(30, rig->task.lastStep().step);
}

// Rule 2 however often it happens: the assembler's count of stuck samples stops at 255
// (ErrorCounters), the detection and the task's own count do not. A source that sticks for one period and then recovers, 300 times over, is
// caught every time.
TEST(Freshness, AStuckSourceIsCaughtEveryTimePastItsCountersLimit) {
  run(0, 2);
  std::uint16_t k = 2;
  for (int i = 0; i < 300; ++i, ++k) {
    rig->period(k);
    CHECK(proto::Mode::Running == rig->task.mode());
    rig->sendSample(sampleAt(k), k * kPeriodUs + kPeriodUs / 2);  // the same index again
    CHECK_TEXT(proto::Mode::Failsafe == rig->task.mode(), StringFromFormat("stuck sample %d", i + 1).asCharString());
  }
  UNSIGNED_LONGS_EQUAL(255, rig->task.counters().repeated_index);
  // The task's own count of the stuck samples is 32 bits: every one of them.
  UNSIGNED_LONGS_EQUAL(300, rig->task.navHealth().frozen_samples);
  UNSIGNED_LONGS_EQUAL(300, rig->task.navHealth().failsafe_entries);
}

// Rule 5's other half: a fresh index carrying the last sample's five values exactly is a
// frozen source. Failsafe at once, the sample never acted on, and the status says why.
TEST(Freshness, FrozenValuesUnderAFreshIndexAreFailsafeAndFlagged) {
  run(0, 10);
  CHECK((rig->faultsSeen() & proto::fault::kStaleSampleSeen) == 0U);
  const std::uint32_t steps = rig->task.stepsRun();
  proto::NavSampleRaw frozen = sampleAt(9);
  frozen.sample_index = 10;
  rig->sendSample(frozen, 10 * kPeriodUs);
  rig->tick(10 * kPeriodUs);
  UNSIGNED_LONGS_EQUAL(steps, rig->task.stepsRun());
  CHECK(proto::Mode::Failsafe == rig->task.mode());
  UNSIGNED_LONGS_EQUAL(1, rig->task.navHealth().frozen_samples);
  CHECK((rig->statuses[rig->n_statuses - 1].faults & proto::fault::kStaleSampleSeen) != 0U);
}

// Rule 3: a sample delayed by more than max_latency_periods is late: dropped, counted, flagged;
// one delayed by one period is still acted on, at its own (earlier) step.
TEST(Freshness, DelayedSampleBeyondTheLatencyBoundIsLateAndFlagged) {
  run(0, 10);
  const Captured c10 = capture(*rig, 10);
  rig->tick(10 * kPeriodUs);
  rig->period(11);
  rig->tick(12 * kPeriodUs);
  const std::uint32_t steps = rig->task.stepsRun();
  for (const CanFrame& f : c10.f) rig->feed(f, 12 * kPeriodUs);  // older than sample 11: stale
  UNSIGNED_LONGS_EQUAL(steps, rig->task.stepsRun());
  // Sample 12 arrives at period 14 (two periods late): late.
  const Captured c12 = capture(*rig, 12);
  for (const CanFrame& f : c12.f) rig->feed(f, 14 * kPeriodUs);
  UNSIGNED_LONGS_EQUAL(steps, rig->task.stepsRun());
  UNSIGNED_LONGS_EQUAL(1, rig->task.navHealth().late_samples);
  UNSIGNED_LONGS_EQUAL(2, rig->task.navHealth().max_latency_periods);
  rig->tick(14 * kPeriodUs);
  rig->tick(16 * kPeriodUs);
  CHECK((rig->faultsSeen() & proto::fault::kLateSampleSeen) != 0U);
  // Sample 15 one period late (at 16): acted on, at step 15.
  const Captured c15 = capture(*rig, 15);
  for (const CanFrame& f : c15.f) rig->feed(f, 16 * kPeriodUs);
  UNSIGNED_LONGS_EQUAL(15, rig->task.lastStep().step);
  UNSIGNED_LONGS_EQUAL(1, rig->task.lastStep().latency_periods);
  // The flag went out with a status frame, and nothing late came since: the next frames are
  // clean of it.
  for (std::uint16_t k = 16; k < 22; ++k) rig->period(k);
  CHECK((rig->statuses[rig->n_statuses - 1].faults & proto::fault::kLateSampleSeen) == 0U);
  CHECK((rig->task.faults() & proto::fault::kLateSampleSeen) == 0U);
}

// Rule 3: a persistent latency beyond the bound is never acted on: the task goes to Failsafe
// and says why in the status frame.
TEST(Freshness, PersistentLatencyIsDetectedAndNeverActedOn) {
  run(0, 10);
  const std::uint32_t steps = rig->task.stepsRun();
  for (std::uint16_t k = 10; k < 40; ++k) {
    const Captured c = capture(*rig, k);
    for (const CanFrame& f : c.f) rig->feed(f, (k + 5U) * kPeriodUs);
    rig->tick((k + 5U) * kPeriodUs);
  }
  UNSIGNED_LONGS_EQUAL(steps, rig->task.stepsRun());
  CHECK(proto::Mode::Failsafe == rig->task.mode());
  CHECK(rig->task.navHealth().late_samples >= 25U);
  CHECK((rig->statuses[rig->n_statuses - 1].faults & proto::fault::kLateSampleSeen) != 0U);
  UNSIGNED_LONGS_EQUAL(0, rig->task.navHealth().restarts);
}

// Lost samples: the observers predict across the real elapsed time, and the E2E tolerance
// agrees with the timeout (the first sample after two lost ones is taken: counter step 3).
TEST(Freshness, TwoLostSamplesInsideTheTimeoutAreBridged) {
  run(0, 10);
  (void)capture(*rig, 10);  // lost: the sender's counters advance
  rig->tick(10 * kPeriodUs);
  (void)capture(*rig, 11);
  rig->tick(11 * kPeriodUs);
  rig->period(12);
  CHECK(proto::Mode::Running == rig->task.mode());
  UNSIGNED_LONGS_EQUAL(12, rig->task.lastStep().step);
  UNSIGNED_LONGS_EQUAL(3, rig->task.lastStep().gap_periods);
  UNSIGNED_LONGS_EQUAL(2, rig->task.navHealth().lost_samples);
  UNSIGNED_LONGS_EQUAL(0, rig->task.counters().counter);
}

// Rule 4: a navigation node that restarts from index 0 is taken after the timeout and three
// samples in sequence; the reference continues with the controller's clock.
TEST(Freshness, RestartedNavigationNodeIsRecognisedByTheDocumentedRule) {
  run(0, 200);
  NavSender restarted;
  std::uint16_t k = 200;
  for (; k < 204; ++k) rig->tick(k * kPeriodUs);  // the old node is gone
  CHECK(proto::Mode::Failsafe == rig->task.mode());
  CHECK((rig->faultsSeen() & proto::fault::kStaleSampleSeen) == 0U);
  const std::uint32_t steps = rig->task.stepsRun();
  for (std::uint16_t i = 0; i < 3; ++i, ++k) {
    const proto::NavSampleRaw s = sampleAt(i);
    for (std::size_t j = 0; j < kNav; ++j) rig->feed(restarted.frame(j, s), k * kPeriodUs);
    rig->tick(k * kPeriodUs);
    UNSIGNED_LONGS_EQUAL(i < 2 ? steps : steps + 1, rig->task.stepsRun());
  }
  CHECK(proto::Mode::Running == rig->task.mode());
  // The two samples held back as restart candidates were dropped, and the status says so.
  CHECK((rig->faultsSeen() & proto::fault::kStaleSampleSeen) != 0U);
  UNSIGNED_LONGS_EQUAL(1, rig->task.navHealth().restarts);
  UNSIGNED_LONGS_EQUAL(k - 1U, rig->task.lastStep().step);
}

// Rules 2 and 3: a burst of samples with advancing indices, all at one instant, moves the
// reference at most one period ahead of the clock (one epoch move; the next one is at least
// kDriftSamples samples away), and the rest of the burst is stale.
TEST(Freshness, BurstOfSamplesAtOneInstantNeverRunsTheReferenceAheadOfTheClock) {
  run(0, 10);
  const std::uint64_t now = 10 * kPeriodUs;
  for (std::uint16_t k = 10; k < 40; ++k) {
    proto::NavSampleRaw s = sampleAt(k);
    for (std::size_t i = 0; i < kNav; ++i) rig->feed(rig->nav.frame(i, s), now);
    CHECK(rig->task.lastStep().step <= 11U);
  }
  CHECK(rig->task.stepsRun() <= 13U);  // samples 10, 11 and 12 at most
  CHECK(rig->task.counters().stale > 0U);
}

// Rule 4: while the link is healthy, a burst of samples under other indices never restarts.
TEST(Freshness, NoRestartWhileTheLinkIsHealthy) {
  run(0, 50);
  NavSender other;
  for (std::uint16_t k = 50; k < 60; ++k) {
    const proto::NavSampleRaw s = sampleAt(static_cast<std::uint16_t>(1000 + k));
    for (std::size_t j = 0; j < kNav; ++j) rig->feed(other.frame(j, s), k * kPeriodUs);
    rig->period(k);
  }
  UNSIGNED_LONGS_EQUAL(0, rig->task.navHealth().restarts);
  UNSIGNED_LONGS_EQUAL(59, rig->task.lastStep().step);
}

// Rule 5: after an outage, with navigation one period late, the ESC takes the first real
// command set (the zero sets never outnumber the samples).
TEST(Freshness, RealCommandsAfterRecoveryAreNeverDroppedByTheEsc) {
  run(0, 10);
  for (std::uint16_t k = 10; k < 20; ++k) {
    (void)capture(*rig, k);
    rig->tick(k * kPeriodUs);
  }
  CHECK(proto::Mode::Failsafe == rig->task.mode());
  const Captured c = capture(*rig, 20);  // sent at period 20, delivered one period late
  rig->tick(20 * kPeriodUs);
  for (const CanFrame& f : c.f) rig->feed(f, 21 * kPeriodUs);
  rig->tick(21 * kPeriodUs);
  CHECK(proto::Mode::Running == rig->task.mode());
  // The zero set of period 20 carried index 20; the real set supersedes it under 21, and the ESC
  // took it (its last command is the controller's, not zero).
  UNSIGNED_LONGS_EQUAL(0, rig->esc.counters().mismatch);
  const proto::ThrusterCommandRaw& last = rig->commands[rig->n_commands - 1];
  UNSIGNED_LONGS_EQUAL(21, last.sample_index);
  bool nonzero = false;
  for (std::size_t j = 0; j < kNumThrusters; ++j) nonzero = nonzero || last.cmd[j] != 0;
  CHECK(nonzero);
  for (std::size_t j = 0; j < kNumThrusters; ++j) LONGS_EQUAL(rig->task.lastStep().commands.cmd[j], last.cmd[j]);
}

// After an outage longer than coast_max_periods the observers restart from the measurement
// and the reference's rate, keeping their disturbance estimates.
TEST(Freshness, LongOutageResumesFromMeasurementAndReferenceRate) {
  run(0, 10);
  const double z3_before = rig->task.controller().observer(0).z3();
  const std::uint16_t k = static_cast<std::uint16_t>(10 + rig->cfg.coast_max_periods + 5);
  for (std::uint16_t t = 10; t < k; ++t) {
    (void)capture(*rig, t);
    rig->tick(t * kPeriodUs);
  }
  rig->period(k);
  CHECK(proto::Mode::Running == rig->task.mode());
  const LesoState<double>& x = rig->task.controller().observer(0);
  DOUBLES_EQUAL(sampleAt(k).x * 1e-4, x.z1(), 1e-12);
  const HelixTrajectory<double> helix(rig->cfg.reference, rig->cfg.reference_period_s);
  DOUBLES_EQUAL(helix.sampleStep(k).rd(0), x.z2(), 1e-12);
  DOUBLES_EQUAL(z3_before, x.z3(), 1e-12);
}

TEST_GROUP(FreshnessConfig){};

// The parameters agree with each other or the task does not start.
TEST(FreshnessConfig, ParametersThatDisagreeAreRejected) {
  app::FreshnessConfig c;
  CHECK(app::FreshnessError::kOk == app::validate(c));
  UNSIGNED_LONGS_EQUAL(4, app::maxCounterStep(c));  // 3 periods of timeout + 1 of latency
  c.max_latency_periods = 2;
  CHECK(app::FreshnessError::kLatency == app::validate(c));
  c = app::FreshnessConfig{};
  c.timeout_periods = 1;
  CHECK(app::FreshnessError::kTimeout == app::validate(c));
  c = app::FreshnessConfig{};
  c.timeout_periods = 40;  // a long timeout is valid; the counter step stops at the counter's 14
  CHECK(app::FreshnessError::kOk == app::validate(c));
  UNSIGNED_LONGS_EQUAL(14, app::maxCounterStep(c));
  c = app::FreshnessConfig{};
  c.restart_confirm_samples = 1;
  CHECK(app::FreshnessError::kRestartConfirm == app::validate(c));
  c = app::FreshnessConfig{};
  c.period_us = 0;
  CHECK(app::FreshnessError::kPeriod == app::validate(c));

  hal::MemoryCanBus<2, 64> bus;
  app::TaskConfig<double> cfg = app::defaultTaskConfig<double>(LawKind::kNtsm);
  cfg.max_latency_periods = 2;  // with a 3-period timeout
  app::TaskStore<double> store(cfg);
  app::ControlTask<double> task(bus.endpoint(1), store);
  CHECK_FALSE(task.start(0));
}

// The designed defaults: 150 ms timeout, one period of latency, three samples to restart, 2 s
// bridged.
TEST(FreshnessConfig, DesignedDefaults) {
  UNSIGNED_LONGS_EQUAL(50000, app::AppDefaults::kPeriodUs);
  UNSIGNED_LONGS_EQUAL(3, app::AppDefaults::kSensorTimeoutPeriods);
  UNSIGNED_LONGS_EQUAL(1, app::AppDefaults::kMaxLatencyPeriods);
  UNSIGNED_LONGS_EQUAL(3, app::AppDefaults::kRestartConfirmSamples);
  UNSIGNED_LONGS_EQUAL(40, app::AppDefaults::kCoastMaxPeriods);
}

// The assembler's index window: only base+1 .. base+max_ahead are taken; a frame outside it
// leaves no trace (the pending sample and the E2E sequence are untouched).
// The clock arithmetic is the same on either side of 2^32 us (71 minutes), where the
// quotient stops being a 32-bit division: the period count and the timeout do not jump.
TEST(FreshnessConfig, ClockStepsAreExactAcrossTwoToTheThirtyTwoMicroseconds) {
  app::FreshnessConfig c;
  app::SampleFreshness f(c);
  const std::uint64_t t0 = 1000;
  app::SampleDecision d = f.classify(0, t0);
  CHECK(d.first);
  f.accept(0, d, t0);
  const std::uint64_t h = c.period_us;
  for (std::uint64_t k : {std::uint64_t{85899}, std::uint64_t{85900}, std::uint64_t{200000}}) {
    // 85899 periods of 50 ms end below 2^32 us, 85900 beyond it.
    UNSIGNED_LONGS_EQUAL(k, f.clockStep(t0 + k * h));
    UNSIGNED_LONGS_EQUAL(k, f.clockStep(t0 + k * h + h / 2U - 1U));
    UNSIGNED_LONGS_EQUAL(k + 1U, f.clockStep(t0 + k * h + h / 2U));
    UNSIGNED_LONGS_EQUAL(k, f.periodsSinceLast(t0 + k * h));
    UNSIGNED_LONGS_EQUAL(k - 1U, f.periodsSinceLast(t0 + k * h - 1U));
  }
}

// The rules at their edges, on SampleFreshness alone (the default configuration: h = 50 ms,
// N = 3, L = 1, K = 3).
TEST_GROUP(FreshnessEdges) {
  app::FreshnessConfig c;
  std::uint64_t h = 0;

  void setup() override { h = c.period_us; }

  /// Samples 0..4 acted on at their own instants k h.
  void actOnFive(app::SampleFreshness& f) {
    for (std::uint16_t k = 0; k < 5; ++k) {
      const app::SampleDecision d = f.classify(k, k * h);
      CHECK(d.verdict == app::SampleVerdict::kFresh);
      f.accept(k, d, k * h);
    }
  }
};

// Rule 2: a sample exactly one period ahead of the clock is consistent (and fresh); one index
// further is not.
TEST(FreshnessEdges, TheIndexWindowEndsOnePeriodAheadOfTheClock) {
  app::SampleFreshness f(c);
  actOnFive(f);
  const std::uint64_t now = 5 * h;  // kc = 5: index 6 is one period ahead
  std::uint16_t base = 0;
  std::uint16_t ahead = 0;
  CHECK(f.indexWindow(now, base, ahead));
  UNSIGNED_LONGS_EQUAL(4, base);
  UNSIGNED_LONGS_EQUAL(2, ahead);
  const app::SampleDecision edge = f.classify(6, now);
  CHECK(edge.verdict == app::SampleVerdict::kFresh);
  UNSIGNED_LONGS_EQUAL(6, edge.step);
  UNSIGNED_LONGS_EQUAL(5, edge.ref_step);  // never ahead of the clock
  CHECK(f.classify(7, now).verdict == app::SampleVerdict::kStale);
}

// Rule 3, both ways: a sender whose clock runs 0.5 % fast or slow against ours (one period in
// 200 samples) is followed for 2000 samples, every one fresh, by moving the epoch one period
// back or on; the reference step never runs ahead of the clock, nor more than a period behind
// the sample. Without the epoch's moves the fast sender would leave the index window after
// some 300 samples and the slow one would be late from some 200 on.
TEST(FreshnessEdges, ASenderWhoseClockDriftsIsFollowedByMovingTheEpoch) {
  for (const double rate : {0.995, 1.005}) {  // the sender's period, in ours
    app::SampleFreshness f(c);
    for (std::uint32_t k = 0; k < 2000; ++k) {
      const auto now = static_cast<std::uint64_t>(static_cast<double>(k) * rate * static_cast<double>(h));
      const auto index = static_cast<std::uint16_t>(k);
      const app::SampleDecision d = f.classify(index, now);
      CHECK_TEXT(d.verdict == app::SampleVerdict::kFresh, k == 0 ? "first" : "drifting sender dropped");
      CHECK(d.ref_step <= f.clockStep(now));
      CHECK(d.ref_step + 1U >= d.step);
      f.accept(index, d, now);
    }
  }
}

// Rule 4: before the timeout, samples that do not fit the old epoch are stale, however many
// come in sequence; no restart is pending.
TEST(FreshnessEdges, NoRestartCandidateBeforeTheTimeout) {
  app::SampleFreshness f(c);
  actOnFive(f);
  for (std::uint16_t j = 0; j < 6; ++j) {
    // Indices from 1000 on, one per period, inside the N = 3 periods after sample 4.
    const std::uint64_t now = 4 * h + (j % 2U) * h;
    CHECK(f.classify(static_cast<std::uint16_t>(1000U + j), now).verdict == app::SampleVerdict::kStale);
  }
  // After the timeout the same kind of sequence needs its own K = 3 samples from scratch.
  const std::uint64_t out = 8 * h;
  CHECK(f.classify(2000, out).verdict == app::SampleVerdict::kRestartPending);
  CHECK(f.classify(2001, out + h).verdict == app::SampleVerdict::kRestartPending);
  CHECK(f.classify(2002, out + 2 * h).verdict == app::SampleVerdict::kRestarted);
}

// Rule 4: the candidates' indices must increase by exactly 1; a gap or a repeat starts the
// count again, as does a second sample in the same clock period.
TEST(FreshnessEdges, RestartNeedsConsecutiveIndicesInLaterPeriods) {
  app::SampleFreshness f(c);
  actOnFive(f);
  std::uint64_t now = 9 * h;
  for (std::uint16_t idx : {std::uint16_t{100}, std::uint16_t{102}, std::uint16_t{104}, std::uint16_t{106},
                            std::uint16_t{106}}) {
    CHECK(f.classify(idx, now).verdict == app::SampleVerdict::kRestartPending);
    now += h;
  }
  // 107 a period after 106 is the second in a row.
  CHECK(f.classify(107, now).verdict == app::SampleVerdict::kRestartPending);
  // 108 in the same period as 107 starts the count again; 109 and 110 complete it.
  CHECK(f.classify(108, now).verdict == app::SampleVerdict::kRestartPending);
  CHECK(f.classify(109, now + h).verdict == app::SampleVerdict::kRestartPending);
  CHECK(f.classify(110, now + 2 * h).verdict == app::SampleVerdict::kRestarted);
}

TEST_GROUP(AssemblerWindow) {
  proto::SensorSampleAssembler asmb;
  proto::NavEncoder enc;
  CanFrame f[kNav];
  proto::NavSampleRaw out;
  void encode(std::uint16_t k) { enc.encode(sampleAt(k), f); }
};

TEST(AssemblerWindow, EdgesOfTheWindow) {
  asmb.setIndexWindow(100, 3);
  encode(100);  // base itself: stale
  for (const CanFrame& fr : f) CHECK(proto::FrameStatus::Stale == asmb.push(fr));
  encode(104);  // base + 4: beyond
  for (const CanFrame& fr : f) CHECK(proto::FrameStatus::Stale == asmb.push(fr));
  UNSIGNED_LONGS_EQUAL(8, asmb.counters().stale);
  UNSIGNED_LONGS_EQUAL(0, asmb.counters().counter);
  encode(103);  // base + 3: the edge, taken; its counter step (3 from the first) is in sequence
  for (const CanFrame& fr : f) CHECK(proto::FrameStatus::Accepted == asmb.push(fr));
  CHECK(asmb.popSample(out));
  UNSIGNED_LONGS_EQUAL(103, out.sample_index);
  asmb.setIndexWindow(103, 1);
  encode(104);  // base + 1: taken
  for (const CanFrame& fr : f) CHECK(proto::FrameStatus::Accepted == asmb.push(fr));
  CHECK(asmb.popSample(out));
  asmb.clearIndexWindow();
  encode(50);  // without a window: a far step back starts a new sample (the caller decides)
  for (const CanFrame& fr : f) CHECK(proto::FrameStatus::Accepted == asmb.push(fr));
  CHECK(asmb.popSample(out));
  UNSIGNED_LONGS_EQUAL(50, out.sample_index);
}

TEST(AssemblerWindow, WindowAcrossTheIndexWrap) {
  asmb.setIndexWindow(65534, 4);
  encode(1);  // 65534 + 3 modulo 2^16
  for (const CanFrame& fr : f) CHECK(proto::FrameStatus::Accepted == asmb.push(fr));
  CHECK(asmb.popSample(out));
  UNSIGNED_LONGS_EQUAL(1, out.sample_index);
}

// A status frame dropped after its E2E check (a mode out of range) leaves no trace: the next
// frame in sequence is taken.
TEST(AssemblerWindow, StatusFrameOutOfRangeDoesNotMoveTheSequence) {
  proto::StatusEncoder tx;
  proto::StatusReceiver rx;
  proto::ControllerStatus st;
  CanFrame a, bad, b;
  tx.encodeStatus(st, a);  // counter 0
  proto::StatusEncoder other;
  CanFrame skip;
  other.encodeStatus(st, skip);  // counter 0 of another sender: burn one counter value
  other.encodeStatus(st, bad);   // counter 1
  bad.data[2] = 4;               // mode 4: out of range, CRC recomputed below
  bad.data[0] = e2e::frameCrc(proto::info(proto::Message::CtrlStatus).data_id, bad);
  tx.encodeStatus(st, b);  // counter 1
  CHECK(proto::FrameStatus::Accepted == rx.push(a));
  CHECK(proto::FrameStatus::OutOfRange == rx.push(bad));
  CHECK(proto::FrameStatus::Accepted == rx.push(b));
}
