// SPDX-License-Identifier: Apache-2.0
// Scenario limits (sim_host/include/auv/sim/scenario_limits.hpp): the simulator's ranges for
// periods, steps and duration; the open/closed bounds of the pitch, lambda and timeout keys on
// both sides; the per-scalar checks (a value Q16.16 cannot hold is refused, naming the key and
// the range); input files (a directory or device is refused, not read as empty or forever);
// the observer gains in Q16.16 against double; a failed start and a diverged plant as statuses
// with null figures in the JSON.
#include <cfenv>
#include <cmath>
#include <cstdio>
#include <string>
#include <unistd.h>

#include "auv/core/control_laws.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/core/leso.hpp"
#include "auv/core/paper_params.hpp"
#include "auv/sim/input_file.hpp"
#include "auv/sim/report.hpp"
#include "auv/sim/run.hpp"
#include "auv/sim/scenario.hpp"
#include "auv/sim/scenario_limits.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::sim::parseScenario;
using auv::sim::Scenario;
using auv::sim::ScalarKind;
namespace limits = auv::sim::limits;

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

bool accepted(const std::string& text) {
  Scenario s;
  std::string err;
  const bool ok = parseScenario(text, "case.scn", s, err);
  if (!ok) UT_PRINT(err.c_str());
  return ok;
}

std::string refused(const std::string& text) {
  Scenario s;
  std::string err;
  CHECK_FALSE_TEXT(parseScenario(text, "case.scn", s, err), text.c_str());
  return err;
}

Scenario parsed(const std::string& text) {
  Scenario s;
  std::string err;
  CHECK_TRUE_TEXT(parseScenario(text, "case.scn", s, err), err.c_str());
  return s;
}

// Refused for this scalar (the message names the key); returns the message.
std::string refusedFor(const std::string& text, ScalarKind k, const char* key) {
  const Scenario s = parsed(text);
  std::string err;
  CHECK_FALSE_TEXT(limits::validateForScalar(s, k, err), text.c_str());
  STRCMP_CONTAINS(key, err.c_str());
  return err;
}

bool acceptedFor(const std::string& text, ScalarKind k) {
  const Scenario s = parsed(text);
  std::string err;
  const bool ok = limits::validateForScalar(s, k, err);
  if (!ok) UT_PRINT(err.c_str());
  return ok;
}

}  // namespace

TEST_GROUP(SimulatorLimits){};

TEST(SimulatorLimits, ControlPeriodIsWholeMicrosecondsFromOneMillisecondToOneSecond) {
  STRCMP_CONTAINS("control_period_s", refused("control_period_s = 4e-13\nplant_step_s = 4e-13\n").c_str());
  refused("control_period_s = 0.000999\nplant_step_s = 0.000333\n");
  CHECK_TRUE(accepted("control_period_s = " + num(limits::kControlPeriodMinS) + "\n"));
  CHECK_TRUE(accepted("control_period_s = " + num(limits::kControlPeriodMaxS) + "\n"));
  refused("control_period_s = 1.001\n");
  STRCMP_CONTAINS("[0.001, 1] s", refused("control_period_s = 4000\nplant_step_s = 1\n").c_str());
  refused("control_period_s = 0.0100005\nplant_step_s = 0.0100005\n");  // not whole us
}

TEST(SimulatorLimits, PlantStepIsWholeMicrosecondsFromTenAndDividesThePeriod) {
  CHECK_TRUE(accepted("control_period_s = 0.01\nplant_step_s = 0.00001\n"));
  STRCMP_CONTAINS("plant_step_s", refused("control_period_s = 0.01\nplant_step_s = 0.000005\n").c_str());
  STRCMP_CONTAINS("whole multiple", refused("control_period_s = 0.01\nplant_step_s = 0.003\n").c_str());
  refused("control_period_s = 0.01\nplant_step_s = 0.02\n");
  CHECK_TRUE(accepted("control_period_s = 0.01\nplant_step_s = 0.01\n"));
}

