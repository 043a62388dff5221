// SPDX-License-Identifier: Apache-2.0
// TrackingController (core/include/auv/core/tracking_controller.hpp) through its public API:
// closed loop on an ideal decoupled plant, non-finite input, applied-thrust feedback, reset.
//
// The ideal plant: eta'' = B(theta_k, psi_k) tau_k + d per period, with B written out from
// docs/design.md section 2 in the test and d constant, integrated exactly (constant acceleration over
// each period). It is what the decoupling promises the controller: five double integrators.
#include <array>
#include <cfenv>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/core/paper_params.hpp"
#include "auv/core/tracking_controller.hpp"
#include "contract_probe.hpp"
#include "scalar_tolerance.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::ControlOutput;
using auv::ControllerConfig;
using auv::HelixParams;
using auv::HelixTrajectory;
using auv::LawKind;
using auv::Measurement;
using auv::NtsmLaw;
using auv::ReferenceSample;
using auv::TrackingController;
using auv::Vec5;
using auv::VehicleInertia;
using auv::test::ScalarInfo;

constexpr double kPi = 3.14159265358979323846;

using Mat5d = Eigen::Matrix<double, 5, 5>;
using Vec5d = Eigen::Matrix<double, 5, 1>;

Mat5d specB(double th, double ps, const VehicleInertia<double>& m) {
  const double ct = std::cos(th), st = std::sin(th), cp = std::cos(ps), sp = std::sin(ps);
  Mat5d b;
  b << cp * ct / m.m11, -sp / m.m22, cp * st / m.m33, 0, 0,  //
      sp * ct / m.m11, cp / m.m22, sp * st / m.m33, 0, 0,    //
      -st / m.m11, 0, ct / m.m33, 0, 0,                       //
      0, 0, 0, 1 / m.m55, 0,                                  //
      0, 0, 0, 0, 1 / (ct * m.m66);
  return b;
}

double compass(double psi) {
  double w = std::remainder(psi, 2 * kPi);
  if (w <= -kPi) w += 2 * kPi;
  return w;
}

template <class T>
Measurement<T> measure(const Vec5d& eta) {
  return {static_cast<T>(eta(0)), static_cast<T>(eta(1)), static_cast<T>(eta(2)),
          static_cast<T>(eta(3)), static_cast<T>(compass(eta(4)))};
}

struct IdealPlant {
  Vec5d eta = Vec5d::Zero(), rate = Vec5d::Zero(), d = Vec5d::Zero();
  VehicleInertia<double> m = auv::paperInertia<double>();
  void step(double h, const Vec5d& tau) {
    const Vec5d a = specB(eta(3), eta(4), m) * tau + d;
    eta += h * rate + h * h / 2 * a;
    rate += h * a;
  }
};

template <class T>
HelixTrajectory<T> paperHelix() {
  return HelixTrajectory<T>(HelixParams<T>{T(5), T(5), T(10), T(0.03), T(0), T(0.05), T(0.03),
                                           T(0), T(0.03)});
}

template <class T>
Vec5d toD(const Vec5<T>& v) {
  return v.template cast<double>();
}

template <class T>
ReferenceSample<T> hold(const Vec5d& r) {
  ReferenceSample<T> s;
  s.r = r.cast<T>();
  s.rd.setZero();
  s.rdd.setZero();
  return s;
}

const Vec5d kDisturbance = (Vec5d() << 0.3, -0.2, 0.1, 0.05, -0.04).finished();

// NTSM on the paper's helix from eta = 0 (15 m away): worst tracking error after t_check.
template <class T>
Vec5d runNtsmOnHelix(double t_end, double t_check) {
  const ControllerConfig<T> cfg = auv::paperControllerConfig<T>(LawKind::kNtsm);
  TrackingController<T> ctl(cfg);
  const HelixTrajectory<T> traj = paperHelix<T>();
  const HelixTrajectory<double> truth = paperHelix<double>();
  IdealPlant plant;
  plant.d = kDisturbance;
  const double h = static_cast<double>(cfg.period_s);
  Vec5d worst = Vec5d::Zero();
  const long n = std::lround(t_end / h);
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * h;
    const ControlOutput<T> out = ctl.update(measure<T>(plant.eta), traj.sample(static_cast<T>(t)));
    CHECK_EQUAL(0, out.status);
    if (t >= t_check)
      worst = worst.cwiseMax((plant.eta - truth.sample(t).r).cwiseAbs());
    plant.step(h, toD(out.tau));
  }
  return worst;
}

