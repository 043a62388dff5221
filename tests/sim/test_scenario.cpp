// SPDX-License-Identifier: Apache-2.0
// Scenario parser (sim_host/src/scenario.cpp): the shipped files parse, and every kind of bad
// input is refused with a message naming the line and the key.
#include <cfenv>
#include <string>

#include "auv/sim/scenario.hpp"

#include <CppUTest/TestHarness.h>

#ifndef AUV_TEST_SCENARIO_DIR
#error "AUV_TEST_SCENARIO_DIR must point at sim_host/scenarios"
#endif

namespace {

using auv::sim::loadScenario;
using auv::sim::parseScenario;
using auv::sim::Scenario;

const char* const kGood =
    "# a comment line\n"
    "name = my-case\n"
    "duration_s = 30   # trailing comment\n"
    "control_period_s = 0.05\n"
    "plant_step_s = 0.005\n"
    "\n"
    "observer_bandwidth_rad_s = 12.5\n"
    "  reference.radius_m=7\n"
    "initial.x_m = -1.5e0\n"
    "current.north_m_s = 0.25\n"
    "disturbance.scale = 0.5\n"
    "paper.ntsm.max_m = 0.00158\n"
    "paper.ladrc.converge_s = 20\n";

// Parses and expects failure; returns the message.
std::string refused(const std::string& text) {
  Scenario s;
  std::string err;
  CHECK_FALSE(parseScenario(text, "case.scn", s, err));
  return err;
}

}  // namespace

TEST_GROUP(Scenario){};

TEST(Scenario, GoodFileParsesEveryKindOfKey) {
  Scenario s;
  std::string err;
  CHECK_TRUE(parseScenario(kGood, "good.scn", s, err));
  STRCMP_EQUAL("", err.c_str());
  STRCMP_EQUAL("my-case", s.name.c_str());
  STRCMP_EQUAL("good.scn", s.source.c_str());
  DOUBLES_EQUAL(30.0, s.duration_s, 0);
  DOUBLES_EQUAL(0.05, s.control_period_s, 0);
  DOUBLES_EQUAL(0.005, s.plant_step_s, 0);
  DOUBLES_EQUAL(12.5, s.observer_bandwidth_rad_s, 0);
  DOUBLES_EQUAL(7.0, s.ref_radius_m, 0);
  DOUBLES_EQUAL(-1.5, s.initial.eta[0], 0);
  DOUBLES_EQUAL(0.25, s.environment.current_north_m_s, 0);
  DOUBLES_EQUAL(0.5, s.environment.disturbance_scale, 0);
  CHECK_TRUE(s.paper_ntsm.max_m.has_value());
  DOUBLES_EQUAL(0.00158, *s.paper_ntsm.max_m, 0);
  CHECK_TRUE(s.paper_ladrc.converge_s.has_value());
  CHECK_FALSE(s.paper_ladrc.max_m.has_value());
  // Keys not given keep their defaults.
  DOUBLES_EQUAL(5.0, s.ref_center_x_m, 0);
}

TEST(Scenario, ShippedPaperScenariosLoad) {
  for (const char* f : {"/paper-undisturbed.scn", "/paper-disturbed.scn"}) {
    Scenario s;
    std::string err;
    CHECK_TRUE_TEXT(loadScenario(std::string(AUV_TEST_SCENARIO_DIR) + f, s, err), err.c_str());
    DOUBLES_EQUAL(100.0, s.duration_s, 0);
    DOUBLES_EQUAL(0.05, s.control_period_s, 0);
    DOUBLES_EQUAL(10.0, s.ref_radius_m, 0);
  }
  Scenario s;
  std::string err;
  CHECK_TRUE(loadScenario(std::string(AUV_TEST_SCENARIO_DIR) + "/paper-disturbed.scn", s, err));
  DOUBLES_EQUAL(1.0, s.environment.disturbance_scale, 0);
  DOUBLES_EQUAL(0.25, s.environment.current_east_m_s, 0);
  DOUBLES_EQUAL(26.0, s.window_start_s, 0);
}

TEST(Scenario, UnreadableFileIsAnErrorNamingThePath) {
  Scenario s;
  std::string err;
  CHECK_FALSE(loadScenario("/nonexistent/dir/x.scn", s, err));
  STRCMP_CONTAINS("/nonexistent/dir/x.scn", err.c_str());
}

TEST(Scenario, UnknownKeyIsRefusedWithLineAndKey) {
  const std::string err = refused("duration_s = 10\n\nbogus.key = 3\n");
  STRCMP_CONTAINS("case.scn:3:", err.c_str());
  STRCMP_CONTAINS("bogus.key", err.c_str());
  // A misspelt paper figure is unknown too.
  const std::string err2 = refused("paper.ntsm.maxx_m = 3\n");
  STRCMP_CONTAINS("case.scn:1:", err2.c_str());
  STRCMP_CONTAINS("paper.ntsm.maxx_m", err2.c_str());
}

TEST(Scenario, DuplicateKeyIsRefusedAtItsSecondLine) {
  const std::string err = refused("duration_s = 10\ncontrol_period_s = 0.05\nduration_s = 20\n");
  STRCMP_CONTAINS("case.scn:3:", err.c_str());
  STRCMP_CONTAINS("duration_s", err.c_str());
  STRCMP_CONTAINS("duplicate", err.c_str());
}

