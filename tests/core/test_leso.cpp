// SPDX-License-Identifier: Apache-2.0
// LESO (ZOH current observer, core/include/auv/core/leso.hpp) against oracles that do not share
// its closed form: the characteristic polynomial of the error dynamics built from Phi, H, L in
// the test; the continuous observer of docs/design.md section 3 integrated with fine RK4; exact plant
// signals; the analytic steady-state frequency response of the discrete error system.
#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "auv/core/leso.hpp"
#include "scalar_tolerance.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::Leso;
using auv::LesoGains;
using auv::lesoGainsZoh;
using auv::test::ScalarInfo;

constexpr double kPi = 3.14159265358979323846;

// Observer state as doubles, whatever the scalar.
struct Z3 {
  double z1, z2, z3;
};

template <class T>
Z3 stateOf(const Leso<T>& l) {
  return {static_cast<double>(l.z1()), static_cast<double>(l.z2()), static_cast<double>(l.z3())};
}

// ---------------------------------------------------------------------------------------------
// (a) Poles of the discrete error dynamics e_{k+1} = (I - L H) Phi e_k.

template <class T>
void checkErrorDynamicsHaveTriplePoleAtZohImage(double w0, double h, double tol) {
  const LesoGains<T> g = lesoGainsZoh<T>(static_cast<T>(w0), static_cast<T>(h));
  const double hh = static_cast<double>(g.h_s);
  Eigen::Matrix3d phi;
  phi << 1, hh, hh * hh / 2, 0, 1, hh, 0, 0, 1;
  const Eigen::Vector3d l(static_cast<double>(g.l1), static_cast<double>(g.l2),
                          static_cast<double>(g.l3));
  const Eigen::RowVector3d hrow(1, 0, 0);
  const Eigen::Matrix3d a = (Eigen::Matrix3d::Identity() - l * hrow) * phi;
  // det(z I - A) = z^3 + c2 z^2 + c1 z + c0 with the invariants of A.
  const double c2 = -a.trace();
  const double c1 = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0) + a(0, 0) * a(2, 2) -
                    a(0, 2) * a(2, 0) + a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1);
  const double c0 = -a.determinant();
  // (z - beta)^3 = z^3 - 3 beta z^2 + 3 beta^2 z - beta^3.
  const double beta = std::exp(-w0 * h);
  DOUBLES_EQUAL_TEXT(-3 * beta, c2, tol, ScalarInfo<T>::kName);
  DOUBLES_EQUAL_TEXT(3 * beta * beta, c1, tol, ScalarInfo<T>::kName);
  DOUBLES_EQUAL_TEXT(-beta * beta * beta, c0, tol, ScalarInfo<T>::kName);
}

// ---------------------------------------------------------------------------------------------
// (b) Continuous observer of docs/design.md section 3, RK4 in double.

struct ContinuousLeso {
  double w0;
  double x1, x2, x3;

  void deriv(double y, double u, double s1, double s2, double s3, double& d1, double& d2,
             double& d3) const {
    const double e = s1 - y;
    d1 = s2 - 3 * w0 * e;
    d2 = s3 - 3 * w0 * w0 * e + u;
    d3 = -w0 * w0 * w0 * e;
  }

  // One RK4 step of dt from t, y(t) given as a callable, u held.
  template <class Y>
  void step(double t, double dt, const Y& y, double u) {
    double k1[3], k2[3], k3[3], k4[3];
    deriv(y(t), u, x1, x2, x3, k1[0], k1[1], k1[2]);
    deriv(y(t + dt / 2), u, x1 + dt / 2 * k1[0], x2 + dt / 2 * k1[1], x3 + dt / 2 * k1[2], k2[0],
          k2[1], k2[2]);
    deriv(y(t + dt / 2), u, x1 + dt / 2 * k2[0], x2 + dt / 2 * k2[1], x3 + dt / 2 * k2[2], k3[0],
          k3[1], k3[2]);
    deriv(y(t + dt), u, x1 + dt * k3[0], x2 + dt * k3[1], x3 + dt * k3[2], k4[0], k4[1], k4[2]);
    x1 += dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
    x2 += dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
    x3 += dt / 6 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2]);
  }
};

struct Deviation {
  double z1 = 0, z2 = 0, z3 = 0;
};

