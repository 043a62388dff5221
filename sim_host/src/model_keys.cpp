// SPDX-License-Identifier: Apache-2.0
#include "auv/sim/model_keys.hpp"

#include <cmath>
#include <sstream>

namespace auv::sim {

namespace {

enum class Rule { kFinite, kPositive, kNonNegative, kSeed };

struct NumberKey {
  const char* name;
  Rule rule;
  double& (*get)(Scenario&);
};

// 2^53: every whole number up to it is exact in a double, as a seed must be.
constexpr double kMaxSeed = 9007199254740992.0;

#define AUV_PLANT(n, r) {"plant." #n, r, [](Scenario& s) -> double& { return s.plant.n; }}
#define AUV_GROUP(g, i, f) {"sensors." g "." #f, Rule::kFinite, [](Scenario& s) -> double& { return s.sensors.group[i].f; }}
#define AUV_COORD(c, i, f, key) {"sensors." c "." key, Rule::kFinite, [](Scenario& s) -> double& { return s.sensors.coord[i].f; }}
#define AUV_COORDS(c, i) AUV_COORD(c, i, white_std, "noise_std"), AUV_COORD(c, i, bias, "bias"), AUV_COORD(c, i, bias_walk_std, "bias_walk_std")

const NumberKey kNumberKeys[] = {
    AUV_PLANT(m11, Rule::kPositive), AUV_PLANT(m22, Rule::kPositive), AUV_PLANT(m33, Rule::kPositive),
    AUV_PLANT(m55, Rule::kPositive), AUV_PLANT(m66, Rule::kPositive),
    AUV_PLANT(d11_lin, Rule::kNonNegative), AUV_PLANT(d11_quad, Rule::kNonNegative),
    AUV_PLANT(d22_lin, Rule::kNonNegative), AUV_PLANT(d22_quad, Rule::kNonNegative),
    AUV_PLANT(d33_lin, Rule::kNonNegative), AUV_PLANT(d33_quad, Rule::kNonNegative),
    AUV_PLANT(d55_lin, Rule::kNonNegative), AUV_PLANT(d55_quad, Rule::kNonNegative),
    AUV_PLANT(d66_lin, Rule::kNonNegative), AUV_PLANT(d66_quad, Rule::kNonNegative),
    AUV_GROUP("position", 0, rate_hz), AUV_GROUP("position", 0, latency_s), AUV_GROUP("position", 0, dropout),
    AUV_GROUP("depth", 1, rate_hz), AUV_GROUP("depth", 1, latency_s), AUV_GROUP("depth", 1, dropout),
    AUV_GROUP("attitude", 2, rate_hz), AUV_GROUP("attitude", 2, latency_s), AUV_GROUP("attitude", 2, dropout),
    AUV_COORDS("x", 0), AUV_COORDS("y", 1), AUV_COORDS("z", 2), AUV_COORDS("theta", 3), AUV_COORDS("psi", 4),
    {"thrusters.time_constant_s", Rule::kFinite, [](Scenario& s) -> double& { return s.thruster_model.time_constant_s; }},
    {"thrusters.bessa_linear_share", Rule::kFinite, [](Scenario& s) -> double& { return s.thruster_model.bessa_linear_share; }},
    {"thrusters.rate_limit_per_s", Rule::kFinite, [](Scenario& s) -> double& { return s.thruster_model.rate_limit_per_s; }},
    {"thrusters.dead_band", Rule::kFinite, [](Scenario& s) -> double& { return s.thruster_model.curve.dead_band; }},
    {"thrusters.reverse_ratio", Rule::kFinite, [](Scenario& s) -> double& { return s.thruster_model.curve.reverse_ratio; }},
};

#undef AUV_COORDS
#undef AUV_COORD
#undef AUV_GROUP
#undef AUV_PLANT

const NumberKey* findNumberKey(const std::string& key) {
  for (const NumberKey& k : kNumberKeys)
    if (key == k.name) return &k;
  return nullptr;
}

bool number(const std::string& text, double& out) { return parseScenarioNumber(text, out); }

}  // namespace

bool isModelKey(const std::string& key) {
  if (key == "thrusters.max_force_n") return false;
  return key.rfind("sensors.", 0) == 0 || key.rfind("plant.", 0) == 0 || key.rfind("thrusters.", 0) == 0;
}

bool parseModelKey(const std::string& key, const std::string& value, Scenario& s, std::string& error) {
  if (key == "thrusters.dynamics") {
    if (parseDynamics(value, s.thruster_model.dynamics)) return true;
    error = "'thrusters.dynamics' = " + value + ": must be zero_order, first_order, yoerger or bessa";
    return false;
  }
  if (key == "thrusters.conversion") {
    if (parseConversion(value, s.thruster_model.curve.conversion)) return true;
    error = "'thrusters.conversion' = " + value + ": must be linear, quadratic or table";
    return false;
  }
  if (key == "thrusters.table") {
    std::istringstream in(value);
    std::string word;
    std::size_t n = 0;
    while (in >> word) {
      double v = 0;
      if (n == kThrustTableMaxPoints || !number(word, v)) {
        error = "'thrusters.table' = " + value + ": must be 2 to 9 finite numbers separated by spaces";
        return false;
      }
      s.thruster_model.curve.table[n++] = v;
    }
    s.thruster_model.curve.table_points = static_cast<std::uint8_t>(n);
    return true;  // the curve's own rules: finishModelKeys
  }
  if (key == "sensors.seed") {
    double v = 0;
    if (!number(value, v) || !(v >= 0 && v <= kMaxSeed && v == std::floor(v))) {
      error = "'sensors.seed' = " + value + ": must be a whole number in [0, 2^53]";
      return false;
    }
    s.sensors.seed = static_cast<std::uint64_t>(v);
    return true;
  }
  const NumberKey* k = findNumberKey(key);
  if (k == nullptr) {
    error = "unknown key '" + key + "'";
    return false;
  }
  double v = 0;
  if (!number(value, v)) {
    error = "value of '" + key + "' is not a finite number: '" + value + "'";
    return false;
  }
  if (k->rule == Rule::kPositive && !(v > 0)) {
    error = "'" + key + "' = " + value + ": must be > 0";
    return false;
  }
  if (k->rule == Rule::kNonNegative && !(v >= 0)) {
    error = "'" + key + "' = " + value + ": must be >= 0";
    return false;
  }
  k->get(s) = v;
  return true;
}

bool modelNumber(const Scenario& s, const std::string& key, double& out) {
  if (key == "sensors.seed") {
    out = static_cast<double>(s.sensors.seed);
    return true;
  }
  const NumberKey* k = findNumberKey(key);
  if (k == nullptr) return false;
  Scenario copy = s;  // the table's accessors take a mutable scenario
  out = k->get(copy);
  return true;
}

bool finishModelKeys(const Scenario& s, std::string& error, std::string& key) {
  std::string why = validate(s.sensors);
  if (!why.empty()) {
    error = "sensors." + why;
    key = error.substr(0, error.find(' '));
    return false;
  }
  why = validate(s.thruster_model);
  if (!why.empty()) {
    error = why;
    key = error.substr(0, error.find(' '));
    return false;
  }
  return true;
}

}  // namespace auv::sim