TEST(SimulatorLimits, DurationIsAtLeastOnePeriodAndAtMostADay) {
  CHECK_TRUE(accepted("duration_s = 0.05\n"));
  STRCMP_CONTAINS("duration_s", refused("duration_s = 0.04\n").c_str());
  CHECK_TRUE(accepted("duration_s = " + num(limits::kDurationMaxS) + "\n"));
  refused("duration_s = " + num(limits::kDurationMaxS + 1) + "\n");
  // Work bound: a day at 1 ms control steps is 8.6e7 steps.
  STRCMP_CONTAINS("steps", refused("duration_s = 86400\ncontrol_period_s = 0.001\n").c_str());
}

TEST(SimulatorLimits, ValidateScenarioCatchesAPeriodChangedAfterParsing) {
  Scenario s = parsed("");
  std::string err;
  CHECK_TRUE(limits::validateScenario(s, err));
  s.control_period_s = 4e-13;
  s.plant_step_s = 4e-13;
  CHECK_FALSE(limits::validateScenario(s, err));
  STRCMP_CONTAINS("control_period_s", err.c_str());
}

TEST_GROUP(ScenarioBounds){};

// The decoupling's pitch guard (80 deg) is open: exactly at it is refused, just inside accepted.
TEST(ScenarioBounds, PitchIsOpenAtTheGuard) {
  const double g = auv::OpenChoices::kPitchLimitRad;
  for (const char* key : {"reference.pitch_rad", "initial.theta_rad"}) {
    const std::string k = std::string(key) + " = ";
    STRCMP_CONTAINS(key, refused(k + "1.4\n").c_str());
    refused(k + "-1.4\n");
    refused(k + num(g) + "\n");
    refused(k + num(-g) + "\n");
    CHECK_TRUE(accepted(k + num(g - 1e-9) + "\n"));
    CHECK_TRUE(accepted(k + num(-g + 1e-9) + "\n"));
  }
}

TEST(ScenarioBounds, LambdaIsOpenAtOneAndTwo) {
  STRCMP_CONTAINS("ntsm.x.lambda", refused("ntsm.x.lambda = 2\n").c_str());
  refused("ntsm.psi.lambda = 1\n");
  CHECK_TRUE(accepted("ntsm.x.lambda = 1.999\n"));
  CHECK_TRUE(accepted("ntsm.psi.lambda = 1.001\n"));
}

TEST(ScenarioBounds, NtsmGainsAreBelowTheExactSumsBoundInEveryScalar) {
  // beta, J and sigma in (0, 4096) (kMatVecEntryLimit, NtsmGains::valid()): refused at the bound
  // and at zero, naming the key, in double too (never a contract violation in the run).
  for (const char* ch : {"x", "y", "z", "theta", "psi"}) {
    for (const char* g : {"beta", "j", "sigma"}) {
      const std::string key = std::string("ntsm.") + ch + "." + g;
      const std::string err = refused(key + " = 4096\n");
      STRCMP_CONTAINS(key.c_str(), err.c_str());
      STRCMP_CONTAINS("(0, 4096)", err.c_str());
      refused(key + " = 0\n");
      CHECK_TRUE(accepted(key + " = 4095.5\n"));
    }
  }
  CHECK_TRUE((auv::NtsmGains<double>{4095.5, 1.5, 4095.5, 4095.5}.valid()));
}

TEST(ScenarioBounds, SensorTimeoutIsAWholeCountUpToAThousandThatAgreesWithTheLatencyBound) {
  STRCMP_CONTAINS("controller.sensor_timeout_periods", refused("controller.sensor_timeout_periods = 0\n").c_str());
  // At least the latency bound (1) + 2: zero sets never outnumber a recovered link's samples.
  STRCMP_CONTAINS("controller.max_latency_periods", refused("controller.sensor_timeout_periods = 2\n").c_str());
  CHECK_TRUE(accepted("controller.sensor_timeout_periods = 2\ncontroller.max_latency_periods = 0\n"));
  CHECK_TRUE(accepted("controller.sensor_timeout_periods = 3\n"));
  CHECK_TRUE(accepted("controller.sensor_timeout_periods = 1000\n"));
  refused("controller.sensor_timeout_periods = 1001\n");
  refused("controller.sensor_timeout_periods = 1.5\n");
}

