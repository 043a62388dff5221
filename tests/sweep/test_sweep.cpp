// SPDX-License-Identifier: Apache-2.0
// The units of auv-sweep (sim_host/sweep/): seeds and draws, the campaign parser, the runs'
// scenario text, the thrust activity, the JSON lines and the nearest-rank statistics, on inputs
// whose answers are worked out by hand in the comments.
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "campaign.hpp"
#include "draw.hpp"
#include "record.hpp"
#include "summary.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv::sweep;

namespace {
const double kInf = std::numeric_limits<double>::infinity();
const std::string kBase = std::string("base = ") + AUV_TEST_SCENARIO_DIR + "/paper-disturbed.scn\n";

Campaign parsed(const std::string& text) {
  Campaign c;
  std::string err;
  CHECK_TEXT(parseCampaign(text, "t.sweep", c, err), err.c_str());
  return c;
}

std::string parseError(const std::string& text) {
  Campaign c;
  std::string err;
  CHECK_FALSE(parseCampaign(text, "t.sweep", c, err));
  return err;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST_GROUP(SweepDraws){};

TEST(SweepDraws, UnitIsTheTop53BitsOfTheStandardEngine) {
  std::mt19937_64 ref(12345);
  Draws d(12345);
  for (int i = 0; i < 3; ++i) DOUBLES_EQUAL(static_cast<double>(ref() >> 11) * 0x1.0p-53, d.unit(), 0);
}

TEST(SweepDraws, NormalTakesTwoWordsSoLaterDrawsDoNotDependOnIt) {
  Draws a(7), b(7);
  (void)a.normal(0, 1);
  (void)b.unit();
  (void)b.unit();
  DOUBLES_EQUAL(b.unit(), a.unit(), 0);
}

TEST(SweepDraws, UniformStaysInItsSupportAndNormalHasItsMoments) {
  Draws d(99);
  const int n = 20000;
  double sum_u = 0, sum_n = 0, sum_n2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = d.uniform(-2, 3);
    CHECK(u >= -2 && u < 3);
    sum_u += u;
    const double g = d.normal(1.5, 0.2);
    sum_n += g;
    sum_n2 += (g - 1.5) * (g - 1.5);
  }
  // Mean of the uniform 0.5, std 5/sqrt(12) = 1.44: 5 sigma of the mean of 20000 is 0.051.
  DOUBLES_EQUAL(0.5, sum_u / n, 0.051);
  // Normal: 5 sigma of the mean 5 * 0.2 / sqrt(20000) = 0.0071; of the variance 5 * 0.04 * sqrt(2 / n) = 0.002.
  DOUBLES_EQUAL(1.5, sum_n / n, 0.0071);
  DOUBLES_EQUAL(0.04, sum_n2 / n, 0.002);
}

TEST(SweepDraws, RunSeedsAreInRangeDistinctAndReproducible) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const std::uint64_t s = runSeed(20261217, "a-paper", i);
    CHECK(s >= 1 && s <= kRunSeedMax);
    CHECK(seen.insert(s).second);
    CHECK_EQUAL(s, runSeed(20261217, "a-paper", i));
  }
  CHECK(runSeed(1, "a", 0) != runSeed(1, "b", 0));
  CHECK(runSeed(1, "a", 0) != runSeed(2, "a", 0));
}

TEST_GROUP(SweepCampaign){};

TEST(SweepCampaign, DefaultsAndOneImplicitCondition) {
  const Campaign c = parsed(kBase + "seeds = 3\ncampaign_seed = 5\nset duration_s = 5\n");
  LONGS_EQUAL(3, c.laws.size());
  LONGS_EQUAL(1, c.conditions.size());
  STRCMP_EQUAL("default", c.conditions[0].name.c_str());
  LONGS_EQUAL(1, c.conditions[0].overrides.size());
  LONGS_EQUAL(1, pointCount(c.conditions[0]));
}

TEST(SweepCampaign, ConditionsGetTheCampaignWideLinesFirstAndFromCopiesEarlierOnes) {
  const Campaign c = parsed(kBase + "seeds = 3\ncampaign_seed = 5\nset duration_s = 5\n"
                                    "[condition a]\nspread initial.x_m = uniform -1 1\n"
                                    "[condition b]\nsweep observer_bandwidth_rad_s = 3 6 9\nsweep disturbance.scale = 0 1\n"
                                    "[condition c]\nfrom = a b\n");
  LONGS_EQUAL(3, c.conditions.size());
  STRCMP_EQUAL("duration_s", c.conditions[0].overrides[0].key.c_str());
  STRCMP_EQUAL("initial.x_m", c.conditions[0].overrides[1].key.c_str());
  LONGS_EQUAL(6, pointCount(c.conditions[1]));
  LONGS_EQUAL(4, c.conditions[2].overrides.size());  // duration_s, initial.x_m, two sweeps
  LONGS_EQUAL(6, pointCount(c.conditions[2]));
  LONGS_EQUAL(6, c.conditions[2].overrides[1].at.line);  // where initial.x_m was written
}

