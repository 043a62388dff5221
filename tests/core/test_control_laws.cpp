// SPDX-License-Identifier: Apache-2.0
// NTSM and LADRC laws (core/include/auv/core/control_laws.hpp) against the formulas of
// docs/design.md sections 4 and 5 written out in the test with std::pow / std::tanh in double.
#include <cmath>

#include "auv/core/control_laws.hpp"
#include "auv/core/paper_params.hpp"
#include "contract_probe.hpp"
#include "scalar_tolerance.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::ChannelEstimate;
using auv::ChannelReference;
using auv::LadrcGains;
using auv::LadrcLaw;
using auv::NtsmGains;
using auv::NtsmLaw;
using auv::test::ScalarInfo;

struct Case {
  double z1, z2, z3, r, rd, rdd;
};

struct NtsmD {
  double beta, lambda, j, sigma;
};

double sgnPow(double x, double a) {
  if (x == 0) return 0;
  return std::copysign(std::pow(std::fabs(x), a), x);
}

// docs/design.md section 4.
double ntsmByHand(const Case& c, const NtsmD& g) {
  const double e = c.z1 - c.r, edot = c.z2 - c.rd;
  const double s = e + (1 / g.beta) * sgnPow(edot, g.lambda);
  return -((g.beta / g.lambda) * sgnPow(edot, 2 - g.lambda) + g.j * s + g.sigma * std::tanh(s) +
           c.z3 - c.rdd);
}

// Sum of the magnitudes of the terms of U: the scale of its rounding error.
double ntsmScale(const Case& c, const NtsmD& g) {
  const double e = c.z1 - c.r, edot = c.z2 - c.rd;
  const double s = std::fabs(e) + (1 / g.beta) * std::pow(std::fabs(edot), g.lambda);
  return (g.beta / g.lambda) * std::pow(std::fabs(edot), 2 - g.lambda) + g.j * s + g.sigma +
         std::fabs(c.z3) + std::fabs(c.rdd) + std::fabs(c.z1) + std::fabs(c.r);
}

template <class T>
NtsmGains<T> gainsT(const NtsmD& g) {
  return {static_cast<T>(g.beta), static_cast<T>(g.lambda), static_cast<T>(g.j),
          static_cast<T>(g.sigma)};
}

// The gains as T actually holds them, back in double, so the hand formula sees the same values.
template <class T>
NtsmD asHeld(const NtsmD& g) {
  const NtsmGains<T> t = gainsT<T>(g);
  return {static_cast<double>(t.beta), static_cast<double>(t.lambda), static_cast<double>(t.j),
          static_cast<double>(t.sigma)};
}

template <class T>
Case asHeld(const Case& c) {
  return {static_cast<double>(static_cast<T>(c.z1)), static_cast<double>(static_cast<T>(c.z2)),
          static_cast<double>(static_cast<T>(c.z3)), static_cast<double>(static_cast<T>(c.r)),
          static_cast<double>(static_cast<T>(c.rd)), static_cast<double>(static_cast<T>(c.rdd))};
}

template <class T>
double lawU(const NtsmLaw<T>& law, const Case& c) {
  const ChannelEstimate<T> z{static_cast<T>(c.z1), static_cast<T>(c.z2), static_cast<T>(c.z3)};
  const ChannelReference<T> r{static_cast<T>(c.r), static_cast<T>(c.rd), static_cast<T>(c.rdd)};
  return static_cast<double>(law.update(z, r));
}

// The paper's five channels (docs/design.md section 4).
const NtsmD kPaperGains[] = {{0.60, 15.0 / 13, 0.60, 1.00},
                             {0.75, 13.0 / 11, 0.65, 0.85},
                             {0.55, 15.0 / 13, 0.75, 0.80},
                             {0.25, 11.0 / 9, 0.50, 0.52},
                             {0.20, 17.0 / 15, 0.50, 0.55}};

