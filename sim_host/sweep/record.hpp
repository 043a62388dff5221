// SPDX-License-Identifier: Apache-2.0
// One run of a sweep as a record and as its JSON line (docs/sweep.md "Output"), and the thrust
// activity figures taken from a case's rows. Host only (sim_host).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "auv/core/vehicle.hpp"
#include "auv/sim/run.hpp"

namespace auv::sweep {

/// A thruster counts as saturated at a control instant when |command| >= this, in % of its
/// limit (the commands span -100 .. +99.99 %, sim::SampleRow::cmd_pct).
inline constexpr double kSaturationPct = 99.9;

/// Thrust activity over all rows of a run, per thruster: the total variation of its command
/// (sum over consecutive rows of |cmd_pct[k] - cmd_pct[k-1]|, in %), and the time at saturation
/// (the number of rows with |cmd_pct| >= kSaturationPct times the control period, s: each
/// command is held for one period). A non-finite command makes that thruster's figures NaN.
struct Activity {
  std::array<double, kNumThrusters> tv_pct{}, sat_s{};
};
Activity thrustActivity(const std::vector<sim::SampleRow>& rows, double control_period_s);

struct Record {
  std::string condition;
  std::vector<std::pair<std::string, double>> point;  ///< sweep key -> value
  std::uint64_t point_index = 0;                      ///< the point's index (auv-sweep scenario)
  std::string controller;                             ///< ntsm | ladrc | pid
  std::uint64_t seed_index = 0, seed = 0;
  std::vector<std::pair<std::string, double>> drawn;  ///< spread key -> value
  std::string status;                                 ///< sim::runStatusName()
  /// The figures below are meaningful only when status is "ok" (NaN otherwise, null in JSON).
  double avg_m = 0, max_m = 0;
  double converge_s = -1;  ///< negative: never converged (null in JSON)
  std::array<double, kNumThrusters> tv_pct{}, sat_s{};
  double tv_total_pct = 0, sat_total_s = 0;  ///< sums over the thrusters, in thruster order
};

/// The record of a finished case.
Record makeRecord(const std::string& condition, const std::vector<std::pair<std::string, double>>& point,
                  std::uint64_t point_index, std::uint64_t seed_index, std::uint64_t seed,
                  const std::vector<std::pair<std::string, double>>& drawn, const sim::CaseResult& r,
                  double control_period_s);

/// One line of JSON without its newline; keys in this order: condition, point, point_index, controller,
/// seed_index, seed, drawn, status, avg_m, max_m, converge_s, tv_pct, tv_total_pct, sat_s,
/// sat_total_s. Numbers %.17g (exact); a non-finite number or a never-converged run is null.
std::string jsonLine(const Record& r);

/// Reads a line jsonLine() wrote (any JSON whitespace and key order; unknown keys ignored).
/// false with error set (what is wrong) on anything else.
bool parseJsonLine(const std::string& line, Record& out, std::string& error);

/// "a JSON string" with ", \, control characters escaped.
std::string jsonString(const std::string& s);
/// exactNumber(), or null if v is not finite.
std::string jsonNumber(double v);

}  // namespace auv::sweep
