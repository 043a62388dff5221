// SPDX-License-Identifier: Apache-2.0
// The PID baseline of one channel: the cascade ArduSub flies (AC_PosControl): a position P loop
// gives a velocity setpoint, a velocity PI loop with its integrator limit and anti-windup gives
// the acceleration, plus the reference's rate and acceleration fed forward. It takes the same
// observer estimates as the other laws (z1 as the position, z2 as the velocity, the way a vehicle
// uses its navigation filter) but not z3: rejecting the disturbance is the integrator's job here.
//
//   e    = r - z1
//   v*   = rd + clamp(kp_pos e, -v_max, v_max)
//   ev   = v* - z2
//   I   <- clamp(I + ki_vel h ev, -imax, imax), unless the last output was limited (the applied
//          virtual control differs from the law's output) and ev would push I further into the
//          limit: ArduSub's AC_PID "limit" rule (conditional integration)
//   U    = rdd + kp_vel ev + I
//
// Units per channel: e in m or rad, kp_pos in 1/s, v_max in m/s or rad/s, kp_vel in 1/s, ki_vel
// in 1/s^2, imax and U in m/s^2 or rad/s^2. No heap, no exceptions.
#pragma once

#include "auv/core/control_laws.hpp"
#include "auv/core/scalar.hpp"

namespace auv {

template <class T>
struct PidGains {
  T kp_pos;  ///< position loop P (1/s), > 0
  T v_max;   ///< limit of the position loop's velocity demand (m/s or rad/s), > 0
  T kp_vel;  ///< velocity loop P (1/s), > 0
  T ki_vel;  ///< velocity loop I (1/s^2), >= 0
  T imax;    ///< integrator limit (m/s^2 or rad/s^2), >= 0

  constexpr bool valid() const {
    return kp_pos > T(0) && v_max > T(0) && kp_vel > T(0) && !(ki_vel < T(0)) && !(imax < T(0));
  }
};

template <class T>
class PidLaw {
 public:
  /// The applied control is "limited" when it differs from the law's output by more than this
  /// (m/s^2 or rad/s^2): 0.001, far above the round trip's rounding (1e-12 in double, 1e-6 in
  /// float, a few 2^-16 in Q16.16) and far below any real saturation of the paper's vehicle.
  static constexpr double kLimitedMargin = 1e-3;

  using Coef = typename Math<T>::Coef;
  /// period_s: the control period h (> 0), a precise coefficient as in ControllerConfig. Gains
  /// must satisfy valid(); otherwise a contract violation is reported and the law outputs 0.
  PidLaw(const PidGains<T>& g, Coef period_s)
      : ok_(g.valid() && period_s > Coef(0)),
        kp_pos_(g.kp_pos),
        v_max_(g.v_max),
        kp_vel_(g.kp_vel),
        ki_h_(Math<T>::mulCoef(g.ki_vel, period_s)),
        imax_(g.imax) {
    AUV_ASSERT(ok_);
  }

  /// Forgets the integrator and the last output.
  void reset() {
    integrator_ = T(0);
    last_out_ = T(0);
  }

  /// u_applied: the virtual control this channel really got after the last output (after
  /// allocation and saturation; equal to the last output when nothing limited it).
  T update(const ChannelEstimate<T>& z, const ChannelReference<T>& ref, T u_applied) {
    if (!ok_) return T(0);
    const T e = ref.r - z.z1;
    const T v_demand = clamp(kp_pos_ * e, -v_max_, v_max_);
    const T ev = ref.rd + v_demand - z.z2;
    // The applied control comes back through the allocation (B^-1 then B): equal to the output
    // only to rounding, so "limited" needs a margin above it.
    // Folded to a constant at compile time: a run-time double conversion is soft float on the M3.
    constexpr T margin = Math<T>::fromDouble(kLimitedMargin);
    const T excess = last_out_ - u_applied;  // > 0: limited from above
    const bool winding = (excess > margin && ev > T(0)) || (excess < -margin && ev < T(0));
    if (!winding) integrator_ = clamp(integrator_ + ki_h_ * ev, -imax_, imax_);
    last_out_ = ref.rdd + kp_vel_ * ev + integrator_;
    return last_out_;
  }

  T integrator() const { return integrator_; }

 private:
  static T clamp(T v, T lo, T hi) { return v < lo ? lo : (hi < v ? hi : v); }

  // The gains a step reads (ki_vel only as ki_vel h): the law is one of five in the
  // controller's union, so every word counts five times.
  bool ok_;
  T kp_pos_, v_max_, kp_vel_;
  T ki_h_;  ///< ki_vel h
  T imax_;
  T integrator_{0};
  T last_out_{0};
};

}  // namespace auv
