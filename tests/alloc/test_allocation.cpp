// SPDX-License-Identifier: Apache-2.0
// Thrust allocation: oracles are the defining identities (T T^+ = I, tau = T f), the layout's
// geometry written out by hand, and the saturation contract (limits held, direction kept).
#include <cfenv>
#include <cmath>
#include <cstdint>
#include <string>

#include "auv/core/fixed.hpp"
#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/core/vehicle.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv;

namespace {

using Alloc = ThrustAllocator<double, kNumThrusters>;

Alloc make(double limit_n) {
  ThrusterSpec<double> spec[kNumThrusters];
  defaultThrusterLayout(spec, limit_n);
  Alloc a;
  CHECK_TRUE(a.configure(spec) == AllocStatus::kOk);
  return a;
}

double cosAngle(const Vec5<double>& a, const Vec5<double>& b) {
  return a.dot(b) / (a.norm() * b.norm());
}

}  // namespace

TEST_GROUP(ThrustAllocation){};

TEST(ThrustAllocation, DefaultLayoutGeometryMatchesItsDescription) {
  const Alloc a = make(100);
  const auto& t = a.configuration();
  // Surge pair: X = 1 each, yaw moment -y: +0.3 (port, y = -0.3) and -0.3 (starboard).
  DOUBLES_EQUAL(1.0, t(0, 0), 0);
  DOUBLES_EQUAL(0.30, t(4, 0), 1e-15);
  DOUBLES_EQUAL(-0.30, t(4, 1), 1e-15);
  // Sway pair: Y = 1, yaw moment +x: +0.6 (bow), -0.6 (stern).
  DOUBLES_EQUAL(0.60, t(4, 2), 1e-15);
  DOUBLES_EQUAL(-0.60, t(4, 3), 1e-15);
  // Heave pair: Z = 1, pitch moment -x: -0.6 (bow), +0.6 (stern).
  DOUBLES_EQUAL(-0.60, t(3, 4), 1e-15);
  DOUBLES_EQUAL(0.60, t(3, 5), 1e-15);
}

TEST(ThrustAllocation, PseudoInverseIsARightInverse) {
  const Alloc a = make(100);
  const Eigen::Matrix<double, 5, 5> p = a.configuration() * a.pseudoInverse();
  CHECK_TRUE((p - Eigen::Matrix<double, 5, 5>::Identity()).cwiseAbs().maxCoeff() < 1e-12);
}

TEST(ThrustAllocation, UnsaturatedTauIsReproducedExactly) {
  const Alloc a = make(1e6);
  Vec5<double> tau;
  tau << 120, -35, 18, 4.5, -9;
  const Alloc::Result r = a.allocate(tau);
  DOUBLES_EQUAL(1.0, r.scale, 0);
  CHECK_TRUE((r.tau_applied - tau).cwiseAbs().maxCoeff() < 1e-9);
}

TEST(ThrustAllocation, SaturationHoldsLimitsAndKeepsDirection) {
  const Alloc a = make(100);
  for (int k = 0; k < 50; ++k) {
    Vec5<double> tau;
    tau << 900 * std::sin(k), 700 * std::cos(2.0 * k), 300 * std::sin(3.0 * k + 1), 80 * std::cos(k + 2.0),
        150 * std::sin(0.5 * k);
    const Alloc::Result r = a.allocate(tau);
    CHECK_TRUE(r.force_n.cwiseAbs().maxCoeff() <= 100.0);
    CHECK_TRUE(r.scale <= 1.0);
    DOUBLES_EQUAL(1.0, cosAngle(r.tau_applied, tau), 1e-12);
    CHECK_TRUE((a.produced(r.force_n) - r.tau_applied).cwiseAbs().maxCoeff() < 1e-9);
  }
}

