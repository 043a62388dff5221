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

const char* scalarName(ScalarKind s);
const char* lawName(LawKind l);
bool parseScalar(const std::string& s, ScalarKind& out);
bool parseLaw(const std::string& s, LawKind& out);

/// One row per control instant t_k: the state measured there, the reference, the thrust the
/// controller produced from that measurement (held until t_{k+1}), and E(t_k); cmd_pct are the
/// thruster commands that thrust came from, in % of each thruster's limit (-100..+99.99).
struct SampleRow {
  double t_s;
  std::array<double, 5> eta, ref, tau;
  std::array<double, 3> ref_rate;
  double e_m;
  unsigned status;
  std::array<double, kNumThrusters> cmd_pct;
};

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
};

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

/// Writes the rows as CSV with a header line. Returns false if the file cannot be written.
bool writeCsv(const CaseResult& r, const std::string& path);

}  // namespace auv::sim
