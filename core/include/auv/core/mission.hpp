// SPDX-License-Identifier: Apache-2.0
// Missions: a fixed-capacity queue of reference segments (hold a point, a straight line with a
// speed and acceleration limit, the paper's helix), their validation, and the reference
// generator that flies them (an ITrajectory, used by ControlTask as it uses HelixTrajectory).
// Formulas, rules and codes: docs/missions.md.
//
// Pose and reference vector: (x, y, z, theta, psi) in m, m, m (depth, down positive), rad, rad
// (psi unwrapped), the channel order of ReferenceSample.
//
// Time: segment i starts at the time start_i = sum of the durations of the segments before it
// (the mission's own time, 0 at its first step). sampleStep(k) takes the reference at the step k
// counted from the mission's start step, t = k h formed once from the integer k (a Q16.16 time
// summed step by step would drift); a mission whose first segment is a helix gives, in that
// segment, exactly HelixTrajectory::sampleStep(k) (the same code), bit for bit in every scalar.
// After the last segment's end the reference continues that segment's motion: a hold holds, a
// line goes on at its end speed, a helix keeps turning (the paper's runs fly one helix for as
// long as they last). Before the start (k < 0, t < 0) it is the reference at 0.
//
// Joins: each segment starts where the previous one ended, in r and in rd (validation rule
// PositionJump / RateJump, tolerances below). A hold's point and a helix's start
// (cx, cy + R, z0, theta, psi0 with rate (R w, 0, c, 0, r)) must match the previous end; a line
// starts at the previous end by definition and its start velocity (start speed times its
// direction) must match the previous end's rate. A line cannot be the first segment (it has no
// start point). rdd may jump (the trapezoidal profile's acceleration is piecewise constant).
//
// No heap, no exceptions; every call is O(kMaxSegments) at most.
#pragma once

#include <cstddef>
#include <cstdint>

#include "auv/core/scalar.hpp"
#include "auv/core/trajectory.hpp"
#include "auv/core/types.hpp"

namespace auv::mission {

/// Capacity of a mission (segments).
inline constexpr std::size_t kMaxSegments = 16;

/// Every bound of validation, in SI units, inclusive unless said otherwise (docs/missions.md).
namespace limits {
/// |x|, |y| of every point a segment reaches: the Q16.16 position range (docs/design.md).
inline constexpr double kMaxHorizontal_m = 1000.0;
/// Depth (z, down positive) of every point a segment reaches.
inline constexpr double kMinDepth_m = 0.0;
inline constexpr double kMaxDepth_m = 1000.0;
/// |theta| strictly below this: the scenario parser's pitch guard (the decoupling map's
/// 1/cos(theta) stays below 5.9).
inline constexpr double kPitchGuard_rad = 1.4;
/// |psi| (unwrapped) of every point: the Q16.16 heading range.
inline constexpr double kMaxHeading_rad = 100.0;
/// Speed limit of a line and the rate of each helix channel (x, y: R w; z: c).
inline constexpr double kMaxSpeed_m_s = 3.0;
/// Acceleration limit of a line and the helix's centripetal acceleration R w^2.
inline constexpr double kMaxAccel_m_s2 = 1.0;
/// Pitch and heading rate of a line (at its peak speed) and the helix's yaw rate.
inline constexpr double kMaxAngularRate_rad_s = 0.5;
/// Length of a line (its x, y, z displacement); each component at most kMaxLineLength_m too
/// (the squares stay inside the Q16.16 range).
inline constexpr double kMinLineLength_m = 0.01;
inline constexpr double kMaxLineLength_m = 100.0;
/// Duration of one segment (> 0) and of the whole mission.
inline constexpr double kMaxSegmentDuration_s = 3600.0;
inline constexpr double kMaxMissionDuration_s = 7200.0;
/// Joins: |r_next(start) - r_prev(end)| and |rd_next(start) - rd_prev(end)| per channel
/// (m or rad; m/s or rad/s): ten bus LSBs of position, far above the rounding of any scalar
/// (a Q16.16 LSB is 1.5e-5), far below what the controller would notice.
inline constexpr double kJoinPositionTol = 1e-3;
inline constexpr double kJoinRateTol = 1e-3;
}  // namespace limits

enum class SegmentKind : std::uint8_t { Hold = 0, Line = 1, Helix = 2 };
inline constexpr std::uint8_t kSegmentKindCount = 3;

/// A point of the five channels: m, m, m (depth), rad, rad (unwrapped).
template <class T>
struct Pose {
  T x_m{0};
  T y_m{0};
  T z_m{0};
  T theta_rad{0};
  T psi_rad{0};

