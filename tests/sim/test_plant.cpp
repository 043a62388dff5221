// SPDX-License-Identifier: Apache-2.0
// The 5-DOF plant (sim_host/src/plant.cpp) against closed forms: terminal speeds from the
// damping law of docs/design.md section 1, the energy balance of the rigid-body coupling, and the
// order of its RK4 integrator.
#include <cmath>

#include "auv/sim/plant.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::sim::Environment;
using auv::sim::Plant;
using auv::sim::PlantParams;
using auv::sim::PlantState;
using auv::sim::Vec5d;

// Speed v with (lin + quad |v|) v = f: quad v^2 + lin v - |f| = 0, positive root, sign of f.
double terminalSpeed(double lin, double quad, double f) {
  const double a = std::fabs(f);
  return std::copysign((-lin + std::sqrt(lin * lin + 4 * quad * a)) / (2 * quad), f);
}

PlantState simulate(const Plant& p, PlantState s, const Vec5d& tau, double t_end, double dt) {
  const long n = std::lround(t_end / dt);
  for (long k = 0; k < n; ++k) p.stepRk4(static_cast<double>(k) * dt, dt, tau, s);
  return s;
}

double kinetic(const PlantParams& p, const PlantState& s) {
  const double m[5] = {p.m11, p.m22, p.m33, p.m55, p.m66};
  double e = 0;
  for (int i = 0; i < 5; ++i) e += 0.5 * m[i] * s.nu[i] * s.nu[i];
  return e;
}

// Power dissipated by the damping, sum d_ii(nu_i) nu_i^2 (docs/design.md section 1, Table 1).
double dissipation(const PlantParams& p, const PlantState& s) {
  const double lin[5] = {p.d11_lin, p.d22_lin, p.d33_lin, p.d55_lin, p.d66_lin};
  const double quad[5] = {p.d11_quad, p.d22_quad, p.d33_quad, p.d55_quad, p.d66_quad};
  double w = 0;
  for (int i = 0; i < 5; ++i)
    w += (lin[i] + quad[i] * std::fabs(s.nu[i])) * s.nu[i] * s.nu[i];
  return w;
}

}  // namespace

TEST_GROUP(Plant){};

// Time constant m11 / (70 + 200 u) ~ 1 s; after 60 s the transient is e^-60 of the initial
// speed: the settled speed is the root of the damping law to rounding. Bound 1e-6 (as asked;
// the residual is ~1e-15).
TEST(Plant, ConstantSurgeForceSettlesAtSpeedWhereForceBalancesDamping) {
  const Plant plant(PlantParams{}, Environment{});
  for (double f : {100.0, 20.0, -60.0}) {
    const PlantState s = simulate(plant, PlantState{}, Vec5d{f, 0, 0, 0, 0}, 60.0, 0.01);
    DOUBLES_EQUAL(terminalSpeed(70, 100, f), s.nu[0], 1e-6);
    for (int i = 1; i < 5; ++i) DOUBLES_EQUAL(0.0, s.nu[i], 1e-12);
    // Straight north at that speed.
    DOUBLES_EQUAL(0.0, s.eta[1], 1e-12);
  }
}

// m66 / (50 + 200 r) ~ 0.8 s.
TEST(Plant, ConstantYawTorqueSettlesAtRateWhereTorqueBalancesDamping) {
  const Plant plant(PlantParams{}, Environment{});
  for (double tq : {20.0, 5.0, -35.0}) {
    const PlantState s = simulate(plant, PlantState{}, Vec5d{0, 0, 0, 0, tq}, 60.0, 0.01);
    const double r = terminalSpeed(50, 100, tq);
    DOUBLES_EQUAL(r, s.nu[4], 1e-6);
    // psi' = r / cos(theta) with theta = 0: psi grows at r; position stays put.
    DOUBLES_EQUAL(0.0, s.eta[0], 1e-12);
    DOUBLES_EQUAL(0.0, s.nu[0], 1e-12);
  }
  // Heave and pitch the same way with their own damping, one at a time (together they
  // couple into surge through -m33 w q).
  const PlantState sw = simulate(plant, PlantState{}, Vec5d{0, 0, 40, 0, 0}, 60.0, 0.01);
  DOUBLES_EQUAL(terminalSpeed(100, 100, 40), sw.nu[2], 1e-6);
  const PlantState sq = simulate(plant, PlantState{}, Vec5d{0, 0, 0, 10, 0}, 60.0, 0.01);
  DOUBLES_EQUAL(terminalSpeed(50, 100, 10), sq.nu[3], 1e-6);
}

