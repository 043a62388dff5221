// SPDX-License-Identifier: Apache-2.0
// The realistic vehicle in the simulator (model_keys.hpp, thruster_model.hpp, sensors.hpp in the
// plant node): every key read and every bad value refused with its line; each thruster dynamics
// model, the rate limit and the curve; the paper's ideal vehicle fragment changes nothing; a
// noisy run is scenario + seed, bit for bit; model mismatch reaches the plant only.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "auv/sim/run.hpp"
#include "auv/sim/scenario.hpp"
#include "auv/sim/scenario_overlay.hpp"
#include "auv/sim/thruster_model.hpp"

#include <CppUTest/TestHarness.h>

#ifndef AUV_TEST_SIM_DIR
#error "AUV_TEST_SIM_DIR must point at sim_host"
#endif

using namespace auv;
using namespace auv::sim;

namespace {

std::string fileText(const std::string& rel) {
  std::ifstream in(std::string(AUV_TEST_SIM_DIR) + "/" + rel);
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK_TEXT(!ss.str().empty(), rel.c_str());
  return ss.str();
}

Scenario parsed(const std::string& text) {
  Scenario s;
  std::string err;
  CHECK_TEXT(parseScenario(text, "v.scn", s, err), err.c_str());
  return s;
}

void refusedWith(const std::string& text, const char* line, const char* what) {
  Scenario s;
  std::string err;
  CHECK_FALSE_TEXT(parseScenario(text, "v.scn", s, err), text.c_str());
  CHECK_TEXT(err.find(std::string("v.scn:") + line + ":") == 0, err.c_str());
  CHECK_TEXT(err.find(what) != std::string::npos, err.c_str());
}

// A short disturbed helix: the paper's case for 20 s (the models' effects show within it).
std::string shortDisturbed() {
  std::string t = fileText("scenarios/paper-disturbed.scn");
  std::string out, line;
  std::istringstream in(t);
  while (std::getline(in, line))
    if (line.rfind("duration_s", 0) != 0) out += line + "\n";
  return out + "duration_s = 20\n";
}

}  // namespace

TEST_GROUP(VehicleKeys){};

