// SPDX-License-Identifier: Apache-2.0
// The mission reference generator (core/include/auv/core/mission.hpp), in double, float and
// Q16.16: a single helix is HelixTrajectory bit for bit, line profiles keep their limits and
// arrive, joins have no jump in r or rd, and a hold-line-helix mission sampled end to end.
#include <cmath>
#include <cstdint>

#include "test_mission_support.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::HelixParams;
using auv::HelixTrajectory;
using auv::Math;
using auv::Q16_16;
using auv::ReferenceSample;
using auv::mission::Mission;
using auv::mission::MissionError;
using auv::mission::MissionTrajectory;
using auv::mission::Verdict;
namespace mis = auv::test::mis;

constexpr double kPeriodS = 0.05;

template <class T>
bool same(T a, T b) {
  return a == b;
}

template <class T>
void checkBitIdentical(const ReferenceSample<T>& want, const ReferenceSample<T>& got, std::int32_t k) {
  for (Eigen::Index i = 0; i < 5; ++i) {
    if (!same(want.r(i), got.r(i)) || !same(want.rd(i), got.rd(i)) || !same(want.rdd(i), got.rdd(i))) {
      FAIL_TEST(StringFromFormat("%s step %d channel %d: mission (%.12g, %.12g, %.12g) helix (%.12g, %.12g, %.12g)",
                                 mis::Step<T>::kName, static_cast<int>(k), static_cast<int>(i), mis::d(got.r(i)),
                                 mis::d(got.rd(i)), mis::d(got.rdd(i)), mis::d(want.r(i)), mis::d(want.rd(i)),
                                 mis::d(want.rdd(i)))
                    .asCharString());
    }
  }
}

// A mission of one helix segment is the helix, at every step, in its segment and after it
// (the last segment goes on), and at sampled times.
template <class T>
void checkSingleHelixIsHelixTrajectory(const HelixParams<T>& p) {
  Mission<T> m;
  CHECK(m.push(auv::mission::helixSegment(p, mis::v<T>(100))));
  MissionTrajectory<T> traj(mis::c<T>(kPeriodS));
  CHECK(traj.load(m).ok());
  const HelixTrajectory<T> ref(p, mis::c<T>(kPeriodS));
  for (std::int32_t k = 0; k <= 2400; ++k) checkBitIdentical(ref.sampleStep(k), traj.sampleStep(k), k);
  for (std::int32_t k : {4000, 40000, 100000}) checkBitIdentical(ref.sampleStep(k), traj.sampleStep(k), k);
  for (double t : {0.0, 0.25, 17.5, 99.75, 100.0, 250.5})
    checkBitIdentical(ref.sample(mis::v<T>(t)), traj.sample(mis::v<T>(t)), static_cast<std::int32_t>(t));
}

template <class T>
void checkHelixEquivalence() {
  checkSingleHelixIsHelixTrajectory<T>(mis::paperHelix<T>());
  // Every rate different, every offset non-zero (a mix-up would show).
  checkSingleHelixIsHelixTrajectory<T>(HelixParams<T>{mis::v<T>(-3), mis::v<T>(7), mis::v<T>(4), mis::c<T>(0.11),
                                                      mis::v<T>(2), mis::c<T>(0.07), mis::v<T>(0.09),
                                                      mis::v<T>(1.5), mis::c<T>(0.23)});
}

/// Tolerance of a reference value in T against the double model: double and float a few ulp of
/// the magnitudes involved; Q16.16 the per-operation rounding times the products with t.
template <class T>
double tolOf(double mag);
template <>
double tolOf<double>(double mag) {
  return 1e-12 * (mag + 1);
}
template <>
double tolOf<float>(double mag) {
  return 2e-6 * (mag + 1);
}
template <>
double tolOf<Q16_16>(double mag) {
  return 2e-4 * (mag + 1);
}

struct LineCase {
  double dx, dy, dz, dth, dpsi;  // displacement
  double vmax, amax, v0, v1;
};

