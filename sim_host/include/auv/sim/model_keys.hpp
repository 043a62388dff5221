// SPDX-License-Identifier: Apache-2.0
// The scenario keys of the realistic vehicle (README "Scenario files", docs/robustness.md):
//
//   sensors.seed                                    the sensor models' generator (whole, >= 0)
//   sensors.<group>.rate_hz | latency_s | dropout   group: position, depth, attitude
//   sensors.<c>.noise_std | bias | bias_walk_std    c: x, y, z, theta, psi (m or rad)
//   plant.m11 | m22 | m33 | m55 | m66               the plant's inertia (kg, kg m^2), > 0
//   plant.d<ii>_lin | d<ii>_quad                    its damping (Table 1's form), >= 0
//   thrusters.dynamics    zero_order | first_order | yoerger | bessa
//   thrusters.time_constant_s | bessa_linear_share | rate_limit_per_s
//   thrusters.conversion  linear | quadratic | table
//   thrusters.dead_band | reverse_ratio
//   thrusters.table       2 to 9 numbers: the interpolated curve
//
// The plant.* keys change the simulated vehicle only: the controller keeps its nominal model
// (the paper's), so they are model mismatch. The thruster curve is the vehicle's, known to both
// sides: the plant converts with it and the controller inverts it (TaskConfig::thrust_curve).
// All default to the paper's ideal world, whose runs stay bit for bit what they were.
#pragma once

#include <string>

#include "auv/sim/scenario.hpp"

namespace auv::sim {

/// True for the keys above (thrusters.max_force_n is the parser's own).
bool isModelKey(const std::string& key);

/// Applies one key. False with `error` naming the key and the rule (the caller adds the line).
bool parseModelKey(const std::string& key, const std::string& value, Scenario& s, std::string& error);

/// The value of a numeric key above (not the named choices nor the table).
bool modelNumber(const Scenario& s, const std::string& key, double& out);

/// Checks across keys once all are read: false with `error` and the key at fault.
bool finishModelKeys(const Scenario& s, std::string& error, std::string& key);

}  // namespace auv::sim