TEST(VehicleKeys, EveryKeyIsRead) {
  const Scenario s = parsed(
      "sensors.seed = 42\nsensors.position.rate_hz = 5\nsensors.position.latency_s = 0.1\n"
      "sensors.depth.dropout = 0.1\nsensors.attitude.rate_hz = 50\nsensors.psi.noise_std = 0.01\n"
      "sensors.x.bias = -0.2\nsensors.theta.bias_walk_std = 0.001\n"
      "plant.m11 = 300\nplant.m66 = 90\nplant.d22_lin = 120\nplant.d55_quad = 0\n"
      "thrusters.dynamics = bessa\nthrusters.time_constant_s = 0.2\nthrusters.bessa_linear_share = 0.3\n"
      "thrusters.rate_limit_per_s = 4\nthrusters.conversion = table\nthrusters.table = 0 0.2 0.55 1\n"
      "thrusters.dead_band = 0.05\nthrusters.reverse_ratio = 0.8\n");
  LONGS_EQUAL(42, long(s.sensors.seed));
  DOUBLES_EQUAL(5, s.sensors.group[kGroupPosition].rate_hz, 0);
  DOUBLES_EQUAL(0.1, s.sensors.group[kGroupPosition].latency_s, 0);
  DOUBLES_EQUAL(0.1, s.sensors.group[kGroupDepth].dropout, 0);
  DOUBLES_EQUAL(50, s.sensors.group[kGroupAttitude].rate_hz, 0);
  DOUBLES_EQUAL(0.01, s.sensors.coord[4].white_std, 0);
  DOUBLES_EQUAL(-0.2, s.sensors.coord[0].bias, 0);
  DOUBLES_EQUAL(0.001, s.sensors.coord[3].bias_walk_std, 0);
  DOUBLES_EQUAL(300, s.plant.m11, 0);
  DOUBLES_EQUAL(90, s.plant.m66, 0);
  DOUBLES_EQUAL(120, s.plant.d22_lin, 0);
  DOUBLES_EQUAL(0, s.plant.d55_quad, 0);
  CHECK(s.thruster_model.dynamics == ThrusterDynamics::kBessa);
  DOUBLES_EQUAL(0.2, s.thruster_model.time_constant_s, 0);
  DOUBLES_EQUAL(0.3, s.thruster_model.bessa_linear_share, 0);
  DOUBLES_EQUAL(4, s.thruster_model.rate_limit_per_s, 0);
  CHECK(s.thruster_model.curve.conversion == ThrustConversion::kTable);
  LONGS_EQUAL(4, s.thruster_model.curve.table_points);
  DOUBLES_EQUAL(0.55, s.thruster_model.curve.table[2], 0);
  DOUBLES_EQUAL(0.05, s.thruster_model.curve.dead_band, 0);
  DOUBLES_EQUAL(0.8, s.thruster_model.curve.reverse_ratio, 0);
  double v = 0;
  CHECK_TRUE(scenarioNumber(s, "plant.m11", v));  // the campaign's view of the same keys
  DOUBLES_EQUAL(300, v, 0);
  CHECK_TRUE(scenarioNumber(s, "sensors.x.bias", v));
  DOUBLES_EQUAL(-0.2, v, 0);
  CHECK_TRUE(scenarioNumber(s, "sensors.seed", v));
  DOUBLES_EQUAL(42, v, 0);
  CHECK_FALSE(scenarioNumber(s, "thrusters.dynamics", v));
  // Defaults: the ideal world.
  const Scenario d = parsed("");
  CHECK_TRUE(d.sensors.identity());
  CHECK_TRUE(d.thruster_model.identity());
}

TEST(VehicleKeys, BadValuesAreRefusedWithTheirLineAndKey) {
  refusedWith("\nthrusters.dynamics = second_order\n", "2", "thrusters.dynamics");
  refusedWith("thrusters.conversion = cubic\n", "1", "thrusters.conversion");
  refusedWith("plant.m22 = 0\n", "1", "'plant.m22' = 0: must be > 0");
  refusedWith("plant.d11_lin = -1\n", "1", "must be >= 0");
  refusedWith("plant.m33 = heavy\n", "1", "not a finite number");
  refusedWith("sensors.seed = 1.5\n", "1", "sensors.seed");
  refusedWith("sensors.seed = -1\n", "1", "sensors.seed");
  refusedWith("duration_s = 10\nsensors.depth.dropout = 1\n", "2", "sensors.depth.dropout");
  refusedWith("sensors.position.rate_hz = -5\n", "1", "sensors.position.rate_hz");
  refusedWith("sensors.attitude.latency_s = 11\n", "1", "sensors.attitude.latency_s");
  refusedWith("sensors.y.noise_std = -0.1\n", "1", "sensors.y.noise_std");
  refusedWith("sensors.q.noise_std = 0.1\n", "1", "unknown key 'sensors.q.noise_std'");
  refusedWith("thrusters.time_constant_s = 0\n", "1", "thrusters.time_constant_s");
  refusedWith("thrusters.bessa_linear_share = 1.5\n", "1", "thrusters.bessa_linear_share");
  refusedWith("thrusters.rate_limit_per_s = -1\n", "1", "thrusters.rate_limit_per_s");
  refusedWith("thrusters.dead_band = 0.6\n", "1", "thrusters.dead_band");
  refusedWith("thrusters.reverse_ratio = 0\n", "1", "thrusters.reverse_ratio");
  refusedWith("thrusters.conversion = table\nthrusters.table = 0 0.7 0.5 1\n", "2", "thrusters.table");
  refusedWith("thrusters.table = 0 0.5 1\n", "1", "only with thrusters.conversion = table");
  refusedWith("thrusters.conversion = table\nthrusters.table = 0 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 1\n", "2",
              "2 to 9 finite numbers");
}