// With tau = 0 and no disturbance, the coupling terms of (2) do no work (their sum of
// m_ii nu_i nu_i' cancels identically), so dE/dt = -sum d_ii nu_i^2 < 0: the kinetic energy
// falls at every step, and each step's drop matches the trapezoidal integral of the
// dissipation P: error dt^3 / 12 |P''| per step, |P''| taken from the second difference of
// P around the step (factor 2 margin), plus 1e-9 J for RK4's own O(dt^5) and rounding.
TEST(Plant, KineticEnergyDecreasesMonotonicallyAtDissipationRateWithoutThrust) {
  const PlantParams pp;
  const Plant plant(pp, Environment{});
  PlantState s;
  s.nu = {1.2, -0.6, 0.4, 0.3, -0.5};
  s.eta = {0, 0, 0, 0.2, 1.0};
  const double dt = 0.01;
  double e_prev = kinetic(pp, s);
  double p_prev = dissipation(pp, s);
  const double e0 = e_prev;
  double de_prev = 0, p_prevprev = 0;
  for (int k = 0; k < 2000; ++k) {
    plant.stepRk4(k * dt, dt, Vec5d{}, s);
    const double e = kinetic(pp, s);
    const double p = dissipation(pp, s);
    CHECK(e < e_prev);
    if (k >= 1) {
      // Check the previous step, now that P on both sides of it is known.
      const double p2 = std::fabs(p - 2 * p_prev + p_prevprev) / (dt * dt);
      DOUBLES_EQUAL(-(p_prevprev + p_prev) / 2 * dt, de_prev,
                    2 * dt * dt * dt / 12 * p2 + 1e-9);
    }
    de_prev = e - e_prev;
    p_prevprev = p_prev;
    e_prev = e;
    p_prev = p;
  }
  CHECK(e_prev < 1e-3 * e0);
}

// Classical RK4: global error C dt^4, so the differences between runs at dt, dt/2, dt/4 shrink
// by 2^4 = 16. Checked on a smooth nonlinear case (all velocities stay positive, so |v| is
// smooth), with disturbance and current: ratio within [14, 18].
TEST(Plant, Rk4ErrorFallsSixteenfoldWhenStepIsHalved) {
  Environment env;
  env.current_north_m_s = 0.25;
  env.current_east_m_s = 0.25;
  env.disturbance_scale = 1.0;
  const Plant plant(PlantParams{}, env);
  PlantState s0;
  s0.nu = {0.8, 0.3, 0.2, 0.1, 0.2};
  s0.eta = {0, 0, 0, 0.1, 0.3};
  const Vec5d tau{150, 40, 30, 8, 12};
  const double t_end = 4.0;
  const PlantState a = simulate(plant, s0, tau, t_end, 0.2);
  const PlantState b = simulate(plant, s0, tau, t_end, 0.1);
  const PlantState c = simulate(plant, s0, tau, t_end, 0.05);
  double dab = 0, dbc = 0;
  for (int i = 0; i < 5; ++i) {
    dab = std::fmax(dab, std::fabs(a.nu[i] - b.nu[i]) + std::fabs(a.eta[i] - b.eta[i]));
    dbc = std::fmax(dbc, std::fabs(b.nu[i] - c.nu[i]) + std::fabs(b.eta[i] - c.eta[i]));
  }
  CHECK(dbc > 0);
  const double ratio = dab / dbc;
  CHECK(ratio > 14.0 && ratio < 18.0);
  for (int i = 0; i < 5; ++i) CHECK(c.nu[i] > 0);
}

// The paper's disturbance (docs/design.md section 1) and that scale 0 switches it off.
TEST(Plant, DisturbanceIsThePapersBoundedSignal) {
  const PlantParams pp;
  const Plant plant(pp, Environment{});
  for (double t : {0.0, 10.0, 31.4, 100.0}) {
    const Vec5d d = plant.disturbance(t);
    const double a = 1 + std::sin(0.05 * t), b = 1 + std::cos(0.01 * t);
    DOUBLES_EQUAL(0.02 * 215 * a, d[0], 1e-12);
    DOUBLES_EQUAL(0.02 * 265 * a, d[1], 1e-12);
    DOUBLES_EQUAL(0.02 * 265 * a, d[2], 1e-12);
    DOUBLES_EQUAL(0.01 * 80 * b, d[3], 1e-12);
    DOUBLES_EQUAL(0.01 * 80 * b, d[4], 1e-12);
  }
  PlantState s, ds;
  plant.derivative(3.0, s, Vec5d{}, ds);
  for (int i = 0; i < 5; ++i) DOUBLES_EQUAL(0.0, ds.nu[i], 0);
  Environment env;
  env.disturbance_scale = 1.0;
  const Plant disturbed(pp, env);
  disturbed.derivative(3.0, s, Vec5d{}, ds);
  DOUBLES_EQUAL(0.02 * (1 + std::sin(0.15)), ds.nu[0], 1e-12);  // d_u / m11
}