// Runs the discrete observer and the continuous one on the same y(t) and ZOH u; returns the
// largest deviation at the sampling instants after t_settle.
template <class T, class Y, class U>
Deviation runAgainstContinuous(double w0, double h, double t_end, double t_settle, const Y& y,
                               const U& u_of_t) {
  Leso<T> leso(lesoGainsZoh<T>(static_cast<T>(w0), static_cast<T>(h)));
  ContinuousLeso c{w0, y(0.0), 0.0, 0.0};
  leso.update(static_cast<T>(y(0.0)), T(0));
  const int sub = 500;  // RK4 step h / 500 = 1e-4 s at h = 0.05 s
  const double dt = h / sub;
  Deviation dev;
  const long n = std::lround(t_end / h);
  for (long k = 0; k < n; ++k) {
    const double tk = static_cast<double>(k) * h;
    const double u = u_of_t(tk);  // held over [t_k, t_{k+1})
    for (int j = 0; j < sub; ++j) c.step(tk + j * dt, dt, y, u);
    const double t1 = static_cast<double>(k + 1) * h;
    leso.update(static_cast<T>(y(t1)), static_cast<T>(u));
    if (t1 >= t_settle) {
      const Z3 z = stateOf(leso);
      dev.z1 = std::fmax(dev.z1, std::fabs(z.z1 - c.x1));
      dev.z2 = std::fmax(dev.z2, std::fabs(z.z2 - c.x2));
      dev.z3 = std::fmax(dev.z3, std::fabs(z.z3 - c.x3));
    }
  }
  return dev;
}

double signalY(double t) { return 0.8 * std::sin(0.5 * t) + 0.3 * std::cos(1.1 * t) + 0.1 * t; }
double signalU(double t) { return 0.4 * std::sin(0.3 * t); }

// ---------------------------------------------------------------------------------------------
// (c), (d) helpers.

// A forward-Euler observer with the continuous gains (docs/design.md section 3), for contrast only:
// after processing y_k its state is the estimate for t_{k+1}.
struct ForwardEulerLeso {
  double w0, h;
  double z1, z2, z3;
  void update(double y, double u) {
    const double e = z1 - y;
    const double n1 = z1 + h * (z2 - 3 * w0 * e);
    const double n2 = z2 + h * (z3 - 3 * w0 * w0 * e + u);
    const double n3 = z3 + h * (-w0 * w0 * w0 * e);
    z1 = n1;
    z2 = n2;
    z3 = n3;
  }
};

// Steady-state error e = x - z of the discrete observer when the total disturbance is a unit
// ramp (x3 = t, so x = [t^3/6, t^2/2, t]): e = (I - M Phi)^-1 M w with M = I - L H and the
// model residual w = x_{k+1} - Phi x_k = [h^3/6, h^2/2, h]. Built from Phi, H, L in the test.
template <class T>
Eigen::Vector3d discreteRampLag(const LesoGains<T>& g) {
  const double h = static_cast<double>(g.h_s);
  Eigen::Matrix3d phi;
  phi << 1, h, h * h / 2, 0, 1, h, 0, 0, 1;
  const Eigen::Vector3d l(static_cast<double>(g.l1), static_cast<double>(g.l2),
                          static_cast<double>(g.l3));
  const Eigen::Matrix3d m = Eigen::Matrix3d::Identity() - l * Eigen::RowVector3d(1, 0, 0);
  const Eigen::Vector3d w(h * h * h / 6, h * h / 2, h);
  return (Eigen::Matrix3d::Identity() - m * phi).partialPivLu().solve(m * w);
}

// The same for the continuous observer: e' = (A - L C) e + [0 0 1] x3' with x3' = 1 gives
// e = [1/w0^3, 3/w0^2, 3/w0].
Eigen::Vector3d continuousRampLag(double w0) {
  return Eigen::Vector3d(1 / (w0 * w0 * w0), 3 / (w0 * w0), 3 / w0);
}