TEST_GROUP(ThrusterModels){};

namespace {

// The force of thruster 0 after t_s under a held command u, at the plant's 1 ms step.
double forceAfter(ThrusterModelSpec spec, double u, double t_s) {
  ThrusterBank bank(spec, 100.0);
  std::array<double, kNumThrusters> cmd{};
  cmd[0] = u;
  const long n = std::lround(t_s / 0.001);
  for (long k = 0; k < n; ++k) bank.step(0.001, cmd);
  return bank.forces()[0];
}

}  // namespace

TEST(ThrusterModels, EachDynamicsHasItsDocumentedResponse) {
  ThrusterModelSpec s;
  DOUBLES_EQUAL(50.0, forceAfter(s, 0.5, 0.001), 1e-12);  // zero order: at once
  s.dynamics = ThrusterDynamics::kFirstOrder;
  s.time_constant_s = 0.1;
  DOUBLES_EQUAL(50.0 * (1.0 - std::exp(-1.0)), forceAfter(s, 0.5, 0.1), 1e-9);  // 63 % at tau
  DOUBLES_EQUAL(50.0, forceAfter(s, 0.5, 3.0), 1e-6);                            // steady: the curve's
  // Yoerger: quadratic rotor drag; its steady state is the command, reached more slowly from
  // rest for a small command than for a large one (relative to the command).
  // From rest, n' = (a^2 - n^2) / tau has the solution n = a tanh(a t / tau): a small command
  // (a = 0.1) has reached 1 % of itself after tau, a large one (0.9) 72 %; first order: 63 %.
  s.dynamics = ThrusterDynamics::kYoerger;
  DOUBLES_EQUAL(50.0, forceAfter(s, 0.5, 5.0), 1e-3);
  DOUBLES_EQUAL(10.0 * std::tanh(0.1), forceAfter(s, 0.1, 0.1), 0.01);
  DOUBLES_EQUAL(90.0 * std::tanh(0.9), forceAfter(s, 0.9, 0.1), 0.3);
  // Bessa: between the two; k = 1 is the first-order model.
  s.dynamics = ThrusterDynamics::kBessa;
  s.bessa_linear_share = 1.0;
  DOUBLES_EQUAL(50.0 * (1.0 - std::exp(-1.0)), forceAfter(s, 0.5, 0.1), 0.2);  // Euler at 1 ms: 0.3 %
  s.bessa_linear_share = 0.5;
  DOUBLES_EQUAL(-50.0, forceAfter(s, -0.5, 5.0), 1e-3);
}

TEST(ThrusterModels, RateLimitAndCurveShapeTheForce) {
  ThrusterModelSpec s;
  s.rate_limit_per_s = 2.0;  // 0 -> 1 takes 0.5 s
  DOUBLES_EQUAL(40.0, forceAfter(s, 1.0, 0.2), 1e-9);
  DOUBLES_EQUAL(100.0, forceAfter(s, 1.0, 0.6), 1e-9);
  s = ThrusterModelSpec{};
  s.curve.conversion = ThrustConversion::kQuadratic;
  s.curve.dead_band = 0.1;
  s.curve.reverse_ratio = 0.5;
  DOUBLES_EQUAL(0.0, forceAfter(s, 0.1, 0.01), 0);                           // in the dead band
  DOUBLES_EQUAL(100.0 * 0.25, forceAfter(s, 0.55, 0.01), 1e-9);              // x = 0.5, x^2
  DOUBLES_EQUAL(-100.0 * 0.5 * 0.25, forceAfter(s, -0.55, 0.01), 1e-9);      // reverse ratio
  DOUBLES_EQUAL(100.0, forceAfter(s, 1.7, 0.01), 1e-9);                      // command clamped
  CHECK_FALSE(s.identity());
}

