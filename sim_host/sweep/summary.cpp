// SPDX-License-Identifier: Apache-2.0
#include "summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace auv::sweep {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double finiteOrInf(double v) { return std::isfinite(v) ? v : kInf; }

std::string statJson(const Stat& s) {
  return "{\"median\": " + jsonNumber(s.median) + ", \"p95\": " + jsonNumber(s.p95) +
         ", \"worst\": " + jsonNumber(s.worst) + "}";
}

std::string cell(double v) {
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return "never";
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::string stat3(const Stat& s) { return cell(s.median) + "/" + cell(s.p95) + "/" + cell(s.worst); }

std::string pointLabel(const std::vector<std::pair<std::string, double>>& point) {
  std::string s;
  for (const auto& kv : point) {
    char b[40];
    std::snprintf(b, sizeof b, "%.6g", kv.second);
    s += (s.empty() ? "" : ",") + kv.first + "=" + b;
  }
  return s.empty() ? "-" : s;
}

}  // namespace

double nearestRank(std::vector<double> values, int p) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  std::size_t rank = (static_cast<std::size_t>(p) * n + 99) / 100;  // ceil(p n / 100)
  rank = std::max<std::size_t>(1, std::min(rank, n));
  return values[rank - 1];
}

Stat statOf(const std::vector<double>& values) {
  return {nearestRank(values, kMedianPct), nearestRank(values, kHighPct), nearestRank(values, 100)};
}

std::vector<Group> summarize(const std::vector<Record>& records) {
  struct Acc {
    Group g;
    std::vector<double> avg, max, conv, tv, sat;
  };
  std::vector<Acc> acc;
  for (const Record& r : records) {
    Acc* a = nullptr;
    for (Acc& x : acc)
      if (x.g.condition == r.condition && x.g.point == r.point && x.g.controller == r.controller) a = &x;
    if (a == nullptr) {
      acc.push_back({});
      a = &acc.back();
      a->g.condition = r.condition;
      a->g.point = r.point;
      a->g.controller = r.controller;
    }
    ++a->g.count;
    if (r.status != "ok") {
      ++a->g.failures;
      continue;
    }
    a->avg.push_back(finiteOrInf(r.avg_m));
    a->max.push_back(finiteOrInf(r.max_m));
    a->conv.push_back(r.converge_s < 0 ? kInf : finiteOrInf(r.converge_s));
    if (r.converge_s < 0) ++a->g.never;
    a->tv.push_back(finiteOrInf(r.tv_total_pct));
    a->sat.push_back(finiteOrInf(r.sat_total_s));
  }
  std::vector<Group> out;
  for (Acc& a : acc) {
    a.g.avg_m = statOf(a.avg);
    a.g.max_m = statOf(a.max);
    a.g.converge_s = statOf(a.conv);
    a.g.tv_total_pct = statOf(a.tv);
    a.g.sat_total_s = statOf(a.sat);
    out.push_back(a.g);
  }
  return out;
}

std::string summaryJson(const std::vector<Group>& groups) {
  std::string s = "{\"percentile_rule\": \"nearest-rank\", \"percentiles\": [" + std::to_string(kMedianPct) +
                  ", " + std::to_string(kHighPct) + "], \"groups\": [";
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const Group& g = groups[i];
    std::string point = "{";
    for (std::size_t k = 0; k < g.point.size(); ++k)
      point += (k ? ", " : "") + jsonString(g.point[k].first) + ": " + jsonNumber(g.point[k].second);
    point += "}";
    const std::string conv = statJson(g.converge_s);
    s += std::string(i ? ",\n  " : "\n  ") + "{\"condition\": " + jsonString(g.condition) + ", \"point\": " + point +
         ", \"controller\": " + jsonString(g.controller) + ", \"count\": " + std::to_string(g.count) +
         ", \"failures\": " + std::to_string(g.failures) + ", \"avg_m\": " + statJson(g.avg_m) +
         ", \"max_m\": " + statJson(g.max_m) + ", \"converge_s\": " + conv.substr(0, conv.size() - 1) +
         ", \"never\": " + std::to_string(g.never) + "}, \"tv_total_pct\": " + statJson(g.tv_total_pct) +
         ", \"sat_total_s\": " + statJson(g.sat_total_s) + "}";
  }
  return s + "\n]}\n";
}

std::string summaryTable(const std::vector<Group>& groups) {
  char b[512];
  std::string s;
  std::snprintf(b, sizeof b, "%-14s %-28s %-6s %5s %4s | %-26s | %-26s | %-20s | %-20s | %-18s\n", "condition",
                "point", "ctrl", "n", "fail", "avg_m med/p95/worst", "max_m med/p95/worst", "converge_s",
                "thrust TV %", "saturated s");
  s += b;
  s += std::string(190, '-') + "\n";
  for (const Group& g : groups) {
    std::snprintf(b, sizeof b, "%-14s %-28s %-6s %5zu %4zu | %-26s | %-26s | %-20s | %-20s | %-18s\n",
                  g.condition.c_str(), pointLabel(g.point).c_str(), g.controller.c_str(), g.count, g.failures,
                  stat3(g.avg_m).c_str(), stat3(g.max_m).c_str(), stat3(g.converge_s).c_str(),
                  stat3(g.tv_total_pct).c_str(), stat3(g.sat_total_s).c_str());
    s += b;
  }
  s += "median/p95/worst: nearest rank over the ok runs (docs/sweep.md); never: not converged; "
       "TV: total variation of the commands summed over the thrusters; saturated: time at |cmd| >= 99.9 %, "
       "summed over the thrusters\n";
  return s;
}

}  // namespace auv::sweep