TEST(ThrustAllocation, SaturationActsOnlyWhenALimitIsExceeded) {
  const Alloc a = make(100);
  Vec5<double> tau;
  tau << 150, 0, 0, 0, 0;  // two surge thrusters at 75 N each
  CHECK_EQUAL(1.0, a.allocate(tau).scale);
  tau << 250, 0, 0, 0, 0;  // 125 N each: scaled to 100 N, 200 N total
  const Alloc::Result r = a.allocate(tau);
  DOUBLES_EQUAL(0.8, r.scale, 1e-12);
  DOUBLES_EQUAL(200.0, r.tau_applied(0), 1e-9);
}

TEST(ThrustAllocation, NonFiniteTauGivesZeroForce) {
  const Alloc a = make(100);
  Vec5<double> tau;
  tau << 1, 2, 3, 4, HUGE_VAL;
  const Alloc::Result r = a.allocate(tau);
  CHECK_EQUAL(0.0, r.force_n.cwiseAbs().maxCoeff());
  CHECK_EQUAL(0.0, r.tau_applied.cwiseAbs().maxCoeff());
  // The finiteness test is one sum of tau(k) * 0 (allFinite()): the injected infinity raises
  // FE_INVALID there, as documented; a division by zero or an overflow would be a failure.
  CHECK_EQUAL(0, std::fetestexcept(FE_DIVBYZERO | FE_OVERFLOW));
  std::feclearexcept(FE_INVALID);
}

TEST(ThrustAllocation, RejectsBadSpecAndRankDeficientLayouts) {
  ThrusterSpec<double> spec[kNumThrusters];
  defaultThrusterLayout(spec, 100.0);
  spec[2].max_force_n = 0;
  Alloc a;
  CHECK_TRUE(a.configure(spec) == AllocStatus::kBadSpec);
  defaultThrusterLayout(spec, 100.0);
  spec[0].dir_x = 0.5;  // not unit
  CHECK_TRUE(a.configure(spec) == AllocStatus::kBadSpec);
  defaultThrusterLayout(spec, 100.0);
  // Both heave thrusters at the same place: no pitch moment can be made.
  spec[4].pos_x_m = 0;
  spec[5].pos_x_m = 0;
  CHECK_TRUE(a.configure(spec) == AllocStatus::kNotFullRank);
  CHECK_FALSE(a.configured());
  Vec5<double> tau;
  tau << 1, 1, 1, 1, 1;
  CHECK_EQUAL(0.0, a.allocate(tau).force_n.cwiseAbs().maxCoeff());
}

TEST(ThrustAllocation, FloatAllocatorAgreesWithDouble) {
  ThrusterSpec<float> spec[kNumThrusters];
  defaultThrusterLayout(spec, 100.0f);
  ThrustAllocator<float, kNumThrusters> af;
  CHECK_TRUE(af.configure(spec) == AllocStatus::kOk);
  const Alloc ad = make(100);
  Vec5<double> tau;
  tau << 300, -120, 40, 10, -25;
  const auto rd = ad.allocate(tau);
  const auto rf = af.allocate(tau.cast<float>());
  for (Eigen::Index i = 0; i < 6; ++i) DOUBLES_EQUAL(rd.force_n(i), double(rf.force_n(i)), 1e-4);
}

TEST(ThrustAllocation, TheUnitLengthAndRankChecksAtTheirTolerances) {
  ThrusterSpec<double> spec[kNumThrusters];
  Alloc a;
  // A direction of squared length 1.0005 is unit within 1e-3; 1.002 is not.
  defaultThrusterLayout(spec, 100.0);
  spec[0].dir_x = std::sqrt(1.0005);
  CHECK_TRUE(a.configure(spec) == AllocStatus::kOk);
  spec[0].dir_x = std::sqrt(1.002);
  CHECK_TRUE(a.configure(spec) == AllocStatus::kBadSpec);
  // A pitch moment from a 10 um arm only: T T^T's pivot is 5e-11 of its largest diagonal,
  // below the 1e-6 rank tolerance: not full rank, although no pivot is exactly 0.
  defaultThrusterLayout(spec, 100.0);
  spec[4].pos_x_m = 0;
  spec[5].pos_x_m = 1e-5;
  CHECK_TRUE(a.configure(spec) == AllocStatus::kNotFullRank);
  // A 1 mm arm: the pivot is 2.5e-7 of the largest diagonal, below the tolerance, while T^+'s
  // entries (about 1000) stay inside the product bound (kMatVecEntryLimit): the rank test alone
  // refuses it.
  spec[5].pos_x_m = 1e-3;
  CHECK_TRUE(a.configure(spec) == AllocStatus::kNotFullRank);
  // A 10 cm arm is a real layout.
  spec[5].pos_x_m = 0.1;
  CHECK_TRUE(a.configure(spec) == AllocStatus::kOk);
}