TEST(SweepCampaign, ErrorsNameTheLine) {
  const std::string head = kBase + "seeds = 3\ncampaign_seed = 5\n";
  CHECK(contains(parseError(head + "[condition a]\nseeds = 4\n"), "t.sweep:5: 'seeds' is campaign-wide"));
  CHECK(contains(parseError(head + "spread x = uniform 2 1\n"), "t.sweep:4: spread x: uniform needs LO < HI"));
  CHECK(contains(parseError(head + "spread x = normal 0 -1\n"), "t.sweep:4: spread x: normal needs STD >= 0"));
  CHECK(contains(parseError(head + "spread x = uniform 0\n"), "t.sweep:4:"));
  CHECK(contains(parseError(head + "controllers = ntsm lqr\n"), "t.sweep:4: controllers: 'lqr'"));
  CHECK(contains(parseError(head + "[condition a]\n[condition a]\n"), "t.sweep:5: condition 'a' is already defined"));
  CHECK(contains(parseError(head + "[condition a]\nfrom = b\n"), "t.sweep:5: from: no earlier condition named 'b'"));
  CHECK(contains(parseError(head + "[condition a b]\n"), "t.sweep:4: expected '[condition NAME]'"));
  CHECK(contains(parseError(head + "seed_key = initial.z_m\nset initial.z_m = 1\n"),
                 "t.sweep:5: condition 'default': key 'initial.z_m' is already given at t.sweep:4"));
  CHECK(contains(parseError(kBase + "seeds = 3\n"), "t.sweep: missing 'campaign_seed = N'"));
  CHECK(contains(parseError("seeds = 3\ncampaign_seed = 5\n"), "t.sweep:1: condition 'default' has no base scenario"));
}

TEST(SweepCampaign, TheShippedCampaignsParse) {
  // Their format only: the sensor, plant and vehicle keys they set are checked when they run.
  Campaign c;
  std::string err;
  CHECK_TEXT(loadCampaign(std::string(AUV_TEST_SWEEPS_DIR) + "/robustness.sweep", c, err), err.c_str());
  LONGS_EQUAL(6, c.conditions.size());  // (a)..(e) and (f), (e) at the noise-aware bandwidth
  LONGS_EQUAL(1000, c.seeds);
  LONGS_EQUAL(3, c.laws.size());
  STRCMP_EQUAL("sensors.seed", c.seed_key.c_str());
  const Condition& all = c.conditions[4];
  STRCMP_EQUAL("e-all", all.name.c_str());
  // 4 initial offsets + 5 sensor biases + 5 noise levels + the thruster limit + 5 masses +
  // 10 damping terms + 2 current components + the disturbance scale.
  LONGS_EQUAL(33, all.overrides.size());
  LONGS_EQUAL(2, all.overlays.size());
  CHECK_TEXT(loadCampaign(std::string(AUV_TEST_SWEEPS_DIR) + "/bandwidth.sweep", c, err), err.c_str());
  LONGS_EQUAL(1, c.conditions.size());
  LONGS_EQUAL(11, pointCount(c.conditions[0]));
}

TEST_GROUP(SweepRuns){};

