// SPDX-License-Identifier: Apache-2.0
// The simulator as the supervisor (sim_host supervisor_node.hpp, docs/supervision.md), through
// auv-sim's run loop (runCase): a run that never arms moves nothing; a supervisor whose
// heartbeat stops is a fault with the configured action, hold (the vehicle keeps station where
// it was while the trajectory moves on) or failsafe (zero commands within a period of the
// timeout); and the scenario keys of supervision at the edges of their ranges.
#include <cmath>
#include <string>

#include "auv/sim/run.hpp"
#include "auv/sim/scenario.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::sim::CaseResult;
using auv::sim::parseScenario;
using auv::sim::Scenario;

Scenario scenario(const std::string& text) {
  Scenario s;
  std::string err;
  CHECK_TEXT(parseScenario(text, "test.scn", s, err), err.c_str());
  return s;
}

bool accepted(const std::string& text) {
  Scenario s;
  std::string err;
  return parseScenario(text, "test.scn", s, err);
}

CaseResult runText(const std::string& text) {
  return auv::sim::runCase(scenario(text), auv::LawKind::kNtsm, auv::sim::ScalarKind::kDouble);
}

bool allZero(const auv::sim::SampleRow& r) {
  for (double c : r.cmd_pct)
    if (c != 0.0) return false;
  return true;
}

double distance(const auv::sim::SampleRow& a, const auv::sim::SampleRow& b) {
  const double dx = a.eta[0] - b.eta[0], dy = a.eta[1] - b.eta[1], dz = a.eta[2] - b.eta[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace

TEST_GROUP(SimSupervisor){};

TEST(SimSupervisor, ARunThatNeverArmsSendsNoThrust) {
  const CaseResult r = runText("supervisor.arm = 0\nduration_s = 5\n");
  CHECK(r.rows.size() > 90U);
  for (const auto& row : r.rows) {
    CHECK(allZero(row));
    for (double t : row.tau) DOUBLES_EQUAL(0.0, t, 0.0);
  }
}

TEST(SimSupervisor, ArmedAtTheStartTheFirstCommandAnswersSampleZero) {
  const CaseResult r = runText("duration_s = 1\n");
  CHECK_FALSE(allZero(r.rows[0]));
  UNSIGNED_LONGS_EQUAL(0, r.rows[0].status);  // 0: the plant had its sample's answer
}

TEST(SimSupervisor, HeartbeatLossWithHoldKeepsStationWhileTheTrajectoryMovesOn) {
  // Last heartbeat at 9.9 s, timeout 1 s: hold from 10.9 s on; 5 s later.
  const CaseResult r = runText("duration_s = 16\nsupervisor.heartbeat_end_s = 10\ncontroller.heartbeat_timeout_s = 1\n");
  const auto& at_loss = r.rows[static_cast<std::size_t>(std::lround(10.9 / 0.05))];
  const auto& end = r.rows.back();
  CHECK_FALSE(allZero(end));                    // still under control
  CHECK(distance(at_loss, end) < 0.05);         // where it was
  const double ref_moved = std::hypot(end.ref[0] - at_loss.ref[0], end.ref[1] - at_loss.ref[1]);
  CHECK(ref_moved > 1.0);                       // while the trajectory went on
  CHECK(end.e_m > 1.0);
}

TEST(SimSupervisor, HeartbeatLossWithFailsafeIsZeroThrustWithinAPeriodOfTheTimeout) {
  const CaseResult r = runText("duration_s = 14\nsupervisor.heartbeat_end_s = 10\ncontroller.heartbeat_timeout_s = 1\n"
                           "controller.heartbeat_failsafe = 1\n");
  const auto k_loss = static_cast<std::size_t>(std::lround(10.9 / 0.05));
  CHECK_FALSE(allZero(r.rows[k_loss - 1]));
  for (std::size_t k = k_loss; k < r.rows.size(); ++k) CHECK(allZero(r.rows[k]));
}

TEST(SimSupervisor, HeartbeatTimeoutIsWholeMicrosecondsFromTwoHeartbeatsToAnHour) {
  CHECK(accepted("controller.heartbeat_timeout_s = 0.2\n"));
  CHECK(accepted("controller.heartbeat_timeout_s = 3600\n"));
  CHECK_FALSE(accepted("controller.heartbeat_timeout_s = 0.199999\n"));
  CHECK_FALSE(accepted("controller.heartbeat_timeout_s = 3600.000001\n"));
  CHECK_FALSE(accepted("controller.heartbeat_timeout_s = 0.2000004\n"));
  CHECK_FALSE(accepted("controller.heartbeat_timeout_s = 0\n"));
  CHECK_FALSE(accepted("controller.heartbeat_timeout_s = -1\n"));
}

TEST(SimSupervisor, SupervisionSwitchesAreBooleansAndTheEndTimeIsNonNegative) {
  CHECK(accepted("controller.heartbeat_failsafe = 1\nsupervisor.arm = 0\nsupervisor.heartbeat_end_s = 0\n"));
  CHECK_FALSE(accepted("controller.heartbeat_failsafe = 2\n"));
  CHECK_FALSE(accepted("supervisor.arm = 0.5\n"));
  CHECK_FALSE(accepted("supervisor.heartbeat_end_s = -0.05\n"));
  const Scenario d = scenario("");
  DOUBLES_EQUAL(2.0, d.heartbeat_timeout_s, 0.0);  // AppDefaults::kHeartbeatTimeoutUs
  CHECK_FALSE(d.heartbeat_failsafe);                 // AppDefaults::kHeartbeatHold
  CHECK(d.supervisor_arm);
}
