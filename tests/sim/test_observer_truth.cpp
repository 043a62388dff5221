// SPDX-License-Identifier: Apache-2.0
// The observer columns of auv-sim (docs/usage.md "Observer columns"): the plant's truth in the
// channel coordinates (Plant::channelTruth) against the kinematics and the controller's own B
// map, and each channel's z3 against that truth on the paper's disturbed case, with a bound
// derived from the observer (its gains, the bus's resolution), not copied from a run.
#include <cmath>
#include <string>

#include "auv/core/decoupling.hpp"
#include "auv/core/leso.hpp"
#include "auv/core/protocol.hpp"
#include "auv/sim/plant.hpp"
#include "auv/sim/run.hpp"
#include "auv/sim/scenario.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::sim::ChannelTruth;
using auv::sim::Environment;
using auv::sim::Plant;
using auv::sim::PlantParams;
using auv::sim::PlantState;
using auv::sim::Vec5d;

// A state away from every special case: moving in all five degrees of freedom, pitched and
// turned so that each rotation entry and each rate term of the kinematics is non-zero.
PlantState movingState() {
  PlantState s;
  s.eta = {3.0, -2.0, 1.5, 0.35, 0.9};
  s.nu = {0.6, -0.25, 0.15, 0.08, -0.12};
  return s;
}

Environment disturbed() {
  Environment e;
  e.current_north_m_s = 0.25;
  e.current_east_m_s = 0.25;
  e.disturbance_scale = 1.0;
  return e;
}

auv::VehicleInertia<double> inertiaOf(const PlantParams& p) { return {p.m11, p.m22, p.m33, p.m55, p.m66}; }

// The B map of the controller (decoupling.hpp) at the plant's attitude, without the pitch guard.
Vec5d channelsOf(const Vec5d& force, const PlantState& s, const PlantParams& p) {
  const auv::Attitude<double> a = auv::makeAttitude(s.eta[3], s.eta[4], 1.5);
  auv::Vec5<double> f;
  for (int i = 0; i < 5; ++i) f(i) = force[static_cast<std::size_t>(i)];
  const auv::Vec5<double> u = auv::virtualFromThrust(f, a, inertiaOf(p));
  return {u(0), u(1), u(2), u(3), u(4)};
}

}  // namespace

TEST_GROUP(ChannelTruth){};

// f + w is eta'' - B tau: the channel acceleration, by central differences of the kinematics
// along the plant's own RK4 trajectory, minus what the thrust contributes through B. The
// difference quotient's error is O(dt^2) (about 1e-10 here); 1e-7 m/s^2 is far below both it
// and the observer figures (1e-3) and far above rounding.
TEST(ChannelTruth, TotalIsChannelAccelerationMinusTheThrustsThroughB) {
  const PlantParams p;
  const Plant plant(p, disturbed());
  const Vec5d tau = {120.0, -60.0, 40.0, 15.0, -10.0};
  const double t = 37.0, dt = 1e-4;
  const PlantState s0 = movingState();
  PlantState fwd = s0, back = s0;
  plant.stepRk4(t, dt, tau, fwd);
  plant.stepRk4(t, -dt, tau, back);
  PlantState d_fwd, d_back;
  plant.derivative(t + dt, fwd, tau, d_fwd);
  plant.derivative(t - dt, back, tau, d_back);
  const Vec5d b_tau = channelsOf(tau, s0, p);
  const ChannelTruth truth = plant.channelTruth(t, s0);
  for (std::size_t i = 0; i < 5; ++i) {
    const double eta_dd = (d_fwd.eta[i] - d_back.eta[i]) / (2 * dt);
    DOUBLES_EQUAL(eta_dd - b_tau[i], truth.total[i], 1e-7);
  }
}