template <class T>
void checkAgreesWithContinuousObserverAtSamplingInstants(double rounding_slack) {
  const double w0 = 15.0, h = 0.05;
  // Both observers are exact for a quadratic output (constant total disturbance x3). For a
  // slowly varying x3 each lags it by its own constant vector: e ~ lag * x3' (above). The two
  // therefore differ by |lag_d - lag_c| * max|x3'| to first order; the next order (x3''
  // terms, and the ZOH steps of u, which the observers see as steps of x3) is covered by a
  // 20 % margin. Measured: 0.99 of this first-order prediction in each of z1, z2, z3.
  // For contrast: forward Euler paired with y(t_k) is off by h max|y'| ~ 3e-2 in z1.
  const Eigen::Vector3d lag_diff =
      (discreteRampLag(lesoGainsZoh<T>(static_cast<T>(w0), static_cast<T>(h))) -
       continuousRampLag(w0))
          .cwiseAbs();
  // x3 = y'' - u: its rate is bounded by max|y'''| + max|u'| of signalY and signalU.
  const double max_x3_rate = 0.8 * 0.125 + 0.3 * 1.1 * 1.1 * 1.1 + 0.4 * 0.3;
  const Deviation dev = runAgainstContinuous<T>(w0, h, 20.0, 2.0, signalY, signalU);
  const double margin = 1.2;
  CHECK_TEXT(dev.z1 <= margin * lag_diff(0) * max_x3_rate + rounding_slack,
             ScalarInfo<T>::kName);
  CHECK_TEXT(dev.z2 <= margin * lag_diff(1) * max_x3_rate + rounding_slack,
             ScalarInfo<T>::kName);
  CHECK_TEXT(dev.z3 <= margin * lag_diff(2) * max_x3_rate + rounding_slack,
             ScalarInfo<T>::kName);
  // The bound is not vacuous: far below the one-period lag of forward Euler in z1.
  CHECK(margin * lag_diff(0) * max_x3_rate < 0.01 * h * 0.5);
}

template <class T>
void checkConstantOutputIsEstimatedExactly(double tol) {
  const double c = 2.5;
  Leso<T> leso(lesoGainsZoh<T>(T(15), T(0.05)));
  leso.resetTo(T(-1.0));  // start 3.5 away: the transient must die out
  for (int k = 0; k < 200; ++k) leso.update(static_cast<T>(c), T(0));
  const Z3 z = stateOf(leso);
  DOUBLES_EQUAL_TEXT(c, z.z1, tol, ScalarInfo<T>::kName);
  DOUBLES_EQUAL_TEXT(0.0, z.z2, tol, ScalarInfo<T>::kName);
  DOUBLES_EQUAL_TEXT(0.0, z.z3, tol, ScalarInfo<T>::kName);
}

template <class T>
void checkRampHasNoLagAtSamplingInstant(double rel_tol) {
  const double a = 2.0, b = 0.3, w0 = 15.0, h = 0.05;
  Leso<T> leso(lesoGainsZoh<T>(static_cast<T>(w0), static_cast<T>(h)));
  ForwardEulerLeso fe{w0, h, a, 0, 0};
  double worst_zoh = 0, worst_fe_dev_from_bh = 0, z2_err = 0, z3_err = 0;
  for (int k = 0; k <= 400; ++k) {
    const double t = k * h;
    const double y = a + b * t;
    leso.update(static_cast<T>(y), T(0));
    fe.update(y, 0.0);
    if (t >= 5.0) {
      const Z3 z = stateOf(leso);
      worst_zoh = std::fmax(worst_zoh, std::fabs(z.z1 - y));
      z2_err = std::fmax(z2_err, std::fabs(z.z2 - b));
      z3_err = std::fmax(z3_err, std::fabs(z.z3));
      worst_fe_dev_from_bh = std::fmax(worst_fe_dev_from_bh, std::fabs((fe.z1 - y) - b * h));
    }
  }
  // The contrast oracle: forward Euler's state after y_k is the estimate for t_{k+1}, one
  // period (b h) ahead of the instant the law pairs it with.
  DOUBLES_EQUAL(0.0, worst_fe_dev_from_bh, 1e-9 * b * h);
  // The ZOH current observer's refers to t_k: its error is a tiny fraction of that.
  CHECK_TEXT(worst_zoh <= rel_tol * b * h, ScalarInfo<T>::kName);
  CHECK_TEXT(z2_err <= rel_tol * b, ScalarInfo<T>::kName);
  CHECK_TEXT(z3_err <= rel_tol * b / h, ScalarInfo<T>::kName);
}

