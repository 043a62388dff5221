// SPDX-License-Identifier: Apache-2.0
// The bus <-> scalar conversions of the control application (firmware/app/.../scalar_io.hpp):
// roundClamp() rounds half away from zero in both signs and clamps at both ends (a non-finite
// value gives 0), and the float one (rounding first, an integer clamp) equals the definition
// (clamping first, in float) over every kind of float and the callers' bounds; the fixed-point
// fromTenThousandths() equals the correctly rounded quotient raw 2^16 / 10^4 (computed here in
// 64 bits) in both signs, over every residue modulo 625, the denominator of its 32-bit path, and
// saturates as the definition does in every format; the fixed-point roundClamp() clamps at both
// ends; timesInt() is the exact product, saturated.
#include <cmath>
#include <cstdint>
#include <limits>

#include "auv/app/scalar_io.hpp"
#include "auv/core/fixed_math.hpp"

#include <CppUTest/TestHarness.h>

using auv::Q16_16;
using IoD = auv::app::ScalarIo<double>;
using IoF = auv::app::ScalarIo<float>;
using IoQ = auv::app::ScalarIo<Q16_16>;
using auv::portable::detail::fromBits;

namespace {

/// round(raw * 2^F / 10^4), ties away from zero, in 64 bits: the definition, unsaturated.
template <int F = 16>
std::int64_t wantRaw(std::int32_t raw) {
  const std::int64_t num = std::int64_t{raw} * (std::int64_t{1} << F);
  return num >= 0 ? (num + 5000) / 10000 : -((-num + 5000) / 10000);
}

/// The float roundClamp's definition: a non-finite x gives 0, x clamped in float, then rounded
/// half away from zero.
std::int32_t wantRoundClamp(float x, std::int32_t lo, std::int32_t hi) {
  if (!std::isfinite(x)) return 0;
  if (x <= static_cast<float>(lo)) return lo;
  if (x >= static_cast<float>(hi)) return hi;
  return static_cast<std::int32_t>(x + (x < 0.0F ? -0.5F : 0.5F));
}

}  // namespace

TEST_GROUP(ScalarIo){};

TEST(ScalarIo, DoubleRoundsHalfAwayFromZeroAndClamps) {
  CHECK_EQUAL(3, IoD::roundClamp(2.5, -10, 10));
  CHECK_EQUAL(2, IoD::roundClamp(2.4, -10, 10));
  CHECK_EQUAL(-3, IoD::roundClamp(-2.5, -10, 10));
  CHECK_EQUAL(-2, IoD::roundClamp(-2.4, -10, 10));
  CHECK_EQUAL(-1, IoD::roundClamp(-0.6, -10, 10));
  CHECK_EQUAL(0, IoD::roundClamp(-0.4, -10, 10));
  CHECK_EQUAL(-10, IoD::roundClamp(-10.0, -10, 10));
  CHECK_EQUAL(-10, IoD::roundClamp(-1e9, -10, 10));
  CHECK_EQUAL(10, IoD::roundClamp(10.4, -10, 10));
  CHECK_EQUAL(10, IoD::roundClamp(1e9, -10, 10));
  CHECK_EQUAL(0, IoD::roundClamp(std::numeric_limits<double>::quiet_NaN(), -10, 10));
  CHECK_EQUAL(0, IoD::roundClamp(std::numeric_limits<double>::infinity(), -10, 10));
  CHECK_EQUAL(0, IoD::roundClamp(-std::numeric_limits<double>::infinity(), -10, 10));
  CHECK_EQUAL(0, IoF::roundClamp(std::numeric_limits<float>::infinity(), -10, 10));
  CHECK_EQUAL(-10, IoF::roundClamp(-10.0f, -10, 10));
  CHECK_EQUAL(10, IoF::roundClamp(10.0f, -10, 10));
  CHECK_EQUAL(-3, IoF::roundClamp(-2.5f, -10, 10));
}

TEST(ScalarIo, DoubleLsbIsATenThousandth) {
  DOUBLES_EQUAL(1.2345, IoD::fromTenThousandths(12345), 1e-12);
  DOUBLES_EQUAL(-0.0001, IoD::fromTenThousandths(-1), 1e-16);
}

TEST(ScalarIo, FixedEqualsTheRoundedQuotientInBothSignsOverEveryResidue) {
  for (std::int32_t base : {0, 625 * 1000, 625 * 524287}) {
    for (std::int32_t b = 0; b < 625; ++b) {
      for (std::int32_t sign : {1, -1}) {
        const std::int32_t raw = sign * (base + b);
        if (IoQ::fromTenThousandths(raw).raw() != wantRaw(raw)) {
          FAIL_TEST(StringFromFormat("raw %d: %d, want %lld", static_cast<int>(raw),
                                     static_cast<int>(IoQ::fromTenThousandths(raw).raw()),
                                     static_cast<long long>(wantRaw(raw)))
                        .asCharString());
        }
      }
    }
  }
}

