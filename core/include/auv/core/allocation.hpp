// SPDX-License-Identifier: Apache-2.0
// Thrust allocation: from the generalised force tau (5 DOF) to individual thruster forces and
// back, for a vehicle described as data (vehicle.hpp).
//
// Configuration matrix T (5 x N): column i is thruster i's unit force in the five degrees of
// freedom, [d_x, d_y, d_z, (r x d)_y, (r x d)_z] for position r (m, body frame) and direction d
// (unit); roll ((r x d)_x) is not controlled (docs/design.md section 1) and the layout is chosen to
// produce none. tau = T f.
//
// The allocation is the minimum-norm pseudo-inverse f = T^+ tau, T^+ = T^T (T T^T)^-1, computed
// once at start-up (configure()). If any |f_i| exceeds its limit, the whole vector f is scaled by
// the largest ratio: the produced tau_applied = T f_sat is then parallel to the requested tau
// (the direction of tau is kept exactly; only its magnitude is lost). tau_applied is what the
// caller reports to the controller (TrackingController::setAppliedThrust) so that the observers
// see the thrust really produced and do not wind up.
#pragma once

#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "auv/core/mat_vec.hpp"
#include "auv/core/scalar.hpp"
#include "auv/core/types.hpp"

namespace auv {

template <class T>
struct ThrusterSpec {
  T pos_x_m, pos_y_m, pos_z_m;  ///< position in the body frame (x fwd, y stbd, z down)
  T dir_x, dir_y, dir_z;        ///< unit direction of positive thrust
  T max_force_n;                ///< symmetric limit |f| <= max_force_n, > 0
};

enum class AllocStatus : std::uint8_t {
  kOk = 0,
  kBadSpec,        ///< a limit <= 0, a direction not unit length (within 1e-3), or a lever arm
                   ///< of kMatVecEntryLimit (4096 m) or more
  kNotFullRank,    ///< T T^T singular, or so near it that an entry of T^+ reaches
                   ///< kMatVecEntryLimit (1 N of demand asking 4 kN of a thruster): the
                   ///< layout cannot produce every tau
};

/// The factor that brings forces over their limits back to them: 1 / max(f_i / l_i) over the
/// pairs pushed with f_i > l_i, or 1 when there is none (saturated() false). f_i >= 0, l_i > 0.
/// Float and double: the largest quotient, then its reciprocal. Fixed<F>: the largest ratio by
/// exact cross products (int64), then one quotient l / f, rounded once (0.5 LSB): one division
/// in all instead of one per force over its limit (each two 32-bit divisions on the M3).
template <class T>
class SaturationScale {
 public:
  void push(T f, T l) {
    if (f > l) worst_ = Math<T>::max(worst_, f / l);
  }
  bool saturated() const { return worst_ > T(1); }
  T scale() const { return saturated() ? T(1) / worst_ : T(1); }

 private:
  T worst_ = T(1);
};

template <int F>
class SaturationScale<Fixed<F>> {
 public:
  using T = Fixed<F>;
  void push(T f, T l) {
    // f / l > f_ / l_ as f l_ > f_ l, exactly; the first force over its limit is taken as is.
    if (f > l && (!saturated_ || fixed_detail::mulWide(f.raw(), l_.raw()) >
                                     fixed_detail::mulWide(f_.raw(), l.raw()))) {
      f_ = f;
      l_ = l;
      saturated_ = true;
    }
  }
  bool saturated() const { return saturated_; }
  T scale() const { return saturated_ ? l_ / f_ : T(1); }

 private:
  T f_ = T(1);
  T l_ = T(1);
  bool saturated_ = false;
};

template <class T, std::size_t N>
class ThrustAllocator {
 public:
  static_assert(N >= 5 && N <= 8, "5 to 8 thrusters: the bus carries at most 8 commands");
  using Forces = Eigen::Matrix<T, int(N), 1>;
  using ConfigMatrix = Eigen::Matrix<T, 5, int(N)>;
  using PseudoInverse = Eigen::Matrix<T, int(N), 5>;

  struct Result {
    Forces force_n;      ///< per thruster, after saturation
    Vec5<T> tau_applied; ///< T force_n: what the thrusters produce
    T scale;             ///< 1 if nothing saturated, else the factor applied (0 < scale < 1)
  };