TEST_GROUP(VehicleInTheLoop){};

TEST(VehicleInTheLoop, TheIdealVehicleFragmentChangesNothing) {
  const std::string base = shortDisturbed();
  const CaseResult a = runCase(parsed(base), LawKind::kNtsm, ScalarKind::kDouble);
  const CaseResult b = runCase(parsed(base + fileText("vehicles/paper-ideal.scn")), LawKind::kNtsm, ScalarKind::kDouble);
  LONGS_EQUAL(long(a.rows.size()), long(b.rows.size()));
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    DOUBLES_EQUAL(a.rows[i].e_m, b.rows[i].e_m, 0);
    for (std::size_t c = 0; c < 5; ++c) DOUBLES_EQUAL(a.rows[i].tau[c], b.rows[i].tau[c], 0);
  }
}

TEST(VehicleInTheLoop, ANoisyRunIsScenarioPlusSeedBitForBit) {
  const std::string noisy = shortDisturbed() + fileText("sensors/realistic-nav.scn") + "sensors.seed = 1\n";
  const std::string seed2 = shortDisturbed() + fileText("sensors/realistic-nav.scn") + "sensors.seed = 2\n";
  const CaseResult a = runCase(parsed(noisy), LawKind::kNtsm, ScalarKind::kDouble);
  const CaseResult b = runCase(parsed(noisy), LawKind::kNtsm, ScalarKind::kDouble);
  const CaseResult c = runCase(parsed(seed2), LawKind::kNtsm, ScalarKind::kDouble);
  const CaseResult ideal = runCase(parsed(shortDisturbed()), LawKind::kNtsm, ScalarKind::kDouble);
  bool differs_by_seed = false, differs_from_truth = false;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    DOUBLES_EQUAL(a.rows[i].e_m, b.rows[i].e_m, 0);
    for (std::size_t k = 0; k < kNumThrusters; ++k) DOUBLES_EQUAL(a.rows[i].cmd_pct[k], b.rows[i].cmd_pct[k], 0);
    differs_by_seed = differs_by_seed || a.rows[i].e_m != c.rows[i].e_m;
    differs_from_truth = differs_from_truth || a.rows[i].e_m != ideal.rows[i].e_m;
  }
  CHECK_TRUE(differs_by_seed);
  CHECK_TRUE(differs_from_truth);
}

TEST(VehicleInTheLoop, MismatchReachesThePlantAndTheControllerStillTracks) {
  const std::string base = shortDisturbed();
  const CaseResult nominal = runCase(parsed(base), LawKind::kNtsm, ScalarKind::kDouble);
  const CaseResult heavy =
      runCase(parsed(base + "plant.m11 = 279.5\nplant.m22 = 344.5\nplant.m33 = 344.5\nplant.m55 = 104\nplant.m66 = 104\n"),
              LawKind::kNtsm, ScalarKind::kDouble);
  CHECK(heavy.status == RunStatus::kOk);
  bool differs = false;
  for (std::size_t i = 0; i < nominal.rows.size(); ++i) differs = differs || nominal.rows[i].e_m != heavy.rows[i].e_m;
  CHECK_TRUE(differs);
  // +30 % inertia is a disturbance the observers absorb: the error at the end stays at the
  // centimetre level of the requirement (docs/robustness.md).
  CHECK(heavy.rows.back().e_m < 0.01);
}

