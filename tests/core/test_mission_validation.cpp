// SPDX-License-Identifier: Apache-2.0
// Mission validation (core/include/auv/core/mission.hpp, docs/missions.md): every rule, each at
// its edge (the last value accepted and the first one rejected, in the scalar's own resolution),
// in double, float and Q16.16.
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "test_mission_support.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::HelixParams;
using auv::Q16_16;
using auv::mission::holdSegment;
using auv::mission::lineSegment;
using auv::mission::helixSegment;
using auv::mission::Mission;
using auv::mission::MissionError;
using auv::mission::Segment;
using auv::mission::SegmentKind;
using auv::mission::Verdict;
namespace lim = auv::mission::limits;
namespace mis = auv::test::mis;

template <class T>
void expect(const Mission<T>& m, MissionError e, int segment, int line) {
  const Verdict vd = auv::mission::validate(m);
  if (vd.error != e || (e != MissionError::None && vd.segment != segment)) {
    FAIL_TEST(StringFromFormat("%s (line %d): verdict %d at segment %d, want %d at segment %d", mis::Step<T>::kName,
                               line, static_cast<int>(vd.error), static_cast<int>(vd.segment), static_cast<int>(e),
                               segment)
                  .asCharString());
  }
}
#define EXPECT_OK(m) expect(m, MissionError::None, 0, __LINE__)
#define EXPECT_RULE(m, e, seg) expect(m, MissionError::e, seg, __LINE__)

template <class T>
Mission<T> one(const Segment<T>& s) {
  Mission<T> m;
  m.push(s);
  return m;
}

template <class T>
Mission<T> two(const Segment<T>& a, const Segment<T>& b) {
  Mission<T> m;
  m.push(a);
  m.push(b);
  return m;
}

template <class T>
Segment<T> holdAt(T x, T y, T z, T th, T psi, T dur) {
  return holdSegment(auv::mission::Pose<T>{x, y, z, th, psi}, dur);
}

template <class T>
Segment<T> hold(double x, double y, double z, double dur = 1) {
  return holdSegment(mis::pose<T>(x, y, z, 0, 0), mis::v<T>(dur));
}

/// A line from a hold at (0, 0, 10) to (len, 0, 10), heading change dpsi.
template <class T>
Mission<T> lineFromHold(T len, T vmax, T amax, T v0, T v1, T dpsi = T(0)) {
  return two(hold<T>(0, 0, 10),
             lineSegment(auv::mission::Pose<T>{len, T(0), mis::v<T>(10), T(0), dpsi}, vmax, amax, v0, v1));
}

template <class T>
void checkCountAndKind() {
  EXPECT_RULE(Mission<T>{}, NoSegments, 0);
  Mission<T> m;
  for (std::size_t i = 0; i < auv::mission::kMaxSegments; ++i) CHECK(m.push(hold<T>(1, 2, 3)));
  EXPECT_OK(m);
  CHECK_FALSE(m.push(hold<T>(1, 2, 3)));  // the 17th: the queue is full, nothing changes
  LONGS_EQUAL(auv::mission::kMaxSegments, m.size());
  EXPECT_OK(m);
  Segment<T> s = hold<T>(1, 2, 3);
  s.kind = static_cast<SegmentKind>(auv::mission::kSegmentKindCount);
  EXPECT_RULE(two(hold<T>(1, 2, 3), s), BadKind, 1);
  s.kind = static_cast<SegmentKind>(auv::mission::kSegmentKindCount - 1);  // a helix
  s.helix = mis::paperHelix<T>();
  s.duration_s = mis::v<T>(1);
  EXPECT_OK(one(s));
  EXPECT_RULE(one(lineSegment(mis::pose<T>(1, 0, 5, 0, 0), mis::v<T>(1), mis::v<T>(1))), FirstSegmentIsLine, 0);
}

