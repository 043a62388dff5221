// SPDX-License-Identifier: Apache-2.0
// Thruster models of the plant node: what a real thruster does with the command on the bus
// instead of producing the commanded force at once. Per thruster, in this order:
//
//   1. rate limit: the input the motor controller follows moves towards the bus command u at
//      most rate_limit_per_s (fraction of full command per second; 0 = no limit);
//   2. rotor dynamics of that input v, in a normalised rotor state n (n = v in steady state for
//      every model, so that the steady thrust is the curve's; UUV Simulator's dynamic models):
//        kZeroOrder   n = v
//        kFirstOrder  n' = (v - n) / tau
//        kYoerger     n' = (v|v| - n|n|) / tau     quadratic rotor drag: slow near zero
//        kBessa       n' = (k (v - n) + (1 - k)(v|v| - n|n|)) / tau
//                     a motor's linear back-EMF share k plus the propeller's quadratic load
//      tau = time_constant_s;
//   3. conversion: thrust = curve.thrust(n) * max_force_n, the same curve (core thrust_curve.hpp:
//      linear, quadratic or interpolated, dead band, reverse ratio) the firmware inverts.
//
// The default spec is the paper's ideal thruster (zero order, no limit, linear): identity()
// is true and the plant node keeps its old arithmetic, bit for bit.
//
// Host only (sim_host). Bad input: validate() names the first bad key.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "auv/core/thrust_curve.hpp"
#include "auv/core/vehicle.hpp"

namespace auv::sim {

enum class ThrusterDynamics { kZeroOrder, kFirstOrder, kYoerger, kBessa };

struct ThrusterModelSpec {
  ThrusterDynamics dynamics = ThrusterDynamics::kZeroOrder;
  double time_constant_s = 0.1;     ///< tau of the dynamics, in (0, 10] s
  double bessa_linear_share = 0.5;  ///< k of kBessa, in [0, 1]
  double rate_limit_per_s = 0.0;    ///< 0 = none, else in (0, 1000] (full command per second)
  ThrustCurveSpec<double> curve;    ///< shared with the controller (TaskConfig::thrust_curve)

  bool identity() const;
};

/// "" if usable, else the first bad key and why ("thrusters.time_constant_s must be ...").
std::string validate(const ThrusterModelSpec& spec);

/// "zero_order", "first_order", "yoerger", "bessa"; and back (false for another name).
const char* dynamicsName(ThrusterDynamics d);
bool parseDynamics(const std::string& name, ThrusterDynamics& out);
/// "linear", "quadratic", "table"; and back.
const char* conversionName(ThrustConversion c);
bool parseConversion(const std::string& name, ThrustConversion& out);

/// The vehicle's thrusters under one model; the plant node steps it at the plant's step.
class ThrusterBank {
 public:
  /// spec must pass validate(); max_force_n > 0 (the vehicle's forward limit of each thruster).
  ThrusterBank(const ThrusterModelSpec& spec, double max_force_n);

  /// Advances dt_s > 0 with the bus commands u (fractions of full command, -1..1) held.
  void step(double dt_s, const std::array<double, kNumThrusters>& u);
  /// The forces now (N).
  std::array<double, kNumThrusters> forces() const;
  /// The rotor states n now.
  const std::array<double, kNumThrusters>& rotor() const { return n_; }

 private:
  ThrusterModelSpec spec_;
  ThrustCurve<double> curve_;
  double max_force_n_;
  std::array<double, kNumThrusters> v_{}, n_{};
};

}  // namespace auv::sim
