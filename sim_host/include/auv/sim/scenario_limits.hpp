// SPDX-License-Identifier: Apache-2.0
// Every limit a scenario is checked against, in one place (docs/configuration.md explains them).
//
// Two layers:
//   * validateScenario(): the limits of the simulator itself, the same for every scalar
//     (periods, steps, duration). parseScenario() applies it; so does every program that
//     changes a scenario after parsing it (auv-ctl, auv-plant, auv-replay --rate-hz).
//   * validateForDouble/Float/Fixed() (validateForScalar() picks one): whether the controller
//     built in that scalar can represent every value the scenario gives it. A program that
//     builds a task configuration (sim::taskConfigFromScenario) calls it first, so that a value
//     the scalar cannot hold is an error at start, not a silently saturated limit.
// Each returns false with one line naming the key and the supported range.
#pragma once

#include <string>

#include "auv/core/tuning_limits.hpp"
#include "auv/sim/run.hpp"
#include "auv/sim/scenario.hpp"

namespace auv::sim::limits {

// --- Simulator (all scalars) ----------------------------------------------------------------
/// Control period h: whole microseconds (the task's clock and the bus timestamps are in us),
/// from 1 ms (the fastest rate the host programs are meant for) to 1 s (beyond it the RK4 plant
/// under a zero-order hold and the paper's 15 rad/s observer are no longer a sampled-data
/// design: at 4000 s the plant diverged).
inline constexpr double kControlPeriodMinS = 0.001;
inline constexpr double kControlPeriodMaxS = 1.0;
/// Plant RK4 step: whole microseconds, from 10 us, dividing the control period exactly.
inline constexpr double kPlantStepMinS = 1e-5;
/// Simulated duration: at least one control period, at most one day.
inline constexpr double kDurationMaxS = 86400.0;
/// Work bounds of one case: control steps and plant steps (memory: one CSV row per step).
inline constexpr double kMaxControlSteps = 1e7;
inline constexpr double kMaxPlantSteps = 1e9;
/// Supervisor heartbeat timeout: at least two SupCmd periods (2 x 100 ms: one lost heartbeat
/// never trips it), at most one hour (the task counts it in 32-bit microseconds).
inline constexpr double kHeartbeatTimeoutMinS = 0.2;
inline constexpr double kHeartbeatTimeoutMaxS = 3600.0;
/// Largest scenario file read (a scenario is a few kB; this bounds a wrong or endless input).
inline constexpr long kMaxScenarioBytes = 1L << 20;

// --- Q16.16 (fixed) -----------------------------------------------------------------------------
// The ranges follow core/include/auv/core/fixed.hpp (the signal ranges Q16.16 is sized for:
// positions +-1000 m, velocities +-10 m/s, unwrapped heading +-100 rad, thrust +-32767 N) and
// the measured resolution limit of the Q16.16 observer (docs/configuration.md, the period table).
/// Per-thruster limit: each axis has a pair of thrusters, so tau = 2 f must stay below 32768 N;
/// at 1 N the command LSB (f / 8192) is still 8 Q16.16 LSB.
inline constexpr double kFixedMaxForceMinN = 1.0;
inline constexpr double kFixedMaxForceMaxN = 16000.0;
/// The Q16.16 observer's resolution limit, measured (docs/configuration.md, the period table
/// and the bandwidth grid): below 4 ms the average error grows 3x to 10x over double at every
/// bandwidth tried (7.5 to 60 rad/s; 3 ms at 15 rad/s: 3.5x), and at higher bandwidths the same
/// happens unless w0^2 / h stays at or below its value at 15 rad/s and 4 ms (30 rad/s at 4, 5
/// and 10 ms: 3x, 1.9x, 1.5x; 60 rad/s at 4 and 10 ms: 7x, 2.2x).
inline constexpr double kFixedControlPeriodMinS = 0.004;
inline constexpr double kFixedObserverBw2PerPeriodMax = 15.0 * 15.0 / 0.004;  // rad^2/s^3
/// Observer bandwidth: l3 <= 0.21 w0^2 and the observer's states stay in range
/// (core/include/auv/core/tuning_limits.hpp, as the parameter service's).
inline constexpr double kFixedObserverBwMaxRadS = tuning::kBandwidthMaxRadS;
/// LADRC bandwidth: kp = wc^2 must stay well inside Q16.16.
inline constexpr double kFixedLadrcBwMaxRadS = tuning::kBandwidthMaxRadS;
/// NTSM gains beta, J, sigma (tuning_limits.hpp, as the parameter service's).
inline constexpr double kFixedGainMin = tuning::kNtsmGainMin;
inline constexpr double kFixedGainMax = tuning::kNtsmGainMax;
/// Positions (reference and initial, over the whole run) and the unwrapped heading.
inline constexpr double kFixedPositionMaxM = 1000.0;
inline constexpr double kFixedHeadingMaxRad = 100.0;
/// Reference speeds (R w, descent) and centripetal acceleration R w^2.
inline constexpr double kFixedSpeedMaxMS = 10.0;
inline constexpr double kFixedAccelMaxMS2 = 100.0;

// --- float ---------------------------------------------------------------------------------------
/// Every value the controller gets must be a finite, normal float (FLT_MAX = 3.4e38).

bool validateScenario(const Scenario& s, std::string& error);
bool validateForDouble(const Scenario& s, std::string& error);
bool validateForFloat(const Scenario& s, std::string& error);
bool validateForFixed(const Scenario& s, std::string& error);
/// The scalar's limits, then validateMission().
bool validateForScalar(const Scenario& s, ScalarKind scalar, std::string& error);
/// The mission the scenario's supervisor uploads (mission_plan.hpp's missionOf) passes the
/// controller's rules on the wire; false with one line naming the rule otherwise.
bool validateMission(const Scenario& s, std::string& error);

}  // namespace auv::sim::limits
