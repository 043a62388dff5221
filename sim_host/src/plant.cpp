// SPDX-License-Identifier: Apache-2.0
#include "auv/sim/plant.hpp"

#include <cmath>

namespace auv::sim {

Vec5d Plant::disturbance(double t_s) const {
  const double a = 1.0 + std::sin(0.05 * t_s);
  const double b = 1.0 + std::cos(0.01 * t_s);
  return {0.02 * p_.m11 * a, 0.02 * p_.m22 * a, 0.02 * p_.m33 * a, 0.01 * p_.m55 * b,
          0.01 * p_.m66 * b};
}

void Plant::derivative(double t_s, const PlantState& s, const Vec5d& tau, PlantState& ds) const {
  const double th = s.eta[3], ps = s.eta[4];
  const double u = s.nu[0], v = s.nu[1], w = s.nu[2], q = s.nu[3], r = s.nu[4];
  const double cth = std::cos(th), sth = std::sin(th), cps = std::cos(ps), sps = std::sin(ps);

  ds.eta[0] = u * cps * cth - v * sps + w * sth * cps + env_.current_north_m_s;
  ds.eta[1] = u * sps * cth + v * cps + w * sth * sps + env_.current_east_m_s;
  ds.eta[2] = -u * sth + w * cth;
  ds.eta[3] = q;
  ds.eta[4] = r / cth;

  Vec5d d{};
  if (env_.disturbance_scale != 0.0) {
    d = disturbance(t_s);
    for (double& di : d) di *= env_.disturbance_scale;
  }
  const double d11 = p_.d11_lin + p_.d11_quad * std::fabs(u);
  const double d22 = p_.d22_lin + p_.d22_quad * std::fabs(v);
  const double d33 = p_.d33_lin + p_.d33_quad * std::fabs(w);
  const double d55 = p_.d55_lin + p_.d55_quad * std::fabs(q);
  const double d66 = p_.d66_lin + p_.d66_quad * std::fabs(r);
  ds.nu[0] = (p_.m22 * v * r - p_.m33 * w * q - d11 * u + tau[0] + d[0]) / p_.m11;
  ds.nu[1] = (-p_.m11 * u * r - d22 * v + tau[1] + d[1]) / p_.m22;
  ds.nu[2] = (p_.m11 * u * q - d33 * w + tau[2] + d[2]) / p_.m33;
  ds.nu[3] = ((p_.m33 - p_.m11) * u * w - d55 * q + tau[3] + d[3]) / p_.m55;
  ds.nu[4] = ((p_.m11 - p_.m22) * u * v - d66 * r + tau[4] + d[4]) / p_.m66;
}

namespace {

// eta'' = J(eta) nu' + J'(eta, nu) nu for the kinematics of derivative(). The first term is the
// rotation of a body acceleration into the channels (the B map of decoupling.hpp without the
// inertia); the second, with_rates, the terms of the turning frame. The current is constant and
// drops out.
Vec5d channelAcceleration(const PlantState& s, const Vec5d& nu_dot, bool with_rates) {
  const double th = s.eta[3], ps = s.eta[4];
  const double cth = std::cos(th), sth = std::sin(th), cps = std::cos(ps), sps = std::sin(ps);
  const double du = nu_dot[0], dv = nu_dot[1], dw = nu_dot[2];
  Vec5d a{cps * cth * du - sps * dv + cps * sth * dw, sps * cth * du + cps * dv + sps * sth * dw,
          -sth * du + cth * dw, nu_dot[3], nu_dot[4] / cth};
  if (!with_rates) return a;
  const double u = s.nu[0], v = s.nu[1], w = s.nu[2], r = s.nu[4];
  const double th_dot = s.nu[3], ps_dot = r / cth;
  a[0] += u * (-sps * ps_dot * cth - cps * sth * th_dot) - v * cps * ps_dot +
          w * (cps * cth * th_dot - sps * sth * ps_dot);
  a[1] += u * (cps * ps_dot * cth - sps * sth * th_dot) - v * sps * ps_dot +
          w * (sps * cth * th_dot + cps * sth * ps_dot);
  a[2] += -u * cth * th_dot - w * sth * th_dot;
  a[4] += r * sth * th_dot / (cth * cth);
  return a;
}

}  // namespace

ChannelTruth Plant::channelTruth(double t_s, const PlantState& s) const {
  ChannelTruth out;
  PlantState ds;
  derivative(t_s, s, Vec5d{}, ds);  // without thrust: B tau is all the thrust contributes
  out.total = channelAcceleration(s, ds.nu, true);
  if (env_.disturbance_scale != 0.0) {
    const Vec5d d = disturbance(t_s);
    const double m[5] = {p_.m11, p_.m22, p_.m33, p_.m55, p_.m66};
    Vec5d d_per_inertia{};
    for (int i = 0; i < 5; ++i) d_per_inertia[i] = d[i] * env_.disturbance_scale / m[i];
    out.w = channelAcceleration(s, d_per_inertia, false);
  }
  return out;
}

void Plant::stepRk4(double t_s, double dt_s, const Vec5d& tau, PlantState& s) const {
  PlantState k1, k2, k3, k4, tmp;
  auto axpy = [](const PlantState& x, double a, const PlantState& k, PlantState& out) {
    for (int i = 0; i < 5; ++i) {
      out.eta[i] = x.eta[i] + a * k.eta[i];
      out.nu[i] = x.nu[i] + a * k.nu[i];
    }
  };
  derivative(t_s, s, tau, k1);
  axpy(s, 0.5 * dt_s, k1, tmp);
  derivative(t_s + 0.5 * dt_s, tmp, tau, k2);
  axpy(s, 0.5 * dt_s, k2, tmp);
  derivative(t_s + 0.5 * dt_s, tmp, tau, k3);
  axpy(s, dt_s, k3, tmp);
  derivative(t_s + dt_s, tmp, tau, k4);
  for (int i = 0; i < 5; ++i) {
    s.eta[i] += dt_s / 6.0 * (k1.eta[i] + 2 * k2.eta[i] + 2 * k3.eta[i] + k4.eta[i]);
    s.nu[i] += dt_s / 6.0 * (k1.nu[i] + 2 * k2.nu[i] + 2 * k3.nu[i] + k4.nu[i]);
  }
}

}  // namespace auv::sim
