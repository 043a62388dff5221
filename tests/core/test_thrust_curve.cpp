// SPDX-License-Identifier: Apache-2.0
// The thruster curve (core/include/auv/core/thrust_curve.hpp): the default is the identity;
// every conversion, dead band and reverse ratio gives the documented thrust; command() is the
// inverse of thrust() over the whole range and flags exactly the fractions beyond a direction's
// limit; bad specs are refused and leave the identity; the same in float and Q16.16.
#include <cmath>

#include "auv/core/fixed_math.hpp"
#include "auv/core/thrust_curve.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv;

namespace {

template <class T>
ThrustCurveSpec<T> spec(ThrustConversion c, double dead_band, double reverse_ratio) {
  ThrustCurveSpec<T> s;
  s.conversion = c;
  s.dead_band = Math<T>::fromDouble(dead_band);
  s.reverse_ratio = Math<T>::fromDouble(reverse_ratio);
  if (c == ThrustConversion::kTable) {
    // A measured-looking curve: weak near zero, nearly linear at the top.
    const double g[5] = {0.0, 0.1, 0.3, 0.62, 1.0};
    s.table_points = 5;
    for (int i = 0; i < 5; ++i) s.table[i] = Math<T>::fromDouble(g[i]);
  }
  return s;
}

// The documented formula, in double.
double expectedThrust(ThrustConversion c, double db, double rr, double u) {
  const double a = std::fmin(std::fabs(u), 1.0);
  if (a <= db) return 0.0;
  const double x = (a - db) / (1.0 - db);
  double g = x;
  if (c == ThrustConversion::kQuadratic) g = x * x;
  if (c == ThrustConversion::kTable) {
    const double t[5] = {0.0, 0.1, 0.3, 0.62, 1.0};
    const double p = x * 4.0;
    const int i = p >= 4.0 ? 3 : int(p);
    g = t[i] + (t[i + 1] - t[i]) * (p - i);
  }
  return u < 0 ? -g * rr : g;
}

template <class T>
void checkCurve(ThrustConversion c, double db, double rr, double tol) {
  using M = Math<T>;
  ThrustCurve<T> curve;
  LONGS_EQUAL(int(ThrustCurveError::kOk), int(curve.configure(spec<T>(c, db, rr))));
  CHECK_FALSE(curve.identity());
  for (int k = -100; k <= 100; ++k) {
    const double u = k / 100.0;
    const double f = M::toDouble(curve.thrust(M::fromDouble(u)));
    DOUBLES_EQUAL(expectedThrust(c, db, rr, u), f, tol);
  }
  // command() inverts thrust() on [-rr, 1]; zero maps to zero; beyond the limit it clamps.
  for (int k = -100; k <= 100; ++k) {
    const double f = k / 100.0 * (k < 0 ? rr : 1.0);
    bool clamped = true;
    const T u = curve.command(M::fromDouble(f), clamped);
    CHECK_FALSE(clamped);
    DOUBLES_EQUAL(f, M::toDouble(curve.thrust(u)), 4 * tol);
    if (k == 0) DOUBLES_EQUAL(0.0, M::toDouble(u), 0);
    else CHECK(std::fabs(M::toDouble(u)) > db);  // the dead band is jumped
  }
  bool clamped = false;
  DOUBLES_EQUAL(1.0, M::toDouble(curve.command(M::fromDouble(1.25), clamped)), 0);
  CHECK_TRUE(clamped);
  DOUBLES_EQUAL(-1.0, M::toDouble(curve.command(M::fromDouble(-rr * 1.1), clamped)), 0);
  CHECK_TRUE(clamped);
  if (rr < 1.0) {  // a reverse fraction the forward direction could give is beyond the reverse's
    (void)curve.command(M::fromDouble(-(rr + 1.0) / 2.0), clamped);
    CHECK_TRUE(clamped);
  }
}

template <class T>
void checkAll(double tol) {
  checkCurve<T>(ThrustConversion::kLinear, 0.0, 0.7, tol);
  checkCurve<T>(ThrustConversion::kLinear, 0.08, 1.0, tol);
  checkCurve<T>(ThrustConversion::kQuadratic, 0.0, 1.0, tol);
  checkCurve<T>(ThrustConversion::kQuadratic, 0.05, 0.6, tol);
  checkCurve<T>(ThrustConversion::kTable, 0.0, 1.0, tol);
  checkCurve<T>(ThrustConversion::kTable, 0.1, 0.75, tol);
}

}  // namespace