// LADRC to a fixed setpoint from rest at eta = 0.
template <class T>
Vec5d runLadrcToSetpoint(double wc, double t_end, double t_check) {
  ControllerConfig<T> cfg = auv::paperControllerConfig<T>(LawKind::kLadrc);
  for (auto& g : cfg.ladrc) g.wc_rad_s = static_cast<T>(wc);
  TrackingController<T> ctl(cfg);
  const Vec5d target = (Vec5d() << 2.0, -1.5, 1.0, 0.1, 2.5).finished();
  IdealPlant plant;
  plant.d = kDisturbance;
  const double h = static_cast<double>(cfg.period_s);
  Vec5d worst = Vec5d::Zero();
  const long n = std::lround(t_end / h);
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * h;
    const ControlOutput<T> out = ctl.update(measure<T>(plant.eta), hold<T>(target));
    if (t >= t_check) worst = worst.cwiseMax((plant.eta - target).cwiseAbs());
    plant.step(h, toD(out.tau));
  }
  return worst;
}

template <class T>
void checkNonFiniteMeasurementZeroesOutputAndFlags() {
  const ControllerConfig<T> cfg = auv::paperControllerConfig<T>(LawKind::kNtsm);
  TrackingController<T> ctl(cfg);
  const HelixTrajectory<T> traj = paperHelix<T>();
  IdealPlant plant;
  for (int k = 0; k < 20; ++k) {
    const ControlOutput<T> out = ctl.update(measure<T>(plant.eta), traj.sample(T(0.05) * T(k)));
    plant.step(0.05, toD(out.tau));
  }
  // Nothing so far raised a flag; the plugin would catch it, but the clearing below must not
  // hide anything but the injected NaN's own FE_INVALID.
  CHECK_EQUAL(0, std::fetestexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW | FE_UNDERFLOW));
  for (int channel = 0; channel < 5; ++channel) {
    TrackingController<T> c2 = ctl;
    Measurement<T> m = measure<T>(plant.eta);
    T* fields[5] = {&m.x_m, &m.y_m, &m.z_m, &m.theta_rad, &m.psi_rad};
    *fields[channel] = std::numeric_limits<T>::quiet_NaN();
    const ControlOutput<T> out = c2.update(m, traj.sample(T(1)));
    CHECK_TRUE((out.status & auv::kStatusNonFinite) != 0);
    for (int i = 0; i < 5; ++i) {
      CHECK_EQUAL(T(0), out.tau(i));
      CHECK_EQUAL(T(0), out.u_virtual(i));
      CHECK_EQUAL(T(0), c2.appliedVirtualControl()(i));
    }
  }
  // Infinity too.
  {
    TrackingController<T> c2 = ctl;
    Measurement<T> m = measure<T>(plant.eta);
    m.y_m = std::numeric_limits<T>::infinity();
    const ControlOutput<T> out = c2.update(m, traj.sample(T(1)));
    CHECK_TRUE((out.status & auv::kStatusNonFinite) != 0);
    for (int i = 0; i < 5; ++i) CHECK_EQUAL(T(0), out.tau(i));
  }
  // IEEE 754 makes an ordered comparison (<, >) with a NaN signal FE_INVALID; the core
  // compares its inputs (clamps, heading unwrap, signedPow) and whether the compiler emits
  // a signalling or quiet compare depends on the optimisation level (at -O0 GCC's comisd
  // signals, at -O2 it does not). The NaN here is injected on purpose, so its FE_INVALID is
  // expected; a division by zero or an overflow would still be a failure.
  CHECK_EQUAL(0, std::fetestexcept(FE_DIVBYZERO | FE_OVERFLOW));
  std::feclearexcept(FE_INVALID);
}