TEST(ThrustAllocation, RefusesLeverArmsBeyondTheExactProductBound) {
  // A moment arm of 4096 m (kMatVecEntryLimit) or more would break the fixed-point step's exact
  // row sums: refused as a bad spec, in every scalar (without the check the rank test would
  // refuse it too, as kNotFullRank: its pitch row dwarfs the force rows). 100 m is accepted.
  ThrusterSpec<double> spec[kNumThrusters];
  Alloc a;
  defaultThrusterLayout(spec, 100.0);
  spec[4].pos_x_m = -4096.0;
  CHECK_TRUE(a.configure(spec) == AllocStatus::kBadSpec);
  spec[4].pos_x_m = -100.0;
  CHECK_TRUE(a.configure(spec) == AllocStatus::kOk);
  ThrusterSpec<float> specf[kNumThrusters];
  defaultThrusterLayout(specf, 100.0f);
  specf[4].pos_x_m = -5000.0f;
  ThrustAllocator<float, kNumThrusters> af;
  CHECK_TRUE(af.configure(specf) == AllocStatus::kBadSpec);
}

TEST(ThrustAllocation, SaturationScaleIsTheReciprocalOfTheLargestRatioOverOne) {
  SaturationScale<double> s;
  s.push(50.0, 100.0);
  s.push(100.0, 100.0);  // at its limit: not over it
  CHECK_FALSE(s.saturated());
  DOUBLES_EQUAL(1.0, s.scale(), 0);
  s.push(150.0, 100.0);
  s.push(90.0, 40.0);  // the largest ratio, 2.25, neither the first nor the last pushed
  s.push(120.0, 100.0);
  CHECK(s.saturated());
  DOUBLES_EQUAL(40.0 / 90.0, s.scale(), 1e-15);
}

TEST(ThrustAllocation, FixedSaturationScaleIsTheExactSmallestLimitOverForceRoundedOnce) {
  // Random forces and limits over the Q16.16 range: the scale is within half an LSB of
  // min(l_i / f_i) over the forces over their limits (a quotient of each force's own rounding
  // would be up to about 2 LSB off).
  std::uint32_t seed = 12345U;
  auto next = [&seed]() {
    seed = seed * 1664525U + 1013904223U;
    return seed;
  };
  SaturationScale<Q16_16> at_limit;
  at_limit.push(Q16_16(100), Q16_16(100));  // at its limit: not over it
  CHECK_FALSE(at_limit.saturated());
  CHECK(at_limit.scale() == Q16_16(1));
  for (int trial = 0; trial < 20000; ++trial) {
    SaturationScale<Q16_16> s;
    double want = 1.0;
    const int n = 1 + static_cast<int>(next() % 8U);
    for (int i = 0; i < n; ++i) {
      const auto l_raw = static_cast<std::int32_t>(1U + next() % (200U << 16));       // (0, 200 N]
      const auto f_raw = static_cast<std::int32_t>(next() % (static_cast<std::uint32_t>(l_raw) * 4U));
      s.push(Q16_16::fromRaw(f_raw), Q16_16::fromRaw(l_raw));
      if (f_raw > l_raw) want = std::fmin(want, double(l_raw) / double(f_raw));
    }
    CHECK_EQUAL(want < 1.0, s.saturated());
    const double got = s.scale().toDouble();
    if (want < 1.0 && std::fabs(got - want) > 0.5 / 65536.0 + 1e-12) {
      FAIL(("scale off by more than half an LSB in trial " + std::to_string(trial)).c_str());
    }
  }
}