// The line's path length along the profile in double, written out independently of the code:
// accelerate from v0 to vp, cruise, brake to v1.
struct Profile {
  double len, vp, t1, t2, t3;
  double s(double t) const {
    const double a = acc;
    if (t <= 0) return 0;
    if (t < t1) return v0 * t + a * t * t / 2;
    const double d1 = (v0 + vp) / 2 * t1;
    if (t < t1 + t2) return d1 + vp * (t - t1);
    const double tt = t1 + t2 + t3;
    if (t < tt) {
      const double te = tt - t;
      return len - (v1 * te + a * te * te / 2);
    }
    return len + v1 * (t - tt);
  }
  double v(double t) const {
    if (t <= 0) return v0;
    if (t < t1) return v0 + acc * t;
    if (t < t1 + t2) return vp;
    const double tt = t1 + t2 + t3;
    return t < tt ? v1 + acc * (tt - t) : v1;
  }
  /// Acceleration along the path; false within margin of a phase change (where it jumps).
  bool accel(double t, double margin, double& out) const {
    const double ends[3] = {t1, t1 + t2, t1 + t2 + t3};
    for (double e : ends)
      if (std::fabs(t - e) <= margin) return false;
    out = t < t1 ? acc : t < t1 + t2 ? 0.0 : t < t1 + t2 + t3 ? -acc : 0.0;
    return true;
  }
  double v0, v1, acc;
};

Profile profileOf(const LineCase& c) {
  Profile p{};
  p.len = std::sqrt(c.dx * c.dx + c.dy * c.dy + c.dz * c.dz);
  p.v0 = c.v0;
  p.v1 = c.v1;
  p.acc = c.amax;
  const double up = (c.vmax * c.vmax - c.v0 * c.v0) / (2 * c.amax);
  const double down = (c.vmax * c.vmax - c.v1 * c.v1) / (2 * c.amax);
  p.vp = up + down <= p.len ? c.vmax : std::sqrt(c.amax * p.len + (c.v0 * c.v0 + c.v1 * c.v1) / 2);
  p.t1 = (p.vp - c.v0) / c.amax;
  p.t3 = (p.vp - c.v1) / c.amax;
  const double cruise = p.len - (c.v0 + p.vp) / 2 * p.t1 - (p.vp + c.v1) / 2 * p.t3;
  p.t2 = cruise / p.vp;
  return p;
}

// Trapezoid; triangle; moving start and end; a short one turning a little (its length scaled
// in Q16.16); one that changes pitch and heading along a diagonal.
const LineCase kLines[] = {
    {10, 0, 0, 0, 0, 1.0, 0.2, 0, 0},        {0, 1, 0, 0, 0, 2.0, 0.5, 0, 0},
    {6, -8, 0, 0, 0, 1.0, 0.2, 0.5, 0.3},    {0.03, 0.04, 0, 0.01, -0.02, 0.5, 1.0, 0, 0},
    {-4, 3, 12, 0.2, -0.9, 1.5, 0.3, 0, 0},
};

