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

#include <cstdint>

#include "auv/core/scalar.hpp"

namespace auv {

template <class T>
struct LesoGains {
  T h_s;          ///< sample period, s (> 0)
  T half_h2_s2;   ///< h^2 / 2
  T l1, l2, l3;   ///< correction gains (dimensionless, 1/s, 1/s^2)
};

/// Below this w0 h the gains are formed from x = w0 h in the precise coefficient type
/// Math<T>::Coef (Q3.28 for fixed point, whose range is |c| < 8); from it on, beta < 0.02 and
/// every intermediate is O(1), so T's own precision is enough.
inline constexpr int kLesoPreciseWhMax = 4;

/// Gains for observer bandwidth w0 (rad/s, > 0) and period h (s, > 0, as a precise
/// coefficient: Math<T>::Coef, T itself for IEEE types).
/// Computed at start-up with every small intermediate in Math<T>::Coef: beta, 1 - beta and
/// (1 - beta) / x with x = w0 h, so that l2 = 3 w0 (a/x) a (1 + beta) / 2 and
/// l3 = w0^2 (a/x)^2 a (a = 1 - beta) keep their relative precision down to h = 1 ms. (In
/// Q16.16 h^2 = 4e-6 at h = 2 ms is 0.26 LSB and (1 - beta)^3 two LSB: the direct formula
/// divided 2 LSB by 0.) The caller keeps l3 = w0^2 (a/x)^2 a below T's range (for Q16.16, the
/// host checks them in sim_host/include/auv/sim/scenario_limits.hpp).
/// Bad input (non-positive w0 or h) is a contract violation: assert, then a period of 1 s and
/// bandwidth 1 rad/s are used so that the observer stays finite.
template <class T>
LesoGains<T> lesoGainsZoh(T w0_rad_s, typename Math<T>::Coef h_s) {
  using M = Math<T>;
  using C = typename M::Coef;
  using MC = Math<C>;
  AUV_ASSERT(w0_rad_s > T(0) && h_s > C(0));
  if (!(w0_rad_s > T(0)) || !(h_s > C(0))) {
    w0_rad_s = T(1);
    h_s = C(1);
  }
  LesoGains<T> g{};
  g.h_s = M::mulCoef(T(1), h_s);
  g.half_h2_s2 = M::mulCoef(T(1), M::coefMul(h_s, h_s) / C(2));
  const T x_t = M::mulCoef(w0_rad_s, h_s);
  if (x_t < T(kLesoPreciseWhMax)) {
    const C x = M::coefScale(h_s, w0_rad_s);
    const C beta = MC::exp(-x);
    const C a = C(1) - beta;
    const C r = a / x;  // (1 - beta) / (w0 h), in (0, 1]
    g.l1 = M::mulCoef(T(1), C(1) - beta * beta * beta);
    g.l2 = M::mulCoef(w0_rad_s, C(3) * r * a * (C(1) + beta) / C(2));
    g.l3 = w0_rad_s * M::mulCoef(w0_rad_s, r * r * a);
  } else {
    const T beta = M::exp(-x_t);
    const T a = T(1) - beta;
    const T q = (w0_rad_s * a) / x_t;  // (1 - beta) / h, formed from O(w0) and O(1) terms
    g.l1 = T(1) - beta * beta * beta;
    g.l2 = q * (T(3) * a * (T(1) + beta) / T(2));
    g.l3 = q * q * a;
  }
  return g;
}

/// The state of one channel's observer, without its gains: a controller of five channels keeps
/// one LesoGains for all of them (they share w0 and h) and passes it to every call. Each call
/// takes the gains `g` the state was built with; passing other gains is allowed (the next
/// prediction uses them) and is what a change of bandwidth does.
template <class T>
class LesoState {
 public:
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
  void update(const LesoGains<T>& g, T y, T u_applied) {
    if (!initialised_) {
      resetTo(y);
      return;
    }
    updateInitialised(g, y, u_applied);
  }