  Vec5<T> vec() const {
    Vec5<T> v;
    v << x_m, y_m, z_m, theta_rad, psi_rad;
    return v;
  }
};

/// One segment. Fields a kind does not use are ignored (and not validated).
///   Hold:  point (held, r = point, rd = rdd = 0), duration_s.
///   Line:  point = the end point; from the previous segment's end, along the straight line in
///          (x, y, z), theta and psi following linearly with the path length; trapezoidal speed
///          profile from start_speed_m_s to end_speed_m_s, at most max_speed_m_s, accelerating
///          and braking at max_accel_m_s2; its duration follows from the profile.
///   Helix: helix (HelixParams, its own time from 0 at the segment's start), duration_s.
template <class T>
struct Segment {
  SegmentKind kind = SegmentKind::Hold;
  Pose<T> point{};
  T duration_s{0};
  T max_speed_m_s{0};
  T max_accel_m_s2{0};
  T start_speed_m_s{0};
  T end_speed_m_s{0};
  HelixParams<T> helix{};
};

template <class T>
Segment<T> holdSegment(const Pose<T>& point, T duration_s) {
  Segment<T> s;
  s.kind = SegmentKind::Hold;
  s.point = point;
  s.duration_s = duration_s;
  return s;
}

template <class T>
Segment<T> lineSegment(const Pose<T>& end, T max_speed_m_s, T max_accel_m_s2, T start_speed_m_s = T(0),
                       T end_speed_m_s = T(0)) {
  Segment<T> s;
  s.kind = SegmentKind::Line;
  s.point = end;
  s.max_speed_m_s = max_speed_m_s;
  s.max_accel_m_s2 = max_accel_m_s2;
  s.start_speed_m_s = start_speed_m_s;
  s.end_speed_m_s = end_speed_m_s;
  return s;
}

template <class T>
Segment<T> helixSegment(const HelixParams<T>& p, T duration_s) {
  Segment<T> s;
  s.kind = SegmentKind::Helix;
  s.helix = p;
  s.duration_s = duration_s;
  return s;
}

/// A queue of at most kMaxSegments segments, flown in order.
template <class T>
class Mission {
 public:
  /// Appends a segment; false (mission unchanged) when full.
  bool push(const Segment<T>& s) noexcept {
    if (count_ >= kMaxSegments) return false;
    seg_[count_++] = s;
    return true;
  }
  void clear() noexcept { count_ = 0; }
  std::size_t size() const noexcept { return count_; }
  /// i < size(); anything else gives the last slot (a contract, not checked further).
  const Segment<T>& operator[](std::size_t i) const noexcept {
    return seg_[i < kMaxSegments ? i : kMaxSegments - 1];
  }