// Both signs of e and edot, small and large, and edot = 0.
const Case kCases[] = {
    {1.3, 0.45, -0.2, 1.0, 0.15, 0.05},   // e = 0.3, edot = 0.3
    {1.3, -0.45, -0.2, 1.0, 0.15, 0.05},  // edot = -0.6
    {-4.0, 2.0, 0.7, 10.0, -0.3, -0.01},  // e = -14, edot = 2.3
    {0.01, 1e-4, 0.0, 0.0, 0.0, 0.0},     // tiny edot
    {0.01, -1e-4, 0.0, 0.0, 0.0, 0.0},
    {2.0, 0.3, 0.5, 1.0, 0.3, 0.2},       // edot = 0 exactly
    {-2.0, -0.3, 0.5, -1.0, -0.3, 0.2},
};

template <class T>
void checkNtsmMatchesHandFormula(double rel_tol) {
  for (const NtsmD& g0 : kPaperGains) {
    const NtsmD g = asHeld<T>(g0);
    const NtsmLaw<T> law(gainsT<T>(g0));
    for (const Case& c0 : kCases) {
      const Case c = asHeld<T>(c0);
      DOUBLES_EQUAL_TEXT(ntsmByHand(c, g), lawU(law, c0), rel_tol * ntsmScale(c, g),
                         ScalarInfo<T>::kName);
    }
  }
}

// Values chosen so every power is exact in binary: lambda = 3/2, edot = 1/4:
// |edot|^lambda = 1/8, |edot|^(2 - lambda) = 1/2; beta = 1/2, J = 1, sigma = 2, e = 1/4:
// S = 1/4 + 2 * 1/8 = 1/2;  U = -(1/3 * 1/2 + 1/2 + 2 tanh(1/2) + z3 - rdd).
template <class T>
void checkNtsmWorkedExample(double tol) {
  const NtsmLaw<T> law(NtsmGains<T>{T(0.5), T(1.5), T(1), T(2)});
  const double tanh_half = 0.46211715726000975850;  // tanh(0.5), 20 digits
  const Case c{1.25, 0.5, 0.1, 1.0, 0.25, 0.2};
  const double expected = -(1.0 / 6 + 0.5 + 2 * tanh_half + 0.1 - 0.2);
  DOUBLES_EQUAL_TEXT(expected, lawU(law, c), tol, ScalarInfo<T>::kName);
  const Case neg{-1.25, -0.5, -0.1, -1.0, -0.25, -0.2};
  DOUBLES_EQUAL_TEXT(-expected, lawU(law, neg), tol, ScalarInfo<T>::kName);
  DOUBLES_EQUAL_TEXT(0.5, static_cast<double>(law.slidingSurface(T(0.25), T(0.25))), tol,
                     ScalarInfo<T>::kName);
  DOUBLES_EQUAL_TEXT(-0.5, static_cast<double>(law.slidingSurface(T(-0.25), T(-0.25))), tol,
                     ScalarInfo<T>::kName);
}

// edot = 0: the fractional powers must give exactly 0 (no pow(0, a) through log, no NaN; the
// IEEE754 plugin fails the test on any invalid/div-by-zero flag), so S = e and
// U = -(J e + sigma tanh(e) + z3 - rdd).
template <class T>
void checkNtsmAtZeroRateErrorReducesToReachingLaw(double tol) {
  const NtsmD g = asHeld<T>(kPaperGains[1]);
  const NtsmLaw<T> law(gainsT<T>(kPaperGains[1]));
  CHECK_EQUAL(T(0.7), law.slidingSurface(T(0.7), T(0)));
  CHECK_EQUAL(T(0), law.slidingSurface(T(0), T(0)));
  const Case c = asHeld<T>(Case{2.0, 0.3, 0.5, 1.0, 0.3, 0.2});
  const double e = c.z1 - c.r;
  DOUBLES_EQUAL_TEXT(-(g.j * e + g.sigma * std::tanh(e) + c.z3 - c.rdd), lawU(law, c), tol,
                     ScalarInfo<T>::kName);
  // All zero: U exactly 0.
  CHECK_EQUAL(0.0, lawU(law, Case{0, 0, 0, 0, 0, 0}));
}

