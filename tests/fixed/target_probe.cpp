// SPDX-License-Identifier: Apache-2.0
// Target probe: every run-time operation of Fixed<16> and Math<Fixed<16>> behind an extern "C"
// function, compiled for Cortex-M3 by check_target_probe.cmake, which fails if the object
// references any soft-float helper (__aeabi_d*, __aeabi_f*) and lists each function's size.
#include "auv/core/fixed.hpp"
#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"

using Q = auv::Q16_16;
using M = auv::Math<Q>;

extern "C" {
int32_t probe_add(int32_t a, int32_t b) { return (Q::fromRaw(a) + Q::fromRaw(b)).raw(); }
int32_t probe_sub(int32_t a, int32_t b) { return (Q::fromRaw(a) - Q::fromRaw(b)).raw(); }
int32_t probe_mul(int32_t a, int32_t b) { return (Q::fromRaw(a) * Q::fromRaw(b)).raw(); }
int32_t probe_div(int32_t a, int32_t b) { return (Q::fromRaw(a) / Q::fromRaw(b)).raw(); }
int32_t probe_neg(int32_t a) { return (-Q::fromRaw(a)).raw(); }
int32_t probe_mul_mixed(int32_t a, int32_t c) {
  return auv::mulMixed(Q::fromRaw(a), auv::Q3_28::fromRaw(c)).raw();
}
int32_t probe_from_int(int v) { return Q(v).raw(); }
int32_t probe_sin(int32_t a) { return M::sin(Q::fromRaw(a)).raw(); }
int32_t probe_cos(int32_t a) { return M::cos(Q::fromRaw(a)).raw(); }
int32_t probe_tanh(int32_t a) { return M::tanh(Q::fromRaw(a)).raw(); }
int32_t probe_exp(int32_t a) { return M::exp(Q::fromRaw(a)).raw(); }
int32_t probe_sqrt(int32_t a) { return M::sqrt(Q::fromRaw(a)).raw(); }
int32_t probe_log2(int32_t a) { return M::log2(Q::fromRaw(a)).raw(); }
int32_t probe_signed_pow(int32_t x, int32_t a) {
  return M::signedPow(Q::fromRaw(x), Q::fromRaw(a)).raw();
}
int32_t probe_clamp(int32_t x, int32_t lo, int32_t hi) {
  return M::clamp(Q::fromRaw(x), Q::fromRaw(lo), Q::fromRaw(hi)).raw();
}
/// A compile-time gain: no double arithmetic may survive into the object.
int32_t probe_gain(int32_t x) {
  constexpr Q kGain = M::fromDouble(0.6);
  return (kGain * Q::fromRaw(x)).raw();
}
void probe_mat3_vec3(const int32_t* m, const int32_t* v, int32_t* out) {
  Eigen::Matrix<Q, 3, 3> a;
  Eigen::Matrix<Q, 3, 1> b;
  for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = Q::fromRaw(m[i]);
  for (int i = 0; i < 3; ++i) b(i) = Q::fromRaw(v[i]);
  const Eigen::Matrix<Q, 3, 1> r = a.transpose() * (a * b) + b;
  for (int i = 0; i < 3; ++i) out[i] = r(i).raw();
}
}
