// SPDX-License-Identifier: Apache-2.0
// Compiles the fixed-point headers under the firmware warning set on every build: explicit
// instantiations of the scalar, its Math<> and fixed-size Eigen expressions of it.
#include "auv/core/fixed.hpp"
#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"

namespace auv {

template class Fixed<16>;
template class Fixed<28>;
template struct Math<Fixed<16>>;
template struct Math<Fixed<20>>;

namespace {
using Q = Q16_16;
constexpr Q kH = Q::fromDouble(0.05);
static_assert(kH.raw() == 3277, "fromDouble rounds to nearest at compile time");
static_assert((Q(3) * Q(-2)).raw() == -6 * Q::kRawOne, "constexpr product");
static_assert(Q(40000) == Q::max() && Q(-40000) == Q::min(), "integer conversion saturates");
static_assert(Math<Q>::sqrt(Q(4)) == Q(2), "constexpr integer sqrt");
static_assert(Math<Q>::signedPow(Q(0), Q::fromDouble(15.0 / 13.0)) == Q(0), "0^a is exactly 0");
}  // namespace

/// Fixed-size Eigen expressions over Q16.16 (not called by the firmware; a compile check).
Eigen::Matrix<Q16_16, 3, 1> fixedEigenCompileCheck(const Eigen::Matrix<Q16_16, 3, 3>& a,
                                                   const Eigen::Matrix<Q16_16, 3, 1>& v) {
  const Eigen::Matrix<Q16_16, 3, 3> ata = a.transpose() * a;
  const Eigen::Matrix<Q16_16, 5, 1> w = Eigen::Matrix<Q16_16, 5, 1>::Constant(Q16_16(1));
  return ata * v + a * v - v + Eigen::Matrix<Q16_16, 3, 1>::Constant(w.sum());
}

}  // namespace auv