TEST_GROUP(ScalarLimits){};

TEST(ScalarLimits, FixedRefusesThrusterLimitsQ16CannotHold) {
  const std::string e = refusedFor("thrusters.max_force_n = 1e9\n", ScalarKind::kFixed, "thrusters.max_force_n");
  STRCMP_CONTAINS("[1, 16000] N", e.c_str());
  refusedFor("thrusters.max_force_n = 1e-6\n", ScalarKind::kFixed, "thrusters.max_force_n");
  refusedFor("thrusters.max_force_n = " + num(limits::kFixedMaxForceMaxN + 1) + "\n", ScalarKind::kFixed,
             "thrusters.max_force_n");
  CHECK_TRUE(acceptedFor("thrusters.max_force_n = " + num(limits::kFixedMaxForceMaxN) + "\n", ScalarKind::kFixed));
  CHECK_TRUE(acceptedFor("thrusters.max_force_n = " + num(limits::kFixedMaxForceMinN) + "\n", ScalarKind::kFixed));
  CHECK_TRUE(acceptedFor("thrusters.max_force_n = 1e9\n", ScalarKind::kDouble));
  CHECK_TRUE(acceptedFor("thrusters.max_force_n = 1e9\n", ScalarKind::kFloat));
}

TEST(ScalarLimits, FixedRefusesPeriodsBelowTheObserverResolution) {
  const std::string e = refusedFor("control_period_s = 0.002\n", ScalarKind::kFixed, "control_period_s");
  STRCMP_CONTAINS("[0.004, 1] s", e.c_str());
  refusedFor("control_period_s = 0.0039\nplant_step_s = 0.0003\n", ScalarKind::kFixed, "control_period_s");
  CHECK_TRUE(acceptedFor("control_period_s = 0.004\n", ScalarKind::kFixed));
  // A higher bandwidth needs a longer period: w0^2 / h <= 15^2 / 0.004.
  refusedFor("control_period_s = 0.01\nobserver_bandwidth_rad_s = 30\n", ScalarKind::kFixed,
             "observer_bandwidth_rad_s^2 / control_period_s");
  CHECK_TRUE(acceptedFor("control_period_s = 0.016\nobserver_bandwidth_rad_s = 30\n", ScalarKind::kFixed));
  CHECK_TRUE(acceptedFor("control_period_s = 0.01\nobserver_bandwidth_rad_s = 30\n", ScalarKind::kDouble));
  CHECK_TRUE(acceptedFor("control_period_s = 0.002\n", ScalarKind::kDouble));
  CHECK_TRUE(acceptedFor("control_period_s = 0.002\n", ScalarKind::kFloat));
}

TEST(ScalarLimits, FixedRefusesALambdaThatRoundsOntoTwo) {
  refusedFor("ntsm.z.lambda = 1.999999\n", ScalarKind::kFixed, "ntsm.z.lambda");
  CHECK_TRUE(acceptedFor("ntsm.z.lambda = 1.999\n", ScalarKind::kFixed));
  CHECK_TRUE(acceptedFor("ntsm.z.lambda = 1.999999\n", ScalarKind::kDouble));
}

TEST(ScalarLimits, FixedRefusesPositionsAndHeadingsOutOfRange) {
  refusedFor("initial.x_m = 1001\n", ScalarKind::kFixed, "initial.x_m");
  refusedFor("reference.center_x_m = 995\n", ScalarKind::kFixed, "reference.center_x_m");  // + 10 m radius
  refusedFor("reference.yaw_rate_rad_s = 2\n", ScalarKind::kFixed, "reference.yaw0_rad");  // 200 rad in 100 s
  refusedFor("ntsm.x.beta = 1e-4\n", ScalarKind::kFixed, "ntsm.x.beta");
  CHECK_TRUE(acceptedFor("initial.x_m = 1001\n", ScalarKind::kDouble));
}

