// SPDX-License-Identifier: Apache-2.0
#include "auv/sim/scenario.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "auv/core/paper_params.hpp"

namespace auv::sim {

Tuning::Tuning() {
  const ControllerConfig<double> c = paperControllerConfig<double>();
  for (int i = 0; i < 5; ++i) ntsm[i] = {c.ntsm[i].beta, c.ntsm[i].lambda, c.ntsm[i].j, c.ntsm[i].sigma};
  ladrc_bandwidth_rad_s = c.ladrc[0].wc_rad_s;
  ladrc_feed_rate = c.ladrc[0].feed_rate;
  ladrc_feed_accel = c.ladrc[0].feed_accel;
}

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

bool parseNumber(const std::string& v, double& out) {
  if (v.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (errno != 0 || end == v.c_str() || *end != '\0' || !std::isfinite(d)) return false;
  out = d;
  return true;
}

enum class Range { kAny, kPositive, kNonNegative, kPitch, kLambda, kBool, kCount };

// A static table (no allocation: the parser also runs inside leak-checked tests).
struct Key {
  const char* name;
  Range range;
  double& (*get)(Scenario&);
};

constexpr Key kKeys[] = {
    {"duration_s", Range::kPositive, [](Scenario& s) -> double& { return s.duration_s; }},
    {"control_period_s", Range::kPositive, [](Scenario& s) -> double& { return s.control_period_s; }},
    {"plant_step_s", Range::kPositive, [](Scenario& s) -> double& { return s.plant_step_s; }},
    {"observer_bandwidth_rad_s", Range::kPositive, [](Scenario& s) -> double& { return s.observer_bandwidth_rad_s; }},
    {"metrics.window_start_s", Range::kNonNegative, [](Scenario& s) -> double& { return s.window_start_s; }},
    {"metrics.converge_threshold_m", Range::kPositive, [](Scenario& s) -> double& { return s.converge_threshold_m; }},
    {"reference.center_x_m", Range::kAny, [](Scenario& s) -> double& { return s.ref_center_x_m; }},
    {"reference.center_y_m", Range::kAny, [](Scenario& s) -> double& { return s.ref_center_y_m; }},
    {"reference.radius_m", Range::kNonNegative, [](Scenario& s) -> double& { return s.ref_radius_m; }},
    {"reference.rate_rad_s", Range::kAny, [](Scenario& s) -> double& { return s.ref_rate_rad_s; }},
    {"reference.z0_m", Range::kAny, [](Scenario& s) -> double& { return s.ref_z0_m; }},
    {"reference.descent_m_s", Range::kAny, [](Scenario& s) -> double& { return s.ref_descent_m_s; }},
    {"reference.pitch_rad", Range::kPitch, [](Scenario& s) -> double& { return s.ref_pitch_rad; }},
    {"reference.yaw0_rad", Range::kAny, [](Scenario& s) -> double& { return s.ref_yaw0_rad; }},
    {"reference.yaw_rate_rad_s", Range::kAny, [](Scenario& s) -> double& { return s.ref_yaw_rate_rad_s; }},
    {"initial.x_m", Range::kAny, [](Scenario& s) -> double& { return s.initial.eta[0]; }},
    {"initial.y_m", Range::kAny, [](Scenario& s) -> double& { return s.initial.eta[1]; }},
    {"initial.z_m", Range::kAny, [](Scenario& s) -> double& { return s.initial.eta[2]; }},
    {"initial.theta_rad", Range::kPitch, [](Scenario& s) -> double& { return s.initial.eta[3]; }},
    {"initial.psi_rad", Range::kAny, [](Scenario& s) -> double& { return s.initial.eta[4]; }},
    {"initial.u_m_s", Range::kAny, [](Scenario& s) -> double& { return s.initial.nu[0]; }},
    {"initial.v_m_s", Range::kAny, [](Scenario& s) -> double& { return s.initial.nu[1]; }},
    {"initial.w_m_s", Range::kAny, [](Scenario& s) -> double& { return s.initial.nu[2]; }},
    {"initial.q_rad_s", Range::kAny, [](Scenario& s) -> double& { return s.initial.nu[3]; }},
    {"initial.r_rad_s", Range::kAny, [](Scenario& s) -> double& { return s.initial.nu[4]; }},
    {"current.north_m_s", Range::kAny, [](Scenario& s) -> double& { return s.environment.current_north_m_s; }},
    {"current.east_m_s", Range::kAny, [](Scenario& s) -> double& { return s.environment.current_east_m_s; }},
    {"disturbance.scale", Range::kNonNegative, [](Scenario& s) -> double& { return s.environment.disturbance_scale; }},
    {"ntsm.x.beta", Range::kPositive, [](Scenario& s) -> double& { return s.tuning.ntsm[0].beta; }},
    {"ntsm.x.lambda", Range::kLambda, [](Scenario& s) -> double& { return s.tuning.ntsm[0].lambda; }},
    {"ntsm.x.j", Range::kPositive, [](Scenario& s) -> double& { return s.tuning.ntsm[0].j; }},
    {"ntsm.x.sigma", Range::kPositive, [](Scenario& s) -> double& { return s.tuning.ntsm[0].sigma; }},
    {"ntsm.y.beta", Range::kPositive, [](Scenario& s) -> double& { return s.tuning.ntsm[1].beta; }},
    {"ntsm.y.lambda", Range::kLambda, [](Scenario& s) -> double& { return s.tuning.ntsm[1].lambda; }},
    {"ntsm.y.j", Range::kPositive, [](Scenario& s) -> double& { return s.tuning.ntsm[1].j; }},
    {"ntsm.y.sigma", Range::kPositive, [](Scenario& s) -> double& { return s.tuning.ntsm[1].sigma; }},
    {"ntsm.z.beta", Range::kPositive, [](Scenario& s) -> double& { return s.tuning.ntsm[2].beta; }},
    {"ntsm.z.lambda", Range::kLambda, [](Scenario& s) -> double& { return s.tuning.ntsm[2].lambda; }},
    {"ntsm.z.j", Range::kPositive, [](Scenario& s) -> double& { return s.tuning.ntsm[2].j; }},
    {"ntsm.z.sigma", Range::kPositive, [](Scenario& s) -> double& { return s.tuning.ntsm[2].sigma; }},
    {"ntsm.theta.beta", Range::kPositive, [](Scenario& s) -> double& { return s.tuning.ntsm[3].beta; }},
    {"ntsm.theta.lambda", Range::kLambda, [](Scenario& s) -> double& { return s.tuning.ntsm[3].lambda; }},
    {"ntsm.theta.j", Range::kPositive, [](Scenario& s) -> double& { return s.tuning.ntsm[3].j; }},
    {"ntsm.theta.sigma", Range::kPositive, [](Scenario& s) -> double& { return s.tuning.ntsm[3].sigma; }},
    {"ntsm.psi.beta", Range::kPositive, [](Scenario& s) -> double& { return s.tuning.ntsm[4].beta; }},
    {"ntsm.psi.lambda", Range::kLambda, [](Scenario& s) -> double& { return s.tuning.ntsm[4].lambda; }},
    {"ntsm.psi.j", Range::kPositive, [](Scenario& s) -> double& { return s.tuning.ntsm[4].j; }},
    {"ntsm.psi.sigma", Range::kPositive, [](Scenario& s) -> double& { return s.tuning.ntsm[4].sigma; }},
    {"thrusters.max_force_n", Range::kPositive, [](Scenario& s) -> double& { return s.thruster_max_force_n; }},
    {"controller.sensor_timeout_periods", Range::kCount, [](Scenario& s) -> double& { return s.sensor_timeout_periods; }},
    {"ladrc.bandwidth_rad_s", Range::kPositive, [](Scenario& s) -> double& { return s.tuning.ladrc_bandwidth_rad_s; }},
};

const Key* findKey(const std::string& name) {
  for (const Key& k : kKeys)
    if (name == k.name) return &k;
  return nullptr;
}

bool setPaperKey(const std::string& key, double v, Scenario& s) {
  PaperFigures* fig = nullptr;
  std::string rest;
  if (key.rfind("paper.ntsm.", 0) == 0) {
    fig = &s.paper_ntsm;
    rest = key.substr(11);
  } else if (key.rfind("paper.ladrc.", 0) == 0) {
    fig = &s.paper_ladrc;
    rest = key.substr(12);
  } else {
    return false;
  }
  if (rest == "max_m") fig->max_m = v;
  else if (rest == "min_m") fig->min_m = v;
  else if (rest == "avg_m") fig->avg_m = v;
  else if (rest == "converge_s") fig->converge_s = v;
  else return false;
  return true;
}

const char* rangeText(Range r) {
  switch (r) {
    case Range::kPositive: return "must be > 0";
    case Range::kNonNegative: return "must be >= 0";
    case Range::kPitch: return "must be within (-1.4, 1.4) rad (pitch guard)";
    case Range::kLambda: return "must be in (1, 2)";
    case Range::kBool: return "must be 0 or 1";
    case Range::kCount: return "must be a whole number in [1, 1000]";
    case Range::kAny: break;
  }
  return "";
}

bool inRange(Range r, double v) {
  switch (r) {
    case Range::kPositive: return v > 0;
    case Range::kNonNegative: return v >= 0;
    case Range::kPitch: return std::fabs(v) < 1.4;
    case Range::kLambda: return v > 1 && v < 2;
    case Range::kBool: return v == 0 || v == 1;
    case Range::kCount: return v >= 1 && v <= 1000 && v == std::floor(v);
    case Range::kAny: break;
  }
  return true;
}

}  // namespace

bool parseScenario(const std::string& text, const std::string& source, Scenario& out,
                   std::string& error) {
  Scenario s;
  s.source = source;
  std::map<std::string, int> seen;  // key -> line it was set on
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  auto fail = [&](const std::string& what) {
    error = source + ":" + std::to_string(lineno) + ": " + what;
    return false;
  };
  while (std::getline(in, line)) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) return fail("expected 'key = value', got '" + line + "'");
    const std::string key = trim(line.substr(0, eq));
    const std::string val = trim(line.substr(eq + 1));
    if (key.empty()) return fail("missing key before '='");
    if (!seen.emplace(key, lineno).second) return fail("duplicate key '" + key + "'");
    if (key == "name") {
      if (val.empty() || val.find_first_of(" /\\\t") != std::string::npos)
        return fail("name must be non-empty without spaces or slashes");
      s.name = val;
      continue;
    }
    double v = 0;
    if (!parseNumber(val, v)) return fail("value of '" + key + "' is not a finite number: '" + val + "'");
    if (setPaperKey(key, v, s)) continue;
    if (key == "controller.observe_applied_thrust") {
      if (!inRange(Range::kBool, v)) return fail("'" + key + "' = " + val + ": " + rangeText(Range::kBool));
      s.observe_applied_thrust = v != 0;
      continue;
    }
    if (key == "ladrc.feed_rate" || key == "ladrc.feed_accel") {
      if (!inRange(Range::kBool, v)) return fail("'" + key + "' = " + val + ": " + rangeText(Range::kBool));
      (key == "ladrc.feed_rate" ? s.tuning.ladrc_feed_rate : s.tuning.ladrc_feed_accel) = v != 0;
      continue;
    }
    const Key* k = findKey(key);
    if (k == nullptr) return fail("unknown key '" + key + "'");
    if (!inRange(k->range, v)) return fail("'" + key + "' = " + val + ": " + rangeText(k->range));
    k->get(s) = v;
  }
  // Checks across keys point at the line of whichever of the keys was set last (the one that
  // made the combination invalid); with both at their defaults there is no line to name.
  auto failKeys = [&](const char* a, const char* b, const std::string& what) {
    const auto ia = seen.find(a), ib = seen.find(b);
    lineno = std::max(ia == seen.end() ? 0 : ia->second, ib == seen.end() ? 0 : ib->second);
    error = lineno > 0 ? source + ":" + std::to_string(lineno) + ": " + what : source + ": " + what;
    return false;
  };
  if (s.plant_step_s > s.control_period_s)
    return failKeys("plant_step_s", "control_period_s", "plant_step_s must not exceed control_period_s");
  const double period_us = s.control_period_s * 1e6;
  if (std::fabs(period_us - std::round(period_us)) > 1e-6 || period_us > 4e9)
    return failKeys("control_period_s", "control_period_s",
                    "control_period_s must be a whole number of microseconds, at most 4000 s");
  const double ratio = s.control_period_s / s.plant_step_s;
  if (std::fabs(ratio - std::round(ratio)) > 1e-9 * ratio)
    return failKeys("plant_step_s", "control_period_s",
                    "control_period_s must be a whole multiple of plant_step_s");
  if (s.duration_s / s.control_period_s > 1e7)
    return failKeys("duration_s", "control_period_s", "duration_s / control_period_s exceeds 1e7 steps");
  out = s;
  return true;
}

bool loadScenario(const std::string& path, Scenario& out, std::string& error) {
  std::ifstream f(path);
  if (!f) {
    error = path + ": cannot read scenario file";
    return false;
  }
  std::ostringstream ss;
  ss << f.rdbuf();
  return parseScenario(ss.str(), path, out, error);
}

}  // namespace auv::sim
