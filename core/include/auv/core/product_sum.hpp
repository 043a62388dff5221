// SPDX-License-Identifier: Apache-2.0
// Short sums of products of the step: the decoupling's rotated components (dotUnit), the NTSM
// law's sliding variable (addProduct) and its output (productsPlus).
//
// For float and double each is its expression, evaluated left to right, bit for bit. For
// Fixed<F> each is one exact sum in int64 (SMULL and SMLAL on 32-bit Arm), rounded once (to
// nearest, ties away from zero) and saturated once, by Fixed::fromProduct (a single product's
// rounding): within 0.5 LSB of the exact value, where the operator form rounds every product
// and saturates every partial sum. On the M3 that is about 10 instructions a term fewer
// (docs/timing.md).
//
// The matrix rows of mat_vec.hpp are the same kind of sum.
#pragma once

#include <cstdint>

#include "auv/core/fixed.hpp"

namespace auv {

/// The largest magnitude (exclusive) of a coefficient of an exact Fixed<F> sum whose other
/// factor may be anything (a matrix entry of matVecInto(), a gain of the NTSM law), in the units
/// of the coefficient: 2^(28 - 16), the Q16.16 bound, used for every scalar so that one
/// configuration is valid for all of them. Eight such products of int32 factors sum below 2^62.
inline constexpr double kMatVecEntryLimit = 4096.0;

namespace fixed_detail {

#if defined(__arm__) && defined(__GNUC__)
/// acc + int64_t{a} * b as one SMLAL (GCC emits SMULL, ADDS, ADC for it).
inline int64_t mulAddArm(int64_t acc, int32_t a, int32_t b) noexcept {
  auto lo = static_cast<uint32_t>(acc);
  auto hi = static_cast<int32_t>(static_cast<uint64_t>(acc) >> 32);
  __asm__("smlal %0, %1, %2, %3" : "+r"(lo), "+r"(hi) : "r"(a), "r"(b));
  return static_cast<int64_t>((static_cast<uint64_t>(static_cast<uint32_t>(hi)) << 32) | lo);
}
#endif

/// acc + int64_t{a} * b (no overflow check: the caller bounds the sum).
inline int64_t mulAdd(int64_t acc, int32_t a, int32_t b) noexcept {
#if defined(__arm__) && defined(__GNUC__)
  return mulAddArm(acc, a, b);
#else
  return acc + int64_t{a} * b;
#endif
}

/// A Q.F value as a Q.2F term of such a sum (exact).
template <int F>
constexpr int64_t asProductTerm(Fixed<F> v) noexcept {
  return int64_t{v.raw()} * (int64_t{1} << F);
}

}  // namespace fixed_detail

/// c0 x0 + c1 x1 and c0 x0 + c1 x1 + c2 x2 for factors c_k of magnitude at most 1 (products
/// of sines and cosines): for float and double that expression, evaluated left to right; for
/// Fixed<F> the exact sum, rounded and saturated once (no overflow: |c_k x_k| <= 2^(31 + F)).
template <class T>
T dotUnit(T c0, T x0, T c1, T x1) {
  return c0 * x0 + c1 * x1;
}
template <class T>
T dotUnit(T c0, T x0, T c1, T x1, T c2, T x2) {
  return c0 * x0 + c1 * x1 + c2 * x2;
}

template <int F>
Fixed<F> dotUnit(Fixed<F> c0, Fixed<F> x0, Fixed<F> c1, Fixed<F> x1) {
  return Fixed<F>::fromProduct(
      fixed_detail::mulAdd(fixed_detail::mulWide(c0.raw(), x0.raw()), c1.raw(), x1.raw()));
}
template <int F>
Fixed<F> dotUnit(Fixed<F> c0, Fixed<F> x0, Fixed<F> c1, Fixed<F> x1, Fixed<F> c2, Fixed<F> x2) {
  int64_t acc = fixed_detail::mulWide(c0.raw(), x0.raw());
  acc = fixed_detail::mulAdd(acc, c1.raw(), x1.raw());
  acc = fixed_detail::mulAdd(acc, c2.raw(), x2.raw());
  return Fixed<F>::fromProduct(acc);
}

/// a + c x, for any operands: for float and double that expression; for Fixed<F> the exact
/// sum, rounded and saturated once (no overflow: |c x| <= 2^62 and |a| 2^F <= 2^(31 + F)).
template <class T>
T addProduct(T a, T c, T x) {
  return a + c * x;
}
template <int F>
Fixed<F> addProduct(Fixed<F> a, Fixed<F> c, Fixed<F> x) {
  return Fixed<F>::fromProduct(fixed_detail::mulAdd(fixed_detail::asProductTerm(a), c.raw(), x.raw()));
}

/// c0 x0 + c1 x1 + c2 x2 + a - b: for float and double that expression, evaluated left to
/// right; for Fixed<F> the exact sum, rounded and saturated once.
/// Precondition for Fixed<F> (no overflow of the int64 sum): |c0|, |c1|, |c2| below 2^(28 - F)
/// (kMatVecEntryLimit in Q16.16); the x_k, a and b may be anything. Three products below 2^59
/// each and two terms below 2^(31 + F) each sum below 2^61 for F <= 28.
template <class T>
T productsPlus(T c0, T x0, T c1, T x1, T c2, T x2, T a, T b) {
  return c0 * x0 + c1 * x1 + c2 * x2 + a - b;
}
template <int F>
Fixed<F> productsPlus(Fixed<F> c0, Fixed<F> x0, Fixed<F> c1, Fixed<F> x1, Fixed<F> c2, Fixed<F> x2,
                      Fixed<F> a, Fixed<F> b) {
  int64_t sum = fixed_detail::asProductTerm(a) - fixed_detail::asProductTerm(b);
  sum = fixed_detail::mulAdd(sum, c0.raw(), x0.raw());
  sum = fixed_detail::mulAdd(sum, c1.raw(), x1.raw());
  sum = fixed_detail::mulAdd(sum, c2.raw(), x2.raw());
  return Fixed<F>::fromProduct(sum);
}

}  // namespace auv