// A non-finite virtual control (here from a reference the controller does not check) gives
// zero thrust and the flag on its own: the controller tests tau only, and tau = B^-1 U is
// non-finite wherever U is. Every channel, NaN and both infinities, at a level attitude (where
// some of B^-1's factors are exactly 0, and 0 * inf is NaN) and at a tilted one.
template <class T>
void checkNonFiniteVirtualControlZeroesOutputAndFlags() {
  const T values[3] = {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                       -std::numeric_limits<T>::infinity()};
  const Vec5d attitudes[2] = {(Vec5d() << 1.0, 2.0, 3.0, 0.0, 0.0).finished(),
                              (Vec5d() << 1.0, 2.0, 3.0, 0.3, -1.2).finished()};
  for (const Vec5d& y : attitudes) {
    for (int channel = 0; channel < 5; ++channel) {
      for (const T v : values) {
        TrackingController<T> ctl(auv::paperControllerConfig<T>(LawKind::kNtsm));
        ctl.update(measure<T>(y), hold<T>(y));
        ReferenceSample<T> ref = hold<T>(y);
        ref.rdd(channel) = v;
        const ControlOutput<T> out = ctl.update(measure<T>(y), ref);
        CHECK_TRUE((out.status & auv::kStatusNonFinite) != 0);
        for (int i = 0; i < 5; ++i) {
          CHECK_EQUAL(T(0), out.tau(i));
          CHECK_EQUAL(T(0), out.u_virtual(i));
          CHECK_EQUAL(T(0), ctl.appliedVirtualControl()(i));
        }
      }
    }
  }
  CHECK_EQUAL(0, std::fetestexcept(FE_DIVBYZERO | FE_OVERFLOW));
  std::feclearexcept(FE_INVALID);  // see checkNonFiniteMeasurementZeroesOutputAndFlags
}

template <class T>
void checkResetRecoversFromNonFiniteMeasurement() {
  TrackingController<T> ctl(auv::paperControllerConfig<T>(LawKind::kNtsm));
  const Vec5d r = (Vec5d() << 1.0, 2.0, 3.0, 0.05, 0.4).finished();
  ctl.update(measure<T>(r), hold<T>(r));
  Measurement<T> bad = measure<T>(r);
  bad.z_m = std::numeric_limits<T>::quiet_NaN();
  CHECK_TRUE((ctl.update(bad, hold<T>(r)).status & auv::kStatusNonFinite) != 0);
  ctl.reset();
  const ControlOutput<T> out = ctl.update(measure<T>(r), hold<T>(r));
  CHECK_EQUAL(0, out.status);
  for (int i = 0; i < 5; ++i) CHECK_EQUAL(T(0), out.tau(i));
  CHECK_EQUAL(0, std::fetestexcept(FE_DIVBYZERO | FE_OVERFLOW));
  std::feclearexcept(FE_INVALID);  // see checkNonFiniteMeasurementZeroesOutputAndFlags
}

// One bad navigation sample must not disable control: it is rejected before any state, so the
// next good sample gives exactly what a controller that never saw it would give after a
// period of zero applied control.
template <class T>
void checkNonFiniteSampleDoesNotLatch() {
  TrackingController<T> seen_nan(auv::paperControllerConfig<T>(LawKind::kNtsm));
  TrackingController<T> skipped(auv::paperControllerConfig<T>(LawKind::kNtsm));
  const Vec5d r = (Vec5d() << 1.0, 2.0, 3.0, 0.05, 0.4).finished();
  const Vec5d y = (Vec5d() << 1.2, 1.9, 3.1, 0.04, 0.5).finished();
  seen_nan.update(measure<T>(y), hold<T>(r));
  skipped.update(measure<T>(y), hold<T>(r));
  Measurement<T> bad = measure<T>(y);
  bad.psi_rad = std::numeric_limits<T>::quiet_NaN();
  const ControlOutput<T> rejected = seen_nan.update(bad, hold<T>(r));
  CHECK_EQUAL(auv::kStatusNonFinite, rejected.status);  // and not the pitch guard
  skipped.setAppliedThrust(Vec5<T>::Zero());
  const ControlOutput<T> a = seen_nan.update(measure<T>(y), hold<T>(r));
  const ControlOutput<T> b = skipped.update(measure<T>(y), hold<T>(r));
  CHECK_EQUAL(0, a.status);
  for (int i = 0; i < 5; ++i) {
    CHECK_TRUE(std::isfinite(static_cast<double>(a.tau(i))));
    CHECK_EQUAL(b.tau(i), a.tau(i));
  }
  CHECK_EQUAL(0, std::fetestexcept(FE_DIVBYZERO | FE_OVERFLOW));
  std::feclearexcept(FE_INVALID);  // see checkNonFiniteMeasurementZeroesOutputAndFlags
}

