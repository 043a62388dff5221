// SPDX-License-Identifier: Apache-2.0
// HelixTrajectory (core/include/auv/core/trajectory.hpp): values against docs/design.md section 6 and
// the analytic derivatives against central differences.
#include <cmath>

#include "auv/core/trajectory.hpp"
#include "scalar_tolerance.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::HelixParams;
using auv::HelixTrajectory;
using auv::ReferenceSample;
using auv::test::epsOf;
using auv::test::ScalarInfo;

struct HelixD {
  double cx, cy, radius, rate, z0, descent, pitch, yaw0, yaw_rate;
};

// The paper's helix and a faster, offset one (third derivative 1000x larger).
const HelixD kPaper{5, 5, 10, 0.03, 0, 0.05, 0.03, 0, 0.03};
const HelixD kFast{-3, 7, 4, 0.3, 2, -0.2, -0.1, 1.5, -0.4};

template <class T>
HelixTrajectory<T> make(const HelixD& p) {
  return HelixTrajectory<T>(HelixParams<T>{
      static_cast<T>(p.cx), static_cast<T>(p.cy), static_cast<T>(p.radius),
      static_cast<T>(p.rate), static_cast<T>(p.z0), static_cast<T>(p.descent),
      static_cast<T>(p.pitch), static_cast<T>(p.yaw0), static_cast<T>(p.yaw_rate)});
}

// Central differences of r (for rd) and of rd (for rdd) with step dt. Bound per channel:
// truncation dt^2 / 6 * max|f'''| (f = r or rd) plus rounding: each sample carries <= c ulp of
// the largest magnitude it sums (|f| <= fmax), so the difference quotient carries
// 2 c eps fmax / (2 dt). c = 4 ulp covers sin/cos (1 ulp), the products and the sums.
// dt and t are powers of two / multiples of 1/4 so that t +- dt are exact in T.
template <class T>
void checkDerivativesMatchCentralDifferences(const HelixD& p, double dt) {
  const HelixTrajectory<T> traj = make<T>(p);
  const double eps = epsOf<T>();
  const double w = p.rate, rr = p.radius;
  // max |r'''| and |rd'''| for the circle channels; the others are linear (truncation 0).
  const double r3 = rr * w * w * w, rd3 = rr * w * w * w * w;
  const double tmax = 40.0;
  // Largest magnitudes of the values entering the differences.
  const double rmax[5] = {std::fabs(p.cx) + rr, std::fabs(p.cy) + rr,
                          std::fabs(p.z0) + std::fabs(p.descent) * tmax, std::fabs(p.pitch),
                          std::fabs(p.yaw0) + std::fabs(p.yaw_rate) * tmax};
  const double rdmax[5] = {rr * std::fabs(w), rr * std::fabs(w), std::fabs(p.descent), 0,
                           std::fabs(p.yaw_rate)};
  const double trunc_rd[5] = {dt * dt / 6 * r3, dt * dt / 6 * r3, 0, 0, 0};
  const double trunc_rdd[5] = {dt * dt / 6 * rd3, dt * dt / 6 * rd3, 0, 0, 0};
  const double c = 4;
  for (double t = 0.25; t <= tmax; t += 1.75) {
    const ReferenceSample<T> s = traj.sample(static_cast<T>(t));
    const ReferenceSample<T> sp = traj.sample(static_cast<T>(t + dt));
    const ReferenceSample<T> sm = traj.sample(static_cast<T>(t - dt));
    for (int i = 0; i < 5; ++i) {
      const double fd_rd = (static_cast<double>(sp.r(i)) - static_cast<double>(sm.r(i))) / (2 * dt);
      const double fd_rdd =
          (static_cast<double>(sp.rd(i)) - static_cast<double>(sm.rd(i))) / (2 * dt);
      // The time argument itself is rounded in T when t is large relative to ulp: t * eps of
      // phase error, times the rate, enters each sample too.
      const double b_rd = trunc_rd[i] + c * eps * (rmax[i] + t * rdmax[i]) / dt;
      const double b_rdd = trunc_rdd[i] + c * eps * (rdmax[i] + t * rr * w * w) / dt;
      DOUBLES_EQUAL_TEXT(fd_rd, static_cast<double>(s.rd(i)), b_rd, ScalarInfo<T>::kName);
      DOUBLES_EQUAL_TEXT(fd_rdd, static_cast<double>(s.rdd(i)), b_rdd, ScalarInfo<T>::kName);
    }
  }
}

// Bound: c ulp of every magnitude that enters, including the phase w t (rounded in T, so the
// circle channels carry R |w| t eps) and the linear terms' rate * t.
template <class T>
void checkValuesAreTheSpecHelix(const HelixD& p, double c) {
  const HelixTrajectory<T> traj = make<T>(p);
  for (double t = 0; t <= 100; t += 3.5) {
    const ReferenceSample<T> s = traj.sample(static_cast<T>(t));
    const double ex[5] = {p.cx + p.radius * std::sin(p.rate * t),
                          p.cy + p.radius * std::cos(p.rate * t), p.z0 + p.descent * t, p.pitch,
                          p.yaw0 + p.yaw_rate * t};
    for (int i = 0; i < 5; ++i)
      DOUBLES_EQUAL_TEXT(ex[i], static_cast<double>(s.r(i)),
                         c * epsOf<T>() *
                             (std::fabs(ex[i]) + p.radius * std::fabs(p.rate) * t +
                              std::fabs(p.descent) * t + std::fabs(p.yaw_rate) * t + 1),
                         ScalarInfo<T>::kName);
  }
}

}  // namespace

TEST_GROUP(Trajectory){};

// 4 ulp: sin/cos (1 ulp), the rounded rate and phase, one product and one sum.
TEST(Trajectory, HelixValuesAreTheSpecReferenceDouble) {
  checkValuesAreTheSpecHelix<double>(kPaper, 4);
  checkValuesAreTheSpecHelix<double>(kFast, 4);
}

TEST(Trajectory, HelixValuesAreTheSpecReferenceFloat) {
  checkValuesAreTheSpecHelix<float>(kPaper, 4);
  checkValuesAreTheSpecHelix<float>(kFast, 4);
}

// Double: dt = 2^-13 s ~ 1.2e-4: truncation <= 1e-12, rounding ~ 2e-11.
TEST(Trajectory, RateAndAccelerationMatchCentralDifferencesDouble) {
  checkDerivativesMatchCentralDifferences<double>(kPaper, 1.0 / 8192);
  checkDerivativesMatchCentralDifferences<double>(kFast, 1.0 / 8192);
}

// Float: rounding dominates at small steps, so dt = 1/4 s: truncation 1e-2 * R w^3 / 6,
// rounding ~ 4 eps * 15 / 0.25 ~ 3e-5.
TEST(Trajectory, RateAndAccelerationMatchCentralDifferencesFloat) {
  checkDerivativesMatchCentralDifferences<float>(kPaper, 0.25);
  checkDerivativesMatchCentralDifferences<float>(kFast, 0.25);
}
