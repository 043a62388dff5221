// SPDX-License-Identifier: Apache-2.0
// Fixed-size Eigen over Fixed<16>: products, sums, transpose products and norms against the same
// expressions in double on the exact input values. A 3-term dot product rounds 3 products:
// within 1.5 LSB of exact; sums are exact (or saturate).
#include <cmath>

#include <Eigen/Core>

#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/core/mat_vec.hpp"
#include "fixed_test_support.hpp"

#include <CppUTest/TestHarness.h>

using Q = auv::Q16_16;
using Mat3 = Eigen::Matrix<Q, 3, 3>;
using Vec3 = Eigen::Matrix<Q, 3, 1>;
using Vec5 = Eigen::Matrix<Q, 5, 1>;

namespace {
constexpr double kLsb = 1.0 / 65536.0;

/// Raw values of magnitude below 2^(bits) LSB, so that products of two stay in range.
Q smallRandom(auv_test::RawGen& g, int bits) {
  const int32_t r = g.next();
  return Q::fromRaw(r % (int32_t{1} << bits));
}

Eigen::Matrix3d toDouble(const Mat3& m) {
  Eigen::Matrix3d d;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d(i, j) = m(i, j).toDouble();
  return d;
}
Eigen::Vector3d toDouble(const Vec3& v) {
  return Eigen::Vector3d(v(0).toDouble(), v(1).toDouble(), v(2).toDouble());
}
}  // namespace

TEST_GROUP(FixedEigen){};

TEST(FixedEigen, TraitsDescribeTheFormat) {
  using Tr = Eigen::NumTraits<Q>;
  CHECK(Tr::epsilon() == Q::epsilon());
  CHECK(Tr::highest() == Q::max());
  CHECK(Tr::lowest() == Q::min());
  CHECK(Tr::dummy_precision() == Q::fromRaw(16));
  LONGS_EQUAL(4, Tr::digits10());
  LONGS_EQUAL(0, Tr::IsComplex);
  LONGS_EQUAL(0, Tr::IsInteger);
  LONGS_EQUAL(1, Tr::IsSigned);
  LONGS_EQUAL(0, Tr::RequireInitialization);
}

TEST(FixedEigen, MatrixVectorAndTransposeProductsWithinOneAndAHalfLsb) {
  auv_test::RawGen g(21);
  auv_test::MaxErr emv;
  auv_test::MaxErr etp;
  for (int trial = 0; trial < 20000; ++trial) {
    Mat3 a;
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
      v(i) = smallRandom(g, 22);  // |v| < 64
      for (int j = 0; j < 3; ++j) a(i, j) = smallRandom(g, 22);
    }
    const Vec3 av = a * v;
    const Mat3 ata = a.transpose() * a;
    const Eigen::Vector3d avd = toDouble(a) * toDouble(v);
    const Eigen::Matrix3d atad = toDouble(a).transpose() * toDouble(a);
    for (int i = 0; i < 3; ++i) {
      emv.add(std::fabs(av(i).toDouble() - avd(i)) / kLsb, 0.0);
      for (int j = 0; j < 3; ++j) etp.add(std::fabs(ata(i, j).toDouble() - atad(i, j)) / kLsb, 0.0);
    }
  }
  emv.print("Eigen Matrix3 * Vector3 vs double");
  etp.print("Eigen A^T A (3x3) vs double");
  CHECK(emv.lsb <= 1.5);
  CHECK(etp.lsb <= 1.5);
}

TEST(FixedEigen, SumsAreExactAndSaturate) {
  auv_test::RawGen g(22);
  Vec5 a;
  Vec5 b;
  for (int i = 0; i < 5; ++i) {
    a(i) = smallRandom(g, 30);
    b(i) = smallRandom(g, 30);
  }
  const Vec5 s = a + b;
  const Vec5 d = a - b;
  for (int i = 0; i < 5; ++i) {
    CHECK(s(i) == a(i) + b(i));
    CHECK(d(i) == a(i) - b(i));
  }
  const Vec3 big = Vec3::Constant(Q::max()) + Vec3::Constant(Q(1));
  CHECK(big(0) == Q::max() && big(2) == Q::max());
  const Mat3 id = Mat3::Identity();
  CHECK(id(0, 0) == Q(1) && id(0, 1) == Q(0));
  const Vec3 z = Vec3::Zero();
  CHECK(z(1) == Q(0));
}

