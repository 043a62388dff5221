// SPDX-License-Identifier: Apache-2.0
// Third-order linear extended state observer (LESO) of one channel, discretised with a
// zero-order hold in the "current observer" form (Miklosovic, Radke, Gao 2006).
//
// Channel model: x1' = x2, x2' = x3 + u, x3' = h(t), y = x1, where u is the virtual control
// (docs/design.md section 2, b0 = 1) and x3 the channel's total disturbance.
//
// Each update(y_k, u_{k-1}) first predicts the state over the last period with the exact ZOH
// transition (u and x3 held over the period), then corrects it with the measurement y_k taken at
// the same instant. The estimate therefore refers to t_k, the instant at which the control law
// pairs it with the reference r(t_k): no one-period lag as with forward Euler (docs/design.md section 3).
//
// Gains: the error dynamics e_{k+1} = (I - L H) Phi e_k have all three poles at
// beta = exp(-w0 h), the ZOH image of the continuous observer's triple pole at -w0:
//   l1 = 1 - beta^3,  l2 = 3 (1 - beta)^2 (1 + beta) / (2 h),  l3 = (1 - beta)^3 / h^2.
#pragma once

#include "auv/core/scalar.hpp"

namespace auv {

template <class T>
struct LesoGains {
  T h_s;          ///< sample period, s (> 0)
  T half_h2_s2;   ///< h^2 / 2
  T l1, l2, l3;   ///< correction gains (dimensionless, 1/s, 1/s^2)
};

/// Gains for observer bandwidth w0 (rad/s, > 0) and period h (s, > 0).
/// Bad input (non-positive w0 or h) is a contract violation: assert, then a period of 1 s and
/// bandwidth 1 rad/s are used so that the observer stays finite.
template <class T>
LesoGains<T> lesoGainsZoh(T w0_rad_s, T h_s) {
  using M = Math<T>;
  AUV_ASSERT(w0_rad_s > T(0) && h_s > T(0));
  if (!(w0_rad_s > T(0)) || !(h_s > T(0))) {
    w0_rad_s = T(1);
    h_s = T(1);
  }
  const T beta = M::exp(-(w0_rad_s * h_s));
  const T one_m = T(1) - beta;
  LesoGains<T> g{};
  g.h_s = h_s;
  g.half_h2_s2 = h_s * h_s / T(2);
  g.l1 = T(1) - beta * beta * beta;
  g.l2 = T(3) * one_m * one_m * (T(1) + beta) / (T(2) * h_s);
  g.l3 = one_m * one_m * one_m / (h_s * h_s);
  return g;
}

template <class T>
class Leso {
 public:
  explicit Leso(const LesoGains<T>& gains) : g_(gains) {}

  /// Forget the state; the next update() initialises z = [y, 0, 0] from its measurement.
  void reset() { initialised_ = false; }

  /// Initialise from a measurement: z = [y, 0, 0].
  void resetTo(T y) {
    z1_ = y;
    z2_ = T(0);
    z3_ = T(0);
    initialised_ = true;
  }

  /// One sample: y = measured output at t_k, u_applied = virtual control that was actually
  /// applied over [t_{k-1}, t_k) (after any saturation). On the first call after reset() the
  /// state is initialised from y and u_applied is ignored.
  void update(T y, T u_applied) {
    if (!initialised_) {
      resetTo(y);
      return;
    }
    const T a = z3_ + u_applied;
    const T p1 = z1_ + g_.h_s * z2_ + g_.half_h2_s2 * a;
    const T p2 = z2_ + g_.h_s * a;
    const T innovation = y - p1;
    z1_ = p1 + g_.l1 * innovation;
    z2_ = p2 + g_.l2 * innovation;
    z3_ = z3_ + g_.l3 * innovation;
  }

  bool initialised() const { return initialised_; }
  T z1() const { return z1_; }  ///< output estimate at t_k
  T z2() const { return z2_; }  ///< rate estimate at t_k
  T z3() const { return z3_; }  ///< total-disturbance estimate at t_k
  const LesoGains<T>& gains() const { return g_; }

 private:
  LesoGains<T> g_;
  T z1_{0}, z2_{0}, z3_{0};
  bool initialised_{false};
};

}  // namespace auv