  /// Builds T and T^+ for the layout. Start-up only (uses a 5x5 Gauss-Jordan elimination with
  /// partial pivoting; no allocation). On failure the allocator outputs zero force.
  [[nodiscard]] AllocStatus configure(const ThrusterSpec<T> (&spec)[N]) {
    ok_ = false;
    for (std::size_t i = 0; i < N; ++i) {
      const ThrusterSpec<T>& s = spec[i];
      const T n2 = s.dir_x * s.dir_x + s.dir_y * s.dir_y + s.dir_z * s.dir_z;
      if (!(s.max_force_n > T(0)) || Math<T>::abs(n2 - T(1)) > sc<T>(1e-3)) return AllocStatus::kBadSpec;
      const auto c = Eigen::Index(i);
      t_(0, c) = s.dir_x;
      t_(1, c) = s.dir_y;
      t_(2, c) = s.dir_z;
      t_(3, c) = s.pos_z_m * s.dir_x - s.pos_x_m * s.dir_z;  // (r x d)_y
      t_(4, c) = s.pos_x_m * s.dir_y - s.pos_y_m * s.dir_x;  // (r x d)_z
      limit_(c) = s.max_force_n;
      neg_limit_(c) = -s.max_force_n;
      // The step's products (matVecInto) sum each row exactly only below this bound.
      for (Eigen::Index r = 3; r < 5; ++r)
        if (!(Math<T>::abs(t_(r, c)) < sc<T>(kMatVecEntryLimit))) return AllocStatus::kBadSpec;
    }
    // noalias(): the products are written in place, not through a temporary on the stack.
    Eigen::Matrix<T, 5, 5> a;
    a.noalias() = t_ * t_.transpose();
    Eigen::Matrix<T, 5, 5> inv = Eigen::Matrix<T, 5, 5>::Identity();
    T scale_ref = T(0);
    for (Eigen::Index r = 0; r < 5; ++r) scale_ref = Math<T>::max(scale_ref, Math<T>::abs(a(r, r)));
    for (Eigen::Index col = 0; col < 5; ++col) {
      Eigen::Index piv = col;
      for (Eigen::Index r = col + 1; r < 5; ++r)
        if (Math<T>::abs(a(r, col)) > Math<T>::abs(a(piv, col))) piv = r;
      if (!(Math<T>::abs(a(piv, col)) > sc<T>(1e-6) * scale_ref)) return AllocStatus::kNotFullRank;
      a.row(col).swap(a.row(piv));
      inv.row(col).swap(inv.row(piv));
      const T d = a(col, col);
      a.row(col) /= d;
      inv.row(col) /= d;
      for (Eigen::Index r = 0; r < 5; ++r) {
        if (r == col) continue;
        const T f = a(r, col);
        a.row(r) -= f * a.row(col);
        inv.row(r) -= f * inv.row(col);
      }
    }
    pinv_.noalias() = t_.transpose() * inv;
    // The same bound for T^+. The rank tolerance above keeps every entry far below it for
    // unit directions (an entry is at most about 1 / sqrt(1e-6) = 1000); kept as the product's
    // precondition, not left to that estimate.
    for (Eigen::Index r = 0; r < 5; ++r)
      for (Eigen::Index c = 0; c < Eigen::Index(N); ++c)
        if (!(Math<T>::abs(pinv_(c, r)) < sc<T>(kMatVecEntryLimit))) return AllocStatus::kNotFullRank;
    ok_ = true;
    return AllocStatus::kOk;
  }

  /// Allocates tau; saturates keeping its direction. Non-finite input gives zero force (and,
  /// in float and double, raises the invalid flag: the test is allFinite()'s one sum).
  Result allocate(const Vec5<T>& tau) const {
    Result out;
    if (allocateForces(tau, out)) matVecInto(t_, out.force_n, out.tau_applied);
    return out;
  }

  /// allocate() without its last product: force_n and scale are the same bits, tau_applied is
  /// zero. For a caller that computes the applied thrust from forces it quantises further
  /// (produced()). Returns false where allocate() gives zero force (not configured, non-finite
  /// input).
  bool allocateForces(const Vec5<T>& tau, Result& out) const {
    out.scale = T(1);
    out.tau_applied.setZero();
    // force_n is zeroed only where it is not computed: the step's path writes it once.
    if (!ok_ || !allFinite(tau.data(), 5)) {
      out.force_n.setZero();
      return false;
    }
    matVecInto(pinv_, tau, out.force_n);
    SaturationScale<T> worst;
    for (Eigen::Index i = 0; i < Eigen::Index(N); ++i) worst.push(Math<T>::abs(out.force_n(i)), limit_(i));
    if (worst.saturated()) {
      out.scale = worst.scale();
      out.force_n *= out.scale;
      // Rounding must not leave a force a hair above its limit: clamp(f, -limit, limit), with
      // one compare for the forces within it (a NaN is left as clamp() leaves it).
      for (Eigen::Index i = 0; i < Eigen::Index(N); ++i) {
        const T f = out.force_n(i);
        if (limit_(i) < Math<T>::abs(f)) out.force_n(i) = f < T(0) ? neg_limit_(i) : limit_(i);
      }
    }
    return true;
  }

  /// The generalised force that given thruster forces produce (the plant's side).
  Vec5<T> produced(const Forces& f) const {
    Vec5<T> out;
    matVecInto(t_, f, out);
    return out;
  }
  /// produced() written into out, without a temporary (out must not alias f).
  void producedInto(const Forces& f, Vec5<T>& out) const { matVecInto(t_, f, out); }

  bool configured() const { return ok_; }
  const ConfigMatrix& configuration() const { return t_; }
  const PseudoInverse& pseudoInverse() const { return pinv_; }
  const Forces& limits() const { return limit_; }

 private:
  ConfigMatrix t_ = ConfigMatrix::Zero();
  PseudoInverse pinv_ = PseudoInverse::Zero();
  Forces limit_ = Forces::Zero();
  Forces neg_limit_ = Forces::Zero();  ///< -limit_, for the clamp of a saturated step (no negation there)
  bool ok_ = false;
};

}  // namespace auv
