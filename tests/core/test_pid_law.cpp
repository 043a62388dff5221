// SPDX-License-Identifier: Apache-2.0
// The PID baseline (core/include/auv/core/pid_law.hpp) on one channel, a double integrator
// x'' = U_applied + d, with a perfect estimator (z1 = x, z2 = x'): its integrator removes a
// constant disturbance that the P cascade alone leaves as an offset, it tracks a ramp, its
// integrator stops at imax, and its conditional integration keeps a saturated loop from winding
// up; the same in float and Q16.16 as in double.
#include <cmath>

#include "auv/core/fixed_math.hpp"
#include "auv/core/paper_params.hpp"
#include "auv/core/pid_law.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv;

namespace {

constexpr double kH = 0.05;

template <class T>
PidGains<T> gains(double ki = 0.5, double imax = 0.2) {
  using M = Math<T>;
  return {M::fromDouble(0.5), M::fromDouble(1.0), M::fromDouble(2.0), M::fromDouble(ki), M::fromDouble(imax)};
}

struct Run {
  double final_error, max_overshoot, final_integrator;
};

/// Simulates t_end seconds: reference r(t) = r0 + rate t, disturbance d, the applied control
/// clamped to +-u_limit; tell_limit: whether the law is told the applied control (otherwise it
/// is told its own output, as a law without anti-windup would assume).
template <class T>
Run simulate(const PidGains<T>& g, double r0, double rate, double d, double u_limit, bool tell_limit,
             double t_end, double rounding = 0.0) {
  using M = Math<T>;
  PidLaw<T> law(g, M::coefFromDouble(kH));
  double x = 0, v = 0, u_applied = 0, overshoot = 0;
  T out{};
  const int n = int(t_end / kH + 0.5);
  for (int k = 0; k < n; ++k) {
    const double t = k * kH;
    ChannelReference<T> ref{M::fromDouble(r0 + rate * t), M::fromDouble(rate), T(0)};
    ChannelEstimate<T> z{M::fromDouble(x), M::fromDouble(v), M::fromDouble(123.0)};  // z3 ignored
    // rounding: the applied control a little below the output, as the allocation's round trip
    // gives it back (never a limit).
    out = law.update(z, ref, tell_limit ? M::fromDouble(u_applied - rounding) : out);
    const double u = M::toDouble(out);
    u_applied = u > u_limit ? u_limit : (u < -u_limit ? -u_limit : u);
    // Exact zero-order-hold step of x'' = u_applied + d.
    const double a = u_applied + d;
    x += v * kH + 0.5 * a * kH * kH;
    v += a * kH;
    if (rate == 0.0 && x - r0 > overshoot) overshoot = x - r0;
  }
  return {r0 + rate * t_end - x, overshoot, M::toDouble(law.integrator())};
}

}  // namespace

TEST_GROUP(PidLaw){};

TEST(PidLaw, TheIntegratorRemovesAConstantDisturbanceThatPAloneLeaves) {
  const Run pi = simulate(gains<double>(), 1.0, 0.0, -0.05, 1e9, true, 120.0);
  CHECK(std::fabs(pi.final_error) < 1e-4);
  DOUBLES_EQUAL(0.05, pi.final_integrator, 1e-4);  // it holds exactly the disturbance
  // Without I: U = kp_vel (kp_pos e - v) = -d at rest, so e = -d / (kp_pos kp_vel) = 0.05 m.
  const Run p = simulate(gains<double>(0.0), 1.0, 0.0, -0.05, 1e9, true, 120.0);
  DOUBLES_EQUAL(0.05, p.final_error, 1e-4);
}

TEST(PidLaw, ARampIsTrackedWithItsRateFedForward) {
  const Run r = simulate(gains<double>(), 0.0, 0.1, 0.0, 1e9, true, 120.0);
  CHECK(std::fabs(r.final_error) < 1e-4);
}

TEST(PidLaw, TheIntegratorStopsAtImax) {
  // A disturbance beyond imax: the integrator saturates at imax and an offset remains.
  const Run r = simulate(gains<double>(0.5, 0.02), 1.0, 0.0, -0.05, 1e9, true, 200.0);
  DOUBLES_EQUAL(0.02, r.final_integrator, 1e-12);
  DOUBLES_EQUAL(0.03 / (0.5 * 2.0), r.final_error, 1e-3);
}

TEST(PidLaw, ConditionalIntegrationKeepsASaturatedLoopFromWindingUp) {
  // A 5 m step against a disturbance with the control limited to 0.1 m/s^2: told the applied
  // control, the law freezes its integrator while pushing into the limit, and overshoots less
  // than the same law told only its own output.
  const Run with = simulate(gains<double>(0.5, 1.0), 5.0, 0.0, -0.02, 0.1, true, 200.0);
  const Run without = simulate(gains<double>(0.5, 1.0), 5.0, 0.0, -0.02, 0.1, false, 200.0);
  CHECK(without.max_overshoot > 0.5);
  CHECK(with.max_overshoot < 0.5 * without.max_overshoot);
  CHECK(std::fabs(with.final_error) < 1e-3);
}