template <class T>
void checkPositionRanges() {
  const T h = mis::v<T>(lim::kMaxHorizontal_m), zlo = mis::v<T>(lim::kMinDepth_m), zhi = mis::v<T>(lim::kMaxDepth_m);
  const T one_s = mis::v<T>(1), zero = T(0), mid = mis::v<T>(5);
  EXPECT_OK(one(holdAt(h, T(-h), zlo, zero, zero, one_s)));
  EXPECT_OK(one(holdAt(T(-h), h, zhi, zero, zero, one_s)));
  EXPECT_RULE(one(holdAt(mis::Step<T>::by(h, 1), zero, mid, zero, zero, one_s)), PositionOutOfRange, 0);
  EXPECT_RULE(one(holdAt(mis::Step<T>::by(T(-h), -1), zero, mid, zero, zero, one_s)), PositionOutOfRange, 0);
  EXPECT_RULE(one(holdAt(zero, mis::Step<T>::by(h, 1), mid, zero, zero, one_s)), PositionOutOfRange, 0);
  EXPECT_RULE(one(holdAt(zero, mis::Step<T>::by(T(-h), -1), mid, zero, zero, one_s)), PositionOutOfRange, 0);
  EXPECT_RULE(one(holdAt(zero, zero, mis::Step<T>::by(zlo, -1), zero, zero, one_s)), PositionOutOfRange, 0);
  EXPECT_RULE(one(holdAt(zero, zero, mis::Step<T>::by(zhi, 1), zero, zero, one_s)), PositionOutOfRange, 0);
  // A line's end point.
  const Segment<T> a = holdAt(T(h - T(1)), T(0), mis::v<T>(10), T(0), T(0), mis::v<T>(1));
  EXPECT_OK(two(a, lineSegment(auv::mission::Pose<T>{h, zero, mis::v<T>(10), zero, zero}, one_s, one_s)));
  EXPECT_RULE(two(a, lineSegment(auv::mission::Pose<T>{mis::Step<T>::by(h, 1), zero, mis::v<T>(10), zero, zero},
                                 one_s, one_s)),
              PositionOutOfRange, 1);
  // A helix: every point of its circle (|c| + R) and the depth at its end.
  HelixParams<T> p = mis::paperHelix<T>();
  p.center_x_m = h - p.radius_m;
  EXPECT_OK(one(helixSegment(p, mis::v<T>(10))));
  p.center_x_m = mis::Step<T>::by(p.center_x_m, 1);
  EXPECT_RULE(one(helixSegment(p, mis::v<T>(10))), PositionOutOfRange, 0);
  p = mis::paperHelix<T>();
  p.center_y_m = T(-(h - p.radius_m));
  EXPECT_OK(one(helixSegment(p, mis::v<T>(10))));
  p.center_y_m = mis::Step<T>::by(p.center_y_m, -1);
  EXPECT_RULE(one(helixSegment(p, mis::v<T>(10))), PositionOutOfRange, 0);
  p = mis::paperHelix<T>();  // 0.05 m/s down from 0: 1000 m after 20000 s; from 999 m, 20 s
  p.z0_m = mis::v<T>(999);
  EXPECT_OK(one(helixSegment(p, mis::v<T>(19.9))));
  EXPECT_RULE(one(helixSegment(p, mis::v<T>(20.1))), PositionOutOfRange, 0);
  p.z0_m = mis::Step<T>::by(zlo, -1);
  EXPECT_RULE(one(helixSegment(p, mis::v<T>(1))), PositionOutOfRange, 0);
}

