// SPDX-License-Identifier: Apache-2.0
// Decoupling (core/include/auv/core/decoupling.hpp) against the B matrix of docs/design.md section 2,
// written out entry by entry in the test as a 5x5 matrix in double.
#include <cfenv>
#include <cmath>

#include <Eigen/Dense>

#include "auv/core/decoupling.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/core/paper_params.hpp"
#include "contract_probe.hpp"
#include "scalar_tolerance.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::Attitude;
using auv::makeAttitude;
using auv::thrustFromVirtual;
using auv::Vec5;
using auv::VehicleInertia;
using auv::virtualFromThrust;
using auv::test::ScalarInfo;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

using Mat5d = Eigen::Matrix<double, 5, 5>;
using Vec5d = Eigen::Matrix<double, 5, 1>;

// docs/design.md section 2, row by row.
Mat5d specB(double th, double ps, const VehicleInertia<double>& m) {
  const double ct = std::cos(th), st = std::sin(th), cp = std::cos(ps), sp = std::sin(ps);
  Mat5d b;
  b << cp * ct / m.m11, -sp / m.m22, cp * st / m.m33, 0, 0,  //
      sp * ct / m.m11, cp / m.m22, sp * st / m.m33, 0, 0,    //
      -st / m.m11, 0, ct / m.m33, 0, 0,                       //
      0, 0, 0, 1 / m.m55, 0,                                  //
      0, 0, 0, 0, 1 / (ct * m.m66);
  return b;
}

template <class T>
Vec5<T> toT(const Vec5d& v) {
  return v.cast<T>();
}

template <class T>
Vec5d toD(const Vec5<T>& v) {
  return v.template cast<double>();
}

const Vec5d kSampleTau[] = {
    (Vec5d() << 120.0, -45.0, 80.0, 12.0, -7.5).finished(),
    (Vec5d() << -300.0, 10.0, -2.0, -40.0, 25.0).finished(),
    (Vec5d() << 1.0, 1.0, 1.0, 1.0, 1.0).finished(),
};

// Grid: theta in [-80, 80] deg by 10, psi in [-180, 180] deg by 15.
template <class F>
void forEachGridAttitude(const F& f) {
  for (int td = -80; td <= 80; td += 10)
    for (int pd = -180; pd <= 180; pd += 15) f(td * kDeg, pd * kDeg);
}

template <class T>
void checkVirtualFromThrustIsSpecB(double rel_tol) {
  const VehicleInertia<double> md = auv::paperInertia<double>();
  const VehicleInertia<T> m = auv::paperInertia<T>();
  const T limit = auv::sc<T>(auv::OpenChoices::kPitchLimitRad);
  forEachGridAttitude([&](double th, double ps) {
    const Attitude<T> a = makeAttitude(static_cast<T>(th), static_cast<T>(ps), limit);
    CHECK_FALSE(a.pitch_guarded);
    const Mat5d b = specB(th, ps, md);
    for (const Vec5d& tau : kSampleTau) {
      const Vec5d expected = b * tau;
      const Vec5d got = toD(virtualFromThrust(toT<T>(tau), a, m));
      // Relative to the size of the terms summed in each entry, |B| |tau|.
      const Vec5d scale = b.cwiseAbs() * tau.cwiseAbs();
      for (int i = 0; i < 5; ++i)
        DOUBLES_EQUAL_TEXT(expected(i), got(i), rel_tol * scale(i), ScalarInfo<T>::kName);
    }
  });
}

template <class T>
void checkInverseRoundTripsBothWays(double rel_tol) {
  const VehicleInertia<T> m = auv::paperInertia<T>();
  const T limit = auv::sc<T>(auv::OpenChoices::kPitchLimitRad);
  forEachGridAttitude([&](double th, double ps) {
    const Attitude<T> a = makeAttitude(static_cast<T>(th), static_cast<T>(ps), limit);
    for (const Vec5d& v : kSampleTau) {
      // tau -> U -> tau
      const Vec5d tau_back = toD(thrustFromVirtual(virtualFromThrust(toT<T>(v), a, m), a, m));
      // U -> tau -> U (use the sample as a virtual control, scaled to accelerations)
      const Vec5d u = v / 100.0;
      const Vec5d u_back = toD(virtualFromThrust(thrustFromVirtual(toT<T>(u), a, m), a, m));
      for (int i = 0; i < 5; ++i) {
        DOUBLES_EQUAL_TEXT(v(i), tau_back(i), rel_tol * v.cwiseAbs().maxCoeff(),
                           ScalarInfo<T>::kName);
        DOUBLES_EQUAL_TEXT(u(i), u_back(i), rel_tol * u.cwiseAbs().maxCoeff(),
                           ScalarInfo<T>::kName);
      }
    }
  });
}