namespace {
/// The definition saturated to 32 bits.
template <int F>
std::int32_t wantSaturated(std::int32_t raw) {
  return auv::Fixed<F>::saturate(wantRaw<F>(raw));
}

template <int F>
void checkSaturationOfFormat() {
  using Io = auv::app::ScalarIo<auv::Fixed<F>>;
  // |raw| / 625 = 2^(35-F) is where the quotient leaves 32 bits: every residue around it.
  const std::int64_t edge = 625 * (std::int64_t{1} << (35 - F));
  for (std::int64_t d = -1300; d <= 1300; ++d) {
    for (std::int64_t sign : {1, -1}) {
      const std::int64_t v = sign * (edge + d);
      if (v < INT32_MIN || v > INT32_MAX) continue;
      const auto raw = static_cast<std::int32_t>(v);
      CHECK_EQUAL(wantSaturated<F>(raw), Io::fromTenThousandths(raw).raw());
    }
  }
  for (std::int64_t v = INT32_MIN; v <= INT32_MAX; v += 65521) {
    const auto raw = static_cast<std::int32_t>(v);
    CHECK_EQUAL(wantSaturated<F>(raw), Io::fromTenThousandths(raw).raw());
  }
  for (const std::int32_t raw : {INT32_MIN, INT32_MIN + 1, INT32_MAX, INT32_MAX - 1}) {
    CHECK_EQUAL(wantSaturated<F>(raw), Io::fromTenThousandths(raw).raw());
  }
}
}  // namespace

// Past +-2^31 LSB the result saturates: the same as the saturated definition near that edge
// (both signs, every residue), across the whole int32 range and at its ends, in Q16.16 and in
// formats whose edge lies elsewhere (Q8.24 saturates from 1.28e6 raw, Q28.4 never).
TEST(ScalarIo, FixedSaturatesExactlyAsTheDefinitionInEveryFormat) {
  checkSaturationOfFormat<16>();
  checkSaturationOfFormat<24>();
  checkSaturationOfFormat<8>();
  checkSaturationOfFormat<4>();
}

// roundClamp() rounds on 32-bit words: the same value as the 64-bit rounding, on every 251st
// raw value and at both ends of the range, with a clamp wide enough to show the rounding.
TEST(ScalarIo, FixedRoundClampEqualsThe64BitRounding) {
  auto reference = [](std::int32_t raw, std::int32_t lo, std::int32_t hi) {
    const std::int64_t r = Q16_16::roundShift(std::int64_t{raw}, 16);
    return r < lo ? lo : (r > hi ? hi : static_cast<std::int32_t>(r));
  };
  for (std::int64_t raw = INT32_MIN; raw <= INT32_MAX; raw += 251) {
    const auto r = static_cast<std::int32_t>(raw);
    CHECK_EQUAL(reference(r, -40000, 40000), IoQ::roundClamp(Q16_16::fromRaw(r), -40000, 40000));
    CHECK_EQUAL(reference(r, -8192, 8191), IoQ::roundClamp(Q16_16::fromRaw(r), -8192, 8191));
  }
  for (const std::int32_t r : {INT32_MIN, INT32_MIN + 1, INT32_MAX, INT32_MAX - 1, -32768, 32768, -32769, 32767}) {
    CHECK_EQUAL(reference(r, -40000, 40000), IoQ::roundClamp(Q16_16::fromRaw(r), -40000, 40000));
  }
}

// timesInt() is fromInt(v) * x bit for bit wherever fromInt(v) is exact, and saturates by the
// product's sign where v x leaves the range.
TEST(ScalarIo, FixedTimesIntIsTheExactProductSaturated) {
  std::uint32_t seed = 12345U;
  auto next = [&seed]() {
    seed = seed * 1664525U + 1013904223U;
    return seed;
  };
  for (int n = 0; n < 200000; ++n) {
    const auto v = static_cast<std::int32_t>(next() % 65535U) - 32767;  // |v| < 2^15
    const Q16_16 x = Q16_16::fromRaw(static_cast<std::int32_t>(next()) >> (next() % 24U));
    CHECK_EQUAL((IoQ::fromInt(v) * x).raw(), IoQ::timesInt(v, x).raw());
  }
  CHECK_EQUAL(INT32_MAX, IoQ::timesInt(40000, Q16_16(1)).raw());
  CHECK_EQUAL(INT32_MIN, IoQ::timesInt(-40000, Q16_16(1)).raw());
  CHECK_EQUAL(INT32_MIN, IoQ::timesInt(40000, Q16_16(-1)).raw());
  CHECK_EQUAL(INT32_MAX, IoQ::timesInt(-2, Q16_16::min()).raw());
  CHECK_EQUAL(INT32_MIN, IoQ::timesInt(1, Q16_16::min()).raw());
  CHECK_EQUAL(-8192 * 8, IoQ::timesInt(-8192, Q16_16::fromRaw(8)).raw());
  CHECK_EQUAL(0, IoQ::timesInt(0, Q16_16::max()).raw());
  DOUBLES_EQUAL(-2.5, IoF::timesInt(-5, 0.5f), 0.0);
}