TEST(ScalarLimits, FixedGainsAndBandwidthsHaveTheDocumentedRanges) {
  // docs/configuration.md and docs/parameters.md: NTSM gains 0.001 .. 1000, bandwidths up to
  // 100 rad/s (tuning_limits.hpp, the parameter service's ranges too).
  refusedFor("ntsm.y.j = 1000.5\n", ScalarKind::kFixed, "ntsm.y.j");
  CHECK_TRUE(acceptedFor("ntsm.y.j = 1000\n", ScalarKind::kFixed));
  CHECK_TRUE(acceptedFor("ntsm.y.j = 0.001\n", ScalarKind::kFixed));
  refusedFor("observer_bandwidth_rad_s = 100.5\ncontrol_period_s = 1\n", ScalarKind::kFixed,
             "observer_bandwidth_rad_s");
  refusedFor("ladrc.bandwidth_rad_s = 100.5\n", ScalarKind::kFixed, "ladrc.bandwidth_rad_s");
  CHECK_TRUE(acceptedFor("ladrc.bandwidth_rad_s = 100\n", ScalarKind::kFixed));
  CHECK_EQUAL(1000.0, auv::tuning::kNtsmGainMax);
  CHECK_EQUAL(100.0, auv::tuning::kBandwidthMaxRadS);
}

TEST(ScalarLimits, FloatRefusesValuesBeyondFloat) {
  refusedFor("thrusters.max_force_n = 1e39\n", ScalarKind::kFloat, "thrusters.max_force_n");
  refusedFor("reference.radius_m = 1e-40\n", ScalarKind::kFloat, "reference.radius_m");
  CHECK_TRUE(acceptedFor("thrusters.max_force_n = 1e39\n", ScalarKind::kDouble));
}

TEST(ScalarLimits, TheShippedScenariosPassEveryScalar) {
  for (const char* f : {"paper-undisturbed.scn", "paper-disturbed.scn", "paper-disturbed-saturated.scn"}) {
    Scenario s;
    std::string err;
    CHECK_TRUE_TEXT(auv::sim::loadScenario(std::string(AUV_TEST_SCENARIO_DIR) + "/" + f, s, err), err.c_str());
    for (ScalarKind k : {ScalarKind::kDouble, ScalarKind::kFloat, ScalarKind::kFixed})
      CHECK_TRUE_TEXT(limits::validateForScalar(s, k, err), err.c_str());
  }
}

TEST_GROUP(InputFiles){};

TEST(InputFiles, ADirectoryOrADeviceIsNotAScenario) {
  Scenario s;
  std::string err;
  CHECK_FALSE(auv::sim::loadScenario("/tmp", s, err));
  STRCMP_CONTAINS("regular file", err.c_str());
  CHECK_FALSE(auv::sim::loadScenario("/dev/zero", s, err));  // would never end if read
  STRCMP_CONTAINS("regular file", err.c_str());
  CHECK_FALSE(auv::sim::loadScenario("/dev/null", s, err));
  CHECK_FALSE(auv::sim::loadScenario("/nonexistent/x.scn", s, err));
  STRCMP_CONTAINS("cannot read", err.c_str());
}

TEST(InputFiles, AScenarioOverTheSizeCapIsRefused) {
  char path[] = "/tmp/auv-limits-XXXXXX";
  const int fd = mkstemp(path);
  CHECK_TRUE(fd >= 0);
  const std::string line(1023, '#');
  for (long i = 0; i <= limits::kMaxScenarioBytes / 1024; ++i) {
    CHECK_TRUE(write(fd, line.c_str(), line.size()) == static_cast<ssize_t>(line.size()));
    CHECK_TRUE(write(fd, "\n", 1) == 1);
  }
  (void)close(fd);
  Scenario s;
  std::string err;
  const bool ok = auv::sim::loadScenario(path, s, err);
  (void)unlink(path);
  CHECK_FALSE(ok);
  STRCMP_CONTAINS("larger than", err.c_str());
}

