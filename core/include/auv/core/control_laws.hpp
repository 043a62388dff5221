// SPDX-License-Identifier: Apache-2.0
// The two state-error feedback laws of one channel. Both are pure: U = law(z, reference).
//
//   e = z1 - r,  edot = z2 - rdot
//
// NTSM (docs/design.md section 4, the paper's (27) and (31), with sgn(edot) kept in every channel):
//   S = e + (1/beta) sgn(edot) |edot|^lambda
//   U = -( (beta/lambda) sgn(edot) |edot|^(2-lambda) + J S + sigma tanh(S) + z3 - rddot )
//
// LADRC (docs/design.md section 5, Gao 2003):
//   U = kp (r - z1) + kd (c1 rdot - z2) - z3 + c2 rddot,  kp = wc^2, kd = 2 wc,
//   c1, c2 in {0, 1}: whether the reference's rate and acceleration are fed forward.
#pragma once

#include "auv/core/product_sum.hpp"
#include "auv/core/scalar.hpp"

namespace auv {

template <class T>
struct ChannelReference {
  T r{0};     ///< reference
  T rd{0};    ///< its first derivative
  T rdd{0};   ///< its second derivative
};

template <class T>
struct ChannelEstimate {
  T z1{0}, z2{0}, z3{0};
};

/// beta, J and sigma lie in (0, kMatVecEntryLimit): the fixed-point law sums its terms exactly
/// (product_sum.hpp), which bounds its coefficients (beta / lambda < beta, J, sigma); the same
/// bound for every scalar, so that one configuration is valid for all of them (the parameter
/// server allows at most 1000).
template <class T>
struct NtsmGains {
  T beta;    ///< in (0, kMatVecEntryLimit)
  T lambda;  ///< in (1, 2)
  T j;       ///< reaching-law linear gain J, in (0, kMatVecEntryLimit)
  T sigma;   ///< reaching-law tanh gain (bound of the observer's error), in (0, kMatVecEntryLimit)

  constexpr bool valid() const {
    const T limit = sc<T>(kMatVecEntryLimit);
    return beta > T(0) && beta < limit && lambda > T(1) && lambda < T(2) && j > T(0) && j < limit &&
           sigma > T(0) && sigma < limit;
  }
};

template <class T>
class NtsmLaw {
 public:
  /// Gains must satisfy valid(); otherwise a contract violation is reported and the law
  /// outputs 0 (never a NaN).
  explicit NtsmLaw(const NtsmGains<T>& g)
      : ok_(g.valid()),
        inv_beta_(ok_ ? T(1) / g.beta : T(0)),
        beta_over_lambda_(ok_ ? g.beta / g.lambda : T(0)),
        lambda_(g.lambda),
        j_(g.j),
        sigma_(g.sigma),
        beta_(g.beta) {
    AUV_ASSERT(ok_);
  }

  /// The gains the law was built from, as given (also when they are invalid).
  NtsmGains<T> gains() const { return NtsmGains<T>{beta_, lambda_, j_, sigma_}; }

  /// Sliding variable S for the given errors.
  T slidingSurface(T e, T edot) const {
    return addProduct(e, inv_beta_, Math<T>::signedPow(edot, lambda_));
  }

  T update(const ChannelEstimate<T>& z, const ChannelReference<T>& ref) const {
    T s{};
    return update(z, ref, s);
  }

  /// As update(); also gives the step's sliding variable (0 when the gains are invalid).
  T update(const ChannelEstimate<T>& z, const ChannelReference<T>& ref, T& sliding) const {
    // sliding written once on each path: a store of 0 first could not be dropped, as the
    // law's own loads below may alias it (the same type).
    if (!ok_) {
      sliding = T(0);
      return T(0);
    }
    return updateValid(z, ref, sliding);
  }

  /// True if the gains were valid (the law computes; otherwise it outputs 0).
  bool ok() const { return ok_; }

  /// update() of a law whose gains are valid (ok() true; otherwise the result means nothing and
  /// may not be finite): for a caller that has checked ok() once for several steps or channels.
  /// Always inlined: GCC kept it out of line in the float step, a call a channel (+95 a step).
  [[gnu::always_inline]] T updateValid(const ChannelEstimate<T>& z, const ChannelReference<T>& ref,
                                       T& sliding) const {
    const T e = z.z1 - ref.r;
    const T edot = z.z2 - ref.rd;
    // sgn(edot)|edot|^lambda and sgn(edot)|edot|^(2-lambda) from one logarithm (and, in float,
    // one exponential: the second power is edot|edot| over the first); the first is
    // signedPow's bits, so s is slidingSurface(e, edot) exactly.
    T p_lambda{}, p_two_minus_lambda{};
    Math<T>::signedPowComplement(edot, lambda_, p_lambda, p_two_minus_lambda);
    // Each sum exact, rounded once in fixed point (product_sum.hpp); in float the same order.
    const T s = addProduct(e, inv_beta_, p_lambda);
    sliding = s;
    return -productsPlus(beta_over_lambda_, p_two_minus_lambda, j_, s, sigma_, Math<T>::tanh(s), z.z3,
                         ref.rdd);
  }

 private:
  bool ok_;
  T inv_beta_, beta_over_lambda_, lambda_, j_, sigma_;
  T beta_;  ///< only for gains(): the step uses its reciprocal
};

template <class T>
struct LadrcGains {
  T wc_rad_s;            ///< controller bandwidth, > 0
  bool feed_rate;        ///< feed rdot forward (c1)
  bool feed_accel;       ///< feed rddot forward (c2)
  constexpr bool valid() const { return wc_rad_s > T(0); }
};

template <class T>
class LadrcLaw {
 public:
  explicit LadrcLaw(const LadrcGains<T>& g)
      : ok_(g.valid()),
        kp_(g.wc_rad_s * g.wc_rad_s),
        kd_(T(2) * g.wc_rad_s),
        wc_rad_s_(g.wc_rad_s),
        feed_rate_(g.feed_rate),
        feed_accel_(g.feed_accel) {
    AUV_ASSERT(ok_);
  }

  /// The gains the law was built from, as given (also when they are invalid).
  LadrcGains<T> gains() const { return LadrcGains<T>{wc_rad_s_, feed_rate_, feed_accel_}; }

  T update(const ChannelEstimate<T>& z, const ChannelReference<T>& ref) const {
    if (!ok_) return T(0);
    const T rd = feed_rate_ ? ref.rd : T(0);
    const T rdd = feed_accel_ ? ref.rdd : T(0);
    return kp_ * (ref.r - z.z1) + kd_ * (rd - z.z2) - z.z3 + rdd;
  }

  T kp() const { return kp_; }
  T kd() const { return kd_; }

 private:
  bool ok_;
  T kp_, kd_;
  T wc_rad_s_;  ///< only for gains()
  bool feed_rate_, feed_accel_;
};

}  // namespace auv
