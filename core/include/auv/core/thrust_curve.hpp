// SPDX-License-Identifier: Apache-2.0
// A thruster's steady-state curve from its normalised command u (the value on the bus, -1..+1)
// to its thrust, and the inverse the firmware uses to send the command that produces the force
// the allocator asks for.
//
//   thrust(u) / F_full = sign(u) * s(u) * g(x),  x = (|u| - dead_band) / (1 - dead_band) in [0, 1]
//                        and 0 for |u| <= dead_band;  s = 1 forward, reverse_ratio backward
//
// with g, the conversion (the names of UUV Simulator's conversion functions in brackets):
//   kLinear     g(x) = x                       (the paper's ideal thruster; the default)
//   kQuadratic  g(x) = x^2                     ("basic": thrust ~ |n| n of the rotor speed n)
//   kTable      g piecewise linear through table[i] at x = i / (points - 1) ("interpolated")
// A dead band with different forward and reverse gains is UUV Simulator's "Bessa" conversion.
// F_full is the thruster's forward limit (ThrusterSpec::max_force_n); reverse_ratio < 1 models a
// propeller that pushes less backwards.
//
// command(f) is the exact inverse of thrust() on its range: a thrust fraction f in
// [-reverse_ratio, 1] gives the u with thrust(u) = f (for f != 0, |u| > dead_band: the dead
// band is jumped, the usual dead-band compensation). A fraction beyond the direction's limit is
// clamped to u = +-1 and reported, so that the caller can flag the saturation.
//
// Pure, no allocation, every scalar (double, float, Q16.16); the default spec is the identity
// (command(f) = f, thrust(u) = u), which ControlTask checks with identity() to keep the paper's
// arithmetic bit for bit.
#pragma once

#include <cstddef>
#include <cstdint>

#include "auv/core/scalar.hpp"

namespace auv {

/// Most points of a kTable curve (x = 0, 1/8, ..., 1).
inline constexpr std::size_t kThrustTableMaxPoints = 9;

enum class ThrustConversion : std::uint8_t { kLinear = 0, kQuadratic = 1, kTable = 2 };

template <class T>
struct ThrustCurveSpec {
  ThrustConversion conversion = ThrustConversion::kLinear;
  T dead_band = T(0);      ///< |u| at or below which there is no thrust, in [0, 0.5]
  T reverse_ratio = T(1);  ///< full reverse thrust over full forward thrust, in (0, 1]
  /// kTable only: points in [2, kThrustTableMaxPoints]; table[i] = g(i / (points - 1)),
  /// table[0] = 0, table[points - 1] = 1, strictly increasing.
  std::uint8_t table_points = 0;
  T table[kThrustTableMaxPoints]{};
};

enum class ThrustCurveError : std::uint8_t {
  kOk = 0,
  kBadConversion,
  kBadDeadBand,
  kBadReverseRatio,
  kBadTable,
};

/// kOk if the spec is usable, else the first bad field. A NaN is refused like any other bad
/// value, without an ordered comparison on it (which would raise FE_INVALID).
template <class T>
ThrustCurveError validate(const ThrustCurveSpec<T>& s) {
  using M = Math<T>;
  if (s.conversion != ThrustConversion::kLinear && s.conversion != ThrustConversion::kQuadratic &&
      s.conversion != ThrustConversion::kTable)
    return ThrustCurveError::kBadConversion;
  if (!M::isFinite(s.dead_band) || s.dead_band < T(0) || sc<T>(0.5) < s.dead_band)
    return ThrustCurveError::kBadDeadBand;
  if (!M::isFinite(s.reverse_ratio) || !(T(0) < s.reverse_ratio) || T(1) < s.reverse_ratio)
    return ThrustCurveError::kBadReverseRatio;
  if (s.conversion == ThrustConversion::kTable) {
    const std::size_t n = s.table_points;
    if (n < 2 || n > kThrustTableMaxPoints) return ThrustCurveError::kBadTable;
    for (std::size_t i = 0; i < n; ++i)
      if (!M::isFinite(s.table[i])) return ThrustCurveError::kBadTable;
    if (!(s.table[0] == T(0)) || !(s.table[n - 1] == T(1))) return ThrustCurveError::kBadTable;
    for (std::size_t i = 1; i < n; ++i)
      if (!(s.table[i - 1] < s.table[i])) return ThrustCurveError::kBadTable;
  }
  return ThrustCurveError::kOk;
}

template <class T>
class ThrustCurve {
 public:
  using M = Math<T>;

  /// Takes the spec if validate() accepts it; otherwise keeps the identity and says why.
  ThrustCurveError configure(const ThrustCurveSpec<T>& s) {
    const ThrustCurveError e = validate(s);
    if (e == ThrustCurveError::kOk) s_ = s;
    else s_ = ThrustCurveSpec<T>{};
    identity_ = s_.conversion == ThrustConversion::kLinear && s_.dead_band == T(0) && s_.reverse_ratio == T(1);
    return e;
  }
  const ThrustCurveSpec<T>& spec() const { return s_; }

  /// True for the default: thrust(u) = u and command(f) = f exactly (decided by configure()).
  bool identity() const { return identity_; }

  /// Steady thrust of command u (clamped to [-1, 1]), as a fraction of the forward limit.
  T thrust(T u) const {
    const bool reverse = u < T(0);
    const T a = M::min(M::abs(u), T(1));
    if (!(a > s_.dead_band)) return T(0);
    const T x = (a - s_.dead_band) / (T(1) - s_.dead_band);
    T g = x;
    if (s_.conversion == ThrustConversion::kQuadratic) g = x * x;
    else if (s_.conversion == ThrustConversion::kTable) g = tableForward(x);
    return reverse ? -(g * s_.reverse_ratio) : g;
  }

  /// The command whose steady thrust is the fraction f of the forward limit; clamped is set
  /// when f is beyond the limit of its direction (the command is then +-1), else cleared.
  T command(T f, bool& clamped) const {
    clamped = false;
    if (f == T(0)) return T(0);
    const bool reverse = f < T(0);
    T a = M::abs(f);
    if (reverse) a = a / s_.reverse_ratio;
    if (a > T(1)) {
      clamped = true;
      a = T(1);
    }
    T x = a;
    if (s_.conversion == ThrustConversion::kQuadratic) x = M::sqrt(a);
    else if (s_.conversion == ThrustConversion::kTable) x = tableInverse(a);
    const T u = s_.dead_band + (T(1) - s_.dead_band) * x;
    return reverse ? -u : u;
  }

 private:
  // The segment of x in (0, 1] and its position in it.
  T tableForward(T x) const {
    const std::size_t last = std::size_t(s_.table_points) - 1U;
    const T pos = x * T(static_cast<int>(last));
    std::size_t i = 0;
    while (i + 1U < last && !(pos < T(static_cast<int>(i + 1U)))) ++i;
    const T w = pos - T(static_cast<int>(i));
    return s_.table[i] + (s_.table[i + 1U] - s_.table[i]) * w;
  }
  T tableInverse(T a) const {
    const std::size_t last = std::size_t(s_.table_points) - 1U;
    std::size_t i = 0;
    while (i + 1U < last && !(a < s_.table[i + 1U])) ++i;
    const T w = (a - s_.table[i]) / (s_.table[i + 1U] - s_.table[i]);
    return (T(static_cast<int>(i)) + w) / T(static_cast<int>(last));
  }

  ThrustCurveSpec<T> s_{};
  bool identity_ = true;
};

}  // namespace auv
