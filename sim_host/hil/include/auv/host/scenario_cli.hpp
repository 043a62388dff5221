// SPDX-License-Identifier: Apache-2.0
// The scenario options the host programs share (auv-ctl, auv-plant, auv-replay): the scenario
// file (default: the built-in defaults, i.e. the paper's undisturbed case) and a control-rate
// override. Host-only wiring: the controller side of a scenario (reference, tuning, limits)
// reaches the firmware's TaskConfig through sim::taskConfigFromScenario(); MCU images get
// their configuration at build time instead and never link the scenario parser.
#pragma once

#include <cmath>
#include <cstdlib>
#include <string>

#include "auv/sim/run.hpp"
#include "auv/sim/scenario.hpp"
#include "auv/sim/scenario_limits.hpp"

namespace auv::host {

/// Loads path (empty: the defaults; otherwise a regular file, sim::loadScenario) and applies
/// rate_hz (> 0: control period 1 / rate_hz, which must be a whole multiple of the scenario's
/// plant step; 0: keep the scenario's period) and duration_s (> 0: replaces the scenario's
/// duration), then checks the result against the simulator's limits and those of the
/// controller's scalar (sim/scenario_limits.hpp). False with a one-line error otherwise.
inline bool loadHostScenario(const std::string& path, double rate_hz, double duration_s,
                             sim::ScalarKind scalar, sim::Scenario& out, std::string& error) {
  sim::Scenario s;
  if (path.empty()) {
    if (!sim::parseScenario("", "<defaults>", s, error)) return false;
  } else if (!sim::loadScenario(path, s, error)) {
    return false;
  }
  if (rate_hz > 0) {
    const double period_s = 1.0 / rate_hz;
    const double sub = period_s / s.plant_step_s;
    if (std::fabs(sub - std::round(sub)) > 1e-6 || std::round(sub) < 1) {
      error = "--rate-hz " + std::to_string(rate_hz) + ": the period is not a whole multiple of "
              "the plant step " + std::to_string(s.plant_step_s) + " s";
      return false;
    }
    s.control_period_s = period_s;
  }
  if (duration_s > 0) s.duration_s = duration_s;
  if (!sim::limits::validateForScalar(s, scalar, error)) return false;
  out = s;
  return true;
}

}  // namespace auv::host