template <class T>
void checkNtsmIsOdd(double rel_tol) {
  for (const NtsmD& g0 : kPaperGains) {
    const NtsmLaw<T> law(gainsT<T>(g0));
    for (const Case& c : kCases) {
      const Case m{-c.z1, -c.z2, -c.z3, -c.r, -c.rd, -c.rdd};
      const double u = lawU(law, c);
      DOUBLES_EQUAL_TEXT(-u, lawU(law, m), rel_tol * ntsmScale(c, asHeld<T>(g0)),
                         ScalarInfo<T>::kName);
    }
  }
}

template <class T>
void checkLadrcMatchesHandFormula(double rel_tol) {
  for (double wc : {0.3, 1.0, 2.5}) {
    for (int flags = 0; flags < 4; ++flags) {
      const bool fr = (flags & 1) != 0, fa = (flags & 2) != 0;
      const LadrcLaw<T> law(LadrcGains<T>{static_cast<T>(wc), fr, fa});
      const double w = static_cast<double>(static_cast<T>(wc));
      DOUBLES_EQUAL_TEXT(w * w, static_cast<double>(law.kp()), rel_tol * w * w,
                         ScalarInfo<T>::kName);
      DOUBLES_EQUAL_TEXT(2 * w, static_cast<double>(law.kd()), rel_tol * w,
                         ScalarInfo<T>::kName);
      for (const Case& c0 : kCases) {
        const Case c = asHeld<T>(c0);
        const double expected = w * w * (c.r - c.z1) + 2 * w * ((fr ? c.rd : 0) - c.z2) - c.z3 +
                                (fa ? c.rdd : 0);
        const double scale = w * w * (std::fabs(c.r) + std::fabs(c.z1)) +
                             2 * w * (std::fabs(c.rd) + std::fabs(c.z2)) + std::fabs(c.z3) +
                             std::fabs(c.rdd);
        const ChannelEstimate<T> z{static_cast<T>(c0.z1), static_cast<T>(c0.z2),
                                   static_cast<T>(c0.z3)};
        const ChannelReference<T> r{static_cast<T>(c0.r), static_cast<T>(c0.rd),
                                    static_cast<T>(c0.rdd)};
        DOUBLES_EQUAL_TEXT(expected, static_cast<double>(law.update(z, r)), rel_tol * scale,
                           ScalarInfo<T>::kName);
      }
    }
  }
}

}  // namespace

TEST_GROUP(ControlLaws){};

// Double: a handful of operations, pow and tanh within 1 ulp: 1e-14 of the term magnitudes.
TEST(ControlLaws, NtsmMatchesSpecFormulaForAllPaperGainsAndBothSignsDouble) {
  checkNtsmMatchesHandFormula<double>(1e-14);
}

// Float: pow in float (1-2 ulp = 1.2e-7 relative) and ~6 roundings: 2e-6.
TEST(ControlLaws, NtsmMatchesSpecFormulaForAllPaperGainsAndBothSignsFloat) {
  checkNtsmMatchesHandFormula<float>(2e-6);
}

TEST(ControlLaws, NtsmGivesWorkedExampleWithExactPowersDouble) {
  checkNtsmWorkedExample<double>(1e-15);
}

TEST(ControlLaws, NtsmGivesWorkedExampleWithExactPowersFloat) {
  checkNtsmWorkedExample<float>(1e-6);
}

TEST(ControlLaws, NtsmAtZeroRateErrorReducesToReachingLawWithoutNaNDouble) {
  checkNtsmAtZeroRateErrorReducesToReachingLaw<double>(1e-14);
}

TEST(ControlLaws, NtsmAtZeroRateErrorReducesToReachingLawWithoutNaNFloat) {
  checkNtsmAtZeroRateErrorReducesToReachingLaw<float>(1e-6);
}

TEST(ControlLaws, NtsmIsOddInAllItsInputsDouble) { checkNtsmIsOdd<double>(1e-15); }

TEST(ControlLaws, NtsmIsOddInAllItsInputsFloat) { checkNtsmIsOdd<float>(1e-7); }

