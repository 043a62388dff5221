// SPDX-License-Identifier: Apache-2.0
// The parameters a supervisor may read and change over the bus (ParamReq / ParamAck,
// auv/core/param_protocol.hpp; docs/parameters.md has the table with its reasons): one entry per
// parameter with a stable 16-bit id, its name, unit, range, what a change does while the vehicle
// is armed, and where it lives in TaskConfig<T>. The defaults are not written here: they are the
// fields of defaultTaskConfig() (paperControllerConfig() and AppDefaults), read through the same
// mapping (defaultParam()).
//
// Ids (hex, stable; a new parameter takes a new id, an id is never reused):
//   01CG  NTSM gain G (0 beta, 1 lambda, 2 J, 3 sigma) of channel C (0 x, 1 y, 2 z, 3 theta, 4 psi)
//   02C0  LADRC bandwidth of channel C
//   0300  observer (LESO) bandwidth, every channel
//   0400  sensor timeout, 0401 latency bound, 0402 restart confirmation, 0403 coast bound
//   050T  full scale of thruster T (0..kNumThrusters-1)
//
// Ranges are the same for every scalar and are checked on the binary32 value as sent (closed
// unless marked open). A value in range that the controller's scalar cannot hold as such is
// NotRepresentable: a count with a fraction, or a Q16.16 value that rounds onto an open bound
// (lambda 1.000001 is 1.0 in Q16.16).
//
// No heap, no exceptions: constexpr tables and O(1) accessors.
#pragma once

#include <cstddef>
#include <cstdint>

#include "auv/app/task_config.hpp"
#include "auv/core/fixed.hpp"
#include "auv/core/param_protocol.hpp"
#include "auv/core/tuning_limits.hpp"