// w is the paper's d(t) through the controller's B map at the plant's attitude (d over each
// channel's inertia, rotated into the channels), and the part of f + w that d makes: the total
// with the disturbance minus the total without it, in the same state.
TEST(ChannelTruth, DisturbanceIsBTimesDAndThePartOfTheTotalItMakes) {
  const PlantParams p;
  const Plant plant(p, disturbed());
  Environment calm = disturbed();
  calm.disturbance_scale = 0.0;
  const Plant undisturbed(p, calm);
  const double t = 61.0;
  const PlantState s = movingState();
  const Vec5d bd = channelsOf(plant.disturbance(t), s, p);
  const ChannelTruth with = plant.channelTruth(t, s);
  const ChannelTruth without = undisturbed.channelTruth(t, s);
  double norm2 = 0;
  for (std::size_t i = 0; i < 5; ++i) {
    DOUBLES_EQUAL(bd[i], with.w[i], 1e-15);
    DOUBLES_EQUAL(with.total[i] - without.total[i], with.w[i], 1e-15);
    DOUBLES_EQUAL(0.0, without.w[i], 0.0);
    norm2 += with.w[i] * with.w[i];
  }
  CHECK(std::sqrt(norm2) > 0.01);  // the case is not trivially zero (d is 1 to 4 % of g here)
}

// z3 follows the true total disturbance f + w.
//
// The bound, per channel, from the observer's linear error dynamics (the virtual control enters
// plant and observer alike, so the estimation error is driven by the total disturbance's change
// and by the measurement's error only):
//   RMS(z3 - (f + w)) <= kMargin * (K_lag RMS(d(f + w)/dt) + G_noise LSB / sqrt(12))
// K_lag (s): the discrete observer's steady z3 error per unit slope of a ramp disturbance,
// measured on the Leso itself (continuous-time limit 3 / w0). G_noise (1/s^2): the RMS gain
// from a white measurement error to z3 (the root-sum-square of z3's impulse response), times
// the RMS of the bus's rounding to its LSB (protocol.hpp). kMargin = 1.5 covers what the
// linear model leaves out: the change of B(theta, psi) within a period, and rounding errors
// that are not quite white.
//
// And the requirement: after the observers converge, each translational z3 resolves the
// paper's disturbance w to within a quarter of its RMS (kRequiredFractionOfW), i.e. the
// feedback cancels at least three quarters of the disturbance the plant really applied.
namespace {

constexpr double kMargin = 1.5;
constexpr double kRequiredFractionOfW = 0.25;

struct ObserverBound {
  double k_lag_s;
  double noise_gain_per_s2;
};

ObserverBound observerBound(double w0_rad_s, double h_s) {
  const auv::LesoGains<double> g = auv::lesoGainsZoh<double>(w0_rad_s, h_s);
  ObserverBound b{};
  // Ramp disturbance F = t (y = t^3 / 6, U = 0): the error settles within a few 1/(w0 h)
  // samples; 400 samples are 20 s at the paper's period, 300 time constants.
  auv::Leso<double> ramp(g);
  double e3 = 0;
  for (int k = 0; k <= 400; ++k) {
    const double t = k * h_s;
    ramp.update(t * t * t / 6.0, 0.0);
    e3 = t - ramp.z3();
  }
  b.k_lag_s = e3;
  auv::Leso<double> impulse(g);
  impulse.update(0.0, 0.0);  // initialised at rest
  double sum2 = 0;
  for (int k = 0; k <= 400; ++k) {
    impulse.update(k == 0 ? 1.0 : 0.0, 0.0);
    sum2 += impulse.z3() * impulse.z3();
  }
  b.noise_gain_per_s2 = std::sqrt(sum2);
  return b;
}

auv::sim::Scenario disturbedScenario() {
  auv::sim::Scenario sc;
  std::string err;
  CHECK_TEXT(auv::sim::loadScenario(std::string(AUV_TEST_SCENARIO_DIR) + "/paper-disturbed.scn", sc, err),
             err.c_str());
  return sc;
}

void checkZ3FollowsTheTruth(auv::LawKind law, auv::sim::ScalarKind scalar) {
  const auv::sim::Scenario sc = disturbedScenario();
  const auv::sim::CaseResult r = auv::sim::runCase(sc, law, scalar);
  CHECK(r.status == auv::sim::RunStatus::kOk);
  CHECK(r.controller_recorded);
  const ObserverBound b = observerBound(sc.observer_bandwidth_rad_s, sc.control_period_s);
  // The continuous observer's 3 / w0 and the discrete one agree to within the discretisation.
  CHECK(b.k_lag_s > 0.5 * 3.0 / sc.observer_bandwidth_rad_s && b.k_lag_s < 3.0 * 3.0 / sc.observer_bandwidth_rad_s);
  const double lsb[5] = {auv::proto::kPositionLsbM, auv::proto::kPositionLsbM, auv::proto::kPositionLsbM,
                         auv::proto::kAngleLsbRad, auv::proto::kAngleLsbRad};
  const auv::sim::ObserverFigures o = auv::sim::observerFigures(r);
  CHECK(o.samples > 1000);
  for (std::size_t c = 0; c < 5; ++c) {
    // RMS of the truth's rate of change over the same rows (central differences).
    double s2 = 0;
    std::size_t n = 0;
    for (std::size_t k = 1; k + 1 < r.rows.size(); ++k) {
      if (r.rows[k].t_s < o.from_s) continue;
      const double rate =
          (r.rows[k + 1].f_total[c] - r.rows[k - 1].f_total[c]) / (r.rows[k + 1].t_s - r.rows[k - 1].t_s);
      s2 += rate * rate;
      ++n;
    }
    const double rms_rate = std::sqrt(s2 / static_cast<double>(n));
    const double bound = kMargin * (b.k_lag_s * rms_rate + b.noise_gain_per_s2 * lsb[c] / std::sqrt(12.0));
    const std::string what = std::string(auv::sim::kChannelNames[c]) + ": RMS(z3 - (f + w)) " +
                             std::to_string(o.rms_z3_minus_f[c]) + ", bound " + std::to_string(bound) +
                             ", RMS(w) " + std::to_string(o.rms_w[c]);
    CHECK_TEXT(std::isfinite(o.rms_z3_minus_f[c]), what.c_str());
    CHECK_TEXT(o.rms_z3_minus_f[c] <= bound, what.c_str());
    if (c < 3) CHECK_TEXT(o.rms_z3_minus_f[c] <= kRequiredFractionOfW * o.rms_w[c], what.c_str());
  }
}

}  // namespace