TEST(ScalarIo, FixedRoundClampClampsAtBothEnds) {
  CHECK_EQUAL(8191, IoQ::roundClamp(Q16_16(9000), -8192, 8191));
  CHECK_EQUAL(-8192, IoQ::roundClamp(Q16_16(-9000), -8192, 8191));
  CHECK_EQUAL(-4, IoQ::roundClamp(Q16_16::fromRaw(-3 * 65536 - 32768), -8192, 8191));  // -3.5
  CHECK_EQUAL(-3, IoQ::roundClamp(Q16_16::fromRaw(-3 * 65536 - 32767), -8192, 8191));
  CHECK_EQUAL(42, IoQ::roundClamp(Q16_16(42), -8192, 8191));
}

TEST(ScalarIo, FloatRoundClampEqualsTheDefinitionEverywhere) {
  // The bounds of every caller (thruster commands, telemetry), the int32 range's own ends (not
  // floats: 2^31 - 1 rounds up to 2^31), a positive range and a single value.
  const std::int32_t bounds[][2] = {{-8192, 8191}, {-32767, 32767}, {-2147483647, 2147483647},
                                    {INT32_MIN, INT32_MAX}, {5, 100}, {-7, -7}};
  long checked = 0;
  auto check = [&](float x) {
    for (const auto& b : bounds) {
      const std::int32_t got = IoF::roundClamp(x, b[0], b[1]);
      const std::int32_t want = wantRoundClamp(x, b[0], b[1]);
      if (got != want) {
        FAIL_TEST(StringFromFormat("x %.9g in [%ld, %ld]: %ld, want %ld", static_cast<double>(x),
                                   static_cast<long>(b[0]), static_cast<long>(b[1]),
                                   static_cast<long>(got), static_cast<long>(want)).asCharString());
      }
      ++checked;
    }
  };
  // Every sign, exponent and mantissa: one bit pattern in 65521 (infinities, subnormals). A NaN,
  // quiet or signalling, gives 0 from its bits alone (the definition's isfinite() would raise
  // the invalid flag on a signalling one, which the test's IEEE plugin fails).
  for (std::uint64_t u = 0; u <= 0xFFFFFFFFULL; u += 65521U) {
    const auto bits = static_cast<std::uint32_t>(u);
    if ((bits & 0x7FFFFFFFU) > 0x7F800000U) {
      for (const auto& b : bounds) LONGS_EQUAL(0, IoF::roundClamp(fromBits(bits), b[0], b[1]));
      continue;
    }
    check(fromBits(bits));
  }
  // The ties n + 1/2 and the floats either side of them, and of the integers, in both signs.
  for (int n = -9000; n <= 9000; ++n) {
    for (float x : {static_cast<float>(n), static_cast<float>(n) + 0.5F}) {
      check(x);
      if (x == 0.0F) continue;  // its neighbours are subnormals, checked below
      check(std::nextafter(x, 1e30F));
      check(std::nextafter(x, -1e30F));
    }
  }
  // Near the int32 range's ends and beyond, where the truncation saturates.
  for (float x : {2147483520.0F, 2147483648.0F, 4294967296.0F, 3e38F, -2147483520.0F, -2147483648.0F,
                  -2147483904.0F, -3e38F, 16777216.0F, 16777217.0F, -16777216.0F,
                  0.49999997F, -0.49999997F}) {
    check(x);
    check(std::nextafter(x, 1e30F));
    check(std::nextafter(x, -1e30F));
  }
  // Zeros and subnormals by their bits (nextafter() into them raises the underflow flag).
  for (std::uint32_t u : {0x00000000U, 0x80000000U, 0x00000001U, 0x00000002U, 0x007FFFFFU, 0x80000001U,
                          0x807FFFFFU})
    check(fromBits(u));
  // The quiet NaN apart too: under the sanitizers GCC's isfinite() in the definition raises
  // the invalid flag even for it.
  for (const auto& b : bounds)
    LONGS_EQUAL(0, IoF::roundClamp(std::numeric_limits<float>::quiet_NaN(), b[0], b[1]));
  check(-std::numeric_limits<float>::infinity());
  CHECK(checked > 600000L);
}
