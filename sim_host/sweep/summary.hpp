// SPDX-License-Identifier: Apache-2.0
// The summary of a sweep (docs/sweep.md "Statistics"): per condition, sweep point and
// controller, the count, the failures and the nearest-rank median, 95th percentile and worst of
// avg_m, max_m, the convergence time, the total variation summed over the thrusters and the
// time at saturation summed over them. Host only (sim_host).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "record.hpp"

namespace auv::sweep {

/// The percentiles reported, in %.
inline constexpr int kMedianPct = 50;
inline constexpr int kHighPct = 95;

/// Nearest rank: the value of rank ceil(p/100 n) (1-based) of the n values sorted ascending;
/// +inf sorts last. p in [1, 100]. NaN if values is empty.
double nearestRank(std::vector<double> values, int p);

struct Stat {
  double median, p95, worst;  ///< NaN: no value; +inf: the value is "never" / not finite
};
Stat statOf(const std::vector<double>& values);

struct Group {
  std::string condition;
  std::vector<std::pair<std::string, double>> point;
  std::string controller;
  std::size_t count = 0;     ///< runs
  std::size_t failures = 0;  ///< runs with status other than "ok"
  std::size_t never = 0;     ///< ok runs that never converged
  /// Over the ok runs; a never-converged run's convergence time and any non-finite figure
  /// count as +inf (they sort worst).
  Stat avg_m{}, max_m{}, converge_s{}, tv_total_pct{}, sat_total_s{};
};

/// The groups in the order their first record appears.
std::vector<Group> summarize(const std::vector<Record>& records);

/// {"percentile_rule": "nearest-rank", "percentiles": [50, 95], "groups": [...]} and a newline;
/// per group: condition, point, controller, count, failures, then per figure {"median", "p95",
/// "worst"} (null: no value or never), converge_s also "never".
std::string summaryJson(const std::vector<Group>& groups);

/// The same as a text table, one line per group, with a header and the rule under it.
std::string summaryTable(const std::vector<Group>& groups);

}  // namespace auv::sweep