template <class T>
void checkLineProfile(const LineCase& lc) {
  const double x0 = 1, y0 = 2, z0 = 20, th0 = 0.1, psi0 = 0.2, hold_s = 1;
  Mission<T> m;
  // A moving start needs a segment that ends moving: a first line from rest to v0 along the
  // same direction (its own profile is checked by the other cases).
  const Profile pr = profileOf(lc);
  const double ux = lc.dx / pr.len, uy = lc.dy / pr.len, uz = lc.dz / pr.len, uth = lc.dth / pr.len,
               ups = lc.dpsi / pr.len;
  double sx = x0, sy = y0, sz = z0, sth = th0, sps = psi0;
  m.push(auv::mission::holdSegment(mis::pose<T>(x0, y0, z0, th0, psi0), mis::v<T>(hold_s)));
  double t_line = hold_s;
  if (lc.v0 > 0) {
    const double lead = lc.v0 * lc.v0 / (2 * lc.amax) + 1.0;  // room to reach v0
    sx += ux * lead, sy += uy * lead, sz += uz * lead, sth += uth * lead, sps += ups * lead;
    m.push(auv::mission::lineSegment(mis::pose<T>(sx, sy, sz, sth, sps), mis::v<T>(lc.vmax), mis::v<T>(lc.amax),
                                     mis::v<T>(0), mis::v<T>(lc.v0)));
    const Profile lp = profileOf({ux * lead, uy * lead, uz * lead, 0, 0, lc.vmax, lc.amax, 0, lc.v0});
    t_line += lp.t1 + lp.t2 + lp.t3;
  }
  const double ex = sx + lc.dx, ey = sy + lc.dy, ez = sz + lc.dz, eth = sth + lc.dth, eps = sps + lc.dpsi;
  m.push(auv::mission::lineSegment(mis::pose<T>(ex, ey, ez, eth, eps), mis::v<T>(lc.vmax), mis::v<T>(lc.amax),
                                   mis::v<T>(lc.v0), mis::v<T>(lc.v1)));
  MissionTrajectory<T> traj(mis::c<T>(0.01));
  const Verdict vd = traj.load(m);
  LONGS_EQUAL_TEXT(0, static_cast<int>(vd.error), mis::Step<T>::kName);
  const double tt = pr.t1 + pr.t2 + pr.t3;
  DOUBLES_EQUAL_TEXT(t_line + tt, mis::d(traj.durationS()), tolOf<T>(t_line + tt) * 20, mis::Step<T>::kName);
  const double u[5] = {ux, uy, uz, uth, ups};
  const double start[5] = {sx, sy, sz, sth, sps};
  const double end[5] = {ex, ey, ez, eth, eps};
  const double mag = std::fabs(ex) + std::fabs(ey) + std::fabs(ez) + 25;
  const auto n = static_cast<std::int32_t>((t_line + tt + 1.0) / 0.01);
  const std::int32_t k0 = static_cast<std::int32_t>(std::ceil(t_line / 0.01)) + 1;
  ReferenceSample<T> prev = traj.sampleStep(k0 - 1);
  for (std::int32_t k = k0; k <= n; ++k) {
    const ReferenceSample<T> s = traj.sampleStep(k);
    const double t = mis::d(traj.timeOfStep(k)) - t_line;
    double speed2 = 0, acc2 = 0;
    for (Eigen::Index i = 0; i < 3; ++i) {
      speed2 += mis::d(s.rd(i)) * mis::d(s.rd(i));
      acc2 += mis::d(s.rdd(i)) * mis::d(s.rdd(i));
    }
    const std::string where = StringFromFormat("%s line (%g, %g, %g) t %.4f", mis::Step<T>::kName, lc.dx, lc.dy,
                                               lc.dz, t).asCharString();
    CHECK_TEXT(std::sqrt(speed2) <= lc.vmax + tolOf<T>(10), where.c_str());
    CHECK_TEXT(std::sqrt(acc2) <= lc.amax + tolOf<T>(10), where.c_str());
    const double sv = pr.s(t);
    for (Eigen::Index i = 0; i < 5; ++i) {
      // Position along the profile (positions carry the products with t); rate continuous.
      const double want = start[i] + u[i] * sv;  // past the end: on at v1
      DOUBLES_EQUAL_TEXT(want, mis::d(s.r(i)), tolOf<T>(mag) * 10, where.c_str());
      CHECK_TEXT(std::fabs(mis::d(s.rd(i)) - mis::d(prev.rd(i))) <= lc.amax * 0.01 + tolOf<T>(10), where.c_str());
      // Rate and acceleration along the profile.
      DOUBLES_EQUAL_TEXT(u[i] * pr.v(t), mis::d(s.rd(i)), tolOf<T>(10) * 10, where.c_str());
      double acc = 0;
      if (pr.accel(t, 0.02, acc)) DOUBLES_EQUAL_TEXT(u[i] * acc, mis::d(s.rdd(i)), tolOf<T>(10), where.c_str());
    }
    if (t >= tt + 0.02 && lc.v1 == 0) {  // past the end in every scalar's duration
      // Arrived and at rest: exactly the end point.
      for (Eigen::Index i = 0; i < 5; ++i) {
        CHECK_TEXT(s.r(i) == mis::v<T>(end[i]), where.c_str());
        CHECK_TEXT(s.rd(i) == T(0), where.c_str());
      }
    }
    prev = s;
  }
}