template <class T>
void checkPitchAndHeading() {
  const T g = mis::v<T>(lim::kPitchGuard_rad), hh = mis::v<T>(lim::kMaxHeading_rad);
  const T one_s = mis::v<T>(1), zero = T(0), z = mis::v<T>(5);
  EXPECT_OK(one(holdAt(zero, zero, z, mis::Step<T>::by(g, -1), zero, one_s)));
  EXPECT_OK(one(holdAt(zero, zero, z, mis::Step<T>::by(T(-g), 1), zero, one_s)));
  EXPECT_RULE(one(holdAt(zero, zero, z, g, zero, one_s)), PitchOutOfGuard, 0);
  EXPECT_RULE(one(holdAt(zero, zero, z, T(-g), zero, one_s)), PitchOutOfGuard, 0);
  HelixParams<T> p = mis::paperHelix<T>();
  p.pitch_rad = mis::Step<T>::by(g, -1);
  EXPECT_OK(one(helixSegment(p, one_s)));
  p.pitch_rad = g;
  EXPECT_RULE(one(helixSegment(p, one_s)), PitchOutOfGuard, 0);
  // A line's end pitch.
  EXPECT_RULE(two(hold<T>(0, 0, 5), lineSegment(auv::mission::Pose<T>{one_s, zero, z, g, zero}, one_s, one_s)),
              PitchOutOfGuard, 1);
  EXPECT_OK(one(holdAt(zero, zero, z, zero, hh, one_s)));
  EXPECT_OK(one(holdAt(zero, zero, z, zero, T(-hh), one_s)));
  EXPECT_RULE(one(holdAt(zero, zero, z, zero, mis::Step<T>::by(hh, 1), one_s)), HeadingOutOfRange, 0);
  EXPECT_RULE(one(holdAt(zero, zero, z, zero, mis::Step<T>::by(T(-hh), -1), one_s)), HeadingOutOfRange, 0);
  // A helix's heading at its end: psi0 99 rad, 0.03 rad/s: 100 rad after 33.3 s.
  p = mis::paperHelix<T>();
  p.yaw0_rad = mis::v<T>(99);
  EXPECT_OK(one(helixSegment(p, mis::v<T>(33.2))));
  EXPECT_RULE(one(helixSegment(p, mis::v<T>(33.4))), HeadingOutOfRange, 0);
}

template <class T>
void checkSpeedsAndAccelerations() {
  const T vm = mis::v<T>(lim::kMaxSpeed_m_s), am = mis::v<T>(lim::kMaxAccel_m_s2), len = mis::v<T>(50);
  const T zero = T(0), small = mis::v<T>(0.5);
  EXPECT_OK(lineFromHold(len, vm, am, zero, zero));
  EXPECT_RULE(lineFromHold(len, mis::Step<T>::by(vm, 1), am, zero, zero), SpeedOutOfRange, 1);
  EXPECT_RULE(lineFromHold(len, zero, am, zero, zero), SpeedOutOfRange, 1);
  EXPECT_RULE(lineFromHold(len, T(-vm), am, zero, zero), SpeedOutOfRange, 1);
  // End speed at most the limit; start speed likewise (a start speed needs a moving start:
  // the rate rule would follow, the speed rule comes first).
  EXPECT_OK(lineFromHold(len, small, am, zero, small));
  EXPECT_RULE(lineFromHold(len, small, am, zero, mis::Step<T>::by(small, 1)), SpeedOutOfRange, 1);
  EXPECT_RULE(lineFromHold(len, small, am, zero, mis::Step<T>::by(zero, -1)), SpeedOutOfRange, 1);
  EXPECT_RULE(lineFromHold(len, small, am, mis::Step<T>::by(small, 1), zero), SpeedOutOfRange, 1);
  EXPECT_RULE(lineFromHold(len, small, am, mis::Step<T>::by(zero, -1), zero), SpeedOutOfRange, 1);
  EXPECT_RULE(lineFromHold(len, vm, mis::Step<T>::by(am, 1), zero, zero), AccelOutOfRange, 1);
  EXPECT_RULE(lineFromHold(len, vm, zero, zero, zero), AccelOutOfRange, 1);
  // Helix: R w per horizontal axis, c, R w^2.
  HelixParams<T> p = mis::paperHelix<T>();
  p.radius_m = mis::v<T>(10);
  p.rate_rad_s = mis::c<T>(0.3);  // R w = 3 m/s, R w^2 = 0.9 m/s^2
  EXPECT_OK(one(helixSegment(p, mis::v<T>(1))));
  p.rate_rad_s = mis::c<T>(0.3 + 4.0 / 65536 / 10);  // R w 4 LSB of Q16.16 above 3
  EXPECT_RULE(one(helixSegment(p, mis::v<T>(1))), SpeedOutOfRange, 0);
  p = mis::paperHelix<T>();
  p.descent_m_s = mis::c<T>(lim::kMaxSpeed_m_s);
  p.z0_m = mis::v<T>(5);
  EXPECT_OK(one(helixSegment(p, mis::v<T>(1))));
  p.descent_m_s = mis::c<T>(-lim::kMaxSpeed_m_s);
  EXPECT_OK(one(helixSegment(p, mis::v<T>(1))));
  p.descent_m_s = mis::c<T>(lim::kMaxSpeed_m_s + 4.0 / 65536);
  EXPECT_RULE(one(helixSegment(p, mis::v<T>(1))), SpeedOutOfRange, 0);
  p = mis::paperHelix<T>();
  p.radius_m = mis::v<T>(4);
  p.rate_rad_s = mis::c<T>(0.5);  // R w = 2, R w^2 = 1
  EXPECT_OK(one(helixSegment(p, mis::v<T>(1))));
  p.rate_rad_s = mis::c<T>(0.5 + 4.0 / 65536);
  EXPECT_RULE(one(helixSegment(p, mis::v<T>(1))), AccelOutOfRange, 0);
}

