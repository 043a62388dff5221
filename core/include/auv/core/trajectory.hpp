// SPDX-License-Identifier: Apache-2.0
// Reference trajectories: one small interface, analytic derivatives.
#pragma once

#include <cstdint>

#include "auv/core/control_laws.hpp"
#include "auv/core/scalar.hpp"
#include "auv/core/types.hpp"

namespace auv {

/// Reference of all five channels at one instant: value, rate, acceleration.
template <class T>
struct ReferenceSample {
  Vec5<T> r;
  Vec5<T> rd;
  Vec5<T> rdd;

  ChannelReference<T> channel(std::size_t i) const { return {r(Eigen::Index(i)), rd(Eigen::Index(i)), rdd(Eigen::Index(i))}; }
};

template <class T>
class ITrajectory {
 public:
  /// Reference at time t_s (s, >= 0) since the start of the run.
  virtual ReferenceSample<T> sample(T t_s) const = 0;

  /// Reference at control step k (t = k h, h the period the trajectory was built with). The
  /// firmware uses this: a step count is exact where a time in T may not be (a Q16.16 time
  /// of 0.05 s steps is 6e-5 off per step).
  virtual ReferenceSample<T> sampleStep(std::int32_t k) const = 0;

  ITrajectory() = default;
  ITrajectory(const ITrajectory&) = delete;
  ITrajectory& operator=(const ITrajectory&) = delete;

 protected:
  ~ITrajectory() = default;
};

/// The paper's cylindrical helix (docs/design.md section 6) generalised:
///   x = cx + R sin(w t), y = cy + R cos(w t), z = z0 + c t, theta = theta_d, psi = psi0 + r t.
/// The rates are Math<T>::Coef, precise small constants: in Q16.16 a rate of 0.03 rad/s would
/// be 4e-5 off (1.2 mm on the 10 m helix after 100 s).
template <class T>
struct HelixParams {
  using Coef = typename Math<T>::Coef;
  T center_x_m, center_y_m, radius_m;
  Coef rate_rad_s;
  T z0_m;
  Coef descent_m_s;
  T pitch_rad;
  T yaw0_rad;
  Coef yaw_rate_rad_s;
};

template <class T>
class HelixTrajectory final : public ITrajectory<T> {
 public:
  using M = Math<T>;
  using Coef = typename M::Coef;

  /// period_s: the control period h used by sampleStep() (0: sampleStep() gives step 0).
  explicit HelixTrajectory(const HelixParams<T>& p, Coef period_s = Coef(0))
      : p_(p),
        rate_step_(M::coefMul(p.rate_rad_s, period_s)),
        descent_step_(M::coefMul(p.descent_m_s, period_s)),
        yaw_step_(M::coefMul(p.yaw_rate_rad_s, period_s)),
        rw_(M::mulCoef(p.radius_m, p.rate_rad_s)),
        rww_(M::mulCoef(rw_, p.rate_rad_s)),
        descent_(M::mulCoef(T(1), p.descent_m_s)),
        yaw_rate_(M::mulCoef(T(1), p.yaw_rate_rad_s)) {}

  ReferenceSample<T> sample(T t_s) const override {
    return at(M::mulCoef(t_s, p_.rate_rad_s), M::mulCoef(t_s, p_.descent_m_s),
              M::mulCoef(t_s, p_.yaw_rate_rad_s));
  }

  ReferenceSample<T> sampleStep(std::int32_t k) const override {
    return at(M::mulIntCoef(k, rate_step_), M::mulIntCoef(k, descent_step_),
              M::mulIntCoef(k, yaw_step_));
  }

  const HelixParams<T>& params() const { return p_; }

 private:
  // Out of line: inlined into the firmware's step (where GCC 12 chose to once the step grew
  // smaller) it cost the M4F 12 instructions more a step, from the step's register pressure.
  [[gnu::noinline]] ReferenceSample<T> at(T wt, T dz, T dpsi) const {
    T s{}, c{};
    M::sinCos(wt, s, c);
    ReferenceSample<T> out;
    out.r << p_.center_x_m + p_.radius_m * s, p_.center_y_m + p_.radius_m * c, p_.z0_m + dz,
        p_.pitch_rad, p_.yaw0_rad + dpsi;
    out.rd << rw_ * c, -(rw_ * s), descent_, T(0), yaw_rate_;
    out.rdd << -(rww_ * s), -(rww_ * c), T(0), T(0), T(0);
    return out;
  }

  HelixParams<T> p_;
  Coef rate_step_, descent_step_, yaw_step_;
  T rw_, rww_, descent_, yaw_rate_;
};

}  // namespace auv
