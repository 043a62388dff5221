// SPDX-License-Identifier: Apache-2.0
// The step-indexed reference HelixTrajectory::sampleStep(k), which ControlTask uses, against the
// time-sampled one sample(k h) in every one of the 15 scalars (r, rd, rdd of the five channels),
// for a helix whose rates are all different (the paper's helix rate and yaw rate are equal, so a
// mix-up between them shows nowhere there) and for every scalar type: in double and float the
// two agree to rounding; in Q16.16, where a time k h cannot be exact, sampleStep(k) is compared
// with the double reference at k h.
#include <cmath>

#include "auv/core/fixed_math.hpp"
#include "auv/core/trajectory.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::HelixParams;
using auv::HelixTrajectory;
using auv::Math;
using auv::ReferenceSample;

// Helix rate, descent rate and yaw rate all different and of different signs; offsets non-zero.
struct HelixD {
  double cx, cy, radius, rate, z0, descent, pitch, yaw0, yaw_rate;
};
constexpr HelixD kHelix{-3.0, 7.0, 4.0, 0.11, 2.0, -0.07, 0.09, 1.5, 0.23};
constexpr double kPeriodS = 0.05;
// Steps: the first, a few, and far into a long run (2000 s at 20 Hz).
constexpr std::int32_t kSteps[] = {0, 1, 2, 3, 17, 400, 4000, 40000};

template <class T>
HelixTrajectory<T> make() {
  using M = Math<T>;
  return HelixTrajectory<T>(
      HelixParams<T>{M::fromDouble(kHelix.cx), M::fromDouble(kHelix.cy), M::fromDouble(kHelix.radius),
                     M::coefFromDouble(kHelix.rate), M::fromDouble(kHelix.z0),
                     M::coefFromDouble(kHelix.descent), M::fromDouble(kHelix.pitch),
                     M::fromDouble(kHelix.yaw0), M::coefFromDouble(kHelix.yaw_rate)},
      M::coefFromDouble(kPeriodS));
}

/// Every scalar of got against want, within tol (absolute, in the scalar's unit).
template <class T>
void checkAllScalars(const ReferenceSample<double>& want, const ReferenceSample<T>& got, double tol,
                     std::int32_t k) {
  for (Eigen::Index i = 0; i < 5; ++i) {
    const double g[3] = {Math<T>::toDouble(got.r(i)), Math<T>::toDouble(got.rd(i)),
                         Math<T>::toDouble(got.rdd(i))};
    const double w[3] = {want.r(i), want.rd(i), want.rdd(i)};
    for (int d = 0; d < 3; ++d) {
      if (std::fabs(g[d] - w[d]) > tol) {
        FAIL_TEST(StringFromFormat("step %d, channel %d, derivative %d: %.9g, want %.9g (tol %.3g)",
                                   static_cast<int>(k), static_cast<int>(i), d, g[d], w[d], tol)
                      .asCharString());
      }
    }
  }
}

}  // namespace

TEST_GROUP(ReferenceSteps){};

TEST(ReferenceSteps, DoubleStepsEqualTheSampledReference) {
  const HelixTrajectory<double> traj = make<double>();
  for (std::int32_t k : kSteps) {
    // The phase w k h reaches 440 rad at the last step: a few ulp of that is the rounding.
    checkAllScalars(traj.sample(k * kPeriodS), traj.sampleStep(k), 1e-11, k);
  }
}

TEST(ReferenceSteps, FloatStepsEqualTheSampledReference) {
  const HelixTrajectory<double> ref = make<double>();
  const HelixTrajectory<float> traj = make<float>();
  for (std::int32_t k : kSteps) {
    // float: a few ulp of the largest magnitude involved (the 440 rad phase, 2800 m of depth
    // change at the last step are below 2^12; 2^12 * 2^-23 * 8 = 4e-3 there, 1e-5 at k <= 400).
    const double tol = k <= 400 ? 1e-5 : 4e-3;
    checkAllScalars(ref.sample(k * kPeriodS), traj.sampleStep(k), tol, k);
    checkAllScalars(ref.sample(k * kPeriodS), traj.sample(static_cast<float>(k * kPeriodS)), tol, k);
  }
}

TEST(ReferenceSteps, FixedStepsEqualTheDoubleReference) {
  const HelixTrajectory<double> ref = make<double>();
  const HelixTrajectory<auv::Q16_16> traj = make<auv::Q16_16>();
  for (std::int32_t k : kSteps) {
    // Q16.16: the step increments are Q3.28 coefficients, exact k times; what remains is the
    // rounding of the products and the sin/cos to the 2^-16 LSB, a few LSB in all (4 LSB = 6e-5).
    checkAllScalars(ref.sample(k * kPeriodS), traj.sampleStep(k), 4.0 / 65536.0, k);
  }
}

TEST(ReferenceSteps, ConsecutiveStepsAdvanceEachChannelByItsOwnRate) {
  const HelixTrajectory<double> traj = make<double>();
  const ReferenceSample<double> a = traj.sampleStep(10);
  const ReferenceSample<double> b = traj.sampleStep(11);
  DOUBLES_EQUAL(kHelix.descent * kPeriodS, b.r(auv::kChZ) - a.r(auv::kChZ), 1e-12);
  DOUBLES_EQUAL(kHelix.yaw_rate * kPeriodS, b.r(auv::kChPsi) - a.r(auv::kChPsi), 1e-12);
  DOUBLES_EQUAL(0.0, b.r(auv::kChTheta) - a.r(auv::kChTheta), 0.0);
  // The helix phase advances by w h: x - cx = R sin(w t), y - cy = R cos(w t).
  const double pa = std::atan2(a.r(auv::kChX) - kHelix.cx, a.r(auv::kChY) - kHelix.cy);
  const double pb = std::atan2(b.r(auv::kChX) - kHelix.cx, b.r(auv::kChY) - kHelix.cy);
  DOUBLES_EQUAL(kHelix.rate * kPeriodS, pb - pa, 1e-12);
}