template <class T>
void checkLineProfiles() {
  for (const LineCase& lc : kLines) checkLineProfile<T>(lc);
}

/// The left limit at a boundary against the value at it: |dr| <= v eps + tol, |drd| <= a eps + tol.
template <class T>
void checkJoins(const Mission<T>& m, double vmax, double amax) {
  MissionTrajectory<T> traj(mis::c<T>(kPeriodS));
  CHECK(traj.load(m).ok());
  const double eps_s = 1.0 / 1024;
  double start = 0;
  for (std::size_t i = 0; i + 1 < m.size(); ++i) {
    // Segment boundaries from the generator's own segment lookup.
    double lo = start, hi = start + 4000;
    while (hi - lo > 1e-4) {
      const double mid = (lo + hi) / 2;
      (traj.segmentAt(mis::v<T>(mid)) > i ? hi : lo) = mid;
    }
    start = hi;
    const ReferenceSample<T> a = traj.sample(mis::v<T>(start - eps_s));
    const ReferenceSample<T> b = traj.sample(mis::v<T>(start + 1e-4));
    for (Eigen::Index c = 0; c < 5; ++c) {
      const std::string where =
          StringFromFormat("%s boundary %d at %.4f s, channel %d", mis::Step<T>::kName, static_cast<int>(i), start,
                           static_cast<int>(c)).asCharString();
      CHECK_TEXT(std::fabs(mis::d(b.r(c)) - mis::d(a.r(c))) <= vmax * (eps_s + 2e-4) + tolOf<T>(30) * 10,
                 where.c_str());
      CHECK_TEXT(std::fabs(mis::d(b.rd(c)) - mis::d(a.rd(c))) <= amax * (eps_s + 2e-4) + tolOf<T>(10) * 10,
                 where.c_str());
    }
  }
  // And step by step over the whole mission.
  const auto n = static_cast<std::int32_t>(mis::d(traj.durationS()) / kPeriodS) + 20;
  ReferenceSample<T> prev = traj.sampleStep(0);
  for (std::int32_t k = 1; k <= n; ++k) {
    const ReferenceSample<T> s = traj.sampleStep(k);
    for (Eigen::Index c = 0; c < 5; ++c) {
      const std::string where = StringFromFormat("%s step %d, channel %d", mis::Step<T>::kName, static_cast<int>(k),
                                                 static_cast<int>(c)).asCharString();
      CHECK_TEXT(std::fabs(mis::d(s.r(c)) - mis::d(prev.r(c))) <= vmax * kPeriodS + tolOf<T>(30) * 10, where.c_str());
      CHECK_TEXT(std::fabs(mis::d(s.rd(c)) - mis::d(prev.rd(c))) <= amax * kPeriodS + tolOf<T>(10) * 10, where.c_str());
    }
    prev = s;
  }
}

// Helix, a line leaving along its end velocity and braking to rest, a hold: the reverse joins.
template <class T>
Mission<T> helixLineHold() {
  const HelixParams<T> p = mis::paperHelix<T>();
  const double dur = 40, w = 0.03, rr = 10;
  const double ph = w * dur;
  const double end[5] = {5 + rr * std::sin(ph), 5 + rr * std::cos(ph), 0.05 * dur, 0.03, 0.03 * dur};
  const double vel[5] = {rr * w * std::cos(ph), -rr * w * std::sin(ph), 0.05, 0, 0.03};
  const double sp = std::sqrt(vel[0] * vel[0] + vel[1] * vel[1] + vel[2] * vel[2]);
  const double k = 8.0 / sp;  // an 8 m line
  Mission<T> m;
  m.push(auv::mission::helixSegment(p, mis::v<T>(dur)));
  const auto tgt = mis::pose<T>(end[0] + k * vel[0], end[1] + k * vel[1], end[2] + k * vel[2], end[3],
                                end[4] + k * vel[4]);
  m.push(auv::mission::lineSegment(tgt, mis::v<T>(0.8), mis::v<T>(0.1), mis::v<T>(sp), mis::v<T>(0)));
  m.push(auv::mission::holdSegment(tgt, mis::v<T>(10)));
  return m;
}