TEST(SweepRuns, OverridesReplaceTheBaseLinesAndErrorsPointAtTheCampaignLine) {
  // paper-disturbed.scn sets initial.x_m = 0 and current.north_m_s = 0.25; thrusters.max_force_n
  // is the parser's default 4000 N.
  Prepared p;
  std::string err;
  Campaign c = parsed(kBase + "seeds = 4\ncampaign_seed = 5\nseed_key = initial.z_m\nset initial.x_m = 1.5\n"
                              "spread current.north_m_s = scale 2 3\nspread thrusters.max_force_n = scale 0.5 1\n"
                              "[condition bad]\nset observer_bandwidth_rad_s = 0\n");
  CHECK_TEXT(prepare(c, p, err), err.c_str());
  RunInput in;
  CHECK_FALSE(buildRun(p, RunSpec{0, 0, 2}, in, err));
  CHECK_TEXT(contains(err, "t.sweep:9: 'observer_bandwidth_rad_s' = 0: must be > 0") &&
                 contains(err, "condition 'bad', point 0, seed index 2"),
             err.c_str());

  c.conditions[0].overrides.pop_back();  // the same campaign without the bad line
  CHECK_TEXT(prepare(c, p, err), err.c_str());
  CHECK_TEXT(buildRun(p, RunSpec{0, 0, 2}, in, err), err.c_str());
  DOUBLES_EQUAL(1.5, in.scenario.initial.eta[0], 0);
  DOUBLES_EQUAL(static_cast<double>(runSeed(5, "bad", 2)), in.scenario.initial.eta[2], 0);
  CHECK_EQUAL(runSeed(5, "bad", 2), in.seed);
  LONGS_EQUAL(2, in.drawn.size());
  DOUBLES_EQUAL(in.drawn[0].second, in.scenario.environment.current_north_m_s, 0);
  CHECK(in.drawn[0].second >= 0.5 && in.drawn[0].second < 0.75);
  CHECK(in.drawn[1].second >= 2000 && in.drawn[1].second < 4000);
  CHECK(!contains(in.text, "initial.x_m = 0"));  // the base's line is gone, ours is there
  CHECK(contains(in.text, "initial.x_m = 1.5\n"));
  // The same spec gives the same text; another seed index other draws.
  RunInput again, other;
  CHECK(buildRun(p, RunSpec{0, 0, 2}, again, err));
  STRCMP_EQUAL(in.text.c_str(), again.text.c_str());
  CHECK(buildRun(p, RunSpec{0, 0, 3}, other, err));
  CHECK(other.drawn[0].second != in.drawn[0].second);
}

TEST(SweepRuns, SweepPointsCountTheFirstAxisSlowest) {
  Prepared p;
  std::string err;
  const Campaign c = parsed(kBase + "seeds = 1\ncampaign_seed = 5\nsweep observer_bandwidth_rad_s = 3 6 9\n"
                                    "sweep disturbance.scale = 0 1\n");
  CHECK(prepare(c, p, err));
  RunInput in;
  CHECK_TEXT(buildRun(p, RunSpec{0, 3, 0}, in, err), err.c_str());  // 3 = (1, 1): 6 rad/s, scale 1
  DOUBLES_EQUAL(6, in.scenario.observer_bandwidth_rad_s, 0);
  DOUBLES_EQUAL(1, in.scenario.environment.disturbance_scale, 0);
  CHECK(buildRun(p, RunSpec{0, 4, 0}, in, err));  // (2, 0)
  DOUBLES_EQUAL(9, in.scenario.observer_bandwidth_rad_s, 0);
  DOUBLES_EQUAL(0, in.scenario.environment.disturbance_scale, 0);
}

TEST(SweepRuns, ScaleNeedsAPlainNumericKey) {
  Prepared p;
  std::string err;
  CHECK_FALSE(prepare(parsed(kBase + "seeds = 1\ncampaign_seed = 5\nspread name = scale 1 2\n"), p, err));
  CHECK_TEXT(contains(err, "t.sweep:4: spread name = scale: 'name' is not a plain numeric scenario key"), err.c_str());
}

TEST_GROUP(SweepRecords){};

TEST(SweepRecords, ThrustActivityIsTotalVariationAndHeldSaturatedPeriods) {
  std::vector<auv::sim::SampleRow> rows(4);
  const double cmd0[4] = {0, 50, -100, 99.95};  // |steps| 50 + 150 + 199.95; saturated at 2 instants
  for (int k = 0; k < 4; ++k) {
    rows[static_cast<std::size_t>(k)].cmd_pct.fill(10);
    rows[static_cast<std::size_t>(k)].cmd_pct[0] = cmd0[k];
  }
  rows[3].cmd_pct[5] = std::nan("");
  const Activity a = thrustActivity(rows, 0.05);
  DOUBLES_EQUAL(399.95, a.tv_pct[0], 1e-12);
  DOUBLES_EQUAL(0.1, a.sat_s[0], 1e-15);
  DOUBLES_EQUAL(0, a.tv_pct[1], 0);
  DOUBLES_EQUAL(0, a.sat_s[1], 0);
  CHECK(std::isnan(a.tv_pct[5]) && std::isnan(a.sat_s[5]));
}