template <class T>
void checkAngularRates() {
  // A 1 m line at 1 m/s turning 0.5 rad turns at 0.5 rad/s at its peak speed.
  const T len = mis::v<T>(1), v = mis::v<T>(1), a = mis::v<T>(1), zero = T(0), r = mis::v<T>(lim::kMaxAngularRate_rad_s);
  EXPECT_OK(lineFromHold(len, v, a, zero, zero, r));
  EXPECT_OK(lineFromHold(len, v, a, zero, zero, T(-r)));
  EXPECT_RULE(lineFromHold(len, v, a, zero, zero, mis::Step<T>::by(r, 1)), AngularRateOutOfRange, 1);
  EXPECT_RULE(lineFromHold(len, v, a, zero, zero, mis::Step<T>::by(T(-r), -1)), AngularRateOutOfRange, 1);
  // Pitch the same way.
  const auto pitched = [&](T dth) {
    return two(hold<T>(0, 0, 10), lineSegment(auv::mission::Pose<T>{len, zero, mis::v<T>(10), dth, zero}, v, a));
  };
  EXPECT_OK(pitched(r));
  EXPECT_RULE(pitched(mis::Step<T>::by(r, 1)), AngularRateOutOfRange, 1);
  HelixParams<T> p = mis::paperHelix<T>();
  p.yaw_rate_rad_s = mis::c<T>(lim::kMaxAngularRate_rad_s);
  EXPECT_OK(one(helixSegment(p, mis::v<T>(1))));
  p.yaw_rate_rad_s = mis::c<T>(-lim::kMaxAngularRate_rad_s);
  EXPECT_OK(one(helixSegment(p, mis::v<T>(1))));
  p.yaw_rate_rad_s = mis::c<T>(lim::kMaxAngularRate_rad_s + 4.0 / 65536);
  EXPECT_RULE(one(helixSegment(p, mis::v<T>(1))), AngularRateOutOfRange, 0);
}

template <class T>
void checkDurations() {
  const T dmax = mis::v<T>(lim::kMaxSegmentDuration_s), zero = T(0);
  const auto h = [](T dur) { return holdSegment(mis::pose<T>(1, 2, 3, 0, 0), dur); };
  EXPECT_OK(one(h(dmax)));
  EXPECT_OK(one(h(mis::Step<T>::by(zero, 1))));  // the shortest positive duration
  EXPECT_RULE(one(h(mis::Step<T>::by(dmax, 1))), DurationOutOfRange, 0);
  EXPECT_RULE(one(h(zero)), DurationOutOfRange, 0);
  EXPECT_RULE(one(h(mis::Step<T>::by(zero, -1))), DurationOutOfRange, 0);
  HelixParams<T> p = mis::paperHelix<T>();
  p.yaw_rate_rad_s = mis::c<T>(0.02);  // 72 rad of heading after 3600 s
  EXPECT_OK(one(helixSegment(p, dmax)));
  EXPECT_RULE(one(helixSegment(p, mis::Step<T>::by(dmax, 1))), DurationOutOfRange, 0);
  EXPECT_RULE(one(helixSegment(p, zero)), DurationOutOfRange, 0);
  EXPECT_RULE(two(h(mis::v<T>(1)), h(zero)), DurationOutOfRange, 1);
  // A line's duration from its profile: 36 m at 0.01 m/s is 3600 s plus the ramps.
  EXPECT_OK(lineFromHold(mis::v<T>(35.9), mis::v<T>(0.01), mis::v<T>(1), zero, zero));
  EXPECT_RULE(lineFromHold(mis::v<T>(36.1), mis::v<T>(0.01), mis::v<T>(1), zero, zero), DurationOutOfRange, 1);
  // The whole mission: 3600 + 3599 + 1 s is the limit.
  Mission<T> m;
  m.push(h(dmax));
  m.push(h(mis::v<T>(3599)));
  m.push(h(mis::v<T>(1)));
  EXPECT_OK(m);
  Mission<T> m2;
  m2.push(h(dmax));
  m2.push(h(mis::v<T>(3599)));
  m2.push(h(mis::v<T>(1.01)));
  EXPECT_RULE(m2, MissionTooLong, 2);
}

