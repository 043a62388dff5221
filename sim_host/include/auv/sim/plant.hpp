// SPDX-License-Identifier: Apache-2.0
// The 5-DOF AUV plant of docs/design.md section 1 in double precision, for the host simulator.
#pragma once

#include <array>

namespace auv::sim {

using Vec5d = std::array<double, 5>;

struct PlantParams {
  double m11 = 215, m22 = 265, m33 = 265, m55 = 80, m66 = 80;  // Table 1
  // Damping d_ii = lin + quad |velocity| (Table 1).
  double d11_lin = 70, d11_quad = 100;
  double d22_lin = 100, d22_quad = 200;
  double d33_lin = 100, d33_quad = 100;
  double d55_lin = 50, d55_quad = 100;
  double d66_lin = 50, d66_quad = 100;
};

/// The environment of the disturbed case: a constant inertial current carried into xdot and
/// ydot, and the paper's bounded disturbances d(t) scaled by disturbance_scale (1 = the paper,
/// 0 = none).
struct Environment {
  double current_north_m_s = 0;
  double current_east_m_s = 0;
  double disturbance_scale = 0;
};

struct PlantState {
  Vec5d eta{};  ///< x, y, z (m), theta, psi (rad); psi continuous (not wrapped)
  Vec5d nu{};   ///< u, v, w (m/s), q, r (rad/s)
};

/// The truth the channel observers estimate, in the decoupled channel coordinates of
/// docs/design.md section 2 (eta_i'' = f_i + w_i + U_i, U = B(theta, psi) tau), per channel
/// x, y, z (m/s^2), theta, psi (rad/s^2).
struct ChannelTruth {
  /// w = B(theta, psi) d: the disturbance d(t) the plant applied (scaled as configured), mapped
  /// through the plant's inertia and its true attitude; the paper's d over each channel's
  /// inertia, rotated from the body into the inertial channels.
  Vec5d w{};
  /// f + w = eta'' - B tau: every acceleration of the channel not produced by the thrust
  /// (coupling, damping, w); what the LESO's z3 estimates. Independent of tau.
  Vec5d total{};
};

class Plant {
 public:
  Plant(const PlantParams& p, const Environment& env) : p_(p), env_(env) {}

  /// The paper's bounded disturbance at time t (N, N, N, N m, N m), before scaling.
  Vec5d disturbance(double t_s) const;

  /// State derivative under thrust tau at time t.
  void derivative(double t_s, const PlantState& s, const Vec5d& tau, PlantState& ds) const;

  /// The channel-coordinate disturbance and total disturbance at time t in state s (the pitch is
  /// used as it is: finite for |theta| < 90 deg, the plant's own singularity).
  ChannelTruth channelTruth(double t_s, const PlantState& s) const;

  /// One classical RK4 step of dt_s with tau held constant (zero-order hold).
  void stepRk4(double t_s, double dt_s, const Vec5d& tau, PlantState& s) const;

  const PlantParams& params() const { return p_; }
  const Environment& environment() const { return env_; }

 private:
  PlantParams p_;
  Environment env_;
};

}  // namespace auv::sim
