// SPDX-License-Identifier: Apache-2.0
// A mission of three segments flown in auv-sim through the bus (sim_host/scenarios/
// mission-helix-line-hold.scn): the supervisor uploads it as MisData frames, the controller
// validates and starts it, and the vehicle flies the paper's disturbed helix for 60 s, a line
// braking to a stop, and a hold. On the helix part the errors are the paper case's bit for bit;
// the line and the hold are held to the requirements below.
#include <string>
#include <vector>

#include "auv/sim/run.hpp"
#include "auv/sim/scenario.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv;
using namespace auv::sim;

namespace {

Scenario load(const char* name) {
  Scenario s;
  std::string err;
  if (!loadScenario(std::string(AUV_SCENARIO_DIR) + "/" + name, s, err)) FAIL(err.c_str());
  return s;
}

struct Part {
  double max_m = 0, sum_m = 0;
  int n = 0;
  double avg() const { return n > 0 ? sum_m / n : 0; }
};

Part over(const CaseResult& r, double from_s, double to_s) {
  Part p;
  for (const SampleRow& row : r.rows) {
    if (row.t_s < from_s || row.t_s >= to_s) continue;
    p.max_m = row.e_m > p.max_m ? row.e_m : p.max_m;
    p.sum_m += row.e_m;
    ++p.n;
  }
  return p;
}

// The segments of the scenario: helix to 60 s, the line (0.3041 m/s cruise, braking at
// 0.05 m/s^2 over the last 0.925 m of 2 m: 3.53 s + 6.08 s), the hold to the end.
constexpr double kHelixEndS = 60.0;
constexpr double kLineEndS = 69.6;
// Requirements of the line and the hold (docs/missions.md, Flying a mission): within 1 cm of
// the line's reference while it brakes, within 3 cm of the held point in the paper's current
// and disturbance, 1 cm on average.
constexpr double kLineMaxM = 0.01;
constexpr double kHoldMaxM = 0.03;
constexpr double kHoldAvgM = 0.01;

void flyMission(ScalarKind scalar) {
  const CaseResult m = runCase(load("mission-helix-line-hold.scn"), LawKind::kNtsm, scalar);
  const CaseResult p = runCase(load("paper-disturbed.scn"), LawKind::kNtsm, scalar);
  CHECK(m.status == RunStatus::kOk);
  // The helix part is the paper's case: the same errors at every instant before 60 s.
  std::size_t same = 0;
  for (std::size_t i = 0; i < m.rows.size() && m.rows[i].t_s < kHelixEndS; ++i) {
    DOUBLES_EQUAL(p.rows[i].e_m, m.rows[i].e_m, 0.0);
    ++same;
  }
  CHECK(same == 1200U);
  // ... which meets Table 3 over the paper's window on that part.
  const Part helix = over(m, 26.0, kHelixEndS);
  CHECK_COMPARE(helix.avg(), <=, 0.00162);
  CHECK_COMPARE(helix.max_m, <=, 0.0030);
  const Part line = over(m, kHelixEndS, kLineEndS);
  const Part hold = over(m, kLineEndS, 1e9);
  CHECK(line.n > 150 && hold.n > 550);
  CHECK_COMPARE(line.max_m, <=, kLineMaxM);
  CHECK_COMPARE(hold.max_m, <=, kHoldMaxM);
  CHECK_COMPARE(hold.avg(), <=, kHoldAvgM);
  // The reference stopped: at the end the reference is the hold point, at rest.
  const SampleRow& last = m.rows.back();
  DOUBLES_EQUAL(14.2903, last.ref[0], 1e-4);
  DOUBLES_EQUAL(0.8068, last.ref[1], 1e-4);
  DOUBLES_EQUAL(3.3288, last.ref[2], 1e-4);
  for (double v : last.ref_rate) DOUBLES_EQUAL(0.0, v, 0.0);
}

}  // namespace

TEST_GROUP(MissionFlight){};

TEST(MissionFlight, HelixLineHoldInDouble) { flyMission(ScalarKind::kDouble); }
TEST(MissionFlight, HelixLineHoldInFixedPoint) { flyMission(ScalarKind::kFixed); }