 private:
  Segment<T> seg_[kMaxSegments]{};
  std::size_t count_ = 0;
};

/// Validation rule codes. The values are on the bus (MisAck code byte, docs/missions.md): never
/// renumber. 1..63 are validation rules; the transfer's own codes start at 64.
enum class MissionError : std::uint8_t {
  None = 0,
  NoSegments = 1,             ///< an empty mission
  TooManySegments = 2,        ///< more than kMaxSegments (a transfer header)
  BadKind = 3,                ///< unknown segment kind
  FirstSegmentIsLine = 4,     ///< a line has no start point
  PositionOutOfRange = 5,     ///< |x|, |y| > kMaxHorizontal_m or z outside [kMinDepth_m, kMaxDepth_m]
  PitchOutOfGuard = 6,        ///< |theta| >= kPitchGuard_rad
  HeadingOutOfRange = 7,      ///< |psi| > kMaxHeading_rad
  SpeedOutOfRange = 8,        ///< line: max speed not in (0, kMaxSpeed], start or end speed not
                              ///< in [0, max speed]; helix: |R w| or |c| > kMaxSpeed
  AccelOutOfRange = 9,        ///< line: max accel not in (0, kMaxAccel]; helix: |R| w^2 > kMaxAccel
  AngularRateOutOfRange = 10, ///< line pitch / heading rate, helix yaw rate > kMaxAngularRate
  DurationOutOfRange = 11,    ///< a segment's duration not in (0, kMaxSegmentDuration_s]
  MissionTooLong = 12,        ///< the durations sum above kMaxMissionDuration_s
  LineLength = 13,            ///< a line shorter than kMinLineLength_m or longer than kMaxLineLength_m
  LineInfeasible = 14,        ///< |v_end^2 - v_start^2| > 2 a L: the speed change does not fit
  PositionJump = 15,          ///< r of a segment's start differs from the previous end
  RateJump = 16,              ///< rd of a segment's start differs from the previous end
};

/// The first rule a mission breaks and the segment (0-based) that breaks it (0 for rules of the
/// whole mission).
struct Verdict {
  MissionError error = MissionError::None;
  std::uint8_t segment = 0;
  bool ok() const { return error == MissionError::None; }
};

namespace detail {

/// A segment prepared for sampling: its start, its end state and, for a line, its profile.
template <class T>
struct Planned {
  SegmentKind kind = SegmentKind::Hold;
  T start_s{0};     ///< mission time of its start
  T duration_s{0};  ///< hold, helix: given; line: t1 + t2 + t3 of its profile
  Vec5<T> r0 = Vec5<T>::Constant(T(0));    ///< r at its start
  Vec5<T> rd0 = Vec5<T>::Constant(T(0));   ///< rd at its start
  Vec5<T> r1 = Vec5<T>::Constant(T(0));    ///< r at its end
  Vec5<T> rd1 = Vec5<T>::Constant(T(0));   ///< rd at its end
  // Line profile: u = (end - start) / L (per metre of path), speeds, acceleration, phase ends.
  Vec5<T> u = Vec5<T>::Constant(T(0));
  T v0{0}, v1{0}, vp{0}, a{0}, t1{0}, t12{0}, d1{0};
  HelixParams<T> helix{};