// Two controllers with the same history; one is told that only part of its thrust was
// applied. After the next update their observers differ by the ZOH prediction with the
// different input, corrected once:
//   dz1 = (1 - l1) h^2/2 du,  dz2 = h (1 - l2 h / 2) du,  dz3 = -l3 h^2/2 du,
// with du = B(theta, psi) tau_applied - U (B from docs/design.md section 2, attitude of the last update).
template <class T>
void checkAppliedThrustFeedsObserverPrediction(double rel_tol) {
  const ControllerConfig<T> cfg = auv::paperControllerConfig<T>(LawKind::kNtsm);
  TrackingController<T> a(cfg), b(cfg);
  const HelixTrajectory<T> traj = paperHelix<T>();
  IdealPlant plant;
  plant.eta << 4.0, 14.0, 0.5, 0.2, 0.7;  // attitude away from zero, so B mixes channels
  ControlOutput<T> out{};
  for (int k = 0; k < 30; ++k) {
    const T t = T(0.05) * T(k);
    out = a.update(measure<T>(plant.eta), traj.sample(t));
    const ControlOutput<T> out_b = b.update(measure<T>(plant.eta), traj.sample(t));
    for (int i = 0; i < 5; ++i) CHECK_EQUAL(out.tau(i), out_b.tau(i));
    if (k < 29) plant.step(0.05, toD(out.tau));
  }
  const Vec5d tau_applied = 0.5 * toD(out.tau) + (Vec5d() << 3.0, -2.0, 1.0, 0.5, -0.5).finished();
  const Measurement<T> m_last = measure<T>(plant.eta);
  a.setAppliedThrust(tau_applied.cast<T>());
  const Vec5d u_expected =
      specB(static_cast<double>(m_last.theta_rad), static_cast<double>(m_last.psi_rad),
            auv::paperInertia<double>()) *
      tau_applied.cast<T>().template cast<double>();
  for (int i = 0; i < 5; ++i)
    DOUBLES_EQUAL_TEXT(u_expected(i), static_cast<double>(a.appliedVirtualControl()(i)),
                       rel_tol * (std::fabs(u_expected(i)) + 1e-3), ScalarInfo<T>::kName);
  // b applied everything: its recorded control is the U it produced.
  for (int i = 0; i < 5; ++i) CHECK_EQUAL(out.u_virtual(i), b.appliedVirtualControl()(i));

  plant.step(0.05, tau_applied);
  const T t1 = T(0.05) * T(30);
  a.update(measure<T>(plant.eta), traj.sample(t1));
  b.update(measure<T>(plant.eta), traj.sample(t1));
  const auto& g = a.observerGains();
  const double h = static_cast<double>(g.h_s), l1 = static_cast<double>(g.l1),
               l2 = static_cast<double>(g.l2), l3 = static_cast<double>(g.l3);
  for (std::size_t i = 0; i < 5; ++i) {
    const double du = u_expected(Eigen::Index(i)) - static_cast<double>(out.u_virtual(Eigen::Index(i)));
    CHECK(std::fabs(du) > 1e-4);  // the two inputs really differ
    const double dz1 = static_cast<double>(a.observer(i).z1()) - static_cast<double>(b.observer(i).z1());
    const double dz2 = static_cast<double>(a.observer(i).z2()) - static_cast<double>(b.observer(i).z2());
    const double dz3 = static_cast<double>(a.observer(i).z3()) - static_cast<double>(b.observer(i).z3());
    // Absolute slack: the z's themselves (up to ~15 m, 1 m/s, 10 m/s^2) round at eps of their size.
    const double slack = 64 * auv::test::epsOf<T>() * 20;
    DOUBLES_EQUAL_TEXT((1 - l1) * h * h / 2 * du, dz1, rel_tol * std::fabs(du) * h * h + slack,
                       ScalarInfo<T>::kName);
    DOUBLES_EQUAL_TEXT(h * (1 - l2 * h / 2) * du, dz2, rel_tol * std::fabs(du) * h + slack,
                       ScalarInfo<T>::kName);
    DOUBLES_EQUAL_TEXT(-l3 * h * h / 2 * du, dz3, rel_tol * std::fabs(du) * l3 * h * h + slack,
                       ScalarInfo<T>::kName);
  }
}

