// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the scenario parser (sim_host parseScenario) on arbitrary text.
//
// Oracles (FINDING line and abort on failure; docs/fuzzing.md). Crashes, sanitizer reports and
// hangs (libFuzzer's -timeout) are findings by themselves. Then either
//   scenario-error   the parse failed with one line of message: non-empty, no newline, starting
//                    with the source name and a colon;
// or
//   scenario-valid   the parsed scenario passes the documented checks, re-stated here from the
//                    README's key table (not by calling the parser's own): every number finite,
//                    each key within its range, the name without spaces or slashes, the control
//                    period a whole number of microseconds (at most 4000 s) and a whole multiple
//                    of the plant step, at most 1e7 steps; and the same text parses again to the
//                    same result (the parser keeps no state between calls).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "auv/sim/scenario.hpp"
#include "fuzz_check.hpp"

namespace {

using auv::sim::Scenario;

const char* const kSource = "fuzz.scn";

bool finite(double v) { return std::isfinite(v); }
bool positive(double v) { return finite(v) && v > 0; }
bool nonNegative(double v) { return finite(v) && v >= 0; }
bool pitch(double v) { return finite(v) && std::fabs(v) < 1.4; }

/// The README's key table, as a checklist; returns the first violated rule or nullptr.
const char* violation(const Scenario& s) {
  if (s.name.empty() || s.name.find_first_of(" /\\\t") != std::string::npos) return "name";
  if (!positive(s.duration_s)) return "duration_s > 0";
  if (!positive(s.control_period_s)) return "control_period_s > 0";
  if (!positive(s.plant_step_s)) return "plant_step_s > 0";
  if (!positive(s.observer_bandwidth_rad_s)) return "observer_bandwidth_rad_s > 0";
  if (!nonNegative(s.window_start_s)) return "metrics.window_start_s >= 0";
  if (!positive(s.converge_threshold_m)) return "metrics.converge_threshold_m > 0";
  if (!nonNegative(s.ref_radius_m)) return "reference.radius_m >= 0";
  if (!pitch(s.ref_pitch_rad)) return "reference.pitch_rad within +-1.4";
  if (!pitch(s.initial.eta[3])) return "initial.theta_rad within +-1.4";
  if (!nonNegative(s.environment.disturbance_scale)) return "disturbance.scale >= 0";
  for (const auto& n : s.tuning.ntsm) {
    if (!positive(n.beta) || !positive(n.j) || !positive(n.sigma)) return "ntsm beta, j, sigma > 0";
    if (!(finite(n.lambda) && n.lambda > 1 && n.lambda < 2)) return "ntsm lambda in (1, 2)";
  }
  if (!positive(s.tuning.ladrc_bandwidth_rad_s)) return "ladrc.bandwidth_rad_s > 0";
  if (!positive(s.thruster_max_force_n)) return "thrusters.max_force_n > 0";
  const double t = s.sensor_timeout_periods;
  if (!(finite(t) && t >= 1 && t <= 1000 && t == std::floor(t))) return "controller.sensor_timeout_periods";
  const double any[] = {s.ref_center_x_m, s.ref_center_y_m, s.ref_rate_rad_s, s.ref_z0_m, s.ref_descent_m_s,
                        s.ref_yaw0_rad, s.ref_yaw_rate_rad_s, s.environment.current_north_m_s,
                        s.environment.current_east_m_s};
  for (double v : any)
    if (!finite(v)) return "reference and current values finite";
  for (int i = 0; i < 5; ++i)
    if (!finite(s.initial.eta[i]) || !finite(s.initial.nu[i])) return "initial values finite";
  if (s.plant_step_s > s.control_period_s) return "plant_step_s <= control_period_s";
  const double period_us = s.control_period_s * 1e6;
  if (std::fabs(period_us - std::round(period_us)) > 1e-6 || period_us > 4e9)
    return "control_period_s a whole number of microseconds, at most 4000 s";
  const double ratio = s.control_period_s / s.plant_step_s;
  if (std::fabs(ratio - std::round(ratio)) > 1e-9 * ratio) return "control_period_s a multiple of plant_step_s";
  if (s.duration_s / s.control_period_s > 1e7) return "at most 1e7 steps";
  if (s.source != kSource) return "source";
  return nullptr;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scenario s;
  std::string error;
  const bool ok = auv::sim::parseScenario(text, kSource, s, error);
  if (!ok) {
    const std::string prefix = std::string(kSource) + ":";
    AUV_FUZZ_CHECK(error.size() > prefix.size() && error.compare(0, prefix.size(), prefix) == 0 &&
                       error.find('\n') == std::string::npos,
                   "scenario-error", "the error is not one line naming the source: '%s'", error.c_str());
    return 0;
  }
  const char* bad = violation(s);
  AUV_FUZZ_CHECK(bad == nullptr, "scenario-valid", "accepted a scenario that breaks: %s", bad);
  Scenario again;
  std::string error2;
  AUV_FUZZ_CHECK(auv::sim::parseScenario(text, kSource, again, error2) && again.name == s.name &&
                     again.duration_s == s.duration_s && again.control_period_s == s.control_period_s,
                 "scenario-valid", "the same text parsed differently the second time (%s)", error2.c_str());
  return 0;
}