TEST(VehicleInTheLoop, TheControllerInvertsTheVehiclesCurve) {
  // A quadratic curve with a dead band and weaker reverse, thrusters otherwise ideal: the
  // controller sends the command of each force through the inverse, so the thrust the plant
  // gets is what the allocator asked for (to the bus's quantisation) and tracking is kept.
  const std::string curve = "thrusters.conversion = quadratic\nthrusters.dead_band = 0.06\nthrusters.reverse_ratio = 0.77\n"
                            "thrusters.max_force_n = 400\n";
  const CaseResult r = runCase(parsed(shortDisturbed() + curve), LawKind::kNtsm, ScalarKind::kDouble);
  const CaseResult q = runCase(parsed(shortDisturbed() + curve), LawKind::kNtsm, ScalarKind::kFixed);
  CHECK(r.status == RunStatus::kOk);
  CHECK(r.rows.back().e_m < 0.01);
  CHECK(q.rows.back().e_m < 0.01);
  // A command inside the dead band never goes out: every non-zero command jumps it.
  for (const SampleRow& row : r.rows)
    for (double c : row.cmd_pct) CHECK(c == 0.0 || std::fabs(c) > 6.0 - 0.02);
}

TEST_GROUP(ScenarioOverlay){};

TEST(ScenarioOverlay, AFragmentsKeyReplacesTheBasesAndErrorsNameTheirFile) {
  const ScenarioText base{"base.scn", "name = b\nduration_s = 30\nthrusters.max_force_n = 4000\n"};
  const ScenarioText vehicle{"veh.scn", "# a vehicle\nthrusters.max_force_n = 100\nthrusters.dead_band = 0.05\n"};
  const ScenarioText later{"later.scn", "thrusters.max_force_n = 200\n"};
  Scenario s;
  std::string err;
  CHECK_TEXT(parseScenarioWith(base, {vehicle, later}, s, err), err.c_str());
  DOUBLES_EQUAL(200, s.thruster_max_force_n, 0);  // the last part wins
  DOUBLES_EQUAL(0.05, s.thruster_model.curve.dead_band, 0);
  DOUBLES_EQUAL(30, s.duration_s, 0);
  STRCMP_EQUAL("base.scn", s.source.c_str());
  const ScenarioText bad{"bad.scn", "\n\nplant.m11 = -3\n"};
  CHECK_FALSE(parseScenarioWith(base, {vehicle, bad}, s, err));
  CHECK_TEXT(err.rfind("bad.scn:3: ", 0) == 0, err.c_str());
  // A key twice in one fragment is the parser's duplicate, at the fragment's second line.
  const ScenarioText twice{"twice.scn", "plant.m11 = 300\n# again\nplant.m11 = 310\n"};
  CHECK_FALSE(parseScenarioWith(base, {twice}, s, err));
  CHECK_TEXT(err.rfind("twice.scn:3: duplicate key 'plant.m11'", 0) == 0, err.c_str());
  // The base's first line is replaced like any other.
  const ScenarioText first{"first.scn", "duration_s = 30\nname = f\n"};
  const ScenarioText shorter{"short.scn", "duration_s = 10\n"};
  CHECK_TEXT(parseScenarioWith(first, {shorter}, s, err), err.c_str());
  DOUBLES_EQUAL(10, s.duration_s, 0);
  // An error across keys without a line of its own (a table curve without its table) names the
  // base scenario, as parseScenario names its source.
  const ScenarioText no_table{"curve.scn", "thrusters.conversion = table\n"};
  CHECK_FALSE(parseScenarioWith(base, {no_table}, s, err));
  CHECK_TEXT(err.rfind("base.scn: thrusters.table must be", 0) == 0, err.c_str());
  const ScenarioText bad_base{"base.scn", "duration_s = 30\nbogus = 1\n"};
  CHECK_FALSE(parseScenarioWith(bad_base, {vehicle}, s, err));
  CHECK_TEXT(err.rfind("base.scn:2: unknown key 'bogus'", 0) == 0, err.c_str());
  std::string missing;
  CHECK_FALSE(loadScenarioWith(std::string(AUV_TEST_SIM_DIR) + "/scenarios/paper-disturbed.scn", {"/nonexistent.scn"}, s,
                               missing));
  CHECK_TEXT(missing.find("/nonexistent.scn") != std::string::npos, missing.c_str());
}
