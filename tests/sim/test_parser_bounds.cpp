// SPDX-License-Identifier: Apache-2.0
// The scenario parser (sim_host/src/scenario.cpp) at every edge of its documented contract
// (README "Scenario files"): each range accepted at its inclusive edges and rejected just past
// them and at its open edges; duplicates, comments, names, numbers, the period checks and the
// keys that are not plain numbers. Every rejection must come back as false with an error that
// names the source and the key; every acceptance must store the value.
#include <string>

#include "auv/sim/scenario.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::sim::Scenario;

bool parse(const std::string& text, Scenario& s, std::string& err) {
  return auv::sim::parseScenario(text, "bounds.scn", s, err);
}

void accepts(const std::string& text, Scenario& s) {
  std::string err;
  if (!parse(text, s, err)) FAIL_TEST(("rejected '" + text + "': " + err).c_str());
}

void accepts(const std::string& text) {
  Scenario s;
  accepts(text, s);
}

/// Rejected, with an error naming the file and, if given, the key.
void rejects(const std::string& text, const std::string& key = "") {
  Scenario s;
  std::string err;
  if (parse(text, s, err)) FAIL_TEST(("accepted '" + text + "'").c_str());
  CHECK(err.rfind("bounds.scn", 0) == 0);
  if (!key.empty() && err.find(key) == std::string::npos)
    FAIL_TEST(("error does not name '" + key + "': " + err).c_str());
}

void line(const std::string& key, const std::string& value, bool ok) {
  const std::string text = key + " = " + value + "\n";
  if (ok)
    accepts(text);
  else
    rejects(text, key);
}

}  // namespace

TEST_GROUP(ParserBounds){};

// Pitch within the decoupling's guard, 80 deg = 1.3963 rad, open: (-1.3963, 1.3963).
TEST(ParserBounds, PitchIsTheOpenIntervalOfTheDecouplingGuard) {
  for (const char* key : {"reference.pitch_rad", "initial.theta_rad"}) {
    line(key, "1.4", false);
    line(key, "-1.4", false);
    line(key, "1.397", false);
    line(key, "1.396", true);
    line(key, "-1.396", true);
    line(key, "0", true);
  }
  Scenario s;
  accepts("reference.pitch_rad = 1.396\n", s);
  DOUBLES_EQUAL(1.396, s.ref_pitch_rad, 0.0);
}

// Failsafe after this many periods without a fresh sample: a whole number up to 1000, at least
// the latency bound (default 1) + 2 (docs/protocol.md, Freshness).
TEST(ParserBounds, SensorTimeoutIsAWholeNumberOfPeriodsFromTheLatencyBoundPlus2To1000) {
  const char* key = "controller.sensor_timeout_periods";
  line(key, "0", false);
  line(key, "-1", false);
  line(key, "1", false);
  line(key, "2", false);
  line(key, "3", true);
  line(key, "1000", true);
  line(key, "1001", false);
  line(key, "2.5", false);
  accepts("controller.sensor_timeout_periods = 2\ncontroller.max_latency_periods = 0\n");
  Scenario s;
  accepts(std::string(key) + " = 1000\n", s);
  DOUBLES_EQUAL(1000.0, s.sensor_timeout_periods, 0.0);
}

// Samples in sequence a restarted navigation node must send before it is taken again: 2..16
// (docs/protocol.md, Freshness).
TEST(ParserBounds, RestartConfirmationIsAWholeNumberOfSamplesFrom2To16) {
  const char* key = "controller.restart_confirm_samples";
  line(key, "0", false);
  line(key, "1", false);
  line(key, "2", true);
  line(key, "16", true);
  line(key, "17", false);
  line(key, "2.5", false);
  Scenario s;
  accepts(std::string(key) + " = 16\n", s);
  DOUBLES_EQUAL(16.0, s.restart_confirm_samples, 0.0);
}

// NTSM lambda "in (1, 2)", open at both ends, in every channel.
TEST(ParserBounds, LambdaIsTheOpenInterval1To2InEveryChannel) {
  for (const char* ch : {"x", "y", "z", "theta", "psi"}) {
    const std::string key = std::string("ntsm.") + ch + ".lambda";
    line(key, "1", false);
    line(key, "2", false);
    line(key, "1.0001", true);
    line(key, "1.9999", true);
  }
}