template <class T>
void checkAllJoins() {
  checkJoins<T>(mis::threeSegments<T>(), 1.0, 0.21);
  checkJoins<T>(helixLineHold<T>(), 0.8, 0.11);
}

// Hold, line, helix sampled at every control step from start to 20 s past the end: the hold
// point, then the line's start at rest and its end at the helix's start state, then the
// helix in the mission's time, then the helix going on.
template <class T>
void checkThreeSegmentsEndToEnd() {
  const Mission<T> m = mis::threeSegments<T>();
  MissionTrajectory<T> traj(mis::c<T>(kPeriodS));
  const Verdict vd = traj.load(m);
  LONGS_EQUAL_TEXT(0, static_cast<int>(vd.error), mis::Step<T>::kName);
  LONGS_EQUAL(3, traj.size());
  const mis::HelixStart& hs = mis::kPaperStart;
  const double sp = mis::entrySpeed();
  const Profile lp = profileOf({10, 0, 0, 0, 0, 1.0, 0.2, 0, sp});
  const double t_line = lp.t1 + lp.t2 + lp.t3;
  const double t_helix = 5 + t_line;
  DOUBLES_EQUAL_TEXT(t_helix + 60, mis::d(traj.durationS()), tolOf<T>(100) * 20, mis::Step<T>::kName);
  const double k_back = 10.0 / sp;
  const double hold[5] = {hs.x - k_back * hs.vx, hs.y, hs.z - k_back * hs.vz, hs.th, hs.psi - k_back * hs.vpsi};
  const auto n = static_cast<std::int32_t>((t_helix + 80) / kPeriodS);
  std::size_t last_seg = 0;
  for (std::int32_t k = 0; k <= n; ++k) {
    const double t = k * kPeriodS;
    const ReferenceSample<T> s = traj.sampleStep(k);
    const std::size_t seg = traj.segmentAt(traj.timeOfStep(k));
    CHECK(seg >= last_seg && seg <= 2);
    last_seg = seg;
    const std::string where = StringFromFormat("%s step %d segment %d", mis::Step<T>::kName, static_cast<int>(k),
                                               static_cast<int>(seg)).asCharString();
    if (t < 5 - 1e-3) {
      LONGS_EQUAL_TEXT(0, seg, where.c_str());
      for (Eigen::Index i = 0; i < 5; ++i) {
        CHECK_TEXT(s.r(i) == mis::v<T>(hold[i]), where.c_str());
        CHECK_TEXT(s.rd(i) == T(0) && s.rdd(i) == T(0), where.c_str());
      }
    } else if (t > t_helix + 1e-3) {
      LONGS_EQUAL_TEXT(2, seg, where.c_str());
      const double tl = t - t_helix;
      const double want[5] = {5 + 10 * std::sin(0.03 * tl), 5 + 10 * std::cos(0.03 * tl), hs.z + 0.05 * tl, hs.th,
                              hs.psi + 0.03 * tl};
      const double want_rd[5] = {0.3 * std::cos(0.03 * tl), -0.3 * std::sin(0.03 * tl), 0.05, 0, 0.03};
      for (Eigen::Index i = 0; i < 5; ++i) {
        DOUBLES_EQUAL_TEXT(want[i], mis::d(s.r(i)), tolOf<T>(100), where.c_str());
        DOUBLES_EQUAL_TEXT(want_rd[i], mis::d(s.rd(i)), tolOf<T>(1), where.c_str());
      }
    }
    CHECK_TEXT(traj.finishedAt(traj.timeOfStep(k)) == (t >= t_helix + 60 + 1e-3), where.c_str());
  }
  // The line's end is the helix's start: position exactly, rate within the join tolerance.
  const ReferenceSample<T> at_join = traj.sample(mis::v<T>(t_helix));
  const double start_r[5] = {hs.x, hs.y, hs.z, hs.th, hs.psi};
  const double start_rd[5] = {hs.vx, 0, hs.vz, 0, hs.vpsi};
  for (Eigen::Index i = 0; i < 5; ++i) {
    DOUBLES_EQUAL_TEXT(start_r[i], mis::d(at_join.r(i)), tolOf<T>(20), mis::Step<T>::kName);
    DOUBLES_EQUAL_TEXT(start_rd[i], mis::d(at_join.rd(i)), auv::mission::limits::kJoinRateTol, mis::Step<T>::kName);
  }
}