  /// Back to the values above, in place (an assignment from Planned{} builds the whole
  /// temporary on the stack first).
  void clear() {
    kind = SegmentKind::Hold;
    start_s = duration_s = T(0);
    r0.setZero();
    rd0.setZero();
    r1.setZero();
    rd1.setZero();
    u.setZero();
    v0 = v1 = vp = a = t1 = t12 = d1 = T(0);
    helix = HelixParams<T>{};
  }
};

template <class T>
struct LineState {
  T s;    ///< path travelled from the start (phases 1, 2) or left to the end (phase 3), m
  T v;    ///< speed along the path, m/s
  T acc;  ///< acceleration along the path, m/s^2
  bool from_end;
};

/// The line's profile at local time t (clamped below at 0). Phase 1 (t < t1): accelerate from
/// v0; phase 2 (t < t12): cruise at vp; phase 3 (t < duration): brake to v1, computed from the
/// end (the time left te) so that the end is reached exactly; after: on at v1.
template <class T>
LineState<T> lineAt(const Planned<T>& p, T t) {
  const T two(2);
  if (t < T(0)) t = T(0);
  if (t < p.t1) return {t * (p.v0 + p.a * t / two), p.v0 + p.a * t, p.a, false};
  if (t < p.t12) return {p.d1 + p.vp * (t - p.t1), p.vp, T(0), false};
  if (t < p.duration_s) {
    const T te = p.duration_s - t;
    return {te * (p.v1 + p.a * te / two), p.v1 + p.a * te, -p.a, true};
  }
  const T past = t - p.duration_s;
  return {-(p.v1 * past), p.v1, T(0), true};
}

template <class T>
ReferenceSample<T> lineSample(const Planned<T>& p, T t) {
  const LineState<T> st = lineAt(p, t);
  ReferenceSample<T> out;
  for (Eigen::Index i = 0; i < 5; ++i) {
    out.r(i) = st.from_end ? p.r1(i) - p.u(i) * st.s : p.r0(i) + p.u(i) * st.s;
    out.rd(i) = p.u(i) * st.v;
    out.rdd(i) = p.u(i) * st.acc;
  }
  return out;
}

template <class T>
ReferenceSample<T> holdSample(const Planned<T>& p) {
  ReferenceSample<T> out;
  out.r = p.r0;
  out.rd = Vec5<T>::Constant(T(0));
  out.rdd = Vec5<T>::Constant(T(0));
  return out;
}

/// The limits in T, as compile-time constants (no double arithmetic reaches a target).
template <class T>
struct Bounds {
  static constexpr T kMaxHorizontal = sc<T>(limits::kMaxHorizontal_m);
  static constexpr T kMinDepth = sc<T>(limits::kMinDepth_m);
  static constexpr T kMaxDepth = sc<T>(limits::kMaxDepth_m);
  static constexpr T kPitchGuard = sc<T>(limits::kPitchGuard_rad);
  static constexpr T kMaxHeading = sc<T>(limits::kMaxHeading_rad);
  static constexpr T kMaxSpeed = sc<T>(limits::kMaxSpeed_m_s);
  static constexpr T kMaxAccel = sc<T>(limits::kMaxAccel_m_s2);
  static constexpr T kMaxAngularRate = sc<T>(limits::kMaxAngularRate_rad_s);
  static constexpr T kMinLineLength = sc<T>(limits::kMinLineLength_m);
  static constexpr T kMaxLineLength = sc<T>(limits::kMaxLineLength_m);
  static constexpr T kMaxSegmentDuration = sc<T>(limits::kMaxSegmentDuration_s);
  static constexpr T kMaxMissionDuration = sc<T>(limits::kMaxMissionDuration_s);
  static constexpr T kJoinPositionTol = sc<T>(limits::kJoinPositionTol);
  static constexpr T kJoinRateTol = sc<T>(limits::kJoinRateTol);
};

/// lo <= x <= hi; NaN fails.
template <class T>
bool within(T x, T lo, T hi) {
  return !(x < lo) && !(hi < x) && Math<T>::isFinite(x);
}

template <class T>
T coefValue(typename Math<T>::Coef c) {
  return Math<T>::mulCoef(T(1), c);
}

/// Range checks of one point (position, pitch guard, heading).
template <class T>
MissionError checkPose(const Vec5<T>& r) {
  using B = Bounds<T>;
  if (!within(r(0), T(-B::kMaxHorizontal), B::kMaxHorizontal) ||
      !within(r(1), T(-B::kMaxHorizontal), B::kMaxHorizontal) || !within(r(2), B::kMinDepth, B::kMaxDepth))
    return MissionError::PositionOutOfRange;
  if (!(Math<T>::abs(r(3)) < B::kPitchGuard)) return MissionError::PitchOutOfGuard;
  if (!within(r(4), T(-B::kMaxHeading), B::kMaxHeading)) return MissionError::HeadingOutOfRange;
  return MissionError::None;
}

/// 0 < x <= hi; NaN fails.
template <class T>
bool positiveAtMost(T x, T hi) {
  return T(0) < x && !(hi < x);
}

template <class T>
MissionError planHold(const Segment<T>& s, Planned<T>& p) {
  p.r0 = s.point.vec();
  p.r1 = p.r0;
  const MissionError e = checkPose(p.r0);
  if (e != MissionError::None) return e;
  if (!positiveAtMost(s.duration_s, Bounds<T>::kMaxSegmentDuration)) return MissionError::DurationOutOfRange;
  p.duration_s = s.duration_s;
  return MissionError::None;
}

template <class T>
MissionError planHelix(const Segment<T>& s, Planned<T>& p) {
  using B = Bounds<T>;
  using M = Math<T>;
  const HelixParams<T>& h = s.helix;
  if (!positiveAtMost(s.duration_s, B::kMaxSegmentDuration)) return MissionError::DurationOutOfRange;
  {
    // The two ends, one sample at a time (each sample is 60 bytes of stack).
    const HelixTrajectory<T> traj(h);
    {
      const ReferenceSample<T> a = traj.sample(T(0));
      p.r0 = a.r;
      p.rd0 = a.rd;
    }
    const ReferenceSample<T> b = traj.sample(s.duration_s);
    p.r1 = b.r;
    p.rd1 = b.rd;
  }
  // Every point of the circle: |c| + |R| per horizontal axis; depth and heading are monotonic,
  // so their two ends bound them.
  const T ra = M::abs(h.radius_m);
  Vec5<T> lo = p.r0, hi = p.r1;
  lo(0) = M::abs(h.center_x_m) + ra;
  lo(1) = M::abs(h.center_y_m) + ra;
  hi(0) = lo(0);
  hi(1) = lo(1);
  MissionError e = checkPose(lo);
  if (e == MissionError::None) e = checkPose(hi);
  if (e != MissionError::None) return e;
  const T rw = M::abs(M::mulCoef(h.radius_m, h.rate_rad_s));
  if (!(rw <= B::kMaxSpeed) || !(M::abs(coefValue<T>(h.descent_m_s)) <= B::kMaxSpeed))
    return MissionError::SpeedOutOfRange;
  if (!(M::abs(M::mulCoef(M::mulCoef(h.radius_m, h.rate_rad_s), h.rate_rad_s)) <= B::kMaxAccel))
    return MissionError::AccelOutOfRange;
  if (!(M::abs(coefValue<T>(h.yaw_rate_rad_s)) <= B::kMaxAngularRate))
    return MissionError::AngularRateOutOfRange;
  p.helix = h;
  p.duration_s = s.duration_s;
  return MissionError::None;
}

/// Largest scaling of a short line's displacement: 1 cm becomes 1.28 m.
inline constexpr int kMaxLengthScale = 128;

/// start: the previous segment's end point.
template <class T>
MissionError planLine(const Segment<T>& s, const Vec5<T>& start, Planned<T>& p) {
  using B = Bounds<T>;
  using M = Math<T>;
  const T two(2);
  p.r0 = start;
  p.r1 = s.point.vec();
  MissionError e = checkPose(p.r1);
  if (e != MissionError::None) return e;
  Vec5<T> d;
  for (Eigen::Index i = 0; i < 5; ++i) d(i) = p.r1(i) - p.r0(i);
  for (Eigen::Index i = 0; i < 3; ++i)
    if (!(M::abs(d(i)) <= B::kMaxLineLength)) return MissionError::LineLength;
  // A short displacement is scaled up by powers of two (exact in every scalar) until its
  // largest component reaches 1: in Q16.16 the squares of centimetres are a few LSB, and the
  // direction u = d / L taken from them would be percents off.
  T scale(1);
  Vec5<T> ds = d;
  while (M::max(M::abs(ds(0)), M::max(M::abs(ds(1)), M::abs(ds(2)))) < T(1) && scale < T(kMaxLengthScale)) {
    for (Eigen::Index i = 0; i < 5; ++i) ds(i) = ds(i) * two;
    scale = scale * two;
  }
  const T len_s = M::sqrt(ds(0) * ds(0) + ds(1) * ds(1) + ds(2) * ds(2));
  const T len = len_s / scale;
  if (!within(len, B::kMinLineLength, B::kMaxLineLength)) return MissionError::LineLength;
  const T v = s.max_speed_m_s, a = s.max_accel_m_s2, v0 = s.start_speed_m_s, v1 = s.end_speed_m_s;
  if (!positiveAtMost(v, B::kMaxSpeed) || !within(v0, T(0), B::kMaxSpeed) || !(v0 <= v) ||
      !within(v1, T(0), B::kMaxSpeed) || !(v1 <= v))
    return MissionError::SpeedOutOfRange;
  if (!positiveAtMost(a, B::kMaxAccel)) return MissionError::AccelOutOfRange;
  for (Eigen::Index i = 0; i < 5; ++i) p.u(i) = ds(i) / len_s;
  if (!(M::abs(p.u(3)) * v <= B::kMaxAngularRate) ||
      !(M::abs(p.u(4)) * v <= B::kMaxAngularRate))
    return MissionError::AngularRateOutOfRange;
  // Speeds squared over 2a: distances. |v1^2 - v0^2| <= 2 a L, or the change does not fit.
  const T two_a = two * a;
  const T dv2 = v1 * v1 - v0 * v0;
  if (!(M::abs(dv2) <= two_a * len)) return MissionError::LineInfeasible;
  const T d_up = (v * v - v0 * v0) / two_a;
  const T d_down = (v * v - v1 * v1) / two_a;
  T vp = v;
  if (len < d_up + d_down) {
    // No cruise: the peak speed where the two ramps meet, a L + (v0^2 + v1^2) / 2 = vp^2.
    vp = M::sqrt(a * len + (v0 * v0 + v1 * v1) / two);
    vp = M::clamp(vp, M::max(v0, v1), v);
  }
  const T t1 = (vp - v0) / a;
  const T t3 = (vp - v1) / a;
  const T d1 = t1 * (v0 + vp) / two;
  const T d3 = t3 * (vp + v1) / two;
  const T cruise = M::max(len - d1 - d3, T(0));
  const T t2 = cruise / vp;
  const T total = t1 + t2 + t3;
  if (!positiveAtMost(total, B::kMaxSegmentDuration)) return MissionError::DurationOutOfRange;
  p.v0 = v0;
  p.v1 = v1;
  p.vp = vp;
  p.a = a;
  p.t1 = t1;
  p.t12 = t1 + t2;
  p.d1 = d1;
  p.duration_s = total;
  for (Eigen::Index i = 0; i < 5; ++i) {
    p.rd0(i) = p.u(i) * v0;
    p.rd1(i) = p.u(i) * v1;
  }
  return MissionError::None;
}

/// Where the segment before ends: what the next one must join (40 bytes, not a whole Planned).
template <class T>
struct JoinPoint {
  Vec5<T> r1 = Vec5<T>::Constant(T(0));
  Vec5<T> rd1 = Vec5<T>::Constant(T(0));

