// SPDX-License-Identifier: Apache-2.0
// Decoupling of docs/design.md section 2: the virtual control U = B(theta, psi) tau and its inverse.
//
// The upper-left block of B is R(theta, psi) diag(1/m11, 1/m22, 1/m33) with R orthonormal, so
//   tau_uvw = diag(m11, m22, m33) R^T U_xyz,  tau_q = m55 U_theta,  tau_r = m66 cos(theta) U_psi,
// a closed form with no general inverse and no allocation.
//
// Guard near theta = +-90 deg: B is singular there (the yaw channel loses its actuator:
// psi' = r / cos(theta)). The pitch used in both maps is clamped to +-pitch_limit_rad, and the
// result says whether the clamp acted so the caller can flag it. With the clamp, every output
// is finite for finite input.
#pragma once

#include <type_traits>

#include "auv/core/mat_vec.hpp"
#include "auv/core/scalar.hpp"
#include "auv/core/types.hpp"

namespace auv {

/// Rigid-body plus added inertia of the five degrees of freedom (kg, kg, kg, kg m^2, kg m^2).
template <class T>
struct VehicleInertia {
  T m11, m22, m33, m55, m66;
};

/// The reciprocals of VehicleInertia's entries, as coefficients (Math<T>::Coef): the inverse
/// map's divisions become products.
template <class T>
struct InverseInertia {
  typename Math<T>::Coef m11, m22, m33, m55, m66;
};

/// Computed once per configuration (one division an entry). Every inertia must be positive;
/// otherwise a contract violation is reported, and the reciprocal is what coefReciprocal()
/// gives (infinite or negative in floating point). In fixed point coefReciprocal() itself
/// reports an inertia at or below 1/8 kg (kg m^2), whose Q3.28 reciprocal saturates.
template <class T>
InverseInertia<T> inverseOf(const VehicleInertia<T>& m) {
  using M = Math<T>;
  AUV_ASSERT(m.m11 > T(0) && m.m22 > T(0) && m.m33 > T(0) && m.m55 > T(0) && m.m66 > T(0));
  return {M::coefReciprocal(m.m11), M::coefReciprocal(m.m22), M::coefReciprocal(m.m33),
          M::coefReciprocal(m.m55), M::coefReciprocal(m.m66)};
}

/// The rotation's four products, cos(psi) cos(theta), sin(psi) cos(theta), cos(psi) sin(theta)
/// and sin(psi) sin(theta), each rounded once, where makeAttitude() stores them for both maps
/// (B^-1 and B): in fixed point, where a product (about 10 instructions on a Cortex-M3) costs
/// more than its store and load. In floating point a product is one instruction: the type is
/// empty, and each map forms the products itself, with the same bits. kStored is
/// Attitude<T>::kStoresProducts, the one place that choice is made.
template <class T, bool kStored>
struct RotationProducts {
  T v[4];
};
template <class T>
struct RotationProducts<T, false> {};

template <class T>
struct Attitude {
  static constexpr bool kStoresProducts = !std::is_floating_point_v<T>;

  T sin_theta, cos_theta, sin_psi, cos_psi;
  /// Set by makeAttitude() where kStoresProducts; read through the four functions below.
  /// Here and not after pitch_guarded: padding between the sines and the products cost the
  /// M3 step 80 instructions. Empty in floating point, it takes a byte of the bool's padding.
  RotationProducts<T, kStoresProducts> products;
  bool pitch_guarded;  ///< |theta| exceeded the limit and was clamped

  T cosPsiCosTheta() const { return product<0>(cos_psi, cos_theta); }
  T sinPsiCosTheta() const { return product<1>(sin_psi, cos_theta); }
  T cosPsiSinTheta() const { return product<2>(cos_psi, sin_theta); }
  T sinPsiSinTheta() const { return product<3>(sin_psi, sin_theta); }

 private:
  template <int I>
  T product(T a, T b) const {
    if constexpr (kStoresProducts) {
      return products.v[I];
    } else {
      return a * b;
    }
  }
};

/// Trigonometry of the attitude used by both maps; computed once per control step.
template <class T>
Attitude<T> makeAttitude(T theta_rad, T psi_rad, T pitch_limit_rad) {
  using M = Math<T>;
  const T th = M::clamp(theta_rad, -pitch_limit_rad, pitch_limit_rad);
  Attitude<T> a{};
  M::sinCos(th, a.sin_theta, a.cos_theta);
  M::sinCos(psi_rad, a.sin_psi, a.cos_psi);
  if constexpr (Attitude<T>::kStoresProducts) {
    a.products.v[0] = a.cos_psi * a.cos_theta;
    a.products.v[1] = a.sin_psi * a.cos_theta;
    a.products.v[2] = a.cos_psi * a.sin_theta;
    a.products.v[3] = a.sin_psi * a.sin_theta;
  }
  a.pitch_guarded = !(th == theta_rad);
  return a;
}

/// tau = B^-1 U. Always inlined: with dotUnit's calls GCC left it out of line in the float
/// step, which cost the M4F 29 instructions a step (the call, the result's copy, reloads).
template <class T>
[[gnu::always_inline]] inline Vec5<T> thrustFromVirtual(const Vec5<T>& u, const Attitude<T>& a, const VehicleInertia<T>& m) {
  Vec5<T> tau;
  // Each rotated component is one sum (dotUnit: exact in fixed point, rounded once).
  tau(0) = m.m11 * dotUnit(a.cosPsiCosTheta(), u(0), a.sinPsiCosTheta(), u(1), -a.sin_theta, u(2));
  tau(1) = m.m22 * dotUnit(a.cos_psi, u(1), -a.sin_psi, u(0));
  tau(2) = m.m33 * dotUnit(a.cosPsiSinTheta(), u(0), a.sinPsiSinTheta(), u(1), a.cos_theta, u(2));
  tau(3) = m.m55 * u(3);
  tau(4) = m.m66 * a.cos_theta * u(4);
  return tau;
}

/// U = B tau, with the reciprocals of inverseOf(): products instead of four of the five
/// divisions (in Q16.16 a division is about 70 instructions on a Cortex-M3, a product about 10).
/// With the pitch clamp, the yaw entry uses the clamped cos(theta) so that this is the inverse
/// of thrustFromVirtual() (to the rounding of the reciprocals).
template <class T>
Vec5<T> virtualFromThrust(const Vec5<T>& tau, const Attitude<T>& a, const InverseInertia<T>& inv) {
  using M = Math<T>;
  const T fu = M::mulCoef(tau(0), inv.m11);
  const T fv = M::mulCoef(tau(1), inv.m22);
  const T fw = M::mulCoef(tau(2), inv.m33);
  Vec5<T> u;
  u(0) = dotUnit(a.cosPsiCosTheta(), fu, -a.sin_psi, fv, a.cosPsiSinTheta(), fw);
  u(1) = dotUnit(a.sinPsiCosTheta(), fu, a.cos_psi, fv, a.sinPsiSinTheta(), fw);
  u(2) = dotUnit(-a.sin_theta, fu, a.cos_theta, fw);
  u(3) = M::mulCoef(tau(3), inv.m55);
  u(4) = M::mulCoef(tau(4), inv.m66) / a.cos_theta;
  return u;
}

/// virtualFromThrust() for an inertia given as such (its reciprocals computed on each call).
template <class T>
Vec5<T> virtualFromThrust(const Vec5<T>& tau, const Attitude<T>& a, const VehicleInertia<T>& m) {
  return virtualFromThrust(tau, a, inverseOf(m));
}

}  // namespace auv