// Empty until loaded (zero reference); a rejected load leaves the mission in force.
template <class T>
void checkLoadIsAllOrNothing() {
  MissionTrajectory<T> traj(mis::c<T>(kPeriodS));
  CHECK_FALSE(traj.loaded());
  const ReferenceSample<T> z = traj.sampleStep(10);
  for (Eigen::Index i = 0; i < 5; ++i) CHECK(z.r(i) == T(0) && z.rd(i) == T(0) && z.rdd(i) == T(0));
  CHECK(traj.load(mis::threeSegments<T>()).ok());
  const ReferenceSample<T> before = traj.sampleStep(300);
  Mission<T> bad = mis::threeSegments<T>();
  bad.push(auv::mission::holdSegment(mis::pose<T>(0, 0, 1, 0, 0), mis::v<T>(1)));  // jumps
  const Verdict vd = traj.load(bad);
  LONGS_EQUAL(static_cast<int>(MissionError::PositionJump), static_cast<int>(vd.error));
  LONGS_EQUAL(3, vd.segment);
  LONGS_EQUAL(3, traj.size());
  checkBitIdentical(before, traj.sampleStep(300), 300);
  traj.clear();
  CHECK_FALSE(traj.loaded());
  // Before the start: the reference at 0.
  CHECK(traj.load(mis::threeSegments<T>()).ok());
  checkBitIdentical(traj.sampleStep(0), traj.sampleStep(-5), -5);
  checkBitIdentical(traj.sample(T(0)), traj.sample(mis::v<T>(-2)), -2);
}

}  // namespace

TEST_GROUP(Mission){};

TEST(Mission, SingleHelixIsHelixTrajectoryBitForBitDouble) { checkHelixEquivalence<double>(); }
TEST(Mission, SingleHelixIsHelixTrajectoryBitForBitFloat) { checkHelixEquivalence<float>(); }
TEST(Mission, SingleHelixIsHelixTrajectoryBitForBitFixed) { checkHelixEquivalence<Q16_16>(); }

TEST(Mission, LineProfilesKeepTheLimitsAndArriveDouble) { checkLineProfiles<double>(); }
TEST(Mission, LineProfilesKeepTheLimitsAndArriveFloat) { checkLineProfiles<float>(); }
TEST(Mission, LineProfilesKeepTheLimitsAndArriveFixed) { checkLineProfiles<Q16_16>(); }

TEST(Mission, JoinsHaveNoJumpInPositionOrRateDouble) { checkAllJoins<double>(); }
TEST(Mission, JoinsHaveNoJumpInPositionOrRateFloat) { checkAllJoins<float>(); }
TEST(Mission, JoinsHaveNoJumpInPositionOrRateFixed) { checkAllJoins<Q16_16>(); }

TEST(Mission, HoldLineHelixSampledEndToEndDouble) { checkThreeSegmentsEndToEnd<double>(); }
TEST(Mission, HoldLineHelixSampledEndToEndFloat) { checkThreeSegmentsEndToEnd<float>(); }
TEST(Mission, HoldLineHelixSampledEndToEndFixed) { checkThreeSegmentsEndToEnd<Q16_16>(); }

TEST(Mission, LoadIsAllOrNothingDouble) { checkLoadIsAllOrNothing<double>(); }
TEST(Mission, LoadIsAllOrNothingFloat) { checkLoadIsAllOrNothing<float>(); }
TEST(Mission, LoadIsAllOrNothingFixed) { checkLoadIsAllOrNothing<Q16_16>(); }
