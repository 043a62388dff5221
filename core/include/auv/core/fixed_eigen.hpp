// SPDX-License-Identifier: Apache-2.0
// Eigen::NumTraits for auv::Fixed<F>, so that fixed-size Eigen matrices and vectors of Fixed work
// (products, sums, transposes; EIGEN_NO_MALLOC holds because only fixed sizes are used).
//
// Semantics of the traits for a fixed-point type:
//   epsilon()         one LSB, 2^-F (an absolute resolution, not a relative one as for floats)
//   dummy_precision() 16 LSB: the default tolerance of isApprox()/isMuchSmallerThan()
//   highest()/lowest() max()/min() of the format
//   digits10()        decimal digits after the point that survive a round trip: floor(F log10 2)
//   digits()          31 (bits of magnitude in the int32 representation)
// Costs (Eigen's unrolling heuristics): an add is a saturating int64 add, a multiply an int64
// product with rounding and saturation.
//
// Matrix element-wise operations follow Fixed<F>'s contract: every sum and product saturates
// and every product is rounded to nearest; a 3-term dot product is within 1.5 LSB of exact.
// Include this header (or Eigen/Core) before CppUTest's headers in tests.
#pragma once

#include <Eigen/Core>

#include "auv/core/fixed.hpp"

namespace Eigen {

template <int F>
struct NumTraits<auv::Fixed<F>> : GenericNumTraits<auv::Fixed<F>> {
  using Real = auv::Fixed<F>;
  using NonInteger = auv::Fixed<F>;
  using Literal = auv::Fixed<F>;
  using Nested = auv::Fixed<F>;

  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 0,
    ReadCost = 1,
    AddCost = 2,
    MulCost = 4
  };

  static inline Real epsilon() { return Real::epsilon(); }
  static inline Real dummy_precision() { return Real::fromRaw(16); }
  static inline Real highest() { return Real::max(); }
  static inline Real lowest() { return Real::min(); }
  static inline int digits10() { return (F * 30103) / 100000; }
  static inline int digits() { return 31; }
};

}  // namespace Eigen
