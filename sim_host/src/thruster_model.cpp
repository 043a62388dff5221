// SPDX-License-Identifier: Apache-2.0
#include "auv/sim/thruster_model.hpp"

#include <cmath>

namespace auv::sim {

namespace {

constexpr double kMaxTimeConstantS = 10.0;
constexpr double kMaxRateLimitPerS = 1000.0;

double signedSquare(double x) { return x * std::fabs(x); }

}  // namespace

bool ThrusterModelSpec::identity() const {
  if (dynamics != ThrusterDynamics::kZeroOrder || rate_limit_per_s != 0.0) return false;
  ThrustCurve<double> c;
  return c.configure(curve) == ThrustCurveError::kOk && c.identity();
}

std::string validate(const ThrusterModelSpec& s) {
  if (!(s.time_constant_s > 0.0 && s.time_constant_s <= kMaxTimeConstantS))
    return "thrusters.time_constant_s must be in (0, 10] s";
  if (!(s.bessa_linear_share >= 0.0 && s.bessa_linear_share <= 1.0))
    return "thrusters.bessa_linear_share must be in [0, 1]";
  if (!(s.rate_limit_per_s == 0.0 || (s.rate_limit_per_s > 0.0 && s.rate_limit_per_s <= kMaxRateLimitPerS)))
    return "thrusters.rate_limit_per_s must be 0 (none) or in (0, 1000]";
  switch (validate(s.curve)) {
    case ThrustCurveError::kOk: break;
    case ThrustCurveError::kBadConversion: return "thrusters.conversion must be linear, quadratic or table";
    case ThrustCurveError::kBadDeadBand: return "thrusters.dead_band must be in [0, 0.5]";
    case ThrustCurveError::kBadReverseRatio: return "thrusters.reverse_ratio must be in (0, 1]";
    case ThrustCurveError::kBadTable:
      return "thrusters.table must be 2 to 9 strictly increasing values from 0 to 1 (with thrusters.conversion = table)";
  }
  if (s.curve.conversion != ThrustConversion::kTable && s.curve.table_points != 0)
    return "thrusters.table is used only with thrusters.conversion = table";
  return "";
}

const char* dynamicsName(ThrusterDynamics d) {
  switch (d) {
    case ThrusterDynamics::kZeroOrder: return "zero_order";
    case ThrusterDynamics::kFirstOrder: return "first_order";
    case ThrusterDynamics::kYoerger: return "yoerger";
    case ThrusterDynamics::kBessa: return "bessa";
  }
  return "?";
}

bool parseDynamics(const std::string& n, ThrusterDynamics& out) {
  for (ThrusterDynamics d : {ThrusterDynamics::kZeroOrder, ThrusterDynamics::kFirstOrder,
                             ThrusterDynamics::kYoerger, ThrusterDynamics::kBessa}) {
    if (n == dynamicsName(d)) {
      out = d;
      return true;
    }
  }
  return false;
}

const char* conversionName(ThrustConversion c) {
  switch (c) {
    case ThrustConversion::kLinear: return "linear";
    case ThrustConversion::kQuadratic: return "quadratic";
    case ThrustConversion::kTable: return "table";
  }
  return "?";
}

bool parseConversion(const std::string& n, ThrustConversion& out) {
  for (ThrustConversion c : {ThrustConversion::kLinear, ThrustConversion::kQuadratic, ThrustConversion::kTable}) {
    if (n == conversionName(c)) {
      out = c;
      return true;
    }
  }
  return false;
}

ThrusterBank::ThrusterBank(const ThrusterModelSpec& spec, double max_force_n)
    : spec_(spec), max_force_n_(max_force_n) {
  (void)curve_.configure(spec.curve);  // validated by the caller
}

void ThrusterBank::step(double dt_s, const std::array<double, kNumThrusters>& u) {
  const double tau = spec_.time_constant_s;
  const double k = spec_.bessa_linear_share;
  for (std::size_t i = 0; i < kNumThrusters; ++i) {
    const double target = std::fmax(-1.0, std::fmin(1.0, u[i]));
    if (spec_.rate_limit_per_s > 0.0) {
      const double max_step = spec_.rate_limit_per_s * dt_s;
      v_[i] += std::fmax(-max_step, std::fmin(max_step, target - v_[i]));
    } else {
      v_[i] = target;
    }
    const double v = v_[i];
    double& n = n_[i];
    switch (spec_.dynamics) {
      case ThrusterDynamics::kZeroOrder: n = v; break;
      // Exact for a held input: stable for any dt.
      case ThrusterDynamics::kFirstOrder: n += (v - n) * (1.0 - std::exp(-dt_s / tau)); break;
      // Explicit Euler at the plant's step (1 ms against tau >= 10 ms in every shipped file).
      case ThrusterDynamics::kYoerger: n += dt_s / tau * (signedSquare(v) - signedSquare(n)); break;
      case ThrusterDynamics::kBessa:
        n += dt_s / tau * (k * (v - n) + (1.0 - k) * (signedSquare(v) - signedSquare(n)));
        break;
    }
  }
}

std::array<double, kNumThrusters> ThrusterBank::forces() const {
  std::array<double, kNumThrusters> f{};
  for (std::size_t i = 0; i < kNumThrusters; ++i) f[i] = curve_.thrust(n_[i]) * max_force_n_;
  return f;
}

}  // namespace auv::sim
