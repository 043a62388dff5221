// Reference trajectories: one small interface, analytic derivatives.
#pragma once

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

  ITrajectory() = default;
  ITrajectory(const ITrajectory&) = delete;
  ITrajectory& operator=(const ITrajectory&) = delete;

 protected:
  ~ITrajectory() = default;
};

/// The paper's cylindrical helix (SPEC.md section 6) generalised:
///   x = cx + R sin(w t), y = cy + R cos(w t), z = z0 + c t, theta = theta_d, psi = psi0 + r t.
template <class T>
struct HelixParams {
  T center_x_m, center_y_m, radius_m, rate_rad_s;
  T z0_m, descent_m_s;
  T pitch_rad;
  T yaw0_rad, yaw_rate_rad_s;
};

template <class T>
class HelixTrajectory final : public ITrajectory<T> {
 public:
  explicit HelixTrajectory(const HelixParams<T>& p) : p_(p) {}

  ReferenceSample<T> sample(T t_s) const override {
    using M = Math<T>;
    const T wt = p_.rate_rad_s * t_s;
    const T s = M::sin(wt);
    const T c = M::cos(wt);
    const T rw = p_.radius_m * p_.rate_rad_s;
    const T rww = rw * p_.rate_rad_s;
    ReferenceSample<T> out;
    out.r << p_.center_x_m + p_.radius_m * s, p_.center_y_m + p_.radius_m * c,
        p_.z0_m + p_.descent_m_s * t_s, p_.pitch_rad, p_.yaw0_rad + p_.yaw_rate_rad_s * t_s;
    out.rd << rw * c, -(rw * s), p_.descent_m_s, T(0), p_.yaw_rate_rad_s;
    out.rdd << -(rww * s), -(rww * c), T(0), T(0), T(0);
    return out;
  }

  const HelixParams<T>& params() const { return p_; }

 private:
  HelixParams<T> p_;
};

}  // namespace auv