TEST(FixedEigen, NormUsesTheFixedSqrt) {
  const Vec3 v(Q(3), Q(4), Q(0));
  CHECK(v.squaredNorm() == Q(25));
  CHECK(v.norm() == Q(5));
  CHECK(v.dot(Vec3(Q(1), Q(1), Q(1))) == Q(7));
  CHECK(v.isApprox(Vec3(Q(3), Q(4), Q(0))));
  CHECK(v.cwiseAbs().maxCoeff() == Q(4));
}

namespace {
/// The exact row sum of m v rounded to nearest (ties away from zero) and clamped: the oracle
/// of matVecInto, in 128-bit integers.
/// An exact Q32 sum (in 128 bits) as the raw Q16.16 value: rounded to nearest, ties away from
/// zero, saturated.
int32_t roundedSum(__int128 acc) {
  const __int128 half = __int128{1} << 15;
  const __int128 r = acc >= 0 ? (acc + half) >> 16 : -((-acc + half) >> 16);
  if (r > INT32_MAX) return INT32_MAX;
  if (r < INT32_MIN) return INT32_MIN;
  return static_cast<int32_t>(r);
}

template <int R, int C>
int32_t exactRow(const Eigen::Matrix<Q, R, C>& m, const Eigen::Matrix<Q, C, 1>& v, int i) {
  __int128 acc = 0;
  for (int j = 0; j < C; ++j) acc += static_cast<__int128>(m(i, j).raw()) * v(j).raw();
  return roundedSum(acc);
}
}  // namespace

TEST(FixedEigen, MatVecRowsAreOneExactSumRoundedOnce) {
  // Entries below 4096 (kMatVecEntryLimit), vectors over the whole range: every row is the
  // correctly rounded (or saturated) exact sum.
  auv_test::RawGen g(23);
  using M65 = Eigen::Matrix<Q, 6, 5>;
  using V6 = Eigen::Matrix<Q, 6, 1>;
  long saturated = 0;
  long differs_from_eigen = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    M65 m;
    Vec5 v;
    for (int j = 0; j < 5; ++j) {
      v(j) = Q::fromRaw(g.next());
      for (int i = 0; i < 6; ++i) m(i, j) = Q::fromRaw(g.next() % (int32_t{1} << 28));
    }
    V6 out;
    auv::matVecInto(m, v, out);
    const V6 eig = m * v;
    for (int i = 0; i < 6; ++i) {
      LONGS_EQUAL(exactRow(m, v, i), out(i).raw());
      if (out(i).isSaturated()) ++saturated;
      if (!(out(i) == eig(i))) ++differs_from_eigen;
    }
  }
  // Both kinds of row occur: the oracle is exercised in range and at the ends.
  CHECK(saturated > 1000);
  CHECK(differs_from_eigen > 1000);
}

TEST(FixedEigen, MatVecSaturatesOnlyTheWholeRow) {
  // Partial sums far out of range that come back: the exact rows, not a saturated one.
  Eigen::Matrix<Q, 2, 4> m;
  m << Q(1), Q(1), Q(-1), Q(-1),  //
      Q(2), Q(2), Q(-2), Q(-1);
  Eigen::Matrix<Q, 4, 1> v;
  v << Q::max(), Q::max(), Q::max(), Q::max();
  Eigen::Matrix<Q, 2, 1> two;
  auv::matVecInto(m, v, two);
  CHECK(two(0) == Q(0));
  CHECK(two(1) == Q::max());
  v(3) = Q::min();  // 2 max + 2 max - 2 max - min: above the range, saturated once
  auv::matVecInto(m, v, two);
  CHECK(two(1) == Q::max());
  v << Q::min(), Q::min(), Q::max(), Q::max();
  auv::matVecInto(m, v, two);
  CHECK(two(0) == Q::min());
  Eigen::Matrix<Q, 1, 1> out;
  // Ties round away from zero in both directions.
  Eigen::Matrix<Q, 1, 1> h;
  h << Q::fromRaw(1);
  const Eigen::Matrix<Q, 1, 1> x(Q::fromRaw(32768));
  const Eigen::Matrix<Q, 1, 1> nx(Q::fromRaw(-32768));
  auv::matVecInto(h, x, out);
  LONGS_EQUAL(1, out(0).raw());
  auv::matVecInto(h, nx, out);
  LONGS_EQUAL(-1, out(0).raw());
}

TEST(FixedEigen, MatVecOfFloatIsEigensProduct) {
  Eigen::Matrix<float, 5, 6> m;
  Eigen::Matrix<float, 6, 1> v;
  for (int j = 0; j < 6; ++j) {
    v(j) = 0.37f * static_cast<float>(j) - 1.1f;
    for (int i = 0; i < 5; ++i) m(i, j) = 0.013f * static_cast<float>(i * 7 + j * 3) - 0.2f;
  }
  Eigen::Matrix<float, 5, 1> out;
  auv::matVecInto(m, v, out);
  const Eigen::Matrix<float, 5, 1> eig = m * v;
  for (int i = 0; i < 5; ++i) CHECK(out(i) == eig(i));
}