TEST(ThrustAllocation, FixedPointSaturationHoldsLimitsAndScalesTheLargestDemandToItsLimit) {
  using Q = Q16_16;
  ThrusterSpec<Q> spec[kNumThrusters];
  defaultThrusterLayout(spec, Q(100));
  ThrustAllocator<Q, kNumThrusters> a;
  CHECK_TRUE(a.configure(spec) == AllocStatus::kOk);
  for (int k = 0; k < 50; ++k) {
    Vec5<Q> tau;
    tau << Q::fromDouble(900 * std::sin(k)), Q::fromDouble(700 * std::cos(2.0 * k)),
        Q::fromDouble(300 * std::sin(3.0 * k + 1)), Q::fromDouble(80 * std::cos(k + 2.0)),
        Q::fromDouble(150 * std::sin(0.5 * k));
    const auto r = a.allocate(tau);
    // The demand before saturation: its largest force is the one the scale brings to 100 N.
    Eigen::Matrix<Q, int(kNumThrusters), 1> demand;
    matVecInto(a.pseudoInverse(), tau, demand);
    double demand_max = 0;
    for (Eigen::Index i = 0; i < Eigen::Index(kNumThrusters); ++i) {
      CHECK_TRUE(Math<Q>::abs(r.force_n(i)) <= Q(100));
      demand_max = std::fmax(demand_max, std::fabs(demand(i).toDouble()));
    }
    if (demand_max > 100.0) {
      DOUBLES_EQUAL(100.0 / demand_max, r.scale.toDouble(), 0.5 / 65536.0 + 1e-12);
    } else {
      CHECK(r.scale == Q(1));
    }
  }
}

namespace {

/// Saturated allocations of random demands in scalar T: every force within its limit and of
/// its demand's sign (or 0), and the scaled force that rounding left above its limit (the
/// clamp's case) met at least once, so that the clamp is what is tested.
template <class T>
void checkSaturatedClamp() {
  ThrusterSpec<T> spec[kNumThrusters];
  defaultThrusterLayout(spec, T(100));
  ThrustAllocator<T, kNumThrusters> a;
  CHECK_TRUE(a.configure(spec) == AllocStatus::kOk);
  std::uint32_t seed = 2024U;
  auto uniform = [&seed]() {  // in [-1, 1)
    seed = seed * 1664525U + 1013904223U;
    return static_cast<double>(seed >> 8U) / 8388608.0 - 1.0;
  };
  int clamped = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Vec5<T> tau;
    for (Eigen::Index k = 0; k < 5; ++k) tau(k) = Math<T>::fromDouble(1000.0 * uniform());
    const auto r = a.allocate(tau);
    if (!(r.scale < T(1))) continue;
    Eigen::Matrix<T, int(kNumThrusters), 1> demand;
    matVecInto(a.pseudoInverse(), tau, demand);
    for (Eigen::Index i = 0; i < Eigen::Index(kNumThrusters); ++i) {
      const T scaled = demand(i) * r.scale;
      if (T(100) < Math<T>::abs(scaled)) ++clamped;
      CHECK_TRUE(Math<T>::abs(r.force_n(i)) <= T(100));
      CHECK_TRUE(r.force_n(i) == T(0) || ((r.force_n(i) < T(0)) == (demand(i) < T(0))));
    }
  }
  CHECK_TRUE(clamped > 0);
}

}  // namespace

TEST(ThrustAllocation, ASaturatedForceThatRoundingLeftAboveItsLimitIsClampedKeepingItsSign) {
  checkSaturatedClamp<float>();
  checkSaturatedClamp<double>();
  checkSaturatedClamp<Q16_16>();
}