TEST(ControlLaws, NtsmGainsValidOnlyInsideSpecConstraints) {
  CHECK_TRUE((NtsmGains<double>{0.6, 15.0 / 13, 0.6, 1.0}.valid()));
  CHECK_FALSE((NtsmGains<double>{0.6, 1.0, 0.6, 1.0}.valid()));   // lambda = 1
  CHECK_FALSE((NtsmGains<double>{0.6, 2.0, 0.6, 1.0}.valid()));   // lambda = 2
  CHECK_FALSE((NtsmGains<double>{0.6, 0.5, 0.6, 1.0}.valid()));
  CHECK_FALSE((NtsmGains<double>{0.6, 2.5, 0.6, 1.0}.valid()));
  CHECK_FALSE((NtsmGains<double>{0.0, 1.5, 0.6, 1.0}.valid()));   // beta = 0
  CHECK_FALSE((NtsmGains<double>{-0.6, 1.5, 0.6, 1.0}.valid()));
  CHECK_FALSE((NtsmGains<double>{0.6, 1.5, 0.0, 1.0}.valid()));   // J = 0
  CHECK_FALSE((NtsmGains<double>{0.6, 1.5, 0.6, 0.0}.valid()));   // sigma = 0
  CHECK_FALSE((NtsmGains<double>{0.6, 1.5, 0.6, -1.0}.valid()));
  // The exact fixed-point sums' coefficient bound (kMatVecEntryLimit), for every scalar.
  CHECK_TRUE((NtsmGains<double>{4095.0, 1.5, 4095.0, 4095.0}.valid()));
  CHECK_FALSE((NtsmGains<double>{4096.0, 1.5, 0.6, 1.0}.valid()));  // beta
  CHECK_FALSE((NtsmGains<double>{0.6, 1.5, 4096.0, 1.0}.valid()));  // J
  CHECK_FALSE((NtsmGains<double>{0.6, 1.5, 0.6, 4096.0}.valid()));  // sigma
  CHECK_TRUE((NtsmGains<float>{0.6f, 1.0001f, 0.6f, 1.0f}.valid()));
  CHECK_FALSE((NtsmGains<float>{0.6f, 2.0f, 0.6f, 1.0f}.valid()));
  CHECK_TRUE((LadrcGains<double>{0.3, true, false}.valid()));
  CHECK_FALSE((LadrcGains<double>{0.0, true, false}.valid()));
  CHECK_FALSE((LadrcGains<double>{-1.0, true, true}.valid()));
}

TEST(ControlLaws, InvalidGainsAreAContractViolationAndGiveZero) {
  // The constructor reports the broken precondition through the contract hook (once), and the
  // law then outputs 0, never a NaN.
  auv::test::ExpectContractViolations expect;
  const NtsmLaw<double> ntsm(NtsmGains<double>{0.6, 2.0, 0.6, 1.0});  // lambda = 2
  UNSIGNED_LONGS_EQUAL(1, expect.count());
  const auv::LadrcLaw<double> ladrc(LadrcGains<double>{0.0, true, true});
  UNSIGNED_LONGS_EQUAL(2, expect.count());
  const auv::ChannelEstimate<double> z{0.3, -0.2, 0.1};
  const auv::ChannelReference<double> r{1.0, 0.5, 0.2};
  CHECK_EQUAL(0.0, ntsm.update(z, r));
  CHECK_EQUAL(0.0, ladrc.update(z, r));
  // Its sliding variable is 0 too, whatever the caller's variable held.
  double sliding = 7.0;
  CHECK_EQUAL(0.0, ntsm.update(z, r, sliding));
  CHECK_EQUAL(0.0, sliding);
}

TEST(ControlLaws, PaperGainsOfEveryChannelAreValid) {
  const auto cfg = auv::paperControllerConfig<double>();
  for (const auto& g : cfg.ntsm) CHECK_TRUE(g.valid());
  for (const auto& g : cfg.ladrc) CHECK_TRUE(g.valid());
  const auto cfgf = auv::paperControllerConfig<float>();
  for (const auto& g : cfgf.ntsm) CHECK_TRUE(g.valid());
}

TEST(ControlLaws, LadrcUsesSquaredAndDoubledBandwidthAndHonoursFeedforwardFlagsDouble) {
  checkLadrcMatchesHandFormula<double>(1e-15);
}

TEST(ControlLaws, LadrcUsesSquaredAndDoubledBandwidthAndHonoursFeedforwardFlagsFloat) {
  checkLadrcMatchesHandFormula<float>(1e-6);
}
