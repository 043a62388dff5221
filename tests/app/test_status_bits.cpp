// SPDX-License-Identifier: Apache-2.0
// ControlTask's status and fault bits, each set while its cause holds and cleared when it stops,
// and the designed defaults of app_config.hpp seen through behaviour (timeout at 150 ms, status
// every 100 ms, errors every 500 ms, zero commands every 50 ms in failsafe, 4 kN full scale).
// The task runs on an in-memory bus; navigation frames come from the project's NavEncoder, the
// commands and status frames are decoded as an ESC and a monitor see them.
//
// The reference is a constant point (radius and every rate 0), so that a sample at that point
// gives an exactly computable, tiny demand and a sample far from it a large one.
#include <cfenv>
#include <cstdint>

#include "auv/app/control_task.hpp"
#include "auv/core/protocol.hpp"
#include "auv/hal/memory_can.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv;
namespace fault = proto::fault;

namespace {

constexpr std::uint64_t kPeriodUs = 50000;  // the paper's h: see DesignedPeriodsAreThePapers
constexpr std::size_t kMaxLog = 512;
constexpr std::int32_t kRefX = 10000, kRefY = -20000, kRefZ = 30000;  // 1 m, -2 m, 3 m

app::TaskConfig<double> pointConfig(double max_force_n = app::AppDefaults::kDefaultMaxForceN) {
  // The status bits are those of a task without a supervisor (test_supervision.cpp arms one).
  app::TaskConfig<double> c = app::withoutSupervisor(app::defaultTaskConfig<double>(LawKind::kNtsm, max_force_n));
  c.reference = HelixParams<double>{1.0, -2.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0};
  return c;
}

proto::NavSampleRaw at(std::uint16_t k, std::int32_t dx = 0, std::int16_t theta = 0) {
  proto::NavSampleRaw s;
  s.sample_index = k;
  s.x = kRefX + dx;
  s.y = kRefY;
  s.z = kRefZ;
  s.theta = theta;
  s.psi = 0;
  return s;
}

struct Rig {
  explicit Rig(const app::TaskConfig<double>& c) : cfg(c), store(cfg), task(bus.endpoint(1), store) {}

  hal::MemoryCanBus<2, 64> bus;
  app::TaskConfig<double> cfg;
  app::TaskStore<double> store;
  app::ControlTask<double> task;
  proto::NavEncoder nav;
  proto::ThrusterCommandAssembler esc{static_cast<std::uint8_t>(kNumThrusters)};
  proto::StatusReceiver monitor;
  proto::ThrusterCommandRaw commands[kMaxLog];
  std::uint64_t command_us[kMaxLog] = {};
  std::size_t n_commands = 0;
  proto::ControllerStatus status{};
  std::uint64_t status_us[kMaxLog] = {};
  std::size_t n_statuses = 0;
  std::uint64_t errors_us[kMaxLog] = {};
  std::size_t n_errors = 0;
  std::uint64_t now_us = 0;

  void send(const proto::NavSampleRaw& s, std::uint64_t t_us) {
    now_us = t_us;
    CanFrame frames[proto::kNavFrameCount];
    nav.encode(s, frames);
    for (const CanFrame& f : frames) {
      CHECK(hal::PushResult::Accepted == bus.endpoint(0).push(~0ULL, f));
      CanFrame got;
      while (bus.endpoint(1).pop(got) == hal::PopResult::Received) (void)task.onFrame(got, t_us);
    }
    collect();
  }
  void tick(std::uint64_t t_us) {
    now_us = t_us;
    task.onTick(t_us);
    collect();
  }
  void collect() {
    CanFrame f;
    while (bus.endpoint(0).pop(f) == hal::PopResult::Received) {
      (void)esc.push(f);
      (void)monitor.push(f);
      proto::ThrusterCommandRaw c;
      if (esc.popCommand(c) && n_commands < kMaxLog) {
        command_us[n_commands] = now_us;
        commands[n_commands++] = c;
      }
      proto::ControllerStatus st;
      if (monitor.popStatus(st) && n_statuses < kMaxLog) {
        status = st;
        status_us[n_statuses++] = now_us;
      }
      proto::ErrorCounters e;
      if (monitor.popErrors(e) && n_errors < kMaxLog) errors_us[n_errors++] = now_us;
    }
  }
  /// Ticks every period from the last sample until the task is in failsafe.
  void tickIntoFailsafe(std::uint64_t from_us) {
    for (std::uint64_t t = from_us; task.mode() != proto::Mode::Failsafe && t < from_us + 10 * kPeriodUs;
         t += kPeriodUs)
      tick(t);
    CHECK(task.mode() == proto::Mode::Failsafe);
  }
};

}  // namespace


TEST_GROUP(StatusBits){};