  /// The end of p.
  void endOf(const Planned<T>& p) {
    r1 = p.r1;
    rd1 = p.rd1;
  }
};

/// Plans segment s after prev (null for the first), starting at start_s. Joins checked here.
template <class T>
MissionError plan(const Segment<T>& s, const JoinPoint<T>* prev, T start_s, Planned<T>& p) {
  p.clear();
  p.kind = s.kind;
  p.start_s = start_s;
  MissionError e = MissionError::None;
  switch (s.kind) {
    case SegmentKind::Hold: e = planHold(s, p); break;
    case SegmentKind::Helix: e = planHelix(s, p); break;
    case SegmentKind::Line:
      if (prev == nullptr) return MissionError::FirstSegmentIsLine;
      e = planLine(s, prev->r1, p);
      break;
    default: return MissionError::BadKind;
  }
  if (e != MissionError::None || prev == nullptr) return e;
  for (Eigen::Index i = 0; i < 5; ++i)
    if (!(Math<T>::abs(p.r0(i) - prev->r1(i)) <= Bounds<T>::kJoinPositionTol))
      return MissionError::PositionJump;
  for (Eigen::Index i = 0; i < 5; ++i)
    if (!(Math<T>::abs(p.rd0(i) - prev->rd1(i)) <= Bounds<T>::kJoinRateTol))
      return MissionError::RateJump;
  return MissionError::None;
}

}  // namespace detail

/// Checks a mission against every rule (docs/missions.md); the first rule broken wins, segment
/// by segment in order. Uses one planned segment and the join point before it of stack, nothing
/// else.
template <class T>
Verdict validate(const Mission<T>& m) noexcept {
  if (m.size() == 0U) return {MissionError::NoSegments, 0};
  if (m.size() > kMaxSegments) return {MissionError::TooManySegments, 0};
  detail::Planned<T> cur;
  detail::JoinPoint<T> join;
  T start(0);
  for (std::size_t i = 0; i < m.size(); ++i) {
    const MissionError e = detail::plan(m[i], i == 0U ? nullptr : &join, start, cur);
    if (e != MissionError::None) return {e, static_cast<std::uint8_t>(i)};
    join.endOf(cur);
    start = start + cur.duration_s;
    if (!(start <= detail::Bounds<T>::kMaxMissionDuration))
      return {MissionError::MissionTooLong, static_cast<std::uint8_t>(i)};
  }
  return {};
}

/// The reference of a mission (see the file comment for time, joins and what happens after the
/// end). Empty until load() succeeds: then every sample is zero.
template <class T>
class MissionTrajectory final : public ITrajectory<T> {
 public:
  using M = Math<T>;
  using Coef = typename M::Coef;