TEST(ParserBounds, PositiveKeysRejectZeroAndNonNegativeKeysAcceptIt) {
  for (const char* key : {"observer_bandwidth_rad_s", "metrics.converge_threshold_m",
                          "ntsm.x.beta", "ntsm.psi.j", "ntsm.z.sigma", "thrusters.max_force_n",
                          "ladrc.bandwidth_rad_s"}) {
    line(key, "0", false);
    line(key, "-0.5", false);
    line(key, "0.001", true);
  }
  for (const char* key : {"metrics.window_start_s", "reference.radius_m", "disturbance.scale"}) {
    line(key, "0", true);
    line(key, "-0.001", false);
  }
}

TEST(ParserBounds, FlagsAreExactly0Or1AndEachGoesToItsOwnSetting) {
  for (const char* key : {"controller.observe_applied_thrust", "ladrc.feed_rate", "ladrc.feed_accel"}) {
    line(key, "0", true);
    line(key, "1", true);
    line(key, "0.5", false);
    line(key, "2", false);
  }
  Scenario s;
  accepts("controller.observe_applied_thrust = 0\nladrc.feed_rate = 0\nladrc.feed_accel = 1\n", s);
  CHECK_FALSE(s.observe_applied_thrust);
  CHECK_FALSE(s.tuning.ladrc_feed_rate);
  CHECK_TRUE(s.tuning.ladrc_feed_accel);
  Scenario t;
  accepts("ladrc.feed_rate = 1\nladrc.feed_accel = 0\n", t);
  CHECK_TRUE(t.tuning.ladrc_feed_rate);
  CHECK_FALSE(t.tuning.ladrc_feed_accel);
}

TEST(ParserBounds, NumbersMustBeFiniteAndComplete) {
  line("duration_s", "inf", false);
  line("duration_s", "nan", false);
  line("duration_s", "12x", false);
  line("duration_s", "12 5", false);
  line("duration_s", "", false);
  line("duration_s", "12.5", true);
}

TEST(ParserBounds, DuplicatesCommentsAndNames) {
  rejects("duration_s = 10\nduration_s = 20\n", "duplicate");
  Scenario s;
  accepts("duration_s = 10 # = 20, a comment\n# whole-line comment = 3\nname = my-case\n", s);
  DOUBLES_EQUAL(10.0, s.duration_s, 0.0);
  STRCMP_EQUAL("my-case", s.name.c_str());
  rejects("name = a/b\n", "name");
  rejects("name = a\\b\n", "name");
  rejects("name = a b\n", "name");
}

TEST(ParserBounds, PlantStepUpToThePeriodAndAWholeDivisorOfIt) {
  accepts("control_period_s = 0.05\nplant_step_s = 0.05\n");
  rejects("control_period_s = 0.05\nplant_step_s = 0.051\n", "plant_step_s");
  rejects("control_period_s = 0.05\nplant_step_s = 0.003\n", "multiple");
  rejects("control_period_s = 0.05\nplant_step_s = 0.0499\n", "multiple");
  accepts("control_period_s = 0.05\nplant_step_s = 0.0025\n");
}

TEST(ParserBounds, DurationFromOnePeriodToADay) {
  rejects("duration_s = 0\n", "duration_s");
  rejects("duration_s = 0.049\n", "duration_s");
  accepts("duration_s = 0.05\n");
  accepts("duration_s = 86400\n");
  rejects("duration_s = 86401\n", "duration_s");
}

TEST(ParserBounds, PaperFiguresGoToTheirOwnFields) {
  Scenario s;
  accepts("paper.ntsm.max_m = 0.5\npaper.ntsm.converge_s = 8\npaper.ladrc.avg_m = 0.25\n", s);
  CHECK(s.paper_ntsm.max_m.has_value());
  DOUBLES_EQUAL(0.5, *s.paper_ntsm.max_m, 0.0);
  DOUBLES_EQUAL(8.0, *s.paper_ntsm.converge_s, 0.0);
  DOUBLES_EQUAL(0.25, *s.paper_ladrc.avg_m, 0.0);
  CHECK_FALSE(s.paper_ladrc.max_m.has_value());
  rejects("paper.ntsm.median_m = 1\n");
}
