// SPDX-License-Identifier: Apache-2.0
// One closed-loop case: the plant in double, the controller in the chosen scalar.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "auv/core/can_frame.hpp"
#include "auv/core/tracking_controller.hpp"
#include "auv/core/vehicle.hpp"
#include "auv/sim/metrics.hpp"
#include "auv/sim/scenario.hpp"

namespace auv::sim {

enum class ScalarKind { kDouble, kFloat, kFixed };

/// The channels' names in the CSV columns and the summary, in the order of eta.
inline constexpr const char* kChannelNames[5] = {"x", "y", "z", "theta", "psi"};

const char* scalarName(ScalarKind s);
const char* lawName(LawKind l);
bool parseScalar(const std::string& s, ScalarKind& out);
bool parseLaw(const std::string& s, LawKind& out);

/// One row per control instant t_k: the state measured there, the reference, the thrust the
/// controller produced from that measurement (held until t_{k+1}), and E(t_k); cmd_pct are the
/// thruster commands that thrust came from, in % of each thruster's limit (-100..+99.99).
///
/// Per channel x, y, z, theta, psi (index as eta; units m | rad, and their rates):
/// - the plant's truth at t_k (PlantNode, Plant::channelTruth): w, the disturbance d(t_k) in the
///   channel coordinates (m/s^2 | rad/s^2), and f_total, the true total disturbance f + w;
/// - the controller's state after its step of t_k (in-process runs only, see
///   CaseResult::controller_recorded): the LESO's z1 (m | rad), z2 (m/s | rad/s), z3
///   (m/s^2 | rad/s^2), the NTSM sliding variable sigma (m | rad; NaN under LADRC and PID, which
///   have none) and the virtual control U applied until t_{k+1} (m/s^2 | rad/s^2).
struct SampleRow {
  double t_s;
  std::array<double, 5> eta, ref, tau;
  std::array<double, 3> ref_rate;
  double e_m;
  unsigned status;
  std::array<double, kNumThrusters> cmd_pct;
  std::array<double, 5> w, f_total;
  std::array<double, 5> z1, z2, z3, sigma, u_virtual;
};

/// How well each channel's z3 followed the plant's truth over the rows with t >= from_s (RMS
/// over those rows; NaN if there is none or the controller's state was not recorded).
struct ObserverFigures {
  double from_s = 0;
  std::size_t samples = 0;
  std::array<double, 5> rms_w{}, rms_z3_minus_w{}, rms_z3_minus_f{};
};

/// The observers converge within a few 1/w0 (0.2 s at 15 rad/s) after the start, but the first
/// seconds carry the transient of a 15 m initial error with saturated thrust; the figures skip
/// them. The disturbed case's NTSM-ADRDC converges in about 10 s (docs/design.md section 6).
inline constexpr double kObserverFiguresFromS = 10.0;

/// How a case ended. Only kOk is a result; the others are errors the programs report (exit 1).
enum class RunStatus {
  kOk,
  kStartFailed,  ///< ControlTask::start() refused the configuration: nothing ran
  kDiverged,     ///< the plant's state became non-finite (NaN or infinity)
};
/// "ok", "start_failed", "diverged" (the JSON "status" field).
const char* runStatusName(RunStatus s);

struct CaseResult {
  std::string scenario;
  LawKind law;
  ScalarKind scalar;
  std::vector<SampleRow> rows;
  Metrics metrics;
  /// With a fault plan: the fault metrics as JSON fields (FaultMonitor::jsonFields); else empty.
  std::string fault_json;
  RunStatus status = RunStatus::kOk;
  /// True when the rows hold the controller's z1, z2, z3, sigma, U (auv-sim's in-process run);
  /// false where the controller ran elsewhere (auv-plant): those columns are then NaN.
  bool controller_recorded = false;
};

/// The z3 figures of the rows with t >= from_s.
ObserverFigures observerFigures(const CaseResult& r, double from_s = kObserverFiguresFromS);

/// Sees every frame pushed onto the in-memory bus of a case (by the plant node and by the
/// control task), with the lockstep time it was pushed at.
class IFrameTap {
 public:
  virtual void onFrame(std::uint64_t now_us, const CanFrame& frame) = 0;

 protected:
  ~IFrameTap() = default;
};

/// The case in lockstep over the in-memory bus; tap, if given, sees every frame.
CaseResult runCase(const Scenario& sc, LawKind law, ScalarKind scalar, IFrameTap* tap = nullptr);

/// Writes the rows as CSV with a header line: t_s, eta, reference, tau, E_m, status, thr<i>_pct,
/// then per channel c of x, y, z, theta, psi the columns z1_c, z2_c, z3_c, sigma_c, U_c, w_c,
/// f_c with their units in the name (docs/usage.md); a value not known is "nan". Returns false
/// if the file cannot be written.
bool writeCsv(const CaseResult& r, const std::string& path);

}  // namespace auv::sim