// After a history that leaves large estimates (15 m transient, disturbances), reset() and an
// update whose measurement equals a hold reference (rd = rdd = 0) gives U = 0: every observer
// restarts at [y, 0, 0] and the applied control is forgotten. The heading, 3 turns into the
// run, is matched to the reference branch. Without the reset the same update kicks.
template <class T>
void checkResetReinitialisesWithoutKick(double tol) {
  const ControllerConfig<T> cfg = auv::paperControllerConfig<T>(LawKind::kNtsm);
  TrackingController<T> a(cfg), b(cfg);
  const HelixTrajectory<T> traj = paperHelix<T>();
  IdealPlant plant;
  plant.d = kDisturbance;
  for (int k = 0; k < 200; ++k) {
    const T t = T(0.05) * T(k);
    const ControlOutput<T> out = a.update(measure<T>(plant.eta), traj.sample(t));
    b.update(measure<T>(plant.eta), traj.sample(t));
    plant.step(0.05, toD(out.tau));
  }
  const Vec5d r = (Vec5d() << 1.0, 2.0, 3.0, 0.05, 0.4 + 6 * kPi).finished();
  a.reset();
  const ControlOutput<T> out_a = a.update(measure<T>(r), hold<T>(r));
  const ControlOutput<T> out_b = b.update(measure<T>(r), hold<T>(r));
  CHECK_EQUAL(0, out_a.status);
  for (int i = 0; i < 5; ++i) {
    DOUBLES_EQUAL_TEXT(0.0, static_cast<double>(out_a.u_virtual(i)), tol, ScalarInfo<T>::kName);
    DOUBLES_EQUAL_TEXT(0.0, static_cast<double>(out_a.tau(i)), 300 * tol, ScalarInfo<T>::kName);
  }
  DOUBLES_EQUAL_TEXT(r(4), static_cast<double>(a.observer(auv::kChPsi).z1()), 1e-5,
                     ScalarInfo<T>::kName);
  // Contrast: the stale controller pushes hard.
  CHECK(toD(out_b.u_virtual).cwiseAbs().maxCoeff() > 1.0);
  // The next step after the reset is still quiet: U = 0 was applied, nothing moved.
  const ControlOutput<T> out_a2 = a.update(measure<T>(r), hold<T>(r));
  for (int i = 0; i < 5; ++i)
    DOUBLES_EQUAL_TEXT(0.0, static_cast<double>(out_a2.u_virtual(i)), tol, ScalarInfo<T>::kName);
}

// reconfigure(cfg) is the same as a controller built from cfg: after a history under another
// law, other gains and another observer bandwidth, both give the same bits on the same samples.
template <class T>
void checkReconfigureEqualsNewController(LawKind from, LawKind to) {
  ControllerConfig<T> first = auv::paperControllerConfig<T>(from);
  ControllerConfig<T> second = auv::paperControllerConfig<T>(to);
  second.observer_bw_rad_s = static_cast<T>(7);
  second.ntsm[2].beta = static_cast<T>(static_cast<double>(second.ntsm[2].beta) * 1.5);
  second.ladrc[1].wc_rad_s = static_cast<T>(static_cast<double>(second.ladrc[1].wc_rad_s) * 0.5);
  second.pitch_limit_rad = static_cast<T>(1.2);
  second.inertia.m22 = static_cast<T>(static_cast<double>(second.inertia.m22) * 1.3);
  auto sampleAt = [](int k) {
    Vec5d eta;
    eta << 0.3 * std::sin(0.05 * k), 0.2 * k * 0.01, 1.0 - 0.01 * k, 0.1 * std::cos(0.07 * k), 3.0 + 0.02 * k;
    return eta;
  };
  TrackingController<T> a(first);
  for (int k = 0; k < 40; ++k) (void)a.update(measure<T>(sampleAt(k)), hold<T>(sampleAt(k) * 1.1));
  a.reconfigure(second);
  TrackingController<T> b(second);
  for (int k = 40; k < 80; ++k) {
    const ControlOutput<T> oa = a.update(measure<T>(sampleAt(k)), hold<T>(sampleAt(k) * 0.9));
    const ControlOutput<T> ob = b.update(measure<T>(sampleAt(k)), hold<T>(sampleAt(k) * 0.9));
    CHECK_EQUAL_TEXT(ob.status, oa.status, ScalarInfo<T>::kName);
    for (int i = 0; i < 5; ++i) {
      CHECK_TEXT(ob.u_virtual(i) == oa.u_virtual(i), ScalarInfo<T>::kName);
      CHECK_TEXT(ob.tau(i) == oa.tau(i), ScalarInfo<T>::kName);
      CHECK_TEXT(b.observer(std::size_t(i)).z3() == a.observer(std::size_t(i)).z3(), ScalarInfo<T>::kName);
    }
  }
}