template <class T>
void checkPitchBeyondLimitIsClampedAndFlagged(double tol) {
  const double limit = auv::OpenChoices::kPitchLimitRad;
  const T limit_t = static_cast<T>(limit);
  for (double sign : {1.0, -1.0}) {
    const Attitude<T> a = makeAttitude(static_cast<T>(sign * 85 * kDeg), T(0.3), limit_t);
    CHECK_TRUE(a.pitch_guarded);
    DOUBLES_EQUAL_TEXT(sign * std::sin(limit), static_cast<double>(a.sin_theta), tol,
                       ScalarInfo<T>::kName);
    DOUBLES_EQUAL_TEXT(std::cos(limit), static_cast<double>(a.cos_theta), tol,
                       ScalarInfo<T>::kName);
    DOUBLES_EQUAL_TEXT(std::sin(0.3), static_cast<double>(a.sin_psi), tol, ScalarInfo<T>::kName);
    DOUBLES_EQUAL_TEXT(std::cos(0.3), static_cast<double>(a.cos_psi), tol, ScalarInfo<T>::kName);
    // At the limit itself nothing is clamped.
    CHECK_FALSE(makeAttitude(static_cast<T>(sign) * limit_t, T(0.3), limit_t).pitch_guarded);
  }
}

template <class T>
void checkOutputsFiniteAtExactlyNinetyDegrees(double rel_tol) {
  const VehicleInertia<T> m = auv::paperInertia<T>();
  const T limit = auv::sc<T>(auv::OpenChoices::kPitchLimitRad);
  const T half_pi = auv::sc<T>(kPi / 2);
  for (T th : {half_pi, -half_pi}) {
    const Attitude<T> a = makeAttitude(th, T(1.0), limit);
    CHECK_TRUE(a.pitch_guarded);
    for (const Vec5d& v : kSampleTau) {
      const Vec5<T> u = virtualFromThrust(toT<T>(v), a, m);
      const Vec5<T> tau = thrustFromVirtual(toT<T>(v), a, m);
      for (int i = 0; i < 5; ++i) {
        CHECK_TRUE(std::isfinite(u(i)));
        CHECK_TRUE(std::isfinite(tau(i)));
      }
      // The guarded maps are still each other's inverse.
      const Vec5d back = toD(thrustFromVirtual(u, a, m));
      for (int i = 0; i < 5; ++i)
        DOUBLES_EQUAL_TEXT(v(i), back(i), rel_tol * v.cwiseAbs().maxCoeff(), ScalarInfo<T>::kName);
    }
  }
}

}  // namespace

TEST_GROUP(Decoupling){};

// Double: each entry is a sum of <= 3 products of sin/cos (1 ulp each) and 1/m; 1e-12 of the
// summed magnitudes is ~4500 ulp, generous but far below any wrong sign or index (>= 1e-3).
TEST(Decoupling, VirtualFromThrustEqualsSpecBTimesTauOverAttitudeGridDouble) {
  checkVirtualFromThrustIsSpecB<double>(1e-12);
}

// Float: sin/cos of a float angle (the angle itself rounded, 6e-8 relative) and the products:
// ~1e-6 relative; at theta = 80 deg the yaw entry divides by cos = 0.17, which keeps its
// relative error. 1e-5 leaves a factor of ten.
TEST(Decoupling, VirtualFromThrustEqualsSpecBTimesTauOverAttitudeGridFloat) {
  checkVirtualFromThrustIsSpecB<float>(1e-5);
}

TEST(Decoupling, ThrustFromVirtualAndVirtualFromThrustAreMutualInversesDouble) {
  checkInverseRoundTripsBothWays<double>(1e-12);
}

TEST(Decoupling, ThrustFromVirtualAndVirtualFromThrustAreMutualInversesFloat) {
  checkInverseRoundTripsBothWays<float>(1e-5);
}