TEST(SweepRecords, JsonLinesRoundTripExactly) {
  Record r;
  r.condition = "a \"quoted\"";
  r.point = {{"observer_bandwidth_rad_s", 4.5}};
  r.point_index = 3;
  r.controller = "ntsm";
  r.seed_index = 17;
  r.seed = kRunSeedMax;
  r.drawn = {{"initial.x_m", 0.1 + 0.2}, {"plant.m11", -1e-300}};
  r.status = "ok";
  r.avg_m = 1.0 / 3;
  r.max_m = 2.0 / 3;
  r.converge_s = -1;
  r.tv_pct = {1, 2, 3, 4, 5, std::nan("")};
  r.sat_s = {0, 0.05, 0, 0, 0, 0};
  r.tv_total_pct = std::nan("");
  r.sat_total_s = 0.05;
  const std::string line = jsonLine(r);
  CHECK(contains(line, "\"converge_s\": null") && contains(line, "\"tv_total_pct\": null"));
  Record back;
  std::string err;
  CHECK_TEXT(parseJsonLine(line, back, err), err.c_str());
  STRCMP_EQUAL(r.condition.c_str(), back.condition.c_str());
  CHECK(back.point == r.point && back.drawn == r.drawn);
  CHECK_EQUAL(r.seed, back.seed);
  CHECK_EQUAL(r.point_index, back.point_index);
  DOUBLES_EQUAL(r.avg_m, back.avg_m, 0);
  DOUBLES_EQUAL(-1, back.converge_s, 0);
  CHECK(std::isnan(back.tv_pct[5]) && std::isnan(back.tv_total_pct));
  STRCMP_EQUAL(line.c_str(), jsonLine(back).c_str());
  CHECK_FALSE(parseJsonLine("{\"condition\": \"a\"}", back, err));
  CHECK(contains(err, "controller"));
  CHECK_FALSE(parseJsonLine(line + "x", back, err));
  CHECK_FALSE(parseJsonLine(std::string(100, '[') + std::string(100, ']'), back, err));
}

TEST_GROUP(SweepSummary){};

TEST(SweepSummary, NearestRank) {
  const std::vector<double> five = {5, 1, 4, 2, 3};
  DOUBLES_EQUAL(3, nearestRank(five, 50), 0);   // rank ceil(2.5) = 3
  DOUBLES_EQUAL(5, nearestRank(five, 95), 0);   // rank ceil(4.75) = 5
  DOUBLES_EQUAL(1, nearestRank(five, 1), 0);    // rank ceil(0.05) = 1
  std::vector<double> twenty;
  for (int i = 20; i >= 1; --i) twenty.push_back(i);
  DOUBLES_EQUAL(10, nearestRank(twenty, 50), 0);  // rank 10
  DOUBLES_EQUAL(19, nearestRank(twenty, 95), 0);  // rank 19
  DOUBLES_EQUAL(20, nearestRank(twenty, 100), 0);
  CHECK(std::isnan(nearestRank({}, 50)));
  CHECK(std::isinf(nearestRank({kInf, 1}, 95)));
}

TEST(SweepSummary, GroupsCountFailuresAndNeverConverged) {
  std::vector<Record> recs;
  for (int i = 0; i < 4; ++i) {
    Record r;
    r.condition = "a";
    r.controller = i == 3 ? "pid" : "ntsm";
    r.status = i == 2 ? "diverged" : "ok";
    r.avg_m = 0.1 * (i + 1);
    r.max_m = 1;
    r.converge_s = i == 1 ? -1 : 10.0 * (i + 1);
    recs.push_back(r);
  }
  const std::vector<Group> g = summarize(recs);
  LONGS_EQUAL(2, g.size());
  STRCMP_EQUAL("ntsm", g[0].controller.c_str());
  LONGS_EQUAL(3, g[0].count);
  LONGS_EQUAL(1, g[0].failures);
  LONGS_EQUAL(1, g[0].never);
  DOUBLES_EQUAL(0.1, g[0].avg_m.median, 0);  // of the ok runs 0.1, 0.2: rank 1
  DOUBLES_EQUAL(0.2, g[0].avg_m.worst, 0);
  DOUBLES_EQUAL(10, g[0].converge_s.median, 0);  // 10, never: rank 1
  CHECK(std::isinf(g[0].converge_s.p95));
  CHECK(contains(summaryJson(g), "\"converge_s\": {\"median\": 10, \"p95\": null, \"worst\": null, \"never\": 1}"));
  CHECK(contains(summaryTable(g), "never"));
}
