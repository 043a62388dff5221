// SPDX-License-Identifier: Apache-2.0
// The scalar abstraction of the core. Every algorithm is a template on a scalar type T and
// reaches the math it needs only through Math<T>, so that a new scalar (fixed point) is added by
// specialising Math<T> and scalar conversions, never by editing the algorithms.
//
// Contract of Math<T> (every specialisation):
//   T    fromDouble(double)   constexpr conversion of a constant; used for compile-time gains
//   double toDouble(T)        host-side inspection only (tests, logs); never in the control step
//   T    sin(T), cos(T)       radians, any finite argument
//   void sinCos(T x, T& s, T& c) s = sin(x), c = cos(x), bit for bit the same as the two calls;
//                        one range reduction where the implementation has one
//   T    tanh(T)
//   T    sqrt(T)              argument >= 0; negative gives 0
//   T    exp(T)               used at start-up only (observer gains)
//   T    signedPow(T x, T a)  sgn(x)|x|^a for a in (0, 2); exactly 0 at x = 0 (never log 0)
//   void signedPowPair(T x, T a, T b, T& xa, T& xb)
//                        xa = signedPow(x, a), xb = signedPow(x, b), bit for bit the same as the
//                        two calls; one logarithm of |x| shared where the implementation has one
//   void signedPowComplement(T x, T a, T& xa, T& xc)
//                        xa = signedPow(x, a) bit for bit, xc = sgn(x)|x|^(2-a), for a in (0, 2):
//                        the NTSM law's pair; xc within the implementation's stated bound (float:
//                        x|x|/|x|^a, portable_math.hpp; the others signedPow(x, 2 - a) exactly)
//   T    abs(T), min, max, clamp
//   bool isFinite(T)
//   Coef                 type of precise small constants (rates, periods): T itself for
//                        IEEE types, a finer Q format for fixed point
//   Coef coefFromDouble(double)  constexpr
//   Coef coefMul(Coef, Coef)     product of two coefficients (start-up)
//   Coef coefScale(Coef c, T x)  c * x as a coefficient, one rounding, saturating (start-up)
//   T    mulCoef(T x, Coef c)    x * c with one rounding
//   T    mulIntCoef(int32_t k, Coef c)  k * c, exact k (a step count times a per-step increment)
//   Coef coefReciprocal(T x)     1 / x as a coefficient (start-up); fixed point: |x| > 1/8,
//                                 otherwise a contract violation and a saturated result
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "auv/core/config.hpp"
#include "auv/core/portable_math.hpp"

namespace auv {

template <class T>
struct Math;

namespace detail {
template <class T>
struct IeeeMath {
  static constexpr T fromDouble(double v) { return static_cast<T>(v); }
  static constexpr double toDouble(T v) { return static_cast<double>(v); }
  static T sin(T x) { return std::sin(x); }
  static T cos(T x) { return std::cos(x); }
  static void sinCos(T x, T& s, T& c) {
    s = std::sin(x);
    c = std::cos(x);
  }
  static T tanh(T x) { return std::tanh(x); }
  static T exp(T x) { return std::exp(x); }
  static T sqrt(T x) { return x > T(0) ? std::sqrt(x) : T(0); }
  static T abs(T x) { return std::fabs(x); }
  static T signedPow(T x, T a) {
    if (x == T(0)) return T(0);
    const T m = std::pow(std::fabs(x), a);
    return x < T(0) ? -m : m;
  }
  static void signedPowPair(T x, T a, T b, T& xa, T& xb) {
    xa = signedPow(x, a);
    xb = signedPow(x, b);
  }
  static void signedPowComplement(T x, T a, T& xa, T& xc) {
    xa = signedPow(x, a);
    xc = signedPow(x, T(2) - a);
  }
  static bool isFinite(T x) { return std::isfinite(x); }
  static constexpr T min(T a, T b) { return b < a ? b : a; }
  static constexpr T max(T a, T b) { return a < b ? b : a; }
  static constexpr T clamp(T x, T lo, T hi) { return x < lo ? lo : (hi < x ? hi : x); }

  using Coef = T;
  static constexpr Coef coefFromDouble(double v) { return static_cast<T>(v); }
  static constexpr Coef coefMul(Coef a, Coef b) { return a * b; }
  static constexpr Coef coefScale(Coef c, T x) { return c * x; }
  static constexpr T mulCoef(T x, Coef c) { return x * c; }
  static constexpr T mulIntCoef(std::int32_t k, Coef c) { return static_cast<T>(k) * c; }
  static constexpr Coef coefReciprocal(T x) { return T(1) / x; }
};
}  // namespace detail

template <>
struct Math<double> : detail::IeeeMath<double> {};
// Math<float>: by default sin, cos, tanh, exp and signedPow are the libm-free portable_math.hpp
// functions (constant time, the same bits on the host and on every target; error bounds in that
// header). With AUV_FLOAT_MATH_LIBM defined (the same in every translation unit of a program)
// they are <cmath>'s, i.e. newlib's sinf, cosf, tanhf, expf and powf on the target.
#if defined(AUV_FLOAT_MATH_LIBM)
template <>
struct Math<float> : detail::IeeeMath<float> {};
#else
template <>
struct Math<float> : detail::IeeeMath<float> {
  static float sin(float x) { return portable::sin(x); }
  static float cos(float x) { return portable::cos(x); }
  static void sinCos(float x, float& s, float& c) { portable::sinCos(x, s, c); }
  static float tanh(float x) { return portable::tanh(x); }
  static float exp(float x) { return portable::exp(x); }
  static float signedPow(float x, float a) { return portable::signedPow(x, a); }
  static void signedPowPair(float x, float a, float b, float& xa, float& xb) {
    portable::signedPowPair(x, a, b, xa, xb);
  }
  static void signedPowComplement(float x, float a, float& xa, float& xc) {
    portable::signedPowComplement(x, a, xa, xc);
  }
};
#endif

/// Math<T>::isFinite of every v[i], i < n. For an IEEE type one test: v[i] * 0 is 0 for a
/// finite v[i] and NaN for an infinity or a NaN, and a NaN stays NaN through the sum (two
/// operations a value, not a compare and a branch; an infinite or NaN v[i] raises the invalid
/// flag, with the same result). Fixed point is always finite (the loop folds away).
template <class T>
bool allFinite(const T* v, std::size_t n) {
  if constexpr (std::is_floating_point_v<T>) {
    T acc = T(0);
    for (std::size_t i = 0; i < n; ++i) acc = acc + v[i] * T(0);
    return acc == T(0);
  } else {
    bool finite = true;
    for (std::size_t i = 0; i < n; ++i) finite = finite && Math<T>::isFinite(v[i]);
    return finite;
  }
}

/// Shorthand for a compile-time constant in scalar T: kT<T>(0.6).
template <class T>
constexpr T sc(double v) {
  return Math<T>::fromDouble(v);
}

}  // namespace auv