template <class T>
void checkLineGeometry() {
  const T lmin = mis::v<T>(lim::kMinLineLength_m), lmax = mis::v<T>(lim::kMaxLineLength_m);
  const T v = mis::v<T>(1), a = mis::v<T>(1), zero = T(0);
  const int n = std::is_same<T, Q16_16>::value ? 4 : 8;  // the length is a computed root
  EXPECT_OK(lineFromHold(mis::Step<T>::by(lmin, n), v, a, zero, zero));
  EXPECT_RULE(lineFromHold(mis::Step<T>::by(lmin, -n), v, a, zero, zero), LineLength, 1);
  EXPECT_RULE(lineFromHold(zero, v, a, zero, zero), LineLength, 1);
  EXPECT_OK(lineFromHold(lmax, v, a, zero, zero));
  EXPECT_RULE(lineFromHold(mis::Step<T>::by(lmax, 1), v, a, zero, zero), LineLength, 1);
  // A diagonal whose components are each inside the bound but whose length is not.
  const T c71 = mis::v<T>(71);
  EXPECT_RULE(two(hold<T>(0, 0, 10), lineSegment(auv::mission::Pose<T>{c71, c71, mis::v<T>(10), zero, zero}, v, a)),
              LineLength, 1);
  const T c70 = mis::v<T>(70);
  EXPECT_OK(two(hold<T>(0, 0, 10), lineSegment(auv::mission::Pose<T>{c70, c70, mis::v<T>(10), zero, zero}, v, a)));
  // The speed change must fit: v1^2 <= 2 a L (2 m at 1 m/s^2 reaches 2 m/s).
  const T two_m = mis::v<T>(2), v2 = mis::v<T>(2), vmax = mis::v<T>(3);
  EXPECT_OK(lineFromHold(two_m, vmax, a, zero, v2));
  EXPECT_RULE(lineFromHold(two_m, vmax, a, zero, mis::Step<T>::by(v2, n)), LineInfeasible, 1);
}

