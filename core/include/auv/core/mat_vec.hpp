// SPDX-License-Identifier: Apache-2.0
// out = m v for the fixed-size matrices of the step (the thrust allocation's T^+ tau and T f).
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
#include "auv/core/product_sum.hpp"

namespace auv {

template <class T, int R, int C>
void matVecInto(const Eigen::Matrix<T, R, C>& m, const Eigen::Matrix<T, C, 1>& v,
                Eigen::Matrix<T, R, 1>& out) {
  out.noalias() = m * v;
}

template <int F, int R, int C>
void matVecInto(const Eigen::Matrix<Fixed<F>, R, C>& m, const Eigen::Matrix<Fixed<F>, C, 1>& v,
                Eigen::Matrix<Fixed<F>, R, 1>& out) {
  static_assert(C >= 1 && C <= 8, "matVecInto: at most 8 terms a row keep the int64 sum exact");
  for (int i = 0; i < R; ++i) {
    int64_t acc = 0;
    for (int j = 0; j < C; ++j) acc = fixed_detail::mulAdd(acc, m(i, j).raw(), v(j).raw());
    out(i) = Fixed<F>::fromProduct(acc);
  }
}

}  // namespace auv