  /// period_s: the control period h of sampleStep() (0: every step is time 0).
  explicit MissionTrajectory(Coef period_s = Coef(0)) noexcept : period_(period_s) {}

  /// Validates m and, if it passes, makes it the mission flown (all or nothing: a rejected
  /// mission leaves the previous one in force). Returns the verdict.
  Verdict load(const Mission<T>& m) noexcept {
    const Verdict v = validate(m);
    if (!v.ok()) return v;
    T start(0);
    detail::JoinPoint<T> join;
    for (std::size_t i = 0; i < m.size(); ++i) {
      // Deterministic: the same planning validate() just passed.
      (void)detail::plan(m[i], i == 0U ? nullptr : &join, start, seg_[i]);
      join.endOf(seg_[i]);
      start = start + seg_[i].duration_s;
    }
    count_ = m.size();
    total_s_ = start;
    return v;
  }

  /// Back to empty.
  void clear() noexcept { count_ = 0; total_s_ = T(0); }

  bool loaded() const noexcept { return count_ > 0U; }
  std::size_t size() const noexcept { return count_; }
  /// Sum of the segments' durations (s); 0 when empty.
  T durationS() const noexcept { return total_s_; }
  /// Mission time of step k: k h (k < 0 gives 0).
  T timeOfStep(std::int32_t k) const noexcept { return M::mulIntCoef(k < 0 ? 0 : k, period_); }
  /// Index of the segment flown at mission time t (the last one from its start on); 0 when empty.
  std::size_t segmentAt(T t_s) const noexcept {
    std::size_t i = 0;
    while (i + 1U < count_ && !(t_s < seg_[i + 1U].start_s)) ++i;
    return i;
  }
  /// True from the end of the last segment on (and when empty).
  bool finishedAt(T t_s) const noexcept { return !(t_s < total_s_); }