TEST(PidLaw, FloatAndFixedFollowDouble) {
  const Run d = simulate(gains<double>(), 1.0, 0.0, -0.05, 1e9, true, 60.0);
  const Run f = simulate(gains<float>(), 1.0, 0.0, -0.05, 1e9, true, 60.0);
  const Run q = simulate(gains<Q16_16>(), 1.0, 0.0, -0.05, 1e9, true, 60.0);
  DOUBLES_EQUAL(d.final_error, f.final_error, 1e-5);
  DOUBLES_EQUAL(d.final_error, q.final_error, 2e-3);
  DOUBLES_EQUAL(d.final_integrator, q.final_integrator, 2e-3);
}

TEST(PidLaw, GainsAreValidOnlyInsideTheirRanges) {
  CHECK(gains<double>().valid());
  CHECK(gains<double>(0.0, 0.0).valid());  // a P-only cascade is allowed
  for (int field = 0; field < 5; ++field) {
    PidGains<double> g = gains<double>();
    double* f[5] = {&g.kp_pos, &g.v_max, &g.kp_vel, &g.ki_vel, &g.imax};
    *f[field] = field < 3 ? 0.0 : -1e-9;
    CHECK_FALSE(g.valid());
  }
}

TEST(PidLaw, ResetForgetsTheIntegrator) {
  PidLaw<double> law(gains<double>(), kH);
  (void)law.update({0, 0, 0}, {1, 0, 0}, 0.0);
  CHECK(law.integrator() > 0.0);
  law.reset();
  DOUBLES_EQUAL(0.0, law.integrator(), 0.0);
  // After reset the output is the fresh law's: kp_vel * kp_pos * e + ki h (kp_pos e).
  DOUBLES_EQUAL(2.0 * 0.5 + 0.5 * kH * 0.5, law.update({0, 0, 0}, {1, 0, 0}, 0.0), 1e-12);
}

TEST(PidLaw, ThePositionLoopsVelocityDemandIsLimitedToVmaxInBothSigns) {
  // No integrator: U = kp_vel (rd + clamp(kp_pos e, -v_max, v_max) - z2), with kp_pos 0.5,
  // v_max 1 and kp_vel 2.
  PidLaw<double> law(gains<double>(0.0), kH);
  DOUBLES_EQUAL(2.0 * 0.5, law.update({0, 0, 0}, {1, 0, 0}, 0.0), 1e-12);  // inside the limit
  law.reset();
  DOUBLES_EQUAL(2.0 * 1.0, law.update({0, 0, 0}, {10, 0, 0}, 0.0), 1e-12);  // demand 5 -> 1
  law.reset();
  DOUBLES_EQUAL(-2.0 * 1.0, law.update({0, 0, 0}, {-10, 0, 0}, 0.0), 1e-12);
  law.reset();
  // The limit is on the position loop's demand only: the reference rate adds beyond it.
  DOUBLES_EQUAL(2.0 * (1.0 + 3.0), law.update({0, 0, 0}, {10, 3, 0}, 0.0), 1e-12);
}

TEST(PidLaw, TheAllocationsRoundingIsNotALimit) {
  // The applied control back through B^-1 and B differs from the output by rounding only:
  // the integrator must still remove the disturbance.
  const Run r = simulate(gains<double>(), 1.0, 0.0, -0.05, 1e9, true, 120.0, 1e-7);
  CHECK(std::fabs(r.final_error) < 1e-4);
}

TEST(PidLaw, ThePaperVehiclesLoopsAreDampedAt071WithTheIntegratorBelowTheVelocityLoop) {
  const ControllerConfig<double> c = paperControllerConfig<double>(LawKind::kPid);
  for (const PidGains<double>& g : c.pid) {
    CHECK(g.valid());
    DOUBLES_EQUAL(std::sqrt(0.5), 0.5 * std::sqrt(g.kp_vel / g.kp_pos), 1e-12);
    DOUBLES_EQUAL(g.kp_vel / 4.0, g.ki_vel, 1e-12);
  }
}

TEST(PidLaw, TheTrackingControllerFliesThePidLawWhenAskedAndResetsIt) {
  // First step from rest: every observer starts at z = [y, 0, 0], so in each channel
  // U = rdd + kv (rd + clamp(kp (r - y), +-vmax)) + ki h ev, whatever the plant.
  const ControllerConfig<double> cfg = paperControllerConfig<double>(LawKind::kPid);
  TrackingController<double> c(cfg);
  ReferenceSample<double> ref;
  const double r[5] = {0.3, -0.2, 0.1, 0.05, -0.1}, rd[5] = {0.1, 0.0, -0.1, 0.0, 0.02};
  for (Eigen::Index k = 0; k < 5; ++k) {
    ref.r(k) = r[k];
    ref.rd(k) = rd[k];
    ref.rdd(k) = 0.01 * double(k);
  }
  const Measurement<double> m{0, 0, 0, 0, 0};
  const ControlOutput<double> first = c.update(m, ref);
  for (std::size_t i = 0; i < 5; ++i) {
    const PidGains<double>& g = cfg.pid[i];
    const double demand = std::fmax(-g.v_max, std::fmin(g.v_max, g.kp_pos * r[i]));
    const double ev = rd[i] + demand;
    DOUBLES_EQUAL(0.01 * double(i) + g.kp_vel * ev + g.ki_vel * 0.05 * ev, first.u_virtual(Eigen::Index(i)), 1e-9);
  }
  for (int k = 0; k < 20; ++k) (void)c.update(m, ref);
  c.reset();
  const ControlOutput<double> again = c.update(m, ref);
  for (Eigen::Index k = 0; k < 5; ++k) DOUBLES_EQUAL(first.u_virtual(k), again.u_virtual(k), 0.0);
}