TEST(Decoupling, PitchBeyondLimitIsClampedToLimitAndFlaggedDouble) {
  checkPitchBeyondLimitIsClampedAndFlagged<double>(1e-15);
}

TEST(Decoupling, PitchBeyondLimitIsClampedToLimitAndFlaggedFloat) {
  checkPitchBeyondLimitIsClampedAndFlagged<float>(1e-6);
}

TEST(Decoupling, OutputsStayFiniteAndInvertibleAtExactlyNinetyDegreesPitchDouble) {
  checkOutputsFiniteAtExactlyNinetyDegrees<double>(1e-12);
}

TEST(Decoupling, OutputsStayFiniteAndInvertibleAtExactlyNinetyDegreesPitchFloat) {
  checkOutputsFiniteAtExactlyNinetyDegrees<float>(1e-5);
}

namespace {
/// The rotation's four products of makeAttitude(), stored (fixed point) or formed (floating
/// point), against the attitude's own sines and cosines multiplied here: the same bits, over a
/// grid of pitch and heading (the heading far beyond one turn, the pitch past its limit).
template <class T>
void checkRotationProductsAreTheAttitudesOwn() {
  const T limit = auv::sc<T>(1.4);
  for (int i = -9; i <= 9; ++i) {
    for (int j = -12; j <= 12; ++j) {
      const Attitude<T> a = makeAttitude(auv::sc<T>(0.17 * i), auv::sc<T>(0.93 * j), limit);
      CHECK(a.cosPsiCosTheta() == a.cos_psi * a.cos_theta);
      CHECK(a.sinPsiCosTheta() == a.sin_psi * a.cos_theta);
      CHECK(a.cosPsiSinTheta() == a.cos_psi * a.sin_theta);
      CHECK(a.sinPsiSinTheta() == a.sin_psi * a.sin_theta);
    }
  }
}
}  // namespace

TEST(Decoupling, TheRotationProductsAreTheAttitudesOwnInEveryScalar) {
  checkRotationProductsAreTheAttitudesOwn<double>();
  checkRotationProductsAreTheAttitudesOwn<float>();
  checkRotationProductsAreTheAttitudesOwn<auv::Q16_16>();
}

TEST(Decoupling, TheInverseMapsReciprocalsNeedPositiveInertiasAboveAnEighthInFixedPoint) {
  // The paper's vehicle passes in every scalar; each entry at zero, negative, or in fixed point
  // at 1/8 (whose Q3.28 reciprocal would saturate) is a contract violation, one a call.
  auv::test::ExpectContractViolations expect;
  (void)auv::inverseOf(auv::paperInertia<double>());
  (void)auv::inverseOf(auv::paperInertia<float>());
  (void)auv::inverseOf(auv::paperInertia<auv::Q16_16>());
  UNSIGNED_LONGS_EQUAL(0, expect.count());
  double VehicleInertia<double>::*const entries[] = {
      &VehicleInertia<double>::m11, &VehicleInertia<double>::m22, &VehicleInertia<double>::m33,
      &VehicleInertia<double>::m55, &VehicleInertia<double>::m66};
  unsigned want = 0;
  for (auto e : entries) {
    VehicleInertia<double> m = auv::paperInertia<double>();
    m.*e = 0.0;
    (void)auv::inverseOf(m);
    ++want;
    UNSIGNED_LONGS_EQUAL(want, expect.count());
    m.*e = -1.0;
    (void)auv::inverseOf(m);
    ++want;
    UNSIGNED_LONGS_EQUAL(want, expect.count());
    m.*e = 0.01;  // small, but a floating-point reciprocal holds it
    (void)auv::inverseOf(m);
    UNSIGNED_LONGS_EQUAL(want, expect.count());
  }
  using Q = auv::Q16_16;
  VehicleInertia<Q> q = auv::paperInertia<Q>();
  q.m66 = Q::fromRaw(8192);  // exactly 1/8
  (void)auv::inverseOf(q);
  ++want;
  UNSIGNED_LONGS_EQUAL(want, expect.count());
  q.m66 = Q::fromRaw(8193);
  (void)auv::inverseOf(q);
  UNSIGNED_LONGS_EQUAL(want, expect.count());
  // The zero inertias' reciprocals divided by zero on purpose: their flag is not this test's
  // finding (the IEEE754 plugin would report it).
  std::feclearexcept(FE_ALL_EXCEPT);
}