TEST(StatusBits, OutputSaturatedIsSetWhileTheAllocatorSaturatesAndClearedWhenItStops) {
  app::TaskConfig<double> c = pointConfig(100.0);  // 100 N: 10 m off the point asks ~1.5 kN
  c.coast_max_periods = 0;  // any outage restarts the observers from the measurement
  Rig r(c);
  CHECK(r.task.start(0));
  r.send(at(0, 100000), 0);
  CHECK_EQUAL(1U, r.task.stepsRun());
  CHECK(r.task.faults() & fault::kOutputSaturated);
  r.tick(2 * kPeriodUs);  // a status frame leaves and carries it
  CHECK(r.status.faults & fault::kOutputSaturated);

  // Failsafe, then a sample at the point: the observers restart from it (no outage is bridged
  // with coast_max_periods = 0), the demand is ~0.
  r.tickIntoFailsafe(3 * kPeriodUs);
  r.send(at(8), 8 * kPeriodUs);
  CHECK(r.task.mode() == proto::Mode::Running);
  CHECK_FALSE(r.task.faults() & fault::kOutputSaturated);
  r.tick(10 * kPeriodUs);
  CHECK_FALSE(r.status.faults & fault::kOutputSaturated);
}

TEST(StatusBits, OutputSaturatedIsNeverSetWithinTheLimits) {
  Rig r(pointConfig());
  CHECK(r.task.start(0));
  for (std::uint16_t k = 0; k < 5; ++k) {
    r.send(at(k), k * kPeriodUs);
    r.tick(k * kPeriodUs);
    CHECK_FALSE(r.task.faults() & fault::kOutputSaturated);
  }
}

TEST(StatusBits, DecouplingGuardIsSetWhileThePitchIsBeyondTheGuardAndClearedAfter) {
  Rig r(pointConfig());
  CHECK(r.task.start(0));
  r.send(at(0), 0);
  CHECK_FALSE(r.task.faults() & fault::kDecouplingGuard);
  // 1.45 rad: beyond the 80 degree (1.396 rad) guard, inside the bus's +-1.5708 rad.
  r.send(at(1, 0, 14500), kPeriodUs);
  CHECK(r.task.lastStep().output.status & kStatusPitchGuarded);
  CHECK(r.task.faults() & fault::kDecouplingGuard);
  CHECK_FALSE(r.task.faults() & fault::kNonFiniteOutput);
  r.tick(2 * kPeriodUs);
  CHECK(r.status.faults & fault::kDecouplingGuard);
  r.send(at(2), 2 * kPeriodUs);
  CHECK_FALSE(r.task.lastStep().output.status & kStatusPitchGuarded);
  CHECK_FALSE(r.task.faults() & fault::kDecouplingGuard);
  r.tick(4 * kPeriodUs);
  CHECK_FALSE(r.status.faults & fault::kDecouplingGuard);
}

TEST(StatusBits, NonFiniteOutputIsSetWhileTheOutputIsNotFiniteAndClearedAfter) {
  // A surge inertia at the top of double's range: any real surge demand overflows to inf, which
  // the controller must zero and flag. (The overflow is the point of this test: its flags are
  // cleared at the end so the IEEE754 plugin does not report them.)
  app::TaskConfig<double> c = pointConfig();
  c.controller.inertia.m11 = 1e308;
  Rig r(c);
  CHECK(r.task.start(0));
  r.send(at(0), 0);
  CHECK_FALSE(r.task.faults() & fault::kNonFiniteOutput);
  r.send(at(1, 100000), kPeriodUs);
  CHECK(r.task.lastStep().output.status & kStatusNonFinite);
  CHECK(r.task.faults() & fault::kNonFiniteOutput);
  CHECK_FALSE(r.task.faults() & fault::kDecouplingGuard);
  for (std::size_t i = 0; i < kNumThrusters; ++i) CHECK_EQUAL(0, r.task.lastStep().commands.cmd[i]);
  r.tick(2 * kPeriodUs);
  CHECK(r.status.faults & fault::kNonFiniteOutput);

  // Samples at the point (dithered by 0.1 mm, as a real sensor is): once the observers have
  // settled the surge demand is small enough to stay finite, and the flag clears with it.
  r.tickIntoFailsafe(3 * kPeriodUs);
  std::uint16_t k = 8;
  for (; k < 200 && (r.task.lastStep().output.status & kStatusNonFinite) != 0U; ++k) {
    r.send(at(k, k % 2), k * kPeriodUs);
    r.tick(k * kPeriodUs);
  }
  CHECK(k < 200);
  CHECK_FALSE(r.task.lastStep().output.status & kStatusNonFinite);
  CHECK_FALSE(r.task.faults() & fault::kNonFiniteOutput);
  r.tick((k + 2U) * kPeriodUs);
  CHECK_FALSE(r.status.faults & fault::kNonFiniteOutput);
  std::feclearexcept(FE_ALL_EXCEPT);
}

TEST(StatusBits, TxOverflowIsSetWhenTheBusRefusesAFrame) {
  Rig r(pointConfig());
  CHECK(r.task.start(0));
  r.send(at(0), 0);
  CHECK_FALSE(r.task.faults() & fault::kTxOverflow);
  CHECK_EQUAL(0U, r.task.txFailures());
  r.bus.endpoint(1).setTxBlocked(true);
  r.send(at(1), kPeriodUs);
  CHECK(r.task.txFailures() > 0U);
  CHECK(r.task.faults() & fault::kTxOverflow);
}