// Plant x'' = d(t) + u with d = A sin(w t), u = 0, started on the periodic solution
// x = -(A/w^2) sin(w t), x' = -(A/w) cos(w t): y(t_k) is exact.
template <class T>
void checkSinusoidalDisturbanceIsTrackedWithinFrequencyResponse(double rounding_tol) {
  using C = std::complex<double>;
  const double amp = 2.0, w = 0.5, w0 = 15.0, h = 0.05;
  const LesoGains<T> g = lesoGainsZoh<T>(static_cast<T>(w0), static_cast<T>(h));
  const double hh = static_cast<double>(g.h_s);
  // Oracle: steady-state error phasor of e_{k+1} = M (Phi e_k + w_k), with the true state
  // x(t) = Im(X e^{jwt}), X = [-A/w^2, -jA/w, A], and w_k = Im((zeta I - Phi) X e^{jwt_k}),
  // zeta = e^{jwh}:  E = (zeta I - M Phi)^-1 M (zeta I - Phi) X.
  Eigen::Matrix<C, 3, 3> phi;
  phi << 1, hh, hh * hh / 2, 0, 1, hh, 0, 0, 1;
  const Eigen::Matrix<C, 3, 1> l(static_cast<double>(g.l1), static_cast<double>(g.l2),
                                 static_cast<double>(g.l3));
  const Eigen::Matrix<C, 1, 3> hrow(1, 0, 0);
  const Eigen::Matrix<C, 3, 3> id = Eigen::Matrix<C, 3, 3>::Identity();
  const Eigen::Matrix<C, 3, 3> m = id - l * hrow;
  const C zeta = std::exp(C(0, w * hh));
  const Eigen::Matrix<C, 3, 1> x(-amp / (w * w), C(0, -amp / w), amp);
  const Eigen::Matrix<C, 3, 1> e =
      (zeta * id - m * phi).partialPivLu().solve(m * ((zeta * id - phi) * x));
  const double bound = std::abs(e(2));
  // Cross-check of the oracle with the continuous observer's error transfer
  // e3 = s (s^2 + 3 w0 s + 3 w0^2) / (s + w0)^3 d at s = jw: at w h = 0.025 the ZOH image
  // is within 10 % of it.
  const C s(0, w);
  const double cont = amp * std::abs(s * (s * s + 3 * w0 * s + 3 * w0 * w0) /
                                     ((s + w0) * (s + w0) * (s + w0)));
  DOUBLES_EQUAL(cont, bound, 0.1 * cont);

  Leso<T> leso(g);
  double worst = 0, worst_vs_phasor = 0;
  for (int k = 0; k <= 1000; ++k) {
    const double t = k * h;
    leso.update(static_cast<T>(-(amp / (w * w)) * std::sin(w * t)), T(0));
    if (t >= 10.0) {
      const double d = amp * std::sin(w * t);
      const double err = d - static_cast<double>(leso.z3());
      worst = std::fmax(worst, std::fabs(err));
      worst_vs_phasor =
          std::fmax(worst_vs_phasor, std::fabs(err - std::imag(e(2) * std::exp(C(0, w * t)))));
    }
  }
  // The stated tracking bound at this w: |E3| (about 3 w A / w0 = 0.2 here).
  CHECK_TEXT(worst <= bound + rounding_tol, ScalarInfo<T>::kName);
  // And the error is the predicted sinusoid, sample by sample.
  CHECK_TEXT(worst_vs_phasor <= rounding_tol, ScalarInfo<T>::kName);
}

// Phase of z1 against y(t_k) = sin(w t_k), by a least-squares fit over whole periods.
template <class T>
void checkPhaseLagAtSamplingInstantIsNegligible() {
  const double w = 0.5, h = 0.05, w0 = 15.0;
  Leso<T> leso(lesoGainsZoh<T>(static_cast<T>(w0), static_cast<T>(h)));
  double ss = 0, sc = 0, cc = 0, zs = 0, zc = 0;
  const double period = 2 * kPi / w;
  const long n_end = std::lround((5.0 + 4 * period) / h);
  for (long k = 0; k <= n_end; ++k) {
    const double t = static_cast<double>(k) * h;
    leso.update(static_cast<T>(std::sin(w * t)), T(0));
    if (t >= 5.0) {
      const double s = std::sin(w * t), c = std::cos(w * t), z = static_cast<double>(leso.z1());
      ss += s * s;
      sc += s * c;
      cc += c * c;
      zs += z * s;
      zc += z * c;
    }
  }
  // z1 ~ a sin + b cos = R sin(w t - phi): a = R cos(phi), b = -R sin(phi).
  const double det = ss * cc - sc * sc;
  const double a = (zs * cc - zc * sc) / det;
  const double b = (zc * ss - zs * sc) / det;
  const double phi = std::atan2(-b, a);
  const double amp = std::hypot(a, b);
  // Third-order observer: the error in z1 is ~ y''' / w0^3, a phase of ~ (w / w0)^3 = 4e-5
  // rad. Bound: 1 % of w h (forward Euler paired with t_k would be off by ~ w h).
  CHECK_TEXT(std::fabs(phi) < 0.01 * w * h, ScalarInfo<T>::kName);
  DOUBLES_EQUAL_TEXT(1.0, amp, 1e-3, ScalarInfo<T>::kName);
}