TEST(InputFiles, LinesLongerThanTheCapStopTheReader) {
  char path[] = "/tmp/auv-lines-XXXXXX";
  const int fd = mkstemp(path);
  CHECK_TRUE(fd >= 0);
  const std::string text = "short\n" + std::string(300, 'a') + "\n";
  CHECK_TRUE(write(fd, text.c_str(), text.size()) == static_cast<ssize_t>(text.size()));
  (void)close(fd);
  std::string err, line;
  std::FILE* f = auv::sim::openInputFile(path, 1 << 20, "log", err);
  (void)unlink(path);
  CHECK_TRUE(f != nullptr);
  auv::sim::LineReader r(f, 256);
  CHECK_TRUE(r.next(line) == auv::sim::LineReader::Result::kLine);
  STRCMP_EQUAL("short", line.c_str());
  CHECK_TRUE(r.next(line) == auv::sim::LineReader::Result::kTooLong);
}

TEST_GROUP(FixedObserverGains){};

// The gains Q16.16 computes at start-up against the same formula in double, for every period
// the table of docs/configuration.md covers (and up to the 1 s limit). Before the gains were
// formed in Q3.28, h^2 underflowed below 1.6 ms and l3 saturated at 2 ms.
TEST(FixedObserverGains, MatchDoubleWithinARelativeTenThousandthFromOneMillisecondToOneSecond) {
  using auv::Q16_16;
  using MQ = auv::Math<Q16_16>;
  for (double w0 : {15.0, 1.0, 100.0}) {
    for (double h : {0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0}) {
      const auto gd = auv::lesoGainsZoh<double>(w0, h);
      const auto gq = auv::lesoGainsZoh<Q16_16>(MQ::fromDouble(w0), MQ::coefFromDouble(h));
      const double ref[3] = {gd.l1, gd.l2, gd.l3};
      const double got[3] = {gq.l1.toDouble(), gq.l2.toDouble(), gq.l3.toDouble()};
      for (int i = 0; i < 3; ++i) {
        const std::string what = "w0 " + num(w0) + " h " + num(h) + " l" + std::to_string(i + 1);
        // 1e-4 relative, or 2 LSB where the gain itself is small.
        DOUBLES_EQUAL_TEXT(ref[i], got[i], std::max(1e-4 * ref[i], 2.0 / 65536), what.c_str());
      }
    }
  }
}

TEST_GROUP(RunStatus){};

TEST(RunStatus, AFailedStartIsAStatusWithNullFigures) {
  // Past validation: runCase() itself does not validate, a caller that skips it gets a status.
  Scenario s = parsed("duration_s = 1\nthrusters.max_force_n = 1e-6\n");
  const auto r = auv::sim::runCase(s, auv::LawKind::kNtsm, ScalarKind::kFixed);
  CHECK_TRUE(r.status == auv::sim::RunStatus::kStartFailed);
  const std::string j = auv::sim::caseJson(r);
  STRCMP_CONTAINS("\"status\": \"start_failed\"", j.c_str());
  STRCMP_CONTAINS("\"max_m\": null", j.c_str());
}

TEST(RunStatus, ADivergedPlantIsAStatusAndTheJsonHasNoNanOrInf) {
  Scenario s = parsed("duration_s = 1\nmetrics.window_start_s = 0\ninitial.u_m_s = 1e150\n");
  const auto r = auv::sim::runCase(s, auv::LawKind::kNtsm, ScalarKind::kDouble);
  std::feclearexcept(FE_ALL_EXCEPT);  // the plant overflowed on purpose
  CHECK_TRUE(r.status == auv::sim::RunStatus::kDiverged);
  const std::string j = auv::sim::caseJson(r);
  STRCMP_CONTAINS("\"status\": \"diverged\"", j.c_str());
  CHECK_TRUE(j.find("nan") == std::string::npos && j.find("inf") == std::string::npos);
  STRCMP_CONTAINS("\"avg_m\": null", j.c_str());
}

TEST(RunStatus, AGoodRunIsOk) {
  Scenario s = parsed("duration_s = 1\nmetrics.window_start_s = 0\n");
  const auto r = auv::sim::runCase(s, auv::LawKind::kNtsm, ScalarKind::kFixed);
  CHECK_TRUE(r.status == auv::sim::RunStatus::kOk);
  STRCMP_CONTAINS("\"status\": \"ok\"", auv::sim::caseJson(r).c_str());
}