template <class T>
void checkJoins() {
  const double tol = lim::kJoinPositionTol;
  // Hold after hold: the point must be the same, to the tolerance, in every channel (from 0,
  // where the difference is exact in every scalar; depth only downwards, 0 is its minimum).
  for (int c = 0; c < 5; ++c) {
    const auto a = holdSegment(mis::pose<T>(0, 0, 0, 0, 0), mis::v<T>(1));
    auto at = [&](T val) {
      auv::mission::Pose<T> q = mis::pose<T>(0, 0, 0, 0, 0);
      T* f[5] = {&q.x_m, &q.y_m, &q.z_m, &q.theta_rad, &q.psi_rad};
      *f[c] = val;
      return two(a, holdSegment(q, mis::v<T>(1)));
    };
    const T step = mis::v<T>(tol);
    EXPECT_OK(at(step));
    EXPECT_RULE(at(mis::Step<T>::by(step, 1)), PositionJump, 1);
    if (c != 2) {
      EXPECT_OK(at(T(-step)));
      EXPECT_RULE(at(mis::Step<T>::by(T(-step), -1)), PositionJump, 1);
    }
  }
  // A line leaving a hold must start at rest: start speed up to the rate tolerance.
  const T rt = mis::v<T>(lim::kJoinRateTol), len = mis::v<T>(5), v = mis::v<T>(1), zero = T(0);
  EXPECT_OK(lineFromHold(len, v, v, rt, zero));
  EXPECT_RULE(lineFromHold(len, v, v, mis::Step<T>::by(rt, 4), zero), RateJump, 1);
  // A hold after a moving line end; a helix after a line at rest (its start moves at R w).
  EXPECT_RULE(Mission<T>([&] {
                Mission<T> m = lineFromHold(len, v, v, zero, mis::v<T>(0.5));
                m.push(holdSegment(mis::pose<T>(5, 0, 10, 0, 0), mis::v<T>(1)));
                return m;
              }()),
              RateJump, 2);
  const HelixParams<T> hp = mis::paperHelix<T>();
  EXPECT_RULE(two(holdSegment(mis::pose<T>(5, 15, 0, 0.03, 0), mis::v<T>(1)), helixSegment(hp, mis::v<T>(1))),
              RateJump, 1);
  // The helix's start position: (cx, cy + R, z0, theta, psi0).
  EXPECT_RULE(two(holdSegment(mis::pose<T>(5, 15.1, 0, 0.03, 0), mis::v<T>(1)), helixSegment(hp, mis::v<T>(1))),
              PositionJump, 1);
  // The three-segment mission joins within both tolerances.
  EXPECT_OK(mis::threeSegments<T>());
}

}  // namespace

TEST_GROUP(MissionValidation){};

TEST(MissionValidation, CountAndKindDouble) { checkCountAndKind<double>(); }
TEST(MissionValidation, CountAndKindFloat) { checkCountAndKind<float>(); }
TEST(MissionValidation, CountAndKindFixed) { checkCountAndKind<Q16_16>(); }
TEST(MissionValidation, PositionRangesDouble) { checkPositionRanges<double>(); }
TEST(MissionValidation, PositionRangesFloat) { checkPositionRanges<float>(); }
TEST(MissionValidation, PositionRangesFixed) { checkPositionRanges<Q16_16>(); }
TEST(MissionValidation, PitchGuardAndHeadingDouble) { checkPitchAndHeading<double>(); }
TEST(MissionValidation, PitchGuardAndHeadingFloat) { checkPitchAndHeading<float>(); }
TEST(MissionValidation, PitchGuardAndHeadingFixed) { checkPitchAndHeading<Q16_16>(); }
TEST(MissionValidation, SpeedsAndAccelerationsDouble) { checkSpeedsAndAccelerations<double>(); }
TEST(MissionValidation, SpeedsAndAccelerationsFloat) { checkSpeedsAndAccelerations<float>(); }
TEST(MissionValidation, SpeedsAndAccelerationsFixed) { checkSpeedsAndAccelerations<Q16_16>(); }
TEST(MissionValidation, AngularRatesDouble) { checkAngularRates<double>(); }
TEST(MissionValidation, AngularRatesFloat) { checkAngularRates<float>(); }
TEST(MissionValidation, AngularRatesFixed) { checkAngularRates<Q16_16>(); }
TEST(MissionValidation, DurationsDouble) { checkDurations<double>(); }
TEST(MissionValidation, DurationsFloat) { checkDurations<float>(); }
TEST(MissionValidation, DurationsFixed) { checkDurations<Q16_16>(); }
TEST(MissionValidation, LineLengthAndFeasibilityDouble) { checkLineGeometry<double>(); }
TEST(MissionValidation, LineLengthAndFeasibilityFloat) { checkLineGeometry<float>(); }
TEST(MissionValidation, LineLengthAndFeasibilityFixed) { checkLineGeometry<Q16_16>(); }
TEST(MissionValidation, JoinsDouble) { checkJoins<double>(); }
TEST(MissionValidation, JoinsFloat) { checkJoins<float>(); }
TEST(MissionValidation, JoinsFixed) { checkJoins<Q16_16>(); }