  /// update() of an observer already initialised (initialised() true; otherwise z is whatever
  /// the state held): for a caller that knows it of several observers at once.
  void updateInitialised(const LesoGains<T>& g, T y, T u_applied) {
    const T a = z3_ + u_applied;
    const T p1 = z1_ + g.h_s * z2_ + g.half_h2_s2 * a;
    const T p2 = z2_ + g.h_s * a;
    correct(g, y, p1, p2);
  }

  /// As update(), for a sample taken `periods` periods after the last one (periods >= 1; a
  /// sample was lost, or an outage was bridged): the exact ZOH prediction over periods * h with
  /// u_applied and z3 held, then the usual correction. periods == 1 is update() bit for bit;
  /// periods == 0 corrects without predicting (the state already refers to the sample's time).
  void update(const LesoGains<T>& g, T y, T u_applied, std::uint32_t periods) {
    if (periods == 1U || !initialised_) {
      update(g, y, u_applied);
      return;
    }
    if (periods > 1U) predict(g, u_applied, periods);
    correct(g, y, z1_, z2_);
  }

  /// Prediction only, over `periods` periods with u_applied and z3 held (no measurement): the
  /// state then refers to `periods` periods later. No-op before the first update().
  void predict(const LesoGains<T>& g, T u_applied, std::uint32_t periods) {
    if (!initialised_ || periods == 0U) return;
    const T n = T(static_cast<int>(periods));
    const T dt = g.h_s * n;
    const T a = z3_ + u_applied;
    z1_ = z1_ + dt * z2_ + g.half_h2_s2 * n * n * a;
    z2_ = z2_ + dt * a;
  }

  /// Restart from a measurement with a known rate, keeping the disturbance estimate: z = [y,
  /// rate, z3] (after a long outage, so that the law sees only the tracking error).
  void resumeAt(T y, T rate) {
    if (!initialised_) z3_ = T(0);
    z1_ = y;
    z2_ = rate;
    initialised_ = true;
  }

  bool initialised() const { return initialised_; }
  T z1() const { return z1_; }  ///< output estimate at t_k
  T z2() const { return z2_; }  ///< rate estimate at t_k
  T z3() const { return z3_; }  ///< total-disturbance estimate at t_k

 private:
  /// Correction with the measurement y against the prediction (p1, p2).
  void correct(const LesoGains<T>& g, T y, T p1, T p2) {
    const T innovation = y - p1;
    z1_ = p1 + g.l1 * innovation;
    z2_ = p2 + g.l2 * innovation;
    z3_ = z3_ + g.l3 * innovation;
  }

  T z1_{0}, z2_{0}, z3_{0};
  bool initialised_{false};
};

/// One channel's observer with its own gains: LesoState plus the LesoGains it runs with, for
/// a channel used on its own. The calls are LesoState's, without the gains argument.
template <class T>
class Leso {
 public:
  explicit Leso(const LesoGains<T>& gains) : g_(gains) {}

  void reset() { s_.reset(); }
  void resetTo(T y) { s_.resetTo(y); }
  void update(T y, T u_applied) { s_.update(g_, y, u_applied); }
  void update(T y, T u_applied, std::uint32_t periods) { s_.update(g_, y, u_applied, periods); }
  void predict(T u_applied, std::uint32_t periods) { s_.predict(g_, u_applied, periods); }
  void resumeAt(T y, T rate) { s_.resumeAt(y, rate); }

  bool initialised() const { return s_.initialised(); }
  T z1() const { return s_.z1(); }
  T z2() const { return s_.z2(); }
  T z3() const { return s_.z3(); }
  const LesoGains<T>& gains() const { return g_; }
  const LesoState<T>& state() const { return s_; }

 private:
  LesoGains<T> g_;
  LesoState<T> s_;
};

}  // namespace auv
