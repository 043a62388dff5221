// SPDX-License-Identifier: Apache-2.0
// out = m v for the fixed-size matrices of the step (the thrust allocation's T^+ tau and T f),
// and the short sums of trigonometric factors of the decoupling (dotUnit).
//
// For float and double this is Eigen's product, bit for bit. For Fixed<F> every row is one
// exact sum of products in int64 (SMLAL on 32-bit Arm), rounded once (to nearest, ties away
// from zero) and saturated once: within 0.5 LSB of the exact row. Eigen's product rounds every
// term and saturates every partial sum (up to C/2 LSB off, and a saturated partial sum stays
// saturated where a later term would have brought the row back into range).
//
// Precondition for Fixed<F>: at most 8 columns and every |m(i, j)| below 2^(28 - F) (4096 in
// Q16.16; kMatVecEntryLimit), so that no row's int64 sum can overflow whatever v holds
// (8 * 2^28 * 2^31 = 2^62). The thrust allocator refuses a layout whose matrices break it.
// out must not alias v.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "auv/core/fixed.hpp"

namespace auv {

/// The largest magnitude (exclusive) of a matrix entry that matVecInto() takes, in the units
/// of the entries: 2^(28 - 16), the Q16.16 bound, used for every scalar so that one
/// configuration is valid for all of them.
inline constexpr double kMatVecEntryLimit = 4096.0;

template <class T, int R, int C>
void matVecInto(const Eigen::Matrix<T, R, C>& m, const Eigen::Matrix<T, C, 1>& v,
                Eigen::Matrix<T, R, 1>& out) {
  out.noalias() = m * v;
}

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

/// An exact sum of Q.F products (Q.2F in int64) as Q.F: rounded once, saturated once.
template <int F>
Fixed<F> fromProductSum(int64_t acc) noexcept {
  return Fixed<F>::fromRaw(Fixed<F>::saturate(Fixed<F>::roundShift(acc, F)));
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
  return fixed_detail::fromProductSum<F>(
      fixed_detail::mulAdd(fixed_detail::mulWide(c0.raw(), x0.raw()), c1.raw(), x1.raw()));
}
template <int F>
Fixed<F> dotUnit(Fixed<F> c0, Fixed<F> x0, Fixed<F> c1, Fixed<F> x1, Fixed<F> c2, Fixed<F> x2) {
  int64_t acc = fixed_detail::mulWide(c0.raw(), x0.raw());
  acc = fixed_detail::mulAdd(acc, c1.raw(), x1.raw());
  acc = fixed_detail::mulAdd(acc, c2.raw(), x2.raw());
  return fixed_detail::fromProductSum<F>(acc);
}

template <int F, int R, int C>
void matVecInto(const Eigen::Matrix<Fixed<F>, R, C>& m, const Eigen::Matrix<Fixed<F>, C, 1>& v,
                Eigen::Matrix<Fixed<F>, R, 1>& out) {
  static_assert(C >= 1 && C <= 8, "matVecInto: at most 8 terms a row keep the int64 sum exact");
  for (int i = 0; i < R; ++i) {
    int64_t acc = 0;
    for (int j = 0; j < C; ++j) acc = fixed_detail::mulAdd(acc, m(i, j).raw(), v(j).raw());
    out(i) = fixed_detail::fromProductSum<F>(acc);
  }
}

}  // namespace auv
