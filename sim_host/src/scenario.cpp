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

#include <cfloat>
#include <cstdio>

#include "auv/app/freshness.hpp"
#include "auv/sim/task_config.hpp"
#include "auv/core/paper_params.hpp"
#include "auv/core/product_sum.hpp"
#include "auv/sim/input_file.hpp"
#include "auv/sim/mission_plan.hpp"
#include "auv/sim/model_keys.hpp"
#include "auv/sim/scenario_limits.hpp"

namespace auv::sim {

Tuning::Tuning() {
  const ControllerConfig<double> c = paperControllerConfig<double>();
  for (int i = 0; i < 5; ++i) ntsm[i] = {c.ntsm[i].beta, c.ntsm[i].lambda, c.ntsm[i].j, c.ntsm[i].sigma};
  ladrc_bandwidth_rad_s = c.ladrc[0].wc_rad_s;
  ladrc_feed_rate = c.ladrc[0].feed_rate;
  ladrc_feed_accel = c.ladrc[0].feed_accel;
}

namespace {

bool parseNumber(const std::string& v, double& out) {
  if (v.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (errno != 0 || end == v.c_str() || *end != '\0' || !std::isfinite(d)) return false;
  out = d;
  return true;
}

enum class Range { kAny, kPositive, kNonNegative, kPitch, kLambda, kNtsmGain, kBool, kCount, kCountOrZero };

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
    {"ntsm.x.beta", Range::kNtsmGain, [](Scenario& s) -> double& { return s.tuning.ntsm[0].beta; }},
    {"ntsm.x.lambda", Range::kLambda, [](Scenario& s) -> double& { return s.tuning.ntsm[0].lambda; }},
    {"ntsm.x.j", Range::kNtsmGain, [](Scenario& s) -> double& { return s.tuning.ntsm[0].j; }},
    {"ntsm.x.sigma", Range::kNtsmGain, [](Scenario& s) -> double& { return s.tuning.ntsm[0].sigma; }},
    {"ntsm.y.beta", Range::kNtsmGain, [](Scenario& s) -> double& { return s.tuning.ntsm[1].beta; }},
    {"ntsm.y.lambda", Range::kLambda, [](Scenario& s) -> double& { return s.tuning.ntsm[1].lambda; }},
    {"ntsm.y.j", Range::kNtsmGain, [](Scenario& s) -> double& { return s.tuning.ntsm[1].j; }},
    {"ntsm.y.sigma", Range::kNtsmGain, [](Scenario& s) -> double& { return s.tuning.ntsm[1].sigma; }},
    {"ntsm.z.beta", Range::kNtsmGain, [](Scenario& s) -> double& { return s.tuning.ntsm[2].beta; }},
    {"ntsm.z.lambda", Range::kLambda, [](Scenario& s) -> double& { return s.tuning.ntsm[2].lambda; }},
    {"ntsm.z.j", Range::kNtsmGain, [](Scenario& s) -> double& { return s.tuning.ntsm[2].j; }},
    {"ntsm.z.sigma", Range::kNtsmGain, [](Scenario& s) -> double& { return s.tuning.ntsm[2].sigma; }},
    {"ntsm.theta.beta", Range::kNtsmGain, [](Scenario& s) -> double& { return s.tuning.ntsm[3].beta; }},
    {"ntsm.theta.lambda", Range::kLambda, [](Scenario& s) -> double& { return s.tuning.ntsm[3].lambda; }},
    {"ntsm.theta.j", Range::kNtsmGain, [](Scenario& s) -> double& { return s.tuning.ntsm[3].j; }},
    {"ntsm.theta.sigma", Range::kNtsmGain, [](Scenario& s) -> double& { return s.tuning.ntsm[3].sigma; }},
    {"ntsm.psi.beta", Range::kNtsmGain, [](Scenario& s) -> double& { return s.tuning.ntsm[4].beta; }},
    {"ntsm.psi.lambda", Range::kLambda, [](Scenario& s) -> double& { return s.tuning.ntsm[4].lambda; }},
    {"ntsm.psi.j", Range::kNtsmGain, [](Scenario& s) -> double& { return s.tuning.ntsm[4].j; }},
    {"ntsm.psi.sigma", Range::kNtsmGain, [](Scenario& s) -> double& { return s.tuning.ntsm[4].sigma; }},
    {"thrusters.max_force_n", Range::kPositive, [](Scenario& s) -> double& { return s.thruster_max_force_n; }},
    {"controller.sensor_timeout_periods", Range::kCount, [](Scenario& s) -> double& { return s.sensor_timeout_periods; }},
    {"controller.max_latency_periods", Range::kCountOrZero, [](Scenario& s) -> double& { return s.max_latency_periods; }},
    {"controller.restart_confirm_samples", Range::kCount, [](Scenario& s) -> double& { return s.restart_confirm_samples; }},
    {"controller.coast_max_periods", Range::kCountOrZero, [](Scenario& s) -> double& { return s.coast_max_periods; }},
    {"controller.heartbeat_timeout_s", Range::kPositive, [](Scenario& s) -> double& { return s.heartbeat_timeout_s; }},
    {"supervisor.heartbeat_end_s", Range::kNonNegative, [](Scenario& s) -> double& { return s.supervisor_heartbeat_end_s; }},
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
    case Range::kPitch: return "must be within (-1.3963, 1.3963) rad, open (the decoupling's pitch guard, 80 deg)";
    case Range::kLambda: return "must be in (1, 2)";
    case Range::kNtsmGain:
      static_assert(kMatVecEntryLimit == 4096.0, "the bound this message names");
      return "must be in (0, 4096), open (the fixed-point law sums its terms exactly, which bounds its "
             "gains; the same range for every scalar)";
    case Range::kBool: return "must be 0 or 1";
    case Range::kCount: return "must be a whole number in [1, 1000]";
    case Range::kCountOrZero: return "must be a whole number in [0, 1000]";
    case Range::kAny: break;
  }
  return "";
}

bool inRange(Range r, double v) {
  switch (r) {
    case Range::kPositive: return v > 0;
    case Range::kNonNegative: return v >= 0;
    case Range::kPitch: return std::fabs(v) < OpenChoices::kPitchLimitRad;
    case Range::kLambda: return v > 1 && v < 2;
    case Range::kNtsmGain: return v > 0 && v < kMatVecEntryLimit;
    case Range::kBool: return v == 0 || v == 1;
    case Range::kCount: return v >= 1 && v <= 1000 && v == std::floor(v);
    case Range::kCountOrZero: return v >= 0 && v <= 1000 && v == std::floor(v);
    case Range::kAny: break;
  }
  return true;
}

struct Violation {
  const char* key_a = "";
  const char* key_b = "";
  std::string what;
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

bool wholeMicroseconds(double t_s) {
  const double us = t_s * 1e6;
  return std::fabs(us - std::round(us)) <= 1e-6 * std::max(1.0, us);
}

// The simulator's own limits (scenario_limits.hpp), the same for every scalar.
bool checkSimulatorLimits(const Scenario& s, Violation& v) {
  using namespace limits;
  auto bad = [&](const char* a, const char* b, const std::string& what) {
    v = {a, b, what};
    return false;
  };
  const double h = s.control_period_s;
  if (!(h >= kControlPeriodMinS && h <= kControlPeriodMaxS) || !wholeMicroseconds(h))
    return bad("control_period_s", "control_period_s",
               "control_period_s = " + num(h) + ": must be a whole number of microseconds in [" +
                   num(kControlPeriodMinS) + ", " + num(kControlPeriodMaxS) + "] s");
  const double step = s.plant_step_s;
  if (!(step >= kPlantStepMinS && step <= h) || !wholeMicroseconds(step))
    return bad("plant_step_s", "control_period_s",
               "plant_step_s = " + num(step) + ": must be a whole number of microseconds in [" +
                   num(kPlantStepMinS) + " s, control_period_s]");
  const long long h_us = std::llround(h * 1e6), step_us = std::llround(step * 1e6);
  if (h_us % step_us != 0)
    return bad("plant_step_s", "control_period_s",
               "control_period_s must be a whole multiple of plant_step_s");
  if (!(s.duration_s >= h && s.duration_s <= kDurationMaxS))
    return bad("duration_s", "control_period_s",
               "duration_s = " + num(s.duration_s) + ": must be in [control_period_s, " +
                   num(kDurationMaxS) + "] s");
  if (s.duration_s / h > kMaxControlSteps)
    return bad("duration_s", "control_period_s",
               "duration_s / control_period_s exceeds " + num(kMaxControlSteps) + " steps");
  if (s.duration_s / step > kMaxPlantSteps)
    return bad("duration_s", "plant_step_s",
               "duration_s / plant_step_s exceeds " + num(kMaxPlantSteps) + " plant steps");
  // The heartbeat timeout: at least two of the supervisor's heartbeat periods (one lost
  // heartbeat never trips it), at most the longest run, in whole microseconds.
  const double hb = s.heartbeat_timeout_s;
  if (!(hb >= kHeartbeatTimeoutMinS && hb <= kHeartbeatTimeoutMaxS) || !wholeMicroseconds(hb))
    return bad("controller.heartbeat_timeout_s", "controller.heartbeat_timeout_s",
               "controller.heartbeat_timeout_s = " + num(hb) + ": must be a whole number of microseconds in [" +
                   num(kHeartbeatTimeoutMinS) + ", " + num(kHeartbeatTimeoutMaxS) + "] s");
  // The freshness parameters must agree with each other (firmware/app freshness.hpp).
  switch (app::validate(app::freshnessOf(taskConfigFromScenario<double>(s, LawKind::kNtsm)))) {
    case app::FreshnessError::kOk:
    case app::FreshnessError::kPeriod:  // checked above
      break;
    case app::FreshnessError::kTimeout:
      return bad("controller.sensor_timeout_periods", "controller.sensor_timeout_periods",
                 "controller.sensor_timeout_periods must be at least 2 (one lost sample is ridden out)");
    case app::FreshnessError::kLatency:
      return bad("controller.max_latency_periods", "controller.sensor_timeout_periods",
                 "controller.max_latency_periods must be at most controller.sensor_timeout_periods - 2 "
                 "(failsafe zero sets must never outnumber the samples of a recovered link)");
    case app::FreshnessError::kRestartConfirm:
      return bad("controller.restart_confirm_samples", "controller.restart_confirm_samples",
                 "controller.restart_confirm_samples must be in [2, 16]");
  }
  return true;
}

}  // namespace

bool parseScenario(const std::string& text, const std::string& source, Scenario& out,
                   std::string& error) {
  Scenario s;
  s.source = source;
  std::map<std::string, int> seen;  // key -> line it was set on
  MissionKeys mission_keys;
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
    line = trimBlanks(line);
    if (line.empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) return fail("expected 'key = value', got '" + line + "'");
    const std::string key = trimBlanks(line.substr(0, eq));
    const std::string val = trimBlanks(line.substr(eq + 1));
    if (key.empty()) return fail("missing key before '='");
    if (!seen.emplace(key, lineno).second) return fail("duplicate key '" + key + "'");
    if (key == "name") {
      if (val.empty() || val.find_first_of(" /\\\t\"'") != std::string::npos)
        return fail("name must be non-empty without spaces, slashes or quotes");
      s.name = val;
      continue;
    }
    if (isMissionKey(key)) {  // mission.<n>.*: sim_host/src/mission_plan.cpp
      std::string why;
      if (!parseMissionKey(key, val, lineno, mission_keys, why)) return fail(why);
      continue;
    }
    if (isFaultKey(key)) {  // fault.* and expect.*: sim_host/src/fault_keys.cpp
      std::string why;
      if (!parseFaultKey(key, val, lineno, s.faults, why)) return fail(why);
      continue;
    }
    if (isModelKey(key)) {  // sensors.*, plant.*, thrusters.*: sim_host/src/model_keys.cpp
      std::string why;
      if (!parseModelKey(key, val, s, why)) return fail(why);
      continue;
    }
    double v = 0;
    if (!parseNumber(val, v)) return fail("value of '" + key + "' is not a finite number: '" + val + "'");
    if (setPaperKey(key, v, s)) continue;
    if (key == "controller.observe_applied_thrust" || key == "controller.reject_frozen_data") {
      if (!inRange(Range::kBool, v)) return fail("'" + key + "' = " + val + ": " + rangeText(Range::kBool));
      (key == "controller.observe_applied_thrust" ? s.observe_applied_thrust : s.reject_frozen_data) = v != 0;
      continue;
    }
    if (key == "controller.heartbeat_failsafe" || key == "supervisor.arm") {
      if (!inRange(Range::kBool, v)) return fail("'" + key + "' = " + val + ": " + rangeText(Range::kBool));
      (key == "supervisor.arm" ? s.supervisor_arm : s.heartbeat_failsafe) = v != 0;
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
  if (std::string why; !finishFaultPlan(s.faults, why, lineno)) return fail(why);
  if (std::string why; !finishMission(mission_keys, s.mission, why, lineno)) {
    return lineno > 0 ? fail(why) : (error = source + ": " + why, false);
  }

  if (std::string why, at; !finishModelKeys(s, why, at)) return failKeys(at.c_str(), at.c_str(), why);

  Violation v;
  if (!checkSimulatorLimits(s, v)) return failKeys(v.key_a, v.key_b, v.what);
  out = s;
  return true;
}

bool parseScenarioNumber(const std::string& text, double& out) { return parseNumber(text, out); }

std::string trimBlanks(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

bool scenarioNumber(const Scenario& s, const std::string& key, double& out) {
  const Key* k = findKey(key);
  if (k == nullptr) return modelNumber(s, key, out);
  Scenario copy = s;  // the key table's accessors take a mutable scenario
  out = k->get(copy);
  return true;
}

bool loadScenario(const std::string& path, Scenario& out, std::string& error) {
  std::string text;
  if (!readInputFile(path, limits::kMaxScenarioBytes, "scenario file", text, error)) return false;
  return parseScenario(text, path, out, error);
}

namespace limits {

bool validateScenario(const Scenario& s, std::string& error) {
  Violation v;
  if (checkSimulatorLimits(s, v)) return true;
  error = s.source + ": " + v.what;
  return false;
}

bool validateForDouble(const Scenario& s, std::string& error) {
  // Every finite double the parser accepted reaches the double controller unchanged.
  return validateScenario(s, error);
}

bool validateForFloat(const Scenario& s, std::string& error) {
  if (!validateScenario(s, error)) return false;
  Scenario copy = s;  // the key table's accessors take a mutable scenario
  for (const Key& k : kKeys) {
    if (std::string(k.name).rfind("metrics.", 0) == 0) continue;  // host-side only
    const double v = std::fabs(k.get(copy));
    if (v > FLT_MAX || (v != 0 && v < FLT_MIN)) {
      error = s.source + ": " + k.name + " = " + num(k.get(copy)) +
              " is out of range for --scalar float: |value| must be 0 or in [" + num(FLT_MIN) +
              ", " + num(FLT_MAX) + "]";
      return false;
    }
  }
  return true;
}

namespace {

struct FixedRange {
  const char* key;
  double (*get)(const Scenario&);
  double lo, hi;
  const char* unit;
  const char* why;
};

double maxAbsOver(double v0, double rate, double t) {
  return std::max(std::fabs(v0), std::fabs(v0 + rate * t));
}

}  // namespace

bool validateForFixed(const Scenario& s, std::string& error) {
  if (!validateScenario(s, error)) return false;
  static const FixedRange kRanges[] = {
      {"thrusters.max_force_n", [](const Scenario& c) { return c.thruster_max_force_n; },
       kFixedMaxForceMinN, kFixedMaxForceMaxN, "N", "a thruster pair's 2 f must stay below 32768 N"},
      {"observer_bandwidth_rad_s", [](const Scenario& c) { return c.observer_bandwidth_rad_s; },
       0, kFixedObserverBwMaxRadS, "rad/s", "observer gain l3 ~ w0^2 and its states"},
      {"ladrc.bandwidth_rad_s", [](const Scenario& c) { return c.tuning.ladrc_bandwidth_rad_s; },
       kFixedGainMin, kFixedLadrcBwMaxRadS, "rad/s", "kp = wc^2"},
      {"reference.center_x_m", [](const Scenario& c) { return std::fabs(c.ref_center_x_m) + c.ref_radius_m; },
       0, kFixedPositionMaxM, "m", "|centre| + radius: positions"},
      {"reference.center_y_m", [](const Scenario& c) { return std::fabs(c.ref_center_y_m) + c.ref_radius_m; },
       0, kFixedPositionMaxM, "m", "|centre| + radius: positions"},
      {"reference.z0_m", [](const Scenario& c) { return maxAbsOver(c.ref_z0_m, c.ref_descent_m_s, c.duration_s); },
       0, kFixedPositionMaxM, "m", "|z0 + descent t| over the run: positions"},
      {"reference.yaw0_rad", [](const Scenario& c) { return maxAbsOver(c.ref_yaw0_rad, c.ref_yaw_rate_rad_s, c.duration_s); },
       0, kFixedHeadingMaxRad, "rad", "|yaw0 + yaw_rate t| over the run: unwrapped heading"},
      {"reference.rate_rad_s", [](const Scenario& c) { return std::fabs(c.ref_radius_m * c.ref_rate_rad_s); },
       0, kFixedSpeedMaxMS, "m/s", "radius * rate: reference speed"},
      {"reference.rate_rad_s", [](const Scenario& c) { return c.ref_radius_m * c.ref_rate_rad_s * c.ref_rate_rad_s; },
       0, kFixedAccelMaxMS2, "m/s^2", "radius * rate^2: reference acceleration"},
      {"reference.rate_rad_s", [](const Scenario& c) { return std::fabs(c.ref_rate_rad_s) * c.duration_s; },
       0, 32767, "rad", "|rate| * duration_s: the helix phase"},
      {"reference.descent_m_s", [](const Scenario& c) { return std::fabs(c.ref_descent_m_s); },
       0, kFixedSpeedMaxMS, "m/s", "reference speed"},
      {"initial.x_m", [](const Scenario& c) { return std::fabs(c.initial.eta[0]); }, 0, kFixedPositionMaxM, "m", "positions"},
      {"initial.y_m", [](const Scenario& c) { return std::fabs(c.initial.eta[1]); }, 0, kFixedPositionMaxM, "m", "positions"},
      {"initial.z_m", [](const Scenario& c) { return std::fabs(c.initial.eta[2]); }, 0, kFixedPositionMaxM, "m", "positions"},
      {"initial.psi_rad", [](const Scenario& c) { return std::fabs(c.initial.eta[4]); }, 0, kFixedHeadingMaxRad, "rad", "unwrapped heading"},
  };
  for (const FixedRange& r : kRanges) {
    const double v = r.get(s);
    if (!(v >= r.lo && v <= r.hi)) {
      error = s.source + ": " + r.key + ": " + num(v) + " " + r.unit +
              " is out of range for --scalar fixed (Q16.16): supported [" + num(r.lo) + ", " +
              num(r.hi) + "] " + r.unit + " (" + r.why + ")";
      return false;
    }
  }
  static const char* const kCh[5] = {"x", "y", "z", "theta", "psi"};
  for (int i = 0; i < 5; ++i) {
    const Tuning::Ntsm& n = s.tuning.ntsm[i];
    const double g[3] = {n.beta, n.j, n.sigma};
    const char* gn[3] = {"beta", "j", "sigma"};
    for (int k = 0; k < 3; ++k) {
      if (!(g[k] >= kFixedGainMin && g[k] <= kFixedGainMax)) {
        error = s.source + ": ntsm." + kCh[i] + "." + gn[k] + " = " + num(g[k]) +
                " is out of range for --scalar fixed (Q16.16): supported [" + num(kFixedGainMin) +
                ", " + num(kFixedGainMax) + "] (resolution 1.5e-5)";
        return false;
      }
    }
    // lambda must stay strictly inside (1, 2) once rounded to Q16.16.
    const long long raw = std::llround(n.lambda * 65536.0);
    if (raw <= 65536 || raw >= 131072) {
      error = s.source + ": ntsm." + kCh[i] + ".lambda = " + num(n.lambda) +
              " is out of range for --scalar fixed (Q16.16): supported [" + num(65537 / 65536.0) +
              ", " + num(131071 / 65536.0) + "] (rounded to Q16.16 it must stay inside (1, 2))";
      return false;
    }
  }
  if (s.control_period_s < kFixedControlPeriodMinS) {
    error = s.source + ": control_period_s = " + num(s.control_period_s) + " s is below " +
            num(kFixedControlPeriodMinS) + " s for --scalar fixed (Q16.16 observer resolution): supported [" +
            num(kFixedControlPeriodMinS) + ", " + num(kControlPeriodMaxS) + "] s";
    return false;
  }
  const double w0 = s.observer_bandwidth_rad_s;
  if (w0 * w0 / s.control_period_s > kFixedObserverBw2PerPeriodMax) {
    error = s.source + ": observer_bandwidth_rad_s^2 / control_period_s = " + num(w0 * w0 / s.control_period_s) +
            " exceeds " + num(kFixedObserverBw2PerPeriodMax) +
            " for --scalar fixed (Q16.16 observer resolution): at " + num(w0) +
            " rad/s control_period_s must be >= " + num(w0 * w0 / kFixedObserverBw2PerPeriodMax) + " s";
    return false;
  }
  return true;
}

bool validateForScalar(const Scenario& s, ScalarKind scalar, std::string& error) {
  bool ok = false;
  switch (scalar) {
    case ScalarKind::kDouble: ok = validateForDouble(s, error); break;
    case ScalarKind::kFloat: ok = validateForFloat(s, error); break;
    case ScalarKind::kFixed: ok = validateForFixed(s, error); break;
  }
  return ok && validateMission(s, error);
}

bool validateMission(const Scenario& s, std::string& error) {
  mission::Verdict v;
  const bool fits = verdictOnTheWire(missionOf(s), v);
  if (fits && v.ok()) return true;
  const std::string what = s.mission.empty() ? std::string("the reference.* helix")
                                             : "mission segment " + std::to_string(v.segment + 1);
  error = s.source + ": " +
          (fits ? what + " is not a mission the controller accepts: rule " +
                      missionCodeName(static_cast<std::uint8_t>(v.error))
                : std::string("a mission value does not fit its field on the bus")) +
          " (docs/missions.md)";
  return false;
}

}  // namespace limits

}  // namespace auv::sim