TEST_GROUP(ThrustCurve){};

TEST(ThrustCurve, DefaultIsTheIdentityExactly) {
  ThrustCurve<double> c;
  CHECK_TRUE(c.identity());
  bool clamped = true;
  for (double u : {-1.0, -0.3333, 0.0, 1e-9, 0.5, 1.0}) {
    DOUBLES_EQUAL(u, c.thrust(u), 0);
    DOUBLES_EQUAL(u, c.command(u, clamped), 0);
    CHECK_FALSE(clamped);
  }
}

TEST(ThrustCurve, EveryConversionInDouble) { checkAll<double>(1e-12); }
TEST(ThrustCurve, EveryConversionInFloat) { checkAll<float>(2e-6); }
TEST(ThrustCurve, EveryConversionInFixed) { checkAll<Q16_16>(1.5e-4); }

TEST(ThrustCurve, BadSpecsAreRefusedAndLeaveTheIdentity) {
  ThrustCurve<double> c;
  ThrustCurveSpec<double> s;
  s.dead_band = -0.01;
  LONGS_EQUAL(int(ThrustCurveError::kBadDeadBand), int(c.configure(s)));
  s.dead_band = 0.5000001;
  LONGS_EQUAL(int(ThrustCurveError::kBadDeadBand), int(c.configure(s)));
  s.dead_band = 0.5;  // the edge is allowed
  LONGS_EQUAL(int(ThrustCurveError::kOk), int(c.configure(s)));
  s = {};
  s.reverse_ratio = 0.0;
  LONGS_EQUAL(int(ThrustCurveError::kBadReverseRatio), int(c.configure(s)));
  s.reverse_ratio = 1.0000001;
  LONGS_EQUAL(int(ThrustCurveError::kBadReverseRatio), int(c.configure(s)));
  s.reverse_ratio = std::nan("");
  LONGS_EQUAL(int(ThrustCurveError::kBadReverseRatio), int(c.configure(s)));
  s = spec<double>(ThrustConversion::kTable, 0.0, 1.0);
  s.table_points = 1;
  LONGS_EQUAL(int(ThrustCurveError::kBadTable), int(c.configure(s)));
  s.table_points = kThrustTableMaxPoints + 1;
  LONGS_EQUAL(int(ThrustCurveError::kBadTable), int(c.configure(s)));
  s = spec<double>(ThrustConversion::kTable, 0.0, 1.0);
  s.table[2] = s.table[1];  // not strictly increasing
  LONGS_EQUAL(int(ThrustCurveError::kBadTable), int(c.configure(s)));
  s = spec<double>(ThrustConversion::kTable, 0.0, 1.0);
  s.table[4] = 0.99;  // must end at full thrust
  LONGS_EQUAL(int(ThrustCurveError::kBadTable), int(c.configure(s)));
  s = spec<double>(ThrustConversion::kTable, 0.0, 1.0);
  s.table[2] = std::nan("");
  LONGS_EQUAL(int(ThrustCurveError::kBadTable), int(c.configure(s)));
  s = {};
  s.dead_band = std::nan("");
  LONGS_EQUAL(int(ThrustCurveError::kBadDeadBand), int(c.configure(s)));
  s = spec<double>(ThrustConversion::kTable, 0.0, 1.0);
  s.table[0] = 0.01;  // must start at zero
  LONGS_EQUAL(int(ThrustCurveError::kBadTable), int(c.configure(s)));
  s = {};
  s.conversion = static_cast<ThrustConversion>(3);
  LONGS_EQUAL(int(ThrustCurveError::kBadConversion), int(c.configure(s)));
  CHECK_TRUE(c.identity());  // every refusal left the identity
}