namespace auv::app {

/// The numeric choices of the parameter service, in one place.
struct ParamDefaults {
  /// Armed, a gain (NTSM beta, lambda, J, sigma; LADRC bandwidth) may move by at most this
  /// fraction of the value in force per commit. The laws are pure functions of the gains and the
  /// observer's estimate, so a step in a gain steps U by (gain step) x (the term it multiplies):
  /// on the track (errors of mm) 10 % is a few tenths of a newton, and a bigger change is made in
  /// several commits, each one period apart at the least.
  static constexpr double kArmedGainStepFraction = 0.1;
  /// No request for this long: the request sequence restarts (a restarted host tool counts its
  /// alive counter from 0 again, and its first frame would otherwise be a Repeated one).
  static constexpr std::uint64_t kRequestIdleResetUs = 1000000;
  /// NTSM beta, J, sigma (core/include/auv/core/tuning_limits.hpp, as the Q16.16 scenario
  /// limits; docs/configuration.md).
  static constexpr float kGainMin = static_cast<float>(tuning::kNtsmGainMin);
  static constexpr float kGainMax = static_cast<float>(tuning::kNtsmGainMax);
  /// lambda in the open interval (1, 2): the law's |edot|^(2 - lambda) and 1/lambda.
  static constexpr float kLambdaMin = 1.0F;
  static constexpr float kLambdaMax = 2.0F;
  /// Bandwidths (observer w0, LADRC wc), open at 0 (tuning_limits.hpp).
  static constexpr float kBandwidthMaxRadS = static_cast<float>(tuning::kBandwidthMaxRadS);
  /// Freshness counts (freshness.hpp): N >= 2 (one lost sample ridden out), L <= N - 2 (checked
  /// as a rule between parameters), K in 2..16; N and the coast bound at most 1000 periods (50 s
  /// at 20 Hz, the scenario limit of the timeout).
  static constexpr float kTimeoutMinPeriods = 2.0F;
  static constexpr float kCountMaxPeriods = 1000.0F;
  static constexpr float kRestartConfirmMin = 2.0F;
  static constexpr float kRestartConfirmMax = 16.0F;
  /// Thruster full scale: 1 N (the command LSB f / 8192 is still 8 Q16.16 LSB) to 16000 N (a
  /// thruster pair's 2 f below Q16.16's 32768); the Q16.16 scenario limits.
  static constexpr float kFullScaleMinN = 1.0F;
  static constexpr float kFullScaleMaxN = 16000.0F;
};

enum class ParamField : std::uint8_t {
  kNtsmBeta,
  kNtsmLambda,
  kNtsmJ,
  kNtsmSigma,
  kLadrcBandwidth,
  kObserverBandwidth,
  kSensorTimeout,
  kMaxLatency,
  kRestartConfirm,
  kCoastMax,
  kThrusterFullScale,
};

/// What a change does while armed.
enum class ArmedRule : std::uint8_t {
  kAllowed,      ///< takes effect at the next step, no transient in the output
  kBoundedStep,  ///< allowed within ParamDefaults::kArmedGainStepFraction of the value in force
  kRefused,      ///< refused (RefusedArmed): the change would kick the vehicle
};

/// Which parts of the control task a commit changed (ParamServer::applyPending()).
namespace param_change {
inline constexpr std::uint8_t kLaws = 1U << 0U;       ///< NTSM/LADRC gains: rebuild the laws
inline constexpr std::uint8_t kObserver = 1U << 1U;   ///< LESO bandwidth: new gains, re-initialise
inline constexpr std::uint8_t kFreshness = 1U << 2U;  ///< timeouts: freshnessOf(), the E2E step
inline constexpr std::uint8_t kThrusters = 1U << 3U;  ///< full scale: allocator, command scaling
}  // namespace param_change

struct ParamInfo {
  std::uint16_t id;
  const char* name;  ///< the scenario key where there is one
  const char* unit;
  ParamField field;
  std::uint8_t index;  ///< channel (0 x .. 4 psi) or thruster
  float min;
  float max;
  bool min_open;  ///< the range excludes min
  bool max_open;  ///< the range excludes max
  bool integer;  ///< a count (uint16 in TaskConfig); else a real in the scalar T
  ArmedRule armed;
};

namespace detail {
using D = ParamDefaults;
constexpr ParamInfo ntsm(std::uint16_t ch, std::uint16_t g, const char* name) {
  const bool lambda = g == 1U;
  return {static_cast<std::uint16_t>(0x0100U | (static_cast<unsigned>(ch) << 4U) | g),
          name,
          g <= 1U ? "-" : (g == 2U ? "1/s^2" : "u/s^2"),  // u: m (x, y, z) or rad (theta, psi)
          static_cast<ParamField>(g),
          static_cast<std::uint8_t>(ch),
          lambda ? D::kLambdaMin : D::kGainMin,
          lambda ? D::kLambdaMax : D::kGainMax,
          lambda,
          lambda,
          false,
          ArmedRule::kBoundedStep};
}
constexpr ParamInfo ladrc(std::uint16_t ch, const char* name) {
  return {static_cast<std::uint16_t>(0x0200U | (static_cast<unsigned>(ch) << 4U)), name, "rad/s", ParamField::kLadrcBandwidth,
          static_cast<std::uint8_t>(ch), 0.0F, D::kBandwidthMaxRadS, true, false, false, ArmedRule::kBoundedStep};
}
constexpr ParamInfo count(std::uint16_t id, const char* name, const char* unit, ParamField f, float lo, float hi) {
  return {id, name, unit, f, 0U, lo, hi, false, false, true, ArmedRule::kAllowed};
}
constexpr ParamInfo thruster(std::uint16_t t, const char* name) {
  return {static_cast<std::uint16_t>(0x0500U | static_cast<unsigned>(t)), name, "N", ParamField::kThrusterFullScale,
          static_cast<std::uint8_t>(t), D::kFullScaleMinN, D::kFullScaleMaxN, false, false, false, ArmedRule::kRefused};
}
}  // namespace detail

// Armed rules (docs/parameters.md gives the same reasons):
//  * gains, bounded step: the laws are stateless, a gain only scales a term of U;
//  * observer bandwidth, refused: new observer gains re-initialise the observer (a transient of
//    the estimates, z3 above all, straight into U);
//  * timeouts, allowed: they change only when the task declares failsafe or restarts, never U
//    (a shorter timeout can only reach failsafe sooner: the safe direction);
//  * thruster full scale, refused: the int16 command means a fraction of full scale, so the ESCs
//    would apply another force for the same command, a thrust step.
inline constexpr ParamInfo kParams[] = {
    detail::ntsm(0, 0, "ntsm.x.beta"),         detail::ntsm(0, 1, "ntsm.x.lambda"),
    detail::ntsm(0, 2, "ntsm.x.j"),            detail::ntsm(0, 3, "ntsm.x.sigma"),
    detail::ntsm(1, 0, "ntsm.y.beta"),         detail::ntsm(1, 1, "ntsm.y.lambda"),
    detail::ntsm(1, 2, "ntsm.y.j"),            detail::ntsm(1, 3, "ntsm.y.sigma"),
    detail::ntsm(2, 0, "ntsm.z.beta"),         detail::ntsm(2, 1, "ntsm.z.lambda"),
    detail::ntsm(2, 2, "ntsm.z.j"),            detail::ntsm(2, 3, "ntsm.z.sigma"),
    detail::ntsm(3, 0, "ntsm.theta.beta"),     detail::ntsm(3, 1, "ntsm.theta.lambda"),
    detail::ntsm(3, 2, "ntsm.theta.j"),        detail::ntsm(3, 3, "ntsm.theta.sigma"),
    detail::ntsm(4, 0, "ntsm.psi.beta"),       detail::ntsm(4, 1, "ntsm.psi.lambda"),
    detail::ntsm(4, 2, "ntsm.psi.j"),          detail::ntsm(4, 3, "ntsm.psi.sigma"),
    detail::ladrc(0, "ladrc.x.bandwidth_rad_s"), detail::ladrc(1, "ladrc.y.bandwidth_rad_s"),
    detail::ladrc(2, "ladrc.z.bandwidth_rad_s"), detail::ladrc(3, "ladrc.theta.bandwidth_rad_s"),
    detail::ladrc(4, "ladrc.psi.bandwidth_rad_s"),
    {0x0300U, "observer_bandwidth_rad_s", "rad/s", ParamField::kObserverBandwidth, 0U, 0.0F,
     ParamDefaults::kBandwidthMaxRadS, true, false, false, ArmedRule::kRefused},
    detail::count(0x0400U, "controller.sensor_timeout_periods", "periods", ParamField::kSensorTimeout,
                  ParamDefaults::kTimeoutMinPeriods, ParamDefaults::kCountMaxPeriods),
    detail::count(0x0401U, "controller.max_latency_periods", "periods", ParamField::kMaxLatency, 0.0F,
                  ParamDefaults::kCountMaxPeriods),
    detail::count(0x0402U, "controller.restart_confirm_samples", "samples", ParamField::kRestartConfirm,
                  ParamDefaults::kRestartConfirmMin, ParamDefaults::kRestartConfirmMax),
    detail::count(0x0403U, "controller.coast_max_periods", "periods", ParamField::kCoastMax, 0.0F,
                  ParamDefaults::kCountMaxPeriods),
    detail::thruster(0, "thruster.0.full_scale_n"), detail::thruster(1, "thruster.1.full_scale_n"),
    detail::thruster(2, "thruster.2.full_scale_n"), detail::thruster(3, "thruster.3.full_scale_n"),
    detail::thruster(4, "thruster.4.full_scale_n"), detail::thruster(5, "thruster.5.full_scale_n"),
};
inline constexpr std::size_t kParamCount = sizeof(kParams) / sizeof(kParams[0]);
static_assert(kNumThrusters == 6, "one full-scale entry per thruster of the default layout");
static_assert(kNumChannels == 5, "NTSM and LADRC entries per channel");
static_assert(kParamCount <= 0xFFFFU, "a list index is 16 bits");

/// Index of the parameter with this id, or kParamCount.
constexpr std::size_t paramIndex(std::uint16_t id) {
  for (std::size_t i = 0; i < kParamCount; ++i) {
    if (kParams[i].id == id) return i;
  }
  return kParamCount;
}

/// The parts of the task a change of this parameter touches (param_change bits).
constexpr std::uint8_t changeOf(const ParamInfo& p) {
  switch (p.field) {
    case ParamField::kObserverBandwidth:
      return param_change::kObserver;
    case ParamField::kSensorTimeout:
    case ParamField::kMaxLatency:
    case ParamField::kRestartConfirm:
    case ParamField::kCoastMax:
      return param_change::kFreshness;
    case ParamField::kThrusterFullScale:
      return param_change::kThrusters;
    default:
      return param_change::kLaws;
  }
}

/// One parameter's value: real for a real parameter, count for a count.
template <class T>
struct ParamValue {
  T real{};
  std::uint16_t count = 0;
};

/// The value of p in c.
template <class T>
ParamValue<T> readParam(const TaskConfig<T>& c, const ParamInfo& p) {
  ParamValue<T> v;
  const std::size_t i = p.index;
  switch (p.field) {
    case ParamField::kNtsmBeta: v.real = c.controller.ntsm[i].beta; break;
    case ParamField::kNtsmLambda: v.real = c.controller.ntsm[i].lambda; break;
    case ParamField::kNtsmJ: v.real = c.controller.ntsm[i].j; break;
    case ParamField::kNtsmSigma: v.real = c.controller.ntsm[i].sigma; break;
    case ParamField::kLadrcBandwidth: v.real = c.controller.ladrc[i].wc_rad_s; break;
    case ParamField::kObserverBandwidth: v.real = c.controller.observer_bw_rad_s; break;
    case ParamField::kSensorTimeout: v.count = c.sensor_timeout_periods; break;
    case ParamField::kMaxLatency: v.count = c.max_latency_periods; break;
    case ParamField::kRestartConfirm: v.count = c.restart_confirm_samples; break;
    case ParamField::kCoastMax: v.count = c.coast_max_periods; break;
    case ParamField::kThrusterFullScale: v.real = c.thrusters[i].max_force_n; break;
  }
  return v;
}

/// Writes v as p into c (no checks: ParamServer checks before it writes).
template <class T>
void writeParam(TaskConfig<T>& c, const ParamInfo& p, const ParamValue<T>& v) {
  const std::size_t i = p.index;
  switch (p.field) {
    case ParamField::kNtsmBeta: c.controller.ntsm[i].beta = v.real; break;
    case ParamField::kNtsmLambda: c.controller.ntsm[i].lambda = v.real; break;
    case ParamField::kNtsmJ: c.controller.ntsm[i].j = v.real; break;
    case ParamField::kNtsmSigma: c.controller.ntsm[i].sigma = v.real; break;
    case ParamField::kLadrcBandwidth: c.controller.ladrc[i].wc_rad_s = v.real; break;
    case ParamField::kObserverBandwidth: c.controller.observer_bw_rad_s = v.real; break;
    case ParamField::kSensorTimeout: c.sensor_timeout_periods = v.count; break;
    case ParamField::kMaxLatency: c.max_latency_periods = v.count; break;
    case ParamField::kRestartConfirm: c.restart_confirm_samples = v.count; break;
    case ParamField::kCoastMax: c.coast_max_periods = v.count; break;
    case ParamField::kThrusterFullScale: c.thrusters[i].max_force_n = v.real; break;
  }
}

/// The default of p: its field in defaultTaskConfig() (paperControllerConfig(), AppDefaults).
/// Host side and start-up only (defaultTaskConfig builds a whole configuration).
template <class T>
ParamValue<T> defaultParam(const ParamInfo& p) {
  return readParam(defaultTaskConfig<T>(LawKind::kNtsm), p);
}

/// The binary32 wire value <-> scalar T. fromWire: Exact or Rounded with out set, NotFinite or
/// TooLarge (T cannot hold it) with out untouched. toWire: the nearest binary32, status Exact or
/// Rounded. Integer-only for fixed point.
template <class T>
struct ParamWire;

namespace detail {
template <class F>
struct IeeeParamWire {
  static proto::WireStatus fromWire(std::uint32_t bits, F& out) {
    if (!proto::wireFinite(bits)) return proto::WireStatus::NotFinite;
    out = static_cast<F>(proto::wireFloat(bits));
    return proto::WireStatus::Exact;
  }
  static std::uint32_t toWire(F v, proto::WireStatus& status) {
    const auto f = static_cast<float>(v);
    status = static_cast<F>(f) == v ? proto::WireStatus::Exact : proto::WireStatus::Rounded;
    return proto::wireBits(f);
  }
};
}  // namespace detail

template <>
struct ParamWire<float> : detail::IeeeParamWire<float> {};
template <>
struct ParamWire<double> : detail::IeeeParamWire<double> {};

template <int F>
struct ParamWire<Fixed<F>> {
  static proto::WireStatus fromWire(std::uint32_t bits, Fixed<F>& out) {
    std::int64_t raw = 0;
    const proto::WireStatus st = proto::wireToScaled(bits, F, raw);
    if (st == proto::WireStatus::NotFinite || st == proto::WireStatus::TooLarge) return st;
    if (raw > Fixed<F>::kRawMax || raw < Fixed<F>::kRawMin) return proto::WireStatus::TooLarge;
    out = Fixed<F>::fromRaw(static_cast<std::int32_t>(raw));
    return st;
  }
  static std::uint32_t toWire(Fixed<F> v, proto::WireStatus& status) {
    return proto::scaledToWire(v.raw(), F, status);
  }
};

/// The wire value of v as p.
template <class T>
std::uint32_t paramToWire(const ParamInfo& p, const ParamValue<T>& v, proto::WireStatus& status) {
  if (p.integer) return proto::scaledToWire(v.count, 0, status);
  return ParamWire<T>::toWire(v.real, status);
}

/// Checks the wire value bits against p's range and T: Ok (out set), OutOfRange (not finite or
/// outside the range as sent) or NotRepresentable (in range, but T or the count cannot hold it
/// inside the range).
template <class T>
proto::ParamReason paramFromWire(const ParamInfo& p, std::uint32_t bits, ParamValue<T>& out) {
  using proto::ParamReason;
  using proto::WireStatus;
  if (!proto::wireFinite(bits)) return ParamReason::OutOfRange;
  const std::int64_t key = proto::wireOrderKey(bits);
  const std::int64_t lo = proto::wireOrderKey(proto::wireBits(p.min));
  const std::int64_t hi = proto::wireOrderKey(proto::wireBits(p.max));
  if (p.min_open ? key <= lo : key < lo) return ParamReason::OutOfRange;
  if (p.max_open ? key >= hi : key > hi) return ParamReason::OutOfRange;
  if (p.integer) {
    std::int64_t n = 0;
    if (proto::wireToScaled(bits, 0, n) != WireStatus::Exact) return ParamReason::NotRepresentable;
    out.count = static_cast<std::uint16_t>(n);  // 0 .. kCountMaxPeriods by the range check
    return ParamReason::Ok;
  }
  T v{};
  T lo_t{};
  T hi_t{};
  const WireStatus st = ParamWire<T>::fromWire(bits, v);
  if (st == WireStatus::NotFinite || st == WireStatus::TooLarge) return ParamReason::NotRepresentable;
  if (ParamWire<T>::fromWire(proto::wireBits(p.min), lo_t) == WireStatus::TooLarge ||
      ParamWire<T>::fromWire(proto::wireBits(p.max), hi_t) == WireStatus::TooLarge) {
    return ParamReason::NotRepresentable;
  }
  // Rounded into T, the value must still be inside the range (Q16.16: lambda 1.000001 -> 1.0).
  if (p.min_open ? !(lo_t < v) : v < lo_t) return ParamReason::NotRepresentable;
  if (p.max_open ? !(v < hi_t) : hi_t < v) return ParamReason::NotRepresentable;
  out.real = v;
  return ParamReason::Ok;
}

}  // namespace auv::app