TEST(StatusBits, SensorTimeoutIsSetAtTheDesigned150MsAndClearedByTheNextSample) {
  Rig r(app::withoutSupervisor(app::defaultTaskConfig<double>(LawKind::kNtsm)));
  CHECK(r.task.start(0));
  r.send(at(0), 0);
  r.tick(149999);
  CHECK(r.task.mode() == proto::Mode::Running);
  CHECK_FALSE(r.task.faults() & fault::kSensorTimeout);
  r.tick(150000);
  CHECK(r.task.mode() == proto::Mode::Failsafe);
  CHECK(r.task.faults() & fault::kSensorTimeout);
  r.send(at(4, 10), 200000);  // 1 mm on: a sample repeating every value would be a stuck source
  CHECK(r.task.mode() == proto::Mode::Running);
  CHECK_FALSE(r.task.faults() & fault::kSensorTimeout);
}

TEST(StatusBits, StatusEvery100MsAndErrorsEvery500Ms) {
  Rig r(pointConfig());
  CHECK(r.task.start(0));
  for (std::uint64_t t = 0; t <= 2000000; t += 10000) r.tick(t);
  CHECK(r.n_statuses >= 19);
  for (std::size_t i = 1; i < r.n_statuses; ++i)
    if (r.status_us[i] != r.status_us[i - 1]) CHECK_EQUAL(100000U, r.status_us[i] - r.status_us[i - 1]);
  CHECK(r.n_errors >= 3);
  for (std::size_t i = 1; i < r.n_errors; ++i) CHECK_EQUAL(500000U, r.errors_us[i] - r.errors_us[i - 1]);
}

TEST(StatusBits, FailsafeSendsZeroCommandsEvery50MsUnderFreshIndices) {
  Rig r(pointConfig());
  CHECK(r.task.start(0));
  r.send(at(0), 0);
  r.tickIntoFailsafe(kPeriodUs);
  const std::size_t first = r.n_commands;
  const std::uint64_t from_us = r.now_us;
  for (std::uint64_t t = from_us + 10000; t <= from_us + 500000; t += 10000) r.tick(t);
  CHECK(r.n_commands - first >= 9);
  for (std::size_t i = first; i < r.n_commands; ++i) {
    for (std::size_t k = 0; k < kNumThrusters; ++k) CHECK_EQUAL(0, r.commands[i].cmd[k]);
    if (i > first) {
      CHECK_EQUAL(kPeriodUs, r.command_us[i] - r.command_us[i - 1]);
      CHECK_EQUAL(1, static_cast<std::uint16_t>(r.commands[i].sample_index - r.commands[i - 1].sample_index));
    }
  }
}

TEST(StatusBits, SampleAgeSaturatesAt255Periods) {
  Rig r(pointConfig());
  CHECK(r.task.start(0));
  r.send(at(0), 0);
  r.tick(300 * kPeriodUs);
  CHECK_EQUAL(255, r.status.sample_age);
}

TEST(StatusBits, ATaskThatCannotStartSendsZeroCommands) {
  app::TaskConfig<double> c = pointConfig();
  c.thrusters[2].max_force_n = 0.0;  // a bad vehicle description
  Rig r(c);
  CHECK_FALSE(r.task.start(0));
  CHECK(r.task.mode() == proto::Mode::Stopped);
  r.tick(kPeriodUs);
  r.tick(2 * kPeriodUs);
  CHECK(r.n_commands >= 1);
  for (std::size_t k = 0; k < kNumThrusters; ++k) CHECK_EQUAL(0, r.commands[r.n_commands - 1].cmd[k]);
}

TEST(StatusBits, DefaultFullScaleIs4kNAndTheObserversSeeWhatTheCommandsProduce) {
  const app::TaskConfig<double> c = pointConfig();
  for (const auto& t : c.thrusters) DOUBLES_EQUAL(4000.0, t.max_force_n, 0.0);
  Rig r(c);
  CHECK(r.task.start(0));
  r.send(at(0, 2345), 0);  // 23 cm off: a few hundred N, far from whole LSBs
  ThrustAllocator<double, kNumThrusters> alloc;
  CHECK(alloc.configure(c.thrusters) == AllocStatus::kOk);
  ThrustAllocator<double, kNumThrusters>::Forces f;
  for (std::size_t i = 0; i < kNumThrusters; ++i)
    f(Eigen::Index(i)) = r.task.lastStep().commands.cmd[i] * (4000.0 / 8192.0);
  const Vec5<double> want = alloc.produced(f);
  CHECK(want.cwiseAbs().maxCoeff() > 1.0);
  for (Eigen::Index i = 0; i < 5; ++i) DOUBLES_EQUAL(want(i), r.task.lastStep().tau_applied(i), 1e-9);
}