TEST(FixedEigen, DotUnitIsTheExactSumRoundedOnce) {
  // Unit factors (|c| <= 1, as sines and cosines) and any vector entries: the exact sum of two
  // or three products, correctly rounded or saturated, as matVecInto's rows.
  auv_test::RawGen g(24);
  for (int trial = 0; trial < 100000; ++trial) {
    Eigen::Matrix<Q, 1, 3> c;
    Vec3 x;
    for (int k = 0; k < 3; ++k) {
      c(k) = Q::fromRaw(g.next() % 65537);
      x(k) = Q::fromRaw(g.next());
    }
    LONGS_EQUAL(exactRow(c, x, 0), auv::dotUnit(c(0), x(0), c(1), x(1), c(2), x(2)).raw());
    Eigen::Matrix<Q, 1, 2> c2 = c.head<2>();
    Eigen::Matrix<Q, 2, 1> x2 = x.head<2>();
    LONGS_EQUAL(exactRow(c2, x2, 0), auv::dotUnit(c(0), x(0), c(1), x(1)).raw());
  }
  // float: the expression as written, bit for bit.
  const float a = 0.3f, b = -1.7f, d = 0.9f, e = 2.3f, f = -0.4f, h = 11.0f;
  CHECK(auv::dotUnit(a, b, d, e, f, h) == a * b + d * e + f * h);
  CHECK(auv::dotUnit(a, b, d, e) == a * b + d * e);
}

TEST(FixedEigen, ProductSumsAreTheExactSumRoundedOnce) {
  // The law's sums (product_sum.hpp): coefficients below 4096
  // (kMatVecEntryLimit) where the precondition asks for it, everything else over the whole
  // range; each is the correctly rounded (or saturated) exact sum.
  auv_test::RawGen g(25);
  long saturated = 0;
  long differs_from_operators = 0;
  const auto term = [](Q v) { return static_cast<__int128>(v.raw()) * (__int128{1} << 16); };
  const auto prod = [](Q c, Q x) { return static_cast<__int128>(c.raw()) * x.raw(); };
  for (int trial = 0; trial < 100000; ++trial) {
    Q c[3], x[3];
    for (int k = 0; k < 3; ++k) {
      c[k] = Q::fromRaw(g.next() % (int32_t{1} << 28));
      x[k] = Q::fromRaw(g.next());
    }
    const Q a = Q::fromRaw(g.next());
    const Q b = Q::fromRaw(g.next());
    const Q any_c = Q::fromRaw(g.next());  // addProduct needs no bound
    const Q sum1 = auv::addProduct(a, any_c, x[0]);
    LONGS_EQUAL(roundedSum(term(a) + prod(any_c, x[0])), sum1.raw());
    const Q sum3 = auv::productsPlus(c[0], x[0], c[1], x[1], c[2], x[2], a, b);
    LONGS_EQUAL(roundedSum(prod(c[0], x[0]) + prod(c[1], x[1]) + prod(c[2], x[2]) + term(a) - term(b)),
                sum3.raw());
    if (sum3.isSaturated()) ++saturated;
    if (!(sum1 == a + any_c * x[0])) ++differs_from_operators;
  }
  // Both kinds of sum occur, and the operators' rounding differs: the oracle is exercised.
  CHECK(saturated > 1000);
  CHECK(differs_from_operators > 1000);
  // Two half-LSB products: one LSB exactly, where the operators round each up to a whole LSB.
  const Q half = Q::fromRaw(1 << 15);
  const Q lsb = Q::fromRaw(1);
  LONGS_EQUAL(1, auv::productsPlus(half, lsb, half, lsb, Q(), Q(), Q(), Q()).raw());
  LONGS_EQUAL(2, (half * lsb + half * lsb).raw());
  LONGS_EQUAL(-1, auv::productsPlus(half, -lsb, half, -lsb, Q(), Q(), Q(), Q()).raw());
  // float: the expressions as written, bit for bit.
  const float p = 0.3f, q = -1.7f, r = 0.9f, s = 2.3f, t = -0.4f, u = 11.0f, v = 0.01f, w = -5.0f;
  CHECK(auv::addProduct(p, q, r) == p + q * r);
  CHECK(auv::productsPlus(p, q, r, s, t, u, v, w) == p * q + r * s + t * u + v - w);
}