template <class T>
void checkFirstUpdateInitialisesFromMeasurement() {
  Leso<T> leso(lesoGainsZoh<T>(T(15), T(0.05)));
  CHECK_FALSE(leso.initialised());
  leso.update(T(1.5), T(100));  // u ignored on the first call
  CHECK_TRUE(leso.initialised());
  CHECK_EQUAL(T(1.5), leso.z1());
  CHECK_EQUAL(T(0), leso.z2());
  CHECK_EQUAL(T(0), leso.z3());
}

template <class T>
void checkSecondUpdatePredictsWithAppliedControlThenCorrects(double tol) {
  const LesoGains<T> g = lesoGainsZoh<T>(T(15), T(0.05));
  Leso<T> leso(g);
  leso.update(T(1.5), T(0));
  leso.update(T(1.6), T(2));
  // Predict from z = [1.5, 0, 0] over h with x3 + u = 2 held, correct with y = 1.6.
  const double h = static_cast<double>(g.h_s);
  const double p1 = 1.5 + h * h / 2 * 2, p2 = h * 2;
  const double innov = 1.6 - p1;
  const Z3 z = stateOf(leso);
  DOUBLES_EQUAL_TEXT(p1 + static_cast<double>(g.l1) * innov, z.z1, tol, ScalarInfo<T>::kName);
  DOUBLES_EQUAL_TEXT(p2 + static_cast<double>(g.l2) * innov, z.z2, tol, ScalarInfo<T>::kName);
  DOUBLES_EQUAL_TEXT(static_cast<double>(g.l3) * innov, z.z3, tol, ScalarInfo<T>::kName);
}

template <class T>
void checkResetForgetsStateAndResetToSetsIt() {
  Leso<T> leso(lesoGainsZoh<T>(T(15), T(0.05)));
  leso.update(T(1), T(0));
  for (int k = 1; k < 20; ++k) leso.update(static_cast<T>(1 + 0.5 * k), T(3));
  CHECK(leso.z2() != T(0));
  leso.reset();
  CHECK_FALSE(leso.initialised());
  leso.update(T(-3), T(5));
  CHECK_EQUAL(T(-3), leso.z1());
  CHECK_EQUAL(T(0), leso.z2());
  CHECK_EQUAL(T(0), leso.z3());

  leso.resetTo(T(2));
  CHECK_TRUE(leso.initialised());
  CHECK_EQUAL(T(2), leso.z1());
  CHECK_EQUAL(T(0), leso.z2());
  CHECK_EQUAL(T(0), leso.z3());
  // resetTo() counts as the first sample: the next update predicts and corrects; with the
  // same measurement and no control, [2, 0, 0] is an equilibrium.
  leso.update(T(2), T(0));
  CHECK_EQUAL(T(2), leso.z1());
  CHECK_EQUAL(T(0), leso.z2());
  CHECK_EQUAL(T(0), leso.z3());
}

}  // namespace

TEST_GROUP(Leso){};

// (a) -------------------------------------------------------------------------------------------

TEST(Leso, ErrorDynamicsHaveTriplePoleAtExpMinusW0hDouble) {
  checkErrorDynamicsHaveTriplePoleAtZohImage<double>(15.0, 0.05, 1e-12);
  checkErrorDynamicsHaveTriplePoleAtZohImage<double>(5.0, 0.01, 1e-12);
  checkErrorDynamicsHaveTriplePoleAtZohImage<double>(40.0, 0.05, 1e-12);
  checkErrorDynamicsHaveTriplePoleAtZohImage<double>(1.0, 0.1, 1e-12);
}

// In float the gains carry ~1 ulp each (6e-8 relative); the coefficients are sums of O(1)
// products of them, so 1e-6 is ~16 ulp of the largest coefficient (3 beta <= 3).
TEST(Leso, ErrorDynamicsHaveTriplePoleAtExpMinusW0hFloat) {
  checkErrorDynamicsHaveTriplePoleAtZohImage<float>(15.0, 0.05, 1e-6);
  checkErrorDynamicsHaveTriplePoleAtZohImage<float>(5.0, 0.01, 1e-6);
  checkErrorDynamicsHaveTriplePoleAtZohImage<float>(40.0, 0.05, 1e-6);
  checkErrorDynamicsHaveTriplePoleAtZohImage<float>(1.0, 0.1, 1e-6);
}