  ReferenceSample<T> sample(T t_s) const override {
    if (t_s < T(0)) t_s = T(0);
    return at(segmentAt(t_s), t_s, -1);
  }

  ReferenceSample<T> sampleStep(std::int32_t k) const override {
    if (k < 0) k = 0;
    const T t = timeOfStep(k);
    return at(segmentAt(t), t, k);
  }

 private:
  /// k >= 0: the step, used by a helix that starts the mission (HelixTrajectory::sampleStep).
  ReferenceSample<T> at(std::size_t i, T t, std::int32_t k) const {
    if (count_ == 0U) {
      ReferenceSample<T> z;
      z.r = z.rd = z.rdd = Vec5<T>::Constant(T(0));
      return z;
    }
    const detail::Planned<T>& p = seg_[i];
    const T local = t - p.start_s;
    switch (p.kind) {
      case SegmentKind::Line: return detail::lineSample(p, local);
      case SegmentKind::Helix: {
        const HelixTrajectory<T> h(p.helix, period_);
        return i == 0U && k >= 0 ? h.sampleStep(k) : h.sample(local);
      }
      default: return detail::holdSample(p);
    }
  }

  Coef period_;
  detail::Planned<T> seg_[kMaxSegments]{};
  std::size_t count_ = 0;
  T total_s_{0};
};

}  // namespace auv::mission
