// SPDX-License-Identifier: Apache-2.0
// Scenarios: small key = value text files a user copies and edits (README "Scenario files").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "auv/core/mission.hpp"

#include "auv/sim/fault.hpp"
#include "auv/sim/plant.hpp"
#include "auv/sim/sensors.hpp"
#include "auv/sim/thruster_model.hpp"

namespace auv::sim {

struct PaperFigures {  ///< the paper's reported values for a case, shown beside ours
  std::optional<double> max_m, min_m, avg_m, converge_s;
};

/// Controller tuning a scenario may override; defaults are the paper's (core/paper_params.hpp).
struct Tuning {
  struct Ntsm { double beta, lambda, j, sigma; };
  Ntsm ntsm[5];                 ///< x, y, z, theta, psi
  double ladrc_bandwidth_rad_s;
  bool ladrc_feed_rate, ladrc_feed_accel;
  Tuning();
};

struct Scenario {
  std::string name = "unnamed";
  std::string source;  ///< file it was read from

  double duration_s = 100.0;
  double control_period_s = 0.05;
  double plant_step_s = 0.001;
  double observer_bandwidth_rad_s = 15.0;

  double window_start_s = 20.0;
  double converge_threshold_m = 0.05;

  // Helix reference (docs/design.md section 6).
  double ref_center_x_m = 5, ref_center_y_m = 5, ref_radius_m = 10, ref_rate_rad_s = 0.03;
  double ref_z0_m = 0, ref_descent_m_s = 0.05, ref_pitch_rad = 0.03;
  double ref_yaw0_rad = 0, ref_yaw_rate_rad_s = 0.03;

  PlantState initial{};
  Environment environment{};
  /// The simulated vehicle (plant.* keys); the controller keeps the paper's nominal model.
  PlantParams plant{};
  /// What navigation gives the controller (sensors.* keys, sensors.hpp); default: the truth.
  SensorSpec sensors{};
  /// What the thrusters do with a command (thrusters.* keys, thruster_model.hpp); default: the
  /// ideal thruster.
  ThrusterModelSpec thruster_model{};

  Tuning tuning;

  /// Per-thruster force limit of the default layout (core/vehicle.hpp), N. The default is set
  /// high enough that the paper's cases never saturate (app::AppDefaults::kDefaultMaxForceN).
  double thruster_max_force_n = 4000.0;
  /// Controller failsafe after this many periods without a complete sample.
  double sensor_timeout_periods = 3;
  /// Freshness (firmware/app/include/auv/app/freshness.hpp): latency bound, restart rule and
  /// the longest outage bridged by prediction, in control periods; and the stuck-source check.
  double max_latency_periods = 1;
  double restart_confirm_samples = 3;
  double coast_max_periods = 40;
  bool reject_frozen_data = true;
  /// 1: the observers see the thrust really applied (the design); 0: the unsaturated demand.
  bool observe_applied_thrust = true;
  /// Supervision (docs/supervision.md): the controller's heartbeat timeout, s, and its action
  /// (false: hold position at the last reference, true: failsafe); defaults from
  /// app::AppDefaults. The simulated supervisor arms at the start (supervisor_arm) and sends
  /// its heartbeat until supervisor_heartbeat_end_s (by default never stops).
  double heartbeat_timeout_s = 2.0;
  bool heartbeat_failsafe = false;
  bool supervisor_arm = true;
  double supervisor_heartbeat_end_s = 1e9;

  /// mission.* keys (mission_plan.hpp): the segments the supervisor uploads; empty: the helix
  /// of the reference.* keys as the one segment.
  std::vector<mission::Segment<double>> mission;

  PaperFigures paper_ntsm, paper_ladrc;

  /// fault.* and expect.* keys (docs/faults.md); empty: no fault injection.
  FaultPlan faults;
};

/// Parses scenario text. On error returns false and sets `error` to one line naming the
/// problem (with the line number). Unknown keys, duplicate keys, malformed numbers, values
/// out of range and periods, steps or durations outside the simulator's limits
/// (scenario_limits.hpp, limits::validateScenario) are all errors. The limits of the
/// controller's scalar are checked separately (limits::validateForScalar).
bool parseScenario(const std::string& text, const std::string& source, Scenario& out,
                   std::string& error);

/// s without its leading and trailing blanks (spaces, tabs, CR): the parser's rule for keys and
/// values, shared by the tools that read scenario-like text (fragments, auv-sweep campaigns).
std::string trimBlanks(const std::string& s);

/// A scenario value as a number: the whole text, finite (the rule of every numeric key).
bool parseScenarioNumber(const std::string& text, double& out);

/// The value of a plain numeric key of the scenario (the keys of one number with a range, not
/// name, paper.*, mission.*, fault.*, expect.* nor the 0/1 switches): false for any other key.
/// What a campaign reads to spread a key relative to a base scenario (auv-sweep).
bool scenarioNumber(const Scenario& s, const std::string& key, double& out);

/// Reads and parses a file; an unreadable file, a directory, a device, a FIFO and a file over
/// limits::kMaxScenarioBytes are errors like any other (never read as empty, never a hang).
bool loadScenario(const std::string& path, Scenario& out, std::string& error);

}  // namespace auv::sim