// From w0 h = kLesoPreciseWhMax on, the gains come from the other branch of lesoGainsZoh (beta
// < 0.02, every term formed in T): its poles too, at the boundary itself and beyond it. Here
// beta^3 is 6e-6 or less, so only an absolute tolerance well under beta^2 tells l1 = 1 - beta^3
// from a nearby wrong formula.
TEST(Leso, ErrorDynamicsHaveTriplePoleAtExpMinusW0hFromThePreciseRangesEnd) {
  const double h = 0.05;
  for (const double x : {double(auv::kLesoPreciseWhMax), 5.0, 10.0}) {
    checkErrorDynamicsHaveTriplePoleAtZohImage<double>(x / h, h, 1e-12);
    checkErrorDynamicsHaveTriplePoleAtZohImage<float>(x / h, h, 1e-6);
  }
}

// (b) -------------------------------------------------------------------------------------------

TEST(Leso, EstimatesAgreeWithContinuousObserverAtSamplingInstantsDouble) {
  checkAgreesWithContinuousObserverAtSamplingInstants<double>(1e-9);
}

// Float: the observer runs in float (y rounded to ~1e-7); the innovation noise reaches z3
// through l3 ~ 60 /s^2, so 1e-5 of slack covers the rounding.
TEST(Leso, EstimatesAgreeWithContinuousObserverAtSamplingInstantsFloat) {
  checkAgreesWithContinuousObserverAtSamplingInstants<float>(1e-5);
}

// (c) -------------------------------------------------------------------------------------------

TEST(Leso, ConstantOutputGivesZeroRateAndDisturbanceDouble) {
  checkConstantOutputIsEstimatedExactly<double>(1e-9);
}

// Float: 1e-4 is ~400 ulp of 2.5 in z1 and covers rounding noise amplified by l2, l3.
TEST(Leso, ConstantOutputGivesZeroRateAndDisturbanceFloat) {
  checkConstantOutputIsEstimatedExactly<float>(1e-4);
}

TEST(Leso, EstimateHasNoLagAgainstRampAtSamplingInstantDouble) {
  checkRampHasNoLagAtSamplingInstant<double>(1e-9);
}

// Float: y up to 8 carries 5e-7 of rounding, 3e-5 of b h; 1e-3 b h leaves margin.
TEST(Leso, EstimateHasNoLagAgainstRampAtSamplingInstantFloat) {
  checkRampHasNoLagAtSamplingInstant<float>(1e-3);
}

TEST(Leso, SinusoidalDisturbanceTrackedWithinFrequencyResponseBoundDouble) {
  checkSinusoidalDisturbanceIsTrackedWithinFrequencyResponse<double>(1e-9);
}

// Float: y ~ 8 in amplitude (A / w^2) rounds at 5e-7; through l3 that is ~1e-4 in z3.
TEST(Leso, SinusoidalDisturbanceTrackedWithinFrequencyResponseBoundFloat) {
  checkSinusoidalDisturbanceIsTrackedWithinFrequencyResponse<float>(1e-3);
}

// (d) -------------------------------------------------------------------------------------------

TEST(Leso, PhaseLagOfEstimateAtSamplingInstantIsFarBelowOnePeriodDouble) {
  checkPhaseLagAtSamplingInstantIsNegligible<double>();
}

TEST(Leso, PhaseLagOfEstimateAtSamplingInstantIsFarBelowOnePeriodFloat) {
  checkPhaseLagAtSamplingInstantIsNegligible<float>();
}

// (e) -------------------------------------------------------------------------------------------

TEST(Leso, FirstUpdateInitialisesFromMeasurementAndIgnoresControlDouble) {
  checkFirstUpdateInitialisesFromMeasurement<double>();
}

TEST(Leso, FirstUpdateInitialisesFromMeasurementAndIgnoresControlFloat) {
  checkFirstUpdateInitialisesFromMeasurement<float>();
}

TEST(Leso, SecondUpdatePredictsWithAppliedControlThenCorrectsDouble) {
  checkSecondUpdatePredictsWithAppliedControlThenCorrects<double>(1e-14);
}

TEST(Leso, SecondUpdatePredictsWithAppliedControlThenCorrectsFloat) {
  checkSecondUpdatePredictsWithAppliedControlThenCorrects<float>(1e-5);
}

TEST(Leso, ResetForgetsStateAndResetToSetsItDouble) {
  checkResetForgetsStateAndResetToSetsIt<double>();
}

TEST(Leso, ResetForgetsStateAndResetToSetsItFloat) {
  checkResetForgetsStateAndResetToSetsIt<float>();
}