// A law with invalid gains outputs 0 in its own channel and leaves the others alone: the
// channels are decoupled, so the other four fly bit for bit as under valid gains. The test
// of the gains is the controller's, once per set of gains: setLawGains() re-tests it in both
// directions.
template <class T>
void checkAnInvalidLawStopsItsChannelOnly() {
  const ControllerConfig<T> good = auv::paperControllerConfig<T>(LawKind::kNtsm);
  ControllerConfig<T> bad = good;
  bad.ntsm[2].lambda = static_cast<T>(2);  // outside (1, 2)
  auv::test::ExpectContractViolations expect;
  TrackingController<T> ref(good), a(bad), b(good);
  CHECK_TRUE(expect.count() > 0U);
  const HelixTrajectory<T> traj = paperHelix<T>();
  IdealPlant plant;
  const auto stepAll = [&](int k) {
    const T t = T(0.05) * T(k);
    const Measurement<T> m = measure<T>(plant.eta);
    const ReferenceSample<T> r = traj.sample(t);
    const ControlOutput<T> o_ref = ref.update(m, r);
    const ControlOutput<T> o_a = a.update(m, r);
    const ControlOutput<T> o_b = b.update(m, r);
    plant.step(0.05, toD(o_ref.tau));
    return std::array<ControlOutput<T>, 3>{o_ref, o_a, o_b};
  };
  for (int k = 0; k < 20; ++k) {
    const auto o = stepAll(k);
    for (int i = 0; i < 5; ++i) {
      if (i == 2) {
        CHECK_TEXT(o[1].u_virtual(i) == T(0), ScalarInfo<T>::kName);
        CHECK_TEXT(a.slidingVariables()(i) == T(0), ScalarInfo<T>::kName);
        // The reference controller's channel 2 does push (the helix descends).
        if (k > 0) CHECK_TEXT(o[0].u_virtual(i) != T(0), ScalarInfo<T>::kName);
      } else {
        CHECK_TEXT(o[1].u_virtual(i) == o[0].u_virtual(i), ScalarInfo<T>::kName);
      }
    }
  }
  // Valid gains for a, invalid ones for b: a's channel 2 computes again, b's stops.
  a.setLawGains(good);
  b.setLawGains(bad);
  for (int k = 20; k < 30; ++k) {
    const auto o = stepAll(k);
    const auv::ChannelEstimate<T> z{a.observer(2).z1(), a.observer(2).z2(), a.observer(2).z3()};
    const NtsmLaw<T> law(good.ntsm[2]);
    const T want = law.update(z, traj.sample(T(0.05) * T(k)).channel(2));
    CHECK_TEXT(o[1].u_virtual(2) == want, ScalarInfo<T>::kName);
    CHECK_TEXT(want != T(0), ScalarInfo<T>::kName);
    CHECK_TEXT(o[2].u_virtual(2) == T(0), ScalarInfo<T>::kName);
    CHECK_TEXT(o[2].u_virtual(1) == o[0].u_virtual(1), ScalarInfo<T>::kName);
  }
}

// After reset() the controller is a new one: on the same sample it gives the bits of a
// controller just built, whatever it flew before, on its first step and on the two after it.
// Then a sample three periods on (two lost) moves the x channel's observer as one LesoState
// does with the same gains, applied control and gap. For every scalar, Q16.16 included (whose
// step tests the observers' readiness once a step instead of once an observer).
template <class T>
void checkResetIsNewAndGapsArePredicted() {
  using auv::LesoState;
  using auv::sc;
  const ControllerConfig<T> cfg = auv::paperControllerConfig<T>(LawKind::kNtsm);
  TrackingController<T> a(cfg);
  const auto sampleAt = [](int k) {
    return Measurement<T>{sc<T>(10.0 * std::sin(0.02 * k)), sc<T>(10.0 * std::cos(0.02 * k) - 0.5),
                          sc<T>(0.05 * k), sc<T>(0.01), sc<T>(0.3 + 0.01 * k)};
  };
  const auto refAt = [](int k) {
    ReferenceSample<T> r;
    r.r << sc<T>(10.0 * std::sin(0.02 * k)), sc<T>(10.0 * std::cos(0.02 * k)), sc<T>(0.05 * k), sc<T>(0.0),
        sc<T>(0.3 + 0.01 * k);
    r.rd << sc<T>(0.2), sc<T>(-0.1), sc<T>(0.05), sc<T>(0.0), sc<T>(0.01);
    r.rdd.setZero();
    return r;
  };
  for (int k = 0; k < 60; ++k) (void)a.update(sampleAt(k), refAt(k));
  a.reset();
  TrackingController<T> fresh(cfg);
  for (int k = 60; k < 63; ++k) {
    const ControlOutput<T> oa = a.update(sampleAt(k), refAt(k));
    const ControlOutput<T> of = fresh.update(sampleAt(k), refAt(k));
    for (int i = 0; i < 5; ++i) CHECK(oa.u_virtual(i) == of.u_virtual(i));
  }
  // Two samples lost: the next one is three periods on.
  LesoState<T> x = a.observer(0);
  const T u_x = a.appliedVirtualControl()(0);
  const Measurement<T> m = sampleAt(65);
  (void)a.update(m, refAt(65), 3U);
  LesoState<T> one = x;
  x.update(a.observerGains(), m.x_m, u_x, 3U);
  CHECK(x.z1() == a.observer(0).z1());
  CHECK(x.z2() == a.observer(0).z2());
  CHECK(x.z3() == a.observer(0).z3());
  // Not what one period on gives: the gap was predicted.
  one.update(a.observerGains(), m.x_m, u_x, 1U);
  CHECK(!(one.z1() == x.z1()) || !(one.z2() == x.z2()));
}

}  // namespace

