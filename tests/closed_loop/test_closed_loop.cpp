// SPDX-License-Identifier: Apache-2.0
// The closed loop on the shipped paper scenarios against the acceptance thresholds (the
// paper's Tables 2 and 3): oracle = the paper's reported figures, bound = docs/design.md section 6.
#include <string>

#include "auv/sim/run.hpp"
#include "auv/sim/scenario.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv;
using namespace auv::sim;

namespace {

Scenario load(const char* name) {
  Scenario s;
  std::string err;
  const std::string path = std::string(AUV_SCENARIO_DIR) + "/" + name;
  if (!loadScenario(path, s, err)) FAIL(err.c_str());
  return s;
}

void checkNtsm(const char* file, ScalarKind scalar, double avg_max, double max_max,
               double conv_max) {
  const CaseResult r = runCase(load(file), LawKind::kNtsm, scalar);
  CHECK_TRUE(r.metrics.samples_in_window > 1000);
  CHECK_COMPARE(r.metrics.avg_m, <=, avg_max);
  CHECK_COMPARE(r.metrics.max_m, <=, max_max);
  CHECK_COMPARE(r.metrics.converge_s, >=, 0.0);
  CHECK_COMPARE(r.metrics.converge_s, <=, conv_max);
  for (const SampleRow& row : r.rows) CHECK_EQUAL(0u, row.status);
}

}  // namespace

TEST_GROUP(PaperScenarios){};

TEST(PaperScenarios, NtsmUndisturbedDoubleMeetsTable2) {
  checkNtsm("paper-undisturbed.scn", ScalarKind::kDouble, 0.00146, 0.0020, 8.0);
}
TEST(PaperScenarios, NtsmUndisturbedFloatMeetsTable2) {
  checkNtsm("paper-undisturbed.scn", ScalarKind::kFloat, 0.00146, 0.0020, 8.0);
}
TEST(PaperScenarios, NtsmUndisturbedFixedMeetsTable2) {
  checkNtsm("paper-undisturbed.scn", ScalarKind::kFixed, 0.00146, 0.0020, 8.0);
}
TEST(PaperScenarios, NtsmDisturbedFixedMeetsTable3) {
  checkNtsm("paper-disturbed.scn", ScalarKind::kFixed, 0.00162, 0.0030, 10.0);
}

// The Q16.16 controller converges within 0.5 s of the double one in both cases.
TEST(PaperScenarios, FixedConvergesWithinHalfASecondOfDouble) {
  for (const char* f : {"paper-undisturbed.scn", "paper-disturbed.scn"}) {
    const Scenario s = load(f);
    const CaseResult d = runCase(s, LawKind::kNtsm, ScalarKind::kDouble);
    const CaseResult q = runCase(s, LawKind::kNtsm, ScalarKind::kFixed);
    CHECK_COMPARE(q.metrics.converge_s, >=, 0.0);
    DOUBLES_EQUAL(d.metrics.converge_s, q.metrics.converge_s, 0.5);
  }
}

TEST(PaperScenarios, NtsmDisturbedDoubleMeetsTable3) {
  checkNtsm("paper-disturbed.scn", ScalarKind::kDouble, 0.00162, 0.0030, 10.0);
}
TEST(PaperScenarios, NtsmDisturbedFloatMeetsTable3) {
  checkNtsm("paper-disturbed.scn", ScalarKind::kFloat, 0.00162, 0.0030, 10.0);
}

// The baseline's shape (README "The LADRC baseline"): with rate feedforward and no
// acceleration feedforward its steady error is R w^2 / wc^2 = 10 * 0.03^2 / 0.3^2 = 0.1 m on the
// helix's horizontal circle; it must reach that band (within 30 %) after the window start and
// stay an order of magnitude above NTSM-ADRDC.
TEST(PaperScenarios, LadrcBaselineSettlesAtAccelerationLagBand) {
  const double predicted = 10.0 * 0.03 * 0.03 / (0.3 * 0.3);
  for (const char* f : {"paper-undisturbed.scn", "paper-disturbed.scn"}) {
    const CaseResult l = runCase(load(f), LawKind::kLadrc, ScalarKind::kDouble);
    const CaseResult n = runCase(load(f), LawKind::kNtsm, ScalarKind::kDouble);
    DOUBLES_EQUAL(predicted, l.metrics.avg_m, 0.3 * predicted);
    CHECK_COMPARE(l.metrics.avg_m, >, 10.0 * n.metrics.avg_m);
  }
}

TEST(PaperScenarios, FloatControllerTracksDoubleControllerClosely) {
  const Scenario s = load("paper-disturbed.scn");
  const CaseResult d = runCase(s, LawKind::kNtsm, ScalarKind::kDouble);
  const CaseResult f = runCase(s, LawKind::kNtsm, ScalarKind::kFloat);
  CHECK_EQUAL(d.rows.size(), f.rows.size());
  double worst = 0;
  for (std::size_t i = 0; i < d.rows.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      const double diff = d.rows[i].eta[k] - f.rows[i].eta[k];
      worst = diff > worst ? diff : (-diff > worst ? -diff : worst);
    }
  }
  // float's 24-bit mantissa on ~15 m positions is ~1e-6 m per rounding, but the thruster
  // commands are int16 on the bus (0.49 N per LSB at the default 4 kN limit): where float and
  // double round a command to different LSBs the runs part by a little. The loop must keep
  // that difference well inside the tracking error itself: below 0.5 mm and a quarter of
  // NTSM-ADRDC's maximum error.
  CHECK_COMPARE(worst, <, 5e-4);
  CHECK_COMPARE(worst, <, 0.25 * d.metrics.max_m);
}

// Thrust saturation (README "Thrust saturation"): with 100 N thrusters the loop still converges
// to the same steady error, later; fed the unsaturated demand instead of the applied thrust,
// the observers wind up and the loop does not converge at all.
TEST(PaperScenarios, SaturatedThrustersConvergeOnlyWhenObserversSeeAppliedThrust) {
  Scenario s = load("paper-disturbed-saturated.scn");
  const CaseResult good = runCase(s, LawKind::kNtsm, ScalarKind::kDouble);
  const CaseResult ref = runCase(load("paper-disturbed.scn"), LawKind::kNtsm, ScalarKind::kDouble);
  CHECK_COMPARE(good.metrics.converge_s, >, ref.metrics.converge_s);
  CHECK_COMPARE(good.metrics.converge_s, <, 26.0);
  CHECK_COMPARE(good.metrics.avg_m, <=, 0.00162);
  s.observe_applied_thrust = false;
  const CaseResult wound = runCase(s, LawKind::kNtsm, ScalarKind::kDouble);
  CHECK_COMPARE(wound.metrics.converge_s, <, 0.0);
  CHECK_COMPARE(wound.metrics.avg_m, >, 100.0 * good.metrics.avg_m);
}