TEST_GROUP(ObserverFollowsTruth){};

TEST(ObserverFollowsTruth, NtsmOnTheDisturbedCase) {
  checkZ3FollowsTheTruth(auv::LawKind::kNtsm, auv::sim::ScalarKind::kDouble);
}

TEST(ObserverFollowsTruth, LadrcOnTheDisturbedCase) {
  checkZ3FollowsTheTruth(auv::LawKind::kLadrc, auv::sim::ScalarKind::kDouble);
}

// The same bound in Q16.16: its resolution (1.5e-5) is far below the bus's rounding in z3.
TEST(ObserverFollowsTruth, NtsmInFixedPointOnTheDisturbedCase) {
  checkZ3FollowsTheTruth(auv::LawKind::kNtsm, auv::sim::ScalarKind::kFixed);
}

// Without the controller's state (auv-plant's rows), the figures say so: NaN, not zero.
TEST(ObserverFollowsTruth, FiguresWithoutTheControllersStateAreNotANumber) {
  auv::sim::CaseResult r = auv::sim::runCase(disturbedScenario(), auv::LawKind::kNtsm, auv::sim::ScalarKind::kDouble);
  r.controller_recorded = false;
  const auv::sim::ObserverFigures o = auv::sim::observerFigures(r);
  for (std::size_t c = 0; c < 5; ++c) {
    CHECK(std::isnan(o.rms_z3_minus_f[c]));
    CHECK(std::isnan(o.rms_z3_minus_w[c]));
    CHECK(o.rms_w[c] > 0.0);
  }
}