TEST(Scenario, MalformedNumbersAreRefusedWithLineAndKey) {
  for (const char* bad : {"1.5x", "abc", "", "1e400", "nan", "inf", "1,5", "- 3"}) {
    const std::string err = refused(std::string("name = ok\nduration_s = ") + bad + "\n");
    STRCMP_CONTAINS_TEXT("case.scn:2:", err.c_str(), bad);
    STRCMP_CONTAINS_TEXT("duration_s", err.c_str(), bad);
  }
  // strtod raises FE_OVERFLOW on "1e400" (and reports ERANGE, which the parser refuses, as
  // checked above). That flag is the C library's correct reaction to the input this test
  // feeds on purpose, not an overflow in our arithmetic: clear it for the IEEE754 plugin.
  std::feclearexcept(FE_OVERFLOW);
}

TEST(Scenario, NonPositivePeriodIsRefusedWithLineAndKey) {
  for (const char* bad : {"0", "-0.05"}) {
    const std::string err = refused(std::string("\ncontrol_period_s = ") + bad + "\n");
    STRCMP_CONTAINS("case.scn:2:", err.c_str());
    STRCMP_CONTAINS("control_period_s", err.c_str());
  }
  const std::string err = refused("plant_step_s = 0\n");
  STRCMP_CONTAINS("case.scn:1:", err.c_str());
  STRCMP_CONTAINS("plant_step_s", err.c_str());
}

TEST(Scenario, OutOfRangeValuesAreRefusedWithLineAndKey) {
  const std::string e1 = refused("reference.radius_m = -1\n");
  STRCMP_CONTAINS("case.scn:1:", e1.c_str());
  STRCMP_CONTAINS("reference.radius_m", e1.c_str());
  const std::string e2 = refused("\n\ninitial.theta_rad = 1.5\n");  // beyond the pitch guard
  STRCMP_CONTAINS("case.scn:3:", e2.c_str());
  STRCMP_CONTAINS("initial.theta_rad", e2.c_str());
}

// Cross-key check after the last line: the message names both keys.
TEST(Scenario, PeriodNotAMultipleOfPlantStepIsRefusedNamingBothKeys) {
  const std::string err = refused("control_period_s = 0.05\nplant_step_s = 0.003\n");
  STRCMP_CONTAINS("control_period_s", err.c_str());
  STRCMP_CONTAINS("plant_step_s", err.c_str());
  STRCMP_CONTAINS("case.scn", err.c_str());
  const std::string err2 = refused("control_period_s = 0.05\nplant_step_s = 0.1\n");
  STRCMP_CONTAINS("plant_step_s", err2.c_str());
  // Exact multiples, including ones not exact in binary, are accepted.
  Scenario s;
  std::string e;
  CHECK_TRUE(parseScenario("control_period_s = 0.05\nplant_step_s = 0.001\n", "c", s, e));
  CHECK_TRUE(parseScenario("control_period_s = 0.1\nplant_step_s = 0.1\n", "c", s, e));
}

// A cross-key error points at the line of the key that made the combination invalid (here
// plant_step_s on line 2), as every other error does.
TEST(Scenario, PeriodNotAMultipleOfPlantStepNamesTheLineOfTheOffendingKey) {
  const std::string err = refused("control_period_s = 0.05\nplant_step_s = 0.003\n");
  STRCMP_CONTAINS("case.scn:2:", err.c_str());
}

TEST(Scenario, LineWithoutEqualsIsRefusedWithLineAndText) {
  const std::string err = refused("duration_s = 10\nduration_s 20\n");
  STRCMP_CONTAINS("case.scn:2:", err.c_str());
  STRCMP_CONTAINS("duration_s", err.c_str());
  const std::string err2 = refused(" = 3\n");
  STRCMP_CONTAINS("case.scn:1:", err2.c_str());
  STRCMP_CONTAINS("missing key", err2.c_str());
}

TEST(Scenario, RefusedParseLeavesTheOutputUntouched) {
  Scenario s;
  s.name = "before";
  std::string err;
  CHECK_FALSE(parseScenario("name = after\nbogus = 1\n", "c", s, err));
  STRCMP_EQUAL("before", s.name.c_str());
}

TEST(Scenario, BadNameIsRefused) {
  const std::string err = refused("name = two words\n");
  STRCMP_CONTAINS("case.scn:1:", err.c_str());
  STRCMP_CONTAINS("name", err.c_str());
  refused("name = a/b\n");
  refused("name =\n");
}

TEST(Scenario, ScenarioNumberReadsEveryPlainNumericKeyAndNothingElse) {
  Scenario s;
  std::string err;
  CHECK_TRUE(parseScenario(kGood, "good.scn", s, err));
  double v = 0;
  CHECK_TRUE(auv::sim::scenarioNumber(s, "observer_bandwidth_rad_s", v));
  DOUBLES_EQUAL(12.5, v, 0);
  CHECK_TRUE(auv::sim::scenarioNumber(s, "initial.x_m", v));
  DOUBLES_EQUAL(-1.5, v, 0);
  CHECK_TRUE(auv::sim::scenarioNumber(s, "reference.center_x_m", v));  // a default
  DOUBLES_EQUAL(5.0, v, 0);
  CHECK_FALSE(auv::sim::scenarioNumber(s, "name", v));
  CHECK_FALSE(auv::sim::scenarioNumber(s, "paper.ntsm.max_m", v));
  CHECK_FALSE(auv::sim::scenarioNumber(s, "no.such.key", v));
}
