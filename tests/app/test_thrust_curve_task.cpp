// SPDX-License-Identifier: Apache-2.0
// The control task with a thruster curve (TaskConfig::thrust_curve): every command it sends is
// the inverse curve of the allocated force, the observers are told the thrust the curve gives
// for the command as quantised on the bus, and a force beyond a thruster's reverse limit raises
// kOutputSaturated although the allocator did not scale.
#include <cmath>

#include "task_rig.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv;
using namespace auv::testing;

namespace {

constexpr double kMaxForceN = VehicleLimits::kUnlimitedMaxForceN;  // the allocator never scales

app::TaskConfig<double> curveConfig(double reverse_ratio) {
  app::TaskConfig<double> c = app::withoutSupervisor(app::defaultTaskConfig<double>(LawKind::kNtsm, kMaxForceN));
  c.thrust_curve.conversion = ThrustConversion::kQuadratic;
  c.thrust_curve.dead_band = 0.06;
  c.thrust_curve.reverse_ratio = reverse_ratio;
  return c;
}

}  // namespace

TEST_GROUP(TaskThrustCurve){};

TEST(TaskThrustCurve, CommandsAreTheInverseAndTheObserversSeeTheQuantisedThrust) {
  Rig rig(curveConfig(0.77));
  CHECK_TRUE(rig.start());
  ThrustCurve<double> curve;
  CHECK(curve.configure(rig.cfg.thrust_curve) == ThrustCurveError::kOk);
  ThrusterSpec<double> spec[kNumThrusters];
  defaultThrusterLayout(spec, kMaxForceN);
  ThrustAllocator<double, kNumThrusters> alloc;
  CHECK(alloc.configure(spec) == AllocStatus::kOk);
  std::size_t nonzero = 0;
  for (std::uint16_t k = 0; k < 40; ++k) {
    rig.period(k);
    const auto& step = rig.task.lastStep();
    // The allocator's forces for the step's thrust demand, and what the bus then carries.
    ThrustAllocator<double, kNumThrusters>::Result a;
    (void)alloc.allocateForces(step.output.tau, a);
    ThrustAllocator<double, kNumThrusters>::Forces produced;
    for (std::size_t i = 0; i < kNumThrusters; ++i) {
      const auto e = Eigen::Index(i);
      bool clamped = false;
      const double u = curve.command(a.force_n(e) / kMaxForceN, clamped);
      const long raw = std::lround(u * 8192.0);
      LONGS_EQUAL(raw < -32768 ? -32768 : (raw > 32767 ? 32767 : raw), step.commands.cmd[i]);
      if (step.commands.cmd[i] != 0) {
        ++nonzero;
        CHECK(std::fabs(step.commands.cmd[i] / 8192.0) > 0.06);  // the dead band is jumped
      }
      produced(e) = curve.thrust(step.commands.cmd[i] / 8192.0) * kMaxForceN;
    }
    const Vec5<double> tau = alloc.produced(produced);
    for (int c = 0; c < 5; ++c) DOUBLES_EQUAL(tau(c), step.tau_applied(c), 1e-9 * (1.0 + std::fabs(tau(c))));
  }
  CHECK(nonzero > 0);
}

TEST(TaskThrustCurve, AForceBeyondTheReverseLimitIsReportedAsSaturation) {
  // The same flight twice: with a weak reverse (10 N of 1 MN forward) some thruster is asked for
  // more reverse thrust than it has, with a symmetric one never (the allocator never scales).
  Rig weak(curveConfig(1e-5));
  Rig symmetric(curveConfig(1.0));
  CHECK_TRUE(weak.start());
  CHECK_TRUE(symmetric.start());
  bool weak_saturated = false;
  for (std::uint16_t k = 0; k < 40; ++k) {
    weak.period(k);
    symmetric.period(k);
    const bool flagged = (weak.task.faults() & proto::fault::kOutputSaturated) != 0U;
    bool at_reverse_limit = false;
    for (std::int16_t c : weak.task.lastStep().commands.cmd) at_reverse_limit = at_reverse_limit || c == -8192;
    CHECK_EQUAL(at_reverse_limit, flagged);
    weak_saturated = weak_saturated || flagged;
    CHECK_EQUAL(0U, symmetric.task.faults() & proto::fault::kOutputSaturated);
  }
  CHECK_TRUE(weak_saturated);
}