TEST_GROUP(TrackingController){};

TEST(TrackingController, ResetIsANewControllerAndGapsArePredictedDouble) {
  checkResetIsNewAndGapsArePredicted<double>();
}
TEST(TrackingController, ResetIsANewControllerAndGapsArePredictedFloat) {
  checkResetIsNewAndGapsArePredicted<float>();
}
TEST(TrackingController, ResetIsANewControllerAndGapsArePredictedQ16) {
  checkResetIsNewAndGapsArePredicted<auv::Fixed<16>>();
}

TEST(TrackingController, AnInvalidLawStopsItsChannelOnlyDouble) { checkAnInvalidLawStopsItsChannelOnly<double>(); }
TEST(TrackingController, AnInvalidLawStopsItsChannelOnlyFloat) { checkAnInvalidLawStopsItsChannelOnly<float>(); }

// NTSM-ADRDC on five exact double integrators with constant disturbances, from 15 m away:
// the LESO is exact for constant x3, so the only residual is the ZOH of U against a
// reference whose acceleration changes by R w^3 h ~ 1.4e-5 m/s^2 per period. Bound after
// 40 s: 1e-4 (m or rad) in every channel, 15x below the paper's steady error on the full
// plant (1.5e-3 m) and 150x below the |rd| h = 1.5e-2 m a one-period lag would cost.
// (Measured: 4e-6 in double, 2e-5 in float.)
TEST(TrackingController, NtsmClosedLoopOnIdealPlantConvergesToHelixDouble) {
  const Vec5d worst = runNtsmOnHelix<double>(80.0, 40.0);
  for (int i = 0; i < 5; ++i) CHECK_TEXT(worst(i) < 1e-4, "double");
}

TEST(TrackingController, NtsmClosedLoopOnIdealPlantConvergesToHelixFloat) {
  const Vec5d worst = runNtsmOnHelix<float>(80.0, 40.0);
  for (int i = 0; i < 5; ++i) CHECK_TEXT(worst(i) < 1e-4, "float");
}

// LADRC, wc = 1 rad/s: closed-loop poles (s + 1)^2, so after 30 s the transient is
// (1 + 30) e^-30 ~ 3e-12 of the initial 2.5; the observer removes the constant d exactly.
// Bound 1e-6 (float: ~10 ulp of 2.5 and the rounding noise of z3 through 1/wc^2: 1e-4).
TEST(TrackingController, LadrcClosedLoopOnIdealPlantSettlesAtSetpointDouble) {
  const Vec5d worst = runLadrcToSetpoint<double>(1.0, 40.0, 30.0);
  for (int i = 0; i < 5; ++i) CHECK_TEXT(worst(i) < 1e-6, "double");
}

TEST(TrackingController, LadrcClosedLoopOnIdealPlantSettlesAtSetpointFloat) {
  const Vec5d worst = runLadrcToSetpoint<float>(1.0, 40.0, 30.0);
  for (int i = 0; i < 5; ++i) CHECK_TEXT(worst(i) < 1e-4, "float");
}

TEST(TrackingController, NonFiniteMeasurementGivesZeroThrustAndNonFiniteStatusDouble) {
  checkNonFiniteMeasurementZeroesOutputAndFlags<double>();
}

TEST(TrackingController, NonFiniteMeasurementGivesZeroThrustAndNonFiniteStatusFloat) {
  checkNonFiniteMeasurementZeroesOutputAndFlags<float>();
}

TEST(TrackingController, NonFiniteVirtualControlGivesZeroThrustAndNonFiniteStatusDouble) {
  checkNonFiniteVirtualControlZeroesOutputAndFlags<double>();
}

TEST(TrackingController, NonFiniteVirtualControlGivesZeroThrustAndNonFiniteStatusFloat) {
  checkNonFiniteVirtualControlZeroesOutputAndFlags<float>();
}

