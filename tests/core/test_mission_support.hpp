// SPDX-License-Identifier: Apache-2.0
// Helpers of the mission suites: scalar conversions, neighbours of a value in each scalar (for
// the tests at a rule's edge), and the missions the suites fly.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/core/mission.hpp"

namespace auv::test::mis {

using mission::Pose;

template <class T>
T v(double x) {
  return Math<T>::fromDouble(x);
}
template <class T>
typename Math<T>::Coef c(double x) {
  return Math<T>::coefFromDouble(x);
}
template <class T>
double d(T x) {
  return Math<T>::toDouble(x);
}

template <class T>
struct Step;  // n representable values above (n > 0) or below (n < 0) x
/// IEEE types: nextafter, n times; from 0 to the smallest normal, not a subnormal (which raises
/// FE_UNDERFLOW in the suites).
template <class F>
struct IeeeStep {
  static F by(F x, int n) {
    if (x == 0 && n != 0) {
      x = n > 0 ? std::numeric_limits<F>::min() : -std::numeric_limits<F>::min();
      n += n > 0 ? -1 : 1;
    }
    for (; n > 0; --n) x = std::nextafter(x, std::numeric_limits<F>::infinity());
    for (; n < 0; ++n) x = std::nextafter(x, -std::numeric_limits<F>::infinity());
    return x;
  }
};
template <>
struct Step<double> : IeeeStep<double> {
  static constexpr const char* kName = "double";
};
template <>
struct Step<float> : IeeeStep<float> {
  static constexpr const char* kName = "float";
};
template <>
struct Step<Q16_16> {
  static Q16_16 by(Q16_16 x, int n) { return Q16_16::fromRaw(x.raw() + n); }
  static constexpr const char* kName = "Q16.16";
};

/// x moved by n representable values of T.
template <class T>
T nudge(double x, int n) {
  return Step<T>::by(v<T>(x), n);
}

/// Absolute rounding allowance of a quantity of magnitude mag in T (a few units of its last
/// place: 8 ulp in IEEE, 8 LSB in Q16.16).
template <class T>
double lsb(double mag);
template <>
inline double lsb<double>(double mag) {
  return 8.0 * std::numeric_limits<double>::epsilon() * (std::fabs(mag) + 1.0);
}
template <>
inline double lsb<float>(double mag) {
  return 8.0 * std::numeric_limits<float>::epsilon() * (std::fabs(mag) + 1.0);
}
template <>
inline double lsb<Q16_16>(double) {
  return 8.0 / 65536.0;
}

template <class T>
Pose<T> pose(double x, double y, double z, double th, double psi) {
  return Pose<T>{v<T>(x), v<T>(y), v<T>(z), v<T>(th), v<T>(psi)};
}

/// The paper's helix (docs/design.md section 6).
template <class T>
HelixParams<T> paperHelix() {
  return HelixParams<T>{v<T>(5), v<T>(5), v<T>(10), c<T>(0.03), v<T>(0), c<T>(0.05), v<T>(0.03), v<T>(0),
                        c<T>(0.03)};
}

/// Its start: (cx, cy + R, z0, theta, psi0) with rate (R w, 0, c, 0, r).
struct HelixStart {
  double x, y, z, th, psi, vx, vz, vpsi;
};
inline constexpr HelixStart kPaperStart{5, 15, 5.0, 0.03, 0.3, 0.3, 0.05, 0.03};

/// A helix like the paper's, started at depth 5 m and heading 0.3 rad (a line can reach it
/// from above along its start velocity).
template <class T>
HelixParams<T> entryHelix() {
  HelixParams<T> p = paperHelix<T>();
  p.z0_m = v<T>(kPaperStart.z);
  p.yaw0_rad = v<T>(kPaperStart.psi);
  return p;
}

/// The direction of the helix's start velocity, (R w, 0, c, 0, r) / |(R w, 0, c)|, and the speed.
inline double entrySpeed() { return std::sqrt(kPaperStart.vx * kPaperStart.vx + kPaperStart.vz * kPaperStart.vz); }

/// Hold 5 s at a point 10 m before the helix start along its start velocity, a line to the
/// helix start that leaves at rest and arrives at the helix's speed and direction, the helix
/// for 60 s.
template <class T>
mission::Mission<T> threeSegments() {
  const HelixStart& s = kPaperStart;
  const double back_m = 10.0;  // path length of the line
  const double sp = entrySpeed();
  const double k = back_m / sp;  // seconds of the helix's start velocity
  mission::Mission<T> m;
  m.push(mission::holdSegment(pose<T>(s.x - k * s.vx, s.y, s.z - k * s.vz, s.th, s.psi - k * s.vpsi), v<T>(5)));
  m.push(mission::lineSegment(pose<T>(s.x, s.y, s.z, s.th, s.psi), v<T>(1.0), v<T>(0.2), v<T>(0), v<T>(sp)));
  m.push(mission::helixSegment(entryHelix<T>(), v<T>(60)));
  return m;
}

}  // namespace auv::test::mis
