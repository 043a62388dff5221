// SPDX-License-Identifier: Apache-2.0
// The mission.* scenario keys (sim_host mission_plan.hpp): what a scenario's supervisor uploads,
// every malformed key refused with its line, the controller's validation rules applied when the
// scenario is read, and the implicit one-helix mission of a scenario without mission keys.
#include <string>

#include "auv/sim/mission_plan.hpp"
#include "auv/sim/scenario.hpp"
#include "auv/sim/scenario_limits.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv;
using namespace auv::sim;

namespace {

const char* const kHold = "mission.1.kind = hold\nmission.1.x_m = 1\nmission.1.z_m = 2\nmission.1.duration_s = 5\n";

std::string refusal(const std::string& text) {
  Scenario s;
  std::string err;
  CHECK_FALSE_TEXT(parseScenario(text, "m.scn", s, err), text.c_str());
  return err;
}

void refusedWith(const std::string& text, const char* line, const char* what) {
  const std::string err = refusal(text);
  CHECK_TEXT(err.find(std::string("m.scn:") + line + ":") == 0, err.c_str());
  CHECK_TEXT(err.find(what) != std::string::npos, err.c_str());
}

}  // namespace

TEST_GROUP(MissionKeys){};

TEST(MissionKeys, SegmentsAreReadInOrderWithTheirFields) {
  const std::string text = std::string(kHold) +
                           "mission.2.kind = line\nmission.2.x_m = 3\nmission.2.z_m = 2\n"
                           "mission.2.max_speed_m_s = 0.5\nmission.2.max_accel_m_s2 = 0.1\n";
  Scenario s;
  std::string err;
  CHECK_TEXT(parseScenario(text, "m.scn", s, err), err.c_str());
  const mission::Mission<double> m = missionOf(s);
  LONGS_EQUAL(2, m.size());
  CHECK(mission::SegmentKind::Hold == m[0].kind);
  DOUBLES_EQUAL(1.0, m[0].point.x_m, 0.0);
  DOUBLES_EQUAL(5.0, m[0].duration_s, 0.0);
  CHECK(mission::SegmentKind::Line == m[1].kind);
  DOUBLES_EQUAL(3.0, m[1].point.x_m, 0.0);
  DOUBLES_EQUAL(0.5, m[1].max_speed_m_s, 0.0);
  DOUBLES_EQUAL(0.0, m[1].start_speed_m_s, 0.0);  // left out: 0
}

TEST(MissionKeys, WithoutMissionKeysTheReferenceHelixIsTheOneSegment) {
  Scenario s;
  std::string err;
  CHECK_TEXT(parseScenario("reference.radius_m = 4\nduration_s = 30\n", "m.scn", s, err), err.c_str());
  const mission::Mission<double> m = missionOf(s);
  LONGS_EQUAL(1, m.size());
  CHECK(mission::SegmentKind::Helix == m[0].kind);
  DOUBLES_EQUAL(4.0, m[0].helix.radius_m, 0.0);
  DOUBLES_EQUAL(30.0, m[0].duration_s, 0.0);
  CHECK(limits::validateMission(s, err));
}

TEST(MissionKeys, MalformedKeysAreRefusedWithTheirLine) {
  refusedWith("mission.0.kind = hold\n", "1", "mission.<n>.<field>");
  refusedWith("mission.17.kind = hold\n", "1", "outside 1..16");
  refusedWith("mission.1.kind = circle\n", "1", "hold, line or helix");
  refusedWith("mission.1.speed = 3\n", "1", "unknown key");
  refusedWith("mission.1.kind = hold\nmission.1.x_m = abc\n", "2", "not a finite number");
  refusedWith("mission.1x.kind = hold\n", "1", "mission.<n>.<field>");
}

TEST(MissionKeys, ASegmentMustBeNumberedWithoutGapsHaveAKindAndOnlyItsFields) {
  refusedWith(std::string(kHold) + "mission.3.kind = hold\n", "5", "segment 2 is missing");
  refusedWith(std::string(kHold) + "mission.2.x_m = 1\n", "5", "'mission.2.kind' is missing");
  refusedWith(std::string(kHold) + "mission.1.radius_m = 3\n", "5", "does not apply to a hold");
  refusedWith("mission.1.kind = helix\nmission.1.max_speed_m_s = 1\n", "2", "does not apply to a helix");
}

TEST(MissionKeys, TheControllersRulesApplyWhenTheScenarioIsRead) {
  // A line first: no start point.
  refusedWith("mission.1.kind = line\nmission.1.x_m = 1\n", "1", "FirstSegmentIsLine");
  // A hold that does not start where the first one ended.
  refusedWith(std::string(kHold) + "mission.2.kind = hold\nmission.2.x_m = 2\nmission.2.z_m = 2\n"
                                   "mission.2.duration_s = 5\n",
              "5", "PositionJump");
  // Pitch beyond the guard, a hold without duration.
  refusedWith("mission.1.kind = hold\nmission.1.theta_rad = 1.45\nmission.1.duration_s = 5\n", "1", "PitchOutOfGuard");
  refusedWith("mission.1.kind = hold\nmission.1.z_m = 1\n", "1", "DurationOutOfRange");
}

TEST(MissionKeys, AnImplicitHelixTheRulesRefuseFailsValidation) {
  Scenario s;
  std::string err;
  CHECK(parseScenario("reference.yaw_rate_rad_s = 0.8\n", "m.scn", s, err));
  CHECK_FALSE(limits::validateMission(s, err));
  CHECK_TEXT(err.find("AngularRateOutOfRange") != std::string::npos, err.c_str());
}

TEST(MissionKeys, EveryCodeHasAName) {
  for (unsigned c = 0; c <= 16; ++c) CHECK(std::string("unknown code") != missionCodeName(static_cast<std::uint8_t>(c)));
  for (unsigned c = 64; c <= 68; ++c) CHECK(std::string("unknown code") != missionCodeName(static_cast<std::uint8_t>(c)));
  STRCMP_EQUAL("RateJump", missionCodeName(16));
  STRCMP_EQUAL("WhileFlying", missionCodeName(68));
  STRCMP_EQUAL("unknown code", missionCodeName(17));
  STRCMP_EQUAL("unknown code", missionCodeName(69));
}