TEST(TrackingController, NonFiniteSampleIsRejectedWithoutLatchingDouble) {
  checkNonFiniteSampleDoesNotLatch<double>();
}

TEST(TrackingController, NonFiniteSampleIsRejectedWithoutLatchingFloat) {
  checkNonFiniteSampleDoesNotLatch<float>();
}

TEST(TrackingController, ResetRecoversAfterNonFiniteMeasurementDouble) {
  checkResetRecoversFromNonFiniteMeasurement<double>();
}

TEST(TrackingController, ResetRecoversAfterNonFiniteMeasurementFloat) {
  checkResetRecoversFromNonFiniteMeasurement<float>();
}

TEST(TrackingController, AppliedThrustFeedsObserversNextPredictionDouble) {
  checkAppliedThrustFeedsObserverPrediction<double>(1e-9);
}

// Float: B tau in float (1e-6 relative) and z differences of O(1e-3) out of z's of O(10).
TEST(TrackingController, AppliedThrustFeedsObserversNextPredictionFloat) {
  checkAppliedThrustFeedsObserverPrediction<float>(1e-5);
}

TEST(TrackingController, ResetReinitialisesObserversWithoutThrustKickDouble) {
  checkResetReinitialisesWithoutKick<double>(1e-12);
}

TEST(TrackingController, ResetReinitialisesObserversWithoutThrustKickFloat) {
  checkResetReinitialisesWithoutKick<float>(1e-5);
}

TEST(TrackingController, ReconfigureIsANewControllerInPlaceDouble) {
  checkReconfigureEqualsNewController<double>(LawKind::kLadrc, LawKind::kNtsm);
  checkReconfigureEqualsNewController<double>(LawKind::kNtsm, LawKind::kPid);
}

TEST(TrackingController, ReconfigureIsANewControllerInPlaceFloat) {
  checkReconfigureEqualsNewController<float>(LawKind::kNtsm, LawKind::kLadrc);
  checkReconfigureEqualsNewController<float>(LawKind::kPid, LawKind::kNtsm);
}

// The controller holds the laws of one family: its gains accessors give the gains it was built
// or updated with for the law in force and zero gains for the others; reconfigure() moves it to
// another family, setLawGains() changes only the family in force.
TEST(TrackingController, TheGainsAccessorsGiveTheLawInForceOnly) {
  ControllerConfig<double> cfg = auv::paperControllerConfig<double>(LawKind::kLadrc);
  TrackingController<double> c(cfg);
  CHECK(LawKind::kLadrc == c.law());
  DOUBLES_EQUAL(cfg.observer_bw_rad_s, c.observerBandwidth(), 0.0);
  for (std::size_t i = 0; i < 5; ++i) {
    DOUBLES_EQUAL(cfg.ladrc[i].wc_rad_s, c.ladrcGains(i).wc_rad_s, 0.0);
    CHECK(cfg.ladrc[i].feed_rate == c.ladrcGains(i).feed_rate);
    CHECK(cfg.ladrc[i].feed_accel == c.ladrcGains(i).feed_accel);
    DOUBLES_EQUAL(0.0, c.ntsmGains(i).beta, 0.0);
  }
  cfg.law = LawKind::kNtsm;
  c.reconfigure(cfg);
  CHECK(LawKind::kNtsm == c.law());
  cfg.ntsm[2].beta *= 2.0;
  cfg.ntsm[2].sigma *= 0.5;
  cfg.ladrc[2].wc_rad_s *= 3.0;
  c.setLawGains(cfg);
  for (std::size_t i = 0; i < 5; ++i) {
    DOUBLES_EQUAL(cfg.ntsm[i].beta, c.ntsmGains(i).beta, 0.0);
    DOUBLES_EQUAL(cfg.ntsm[i].lambda, c.ntsmGains(i).lambda, 0.0);
    DOUBLES_EQUAL(cfg.ntsm[i].j, c.ntsmGains(i).j, 0.0);
    DOUBLES_EQUAL(cfg.ntsm[i].sigma, c.ntsmGains(i).sigma, 0.0);
    DOUBLES_EQUAL(0.0, c.ladrcGains(i).wc_rad_s, 0.0);
  }
  cfg.law = LawKind::kPid;
  c.reconfigure(cfg);
  CHECK_FALSE(c.hasSlidingVariable());
  DOUBLES_EQUAL(0.0, c.ntsmGains(0).beta, 0.0);
  DOUBLES_EQUAL(0.0, c.ladrcGains(0).wc_rad_s, 0.0);
}
