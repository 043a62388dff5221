// SPDX-License-Identifier: Apache-2.0
// Fault injector (sim_host/src/fault.cpp) and its metrics on a synthetic stream: the navigation
// node's real E2E-protected frames, one sample per period with index k and x = k mm. Each kind
// does exactly what docs/faults.md says, and nothing outside its window, direction and message.
#include <string>
#include <vector>

#include "auv/core/e2e.hpp"
#include "auv/core/protocol.hpp"
#include "auv/sim/fault.hpp"
#include "auv/sim/fault_metrics.hpp"
#include "auv/sim/scenario.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using namespace auv;
using namespace auv::sim;

constexpr std::uint64_t kPeriodUs = 50000;
constexpr long kPeriods = 40;

// The frames the navigation node sends in period k (its own encoder: counters advance).
struct NavSource {
  proto::NavEncoder enc;
  std::vector<CanFrame> sample(long k) {
    proto::NavSampleRaw s;
    s.sample_index = static_cast<std::uint16_t>(k);
    s.x = static_cast<std::int32_t>(10 * k);
    s.y = 7;
    s.z = static_cast<std::int32_t>(100 + k);
    s.theta = 3;
    s.psi = static_cast<std::int16_t>(k);
    CanFrame f[proto::kNavFrameCount];
    enc.encode(s, f);
    return std::vector<CanFrame>(f, f + proto::kNavFrameCount);
  }
};

FaultPlan plan(const std::string& keys) {
  Scenario s;
  std::string err;
  const bool ok = parseScenario(keys, "t.scn", s, err);
  CHECK_TRUE_TEXT(ok, err.c_str());
  return s.faults;
}

// Runs kPeriods periods through an injector; returns the sent frames and what arrived per period.
struct Run {
  std::vector<std::vector<CanFrame>> sent, got;
  std::vector<std::vector<CanFrame>> cmd_got;
};

Run runPlan(const FaultPlan& p, const std::vector<std::vector<CanFrame>>* cmd_in = nullptr) {
  FaultInjector inj(p, kPeriodUs);
  NavSource src;
  Run r;
  for (long k = 0; k < kPeriods; ++k) {
    r.sent.push_back(src.sample(k));
    r.got.emplace_back();
    inj.apply(FaultDirection::kNav, static_cast<std::uint64_t>(k) * kPeriodUs, r.sent.back().data(),
              r.sent.back().size(), r.got.back());
    r.cmd_got.emplace_back();
    if (cmd_in != nullptr) {
      const auto& c = (*cmd_in)[static_cast<std::size_t>(k)];
      inj.apply(FaultDirection::kCmd, static_cast<std::uint64_t>(k) * kPeriodUs, c.data(), c.size(),
                r.cmd_got.back());
    }
  }
  return r;
}

bool same(const CanFrame& a, const CanFrame& b) {
  if (a.id != b.id || a.len != b.len || a.flags != b.flags) return false;
  for (std::size_t i = 0; i < a.len; ++i)
    if (a.data[i] != b.data[i]) return false;
  return true;
}

bool sameList(const std::vector<CanFrame>& a, const std::vector<CanFrame>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

std::uint16_t indexOf(const CanFrame& f) { return le::loadU16(&f.data[6]); }

bool crcOk(const CanFrame& f) {
  proto::Message m{};
  return proto::messageForId(f.id, m) && e2e::frameCrc(proto::info(m).data_id, f) == f.data[0];
}

// Faults from period 10 (0.5 s) to period 20 (1.0 s), exclusive.
const std::string kWin = "fault.1.start_s = 0.5\nfault.1.end_s = 1.0\n";

void checkUntouchedOutside(const Run& r, long from = 10, long to = 20) {
  for (long k = 0; k < kPeriods; ++k) {
    if (k >= from && k < to) continue;
    CHECK_TRUE_TEXT(sameList(r.sent[k], r.got[k]), ("period " + std::to_string(k)).c_str());
  }
}

}  // namespace

TEST_GROUP(FaultInjector){};

TEST(FaultInjector, EmptyPlanPassesEveryFrameUnchanged) {
  const Run r = runPlan(plan(""));
  checkUntouchedOutside(r, 0, 0);
}

TEST(FaultInjector, DropEveryKthFrameCountsFromTheWindowStart) {
  const Run r = runPlan(plan(kWin + "fault.1.kind = drop\nfault.1.every = 7\n"));
  checkUntouchedOutside(r);
  // 40 frames in the window (periods 10..19): the 7th, 14th, ..., 35th are lost.
  long seen = 0;
  for (long k = 10; k < 20; ++k) {
    std::size_t j = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      ++seen;
      if (seen % 7 == 0) continue;
      CHECK_TRUE(j < r.got[k].size());
      CHECK_TRUE(same(r.sent[k][i], r.got[k][j]));
      ++j;
    }
    LONGS_EQUAL(j, r.got[k].size());
  }
}

TEST(FaultInjector, DropWholeSampleOfOnePeriod) {
  const Run r = runPlan(plan("fault.1.kind = drop\nfault.1.unit = sample\nfault.1.start_s = 0.5\nfault.1.end_s = 0.55\n"));
  checkUntouchedOutside(r, 10, 11);
  LONGS_EQUAL(0, r.got[10].size());
}

TEST(FaultInjector, DropOnlyTheNamedMessage) {
  const Run r = runPlan(plan(kWin + "fault.1.kind = drop\nfault.1.message = NavDepth\n"));
  checkUntouchedOutside(r);
  for (long k = 10; k < 20; ++k) {
    LONGS_EQUAL(3, r.got[k].size());
    for (const CanFrame& f : r.got[k]) CHECK_TRUE(f.id != 0x102U);
  }
}

TEST(FaultInjector, RandomDropsAreReproducibleFromTheSeed) {
  const std::string k = kWin + "fault.1.kind = drop\nfault.1.probability = 0.5\n";
  const Run a = runPlan(plan(k + "fault.seed = 7\n"));
  const Run b = runPlan(plan(k + "fault.seed = 7\n"));
  const Run c = runPlan(plan(k + "fault.seed = 8\n"));
  std::size_t na = 0, differ = 0;
  for (long p = 0; p < kPeriods; ++p) {
    CHECK_TRUE(sameList(a.got[p], b.got[p]));
    if (!sameList(a.got[p], c.got[p])) ++differ;
    if (p >= 10 && p < 20) na += a.got[p].size();
  }
  checkUntouchedOutside(a);
  CHECK_TRUE(na > 0 && na < 40);  // some, not all, of the 40 frames
  CHECK_TRUE(differ > 0);         // another seed, other draws
}

TEST(FaultInjector, DelayOneSampleByThreePeriods) {
  const Run r = runPlan(plan("fault.1.kind = delay\nfault.1.periods = 3\nfault.1.start_s = 0.5\nfault.1.end_s = 0.55\n"));
  checkUntouchedOutside(r, 10, 14);
  LONGS_EQUAL(0, r.got[10].size());
  CHECK_TRUE(sameList(r.sent[11], r.got[11]));
  CHECK_TRUE(sameList(r.sent[12], r.got[12]));
  // Period 13: the delayed sample 10 first (as sent), then sample 13.
  std::vector<CanFrame> want = r.sent[10];
  want.insert(want.end(), r.sent[13].begin(), r.sent[13].end());
  CHECK_TRUE(sameList(want, r.got[13]));
}

TEST(FaultInjector, PersistentDelayShiftsEverySample) {
  const Run r = runPlan(plan("fault.1.kind = delay\nfault.1.periods = 5\nfault.1.start_s = 0.5\n"));
  for (long k = 0; k < 10; ++k) CHECK_TRUE(sameList(r.sent[k], r.got[k]));
  for (long k = 10; k < 15; ++k) LONGS_EQUAL(0, r.got[k].size());
  for (long k = 15; k < kPeriods; ++k) CHECK_TRUE(sameList(r.sent[k - 5], r.got[k]));
}

TEST(FaultInjector, FreezeIndexRepeatsTheLastIndexWithFreshCountersAndCrc) {
  const Run r = runPlan(plan(kWin + "fault.1.kind = freeze\nfault.1.freeze = index\n"));
  checkUntouchedOutside(r);
  for (long k = 10; k < 20; ++k) {
    LONGS_EQUAL(4, r.got[k].size());
    for (std::size_t i = 0; i < 4; ++i) {
      const CanFrame& g = r.got[k][i];
      const CanFrame& s = r.sent[k][i];
      LONGS_EQUAL(9, indexOf(g));                    // the last sample before the window
      LONGS_EQUAL(s.data[1], g.data[1]);             // the sender's fresh alive counter
      for (int b = 2; b < 6; ++b) LONGS_EQUAL(s.data[b], g.data[b]);  // fresh data
      CHECK_TRUE(crcOk(g));
    }
  }
}

TEST(FaultInjector, FreezeDataRepeatsTheLastValuesUnderFreshIndices) {
  const Run r = runPlan(plan(kWin + "fault.1.kind = freeze\nfault.1.freeze = data\n"));
  checkUntouchedOutside(r);
  for (long k = 10; k < 20; ++k) {
    for (std::size_t i = 0; i < 4; ++i) {
      const CanFrame& g = r.got[k][i];
      LONGS_EQUAL(k, indexOf(g));
      LONGS_EQUAL(r.sent[k][i].data[1], g.data[1]);
      for (int b = 2; b < 6; ++b) LONGS_EQUAL(r.sent[9][i].data[b], g.data[b]);
      CHECK_TRUE(crcOk(g));
    }
  }
}

TEST(FaultInjector, FreezeBothPassesTheReceiversE2eCheck) {
  const Run r = runPlan(plan(kWin + "fault.1.kind = freeze\n"));
  proto::SensorSampleAssembler rx;
  long samples = 0;
  for (long k = 0; k < kPeriods; ++k) {
    for (const CanFrame& f : r.got[k]) {
      const proto::FrameStatus st = rx.push(f);
      if (k >= 10 && k < 20) {
        // Accepted by E2E; the repeated index makes it a copy of the completed sample 9.
        CHECK_TRUE(st == proto::FrameStatus::Mismatch);
      }
    }
    proto::NavSampleRaw s;
    if (rx.popSample(s)) ++samples;
  }
  LONGS_EQUAL(0, rx.counters().crc);
  LONGS_EQUAL(0, rx.counters().counter);
  LONGS_EQUAL(kPeriods - 10, samples);
}

TEST(FaultInjector, DuplicateSendsEachFrameTwice) {
  const Run r = runPlan(plan(kWin + "fault.1.kind = duplicate\n"));
  checkUntouchedOutside(r);
  for (long k = 10; k < 20; ++k) {
    LONGS_EQUAL(8, r.got[k].size());
    for (std::size_t i = 0; i < 4; ++i) {
      CHECK_TRUE(same(r.sent[k][i], r.got[k][2 * i]));
      CHECK_TRUE(same(r.sent[k][i], r.got[k][2 * i + 1]));
    }
  }
}

TEST(FaultInjector, ReorderReversesTheFramesOfASample) {
  const Run r = runPlan(plan(kWin + "fault.1.kind = reorder\nfault.1.every = 2\n"));
  checkUntouchedOutside(r);
  for (long k = 10; k < 20; ++k) {
    const bool picked = (k - 10 + 1) % 2 == 0;  // every 2nd sample of the window
    for (std::size_t i = 0; i < 4; ++i) CHECK_TRUE(same(r.sent[k][picked ? 3 - i : i], r.got[k][i]));
  }
}

TEST(FaultInjector, BitFlipInvertsExactlyOneBit) {
  const Run r = runPlan(plan(kWin + "fault.1.kind = bitflip\n"));
  checkUntouchedOutside(r);
  for (long k = 10; k < 20; ++k) {
    for (std::size_t i = 0; i < 4; ++i) {
      int bits = 0;
      for (int b = 0; b < 8; ++b) bits += __builtin_popcount(r.sent[k][i].data[b] ^ r.got[k][i].data[b]);
      LONGS_EQUAL(1, bits);
    }
  }
}

TEST(FaultInjector, ReplayResendsTheOldSampleAsCaptured) {
  const Run r = runPlan(plan("fault.1.kind = replay\nfault.1.periods = 13\nfault.1.start_s = 1.0\nfault.1.end_s = 1.05\n"));
  checkUntouchedOutside(r, 20, 21);
  std::vector<CanFrame> want = r.sent[20];
  want.insert(want.end(), r.sent[7].begin(), r.sent[7].end());
  CHECK_TRUE(sameList(want, r.got[20]));
}

TEST(FaultInjector, OutageLetsNothingThroughNotEvenDelayedFrames) {
  const Run r = runPlan(plan("fault.1.kind = delay\nfault.1.periods = 2\nfault.1.start_s = 0.45\nfault.1.end_s = 0.5\n"
                         "fault.2.kind = outage\nfault.2.start_s = 0.5\nfault.2.end_s = 0.6\n"));
  checkUntouchedOutside(r, 9, 12);
  LONGS_EQUAL(0, r.got[9].size());   // delayed to period 11 ...
  LONGS_EQUAL(0, r.got[10].size());  // outage
  LONGS_EQUAL(0, r.got[11].size());  // ... which is in the outage
}

TEST(FaultInjector, GarbageAddsRandomFramesOnOurIds) {
  const Run r = runPlan(plan(kWin + "fault.1.kind = garbage\nfault.1.count = 3\n"));
  checkUntouchedOutside(r);
  for (long k = 10; k < 20; ++k) {
    LONGS_EQUAL(7, r.got[k].size());
    for (std::size_t i = 0; i < 4; ++i) CHECK_TRUE(same(r.sent[k][i], r.got[k][i]));
    for (std::size_t i = 4; i < 7; ++i) {
      const CanFrame& g = r.got[k][i];
      CHECK_TRUE(g.id >= 0x100U && g.id <= 0x103U);
      LONGS_EQUAL(8, g.len);
    }
  }
}

TEST(FaultInjector, CommandFaultsLeaveNavigationAloneAndViceVersa) {
  // Command stream: one ThrCmd01 frame per period from the controller's encoder.
  proto::ThrusterCommandEncoder enc;
  std::vector<std::vector<CanFrame>> cmd;
  for (long k = 0; k < kPeriods; ++k) {
    proto::ThrusterCommandRaw c;
    c.sample_index = static_cast<std::uint16_t>(k);
    c.count = 2;
    c.cmd[0] = static_cast<std::int16_t>(k);
    CanFrame f[proto::kThrusterFrameMax];
    const std::size_t n = enc.encode(c, f);
    cmd.emplace_back(f, f + n);
  }
  const Run r = runPlan(plan(kWin + "fault.1.kind = drop\nfault.1.direction = cmd\n"
                                "fault.2.kind = duplicate\nfault.2.start_s = 0.5\nfault.2.end_s = 1.0\n"),
                    &cmd);
  for (long k = 0; k < kPeriods; ++k) {
    const bool in = k >= 10 && k < 20;
    LONGS_EQUAL(in ? 0U : 1U, r.cmd_got[k].size());
    LONGS_EQUAL(in ? 8U : 4U, r.got[k].size());
  }
}

TEST(FaultInjector, StatsCountWhatHappened) {
  const FaultPlan p = plan(kWin + "fault.1.kind = drop\nfault.1.every = 4\n");
  FaultInjector inj(p, kPeriodUs);
  NavSource src;
  std::vector<CanFrame> out;
  for (long k = 0; k < kPeriods; ++k) {
    const std::vector<CanFrame> s = src.sample(k);
    inj.apply(FaultDirection::kNav, static_cast<std::uint64_t>(k) * kPeriodUs, s.data(), s.size(), out);
  }
  const FaultStats& st = inj.stats(FaultDirection::kNav);
  LONGS_EQUAL(160, st.frames_in);
  LONGS_EQUAL(10, st.dropped);
  LONGS_EQUAL(150, st.frames_out);
  LONGS_EQUAL(150, out.size());
  LONGS_EQUAL(500000, inj.firstStartUs());
  LONGS_EQUAL(1000000, inj.lastEndUs());
}

TEST_GROUP(FaultKeys){};

namespace {
std::string refused(const std::string& text) {
  Scenario s;
  std::string err;
  CHECK_FALSE(parseScenario(text, "f.scn", s, err));
  return err;
}
}  // namespace

TEST(FaultKeys, ParsesAFaultWithEveryParameter) {
  const FaultPlan p = plan("fault.seed = 42\nfault.2.kind = drop\nfault.2.direction = cmd\n"
                           "fault.2.message = ThrCmd23\nfault.2.start_s = 50\nfault.2.end_s = 51\n"
                           "fault.2.every = 3\nfault.2.probability = 0.25\nfault.2.unit = sample\n"
                           "fault.1.kind = delay\nfault.1.periods = 13\nexpect.max_e_after_fault_m = 0.005\n");
  LONGS_EQUAL(42, p.seed);
  LONGS_EQUAL(2, p.faults.size());
  LONGS_EQUAL(1, p.faults[0].number);  // sorted by number
  CHECK_TRUE(p.faults[0].kind == FaultKind::kDelay);
  LONGS_EQUAL(13, p.faults[0].periods);
  const FaultSpec& d = p.faults[1];
  CHECK_TRUE(d.kind == FaultKind::kDrop);
  CHECK_TRUE(d.direction == FaultDirection::kCmd);
  LONGS_EQUAL(0x121, d.can_id);
  DOUBLES_EQUAL(50, d.start_s, 0);
  DOUBLES_EQUAL(51, d.end_s, 0);
  LONGS_EQUAL(3, d.every);
  DOUBLES_EQUAL(0.25, d.probability, 0);
  CHECK_TRUE(d.unit == FaultUnit::kSample);
  DOUBLES_EQUAL(0.005, p.expectations.at("max_e_after_fault_m"), 0);
}

TEST(FaultKeys, BadKeysNameTheKeyAndTheLine) {
  STRCMP_CONTAINS("f.scn:1: 'fault.1.kind' = wobble", refused("fault.1.kind = wobble\n").c_str());
  STRCMP_CONTAINS("f.scn:2: fault.1.periods is not a parameter of kind drop",
                  refused("\nfault.1.kind = drop\nfault.1.periods = 3\n").c_str());
  STRCMP_CONTAINS("f.scn:1: fault.1.kind is missing", refused("fault.1.every = 3\n").c_str());
  STRCMP_CONTAINS("f.scn:1: fault.1.end_s must be after start_s",
                  refused("fault.1.kind = outage\nfault.1.start_s = 5\nfault.1.end_s = 5\n").c_str());
  STRCMP_CONTAINS("message is not of direction nav",
                  refused("fault.1.kind = drop\nfault.1.direction = nav\nfault.1.message = ThrCmd01\n").c_str());
  STRCMP_CONTAINS("f.scn:2: unknown key 'fault.01.kind'", refused("\nfault.01.kind = drop\n").c_str());
  STRCMP_CONTAINS("unknown key 'fault.65.kind'", refused("fault.65.kind = drop\n").c_str());
  STRCMP_CONTAINS("unknown key 'fault.1.wobble'", refused("fault.1.wobble = 1\n").c_str());
  STRCMP_CONTAINS("'fault.1.probability' = 2: must be in [0, 1]",
                  refused("fault.1.kind = drop\nfault.1.probability = 2\n").c_str());
  STRCMP_CONTAINS("'fault.1.periods' = 1.5", refused("fault.1.kind = delay\nfault.1.periods = 1.5\n").c_str());
  STRCMP_CONTAINS("'expect.max_e' = 1: unknown expectation", refused("expect.max_e = 1\n").c_str());
  STRCMP_CONTAINS("duplicate key 'fault.1.kind'", refused("fault.1.kind = drop\nfault.1.kind = drop\n").c_str());
  STRCMP_CONTAINS("'fault.seed' = -1", refused("fault.seed = -1\n").c_str());
  STRCMP_CONTAINS("message must be all for kind reorder",
                  refused("fault.1.kind = reorder\nfault.1.message = NavAtt\n").c_str());
}

// FaultMonitor (sim_host/src/fault_metrics.cpp) on a synthetic controller: commands of peak 10
// before the fault, Failsafe reported in periods 22..29, Running again from 30 with a peak of 40
// in period 31, E = 1 mm before and k mm in period k from the fault on.

namespace {

CanFrame statusFrame(proto::StatusEncoder& enc, proto::Mode mode, std::uint16_t faults) {
  proto::ControllerStatus st;
  st.mode = mode;
  st.faults = faults;
  CanFrame f;
  enc.encodeStatus(st, f);
  return f;
}

std::string fieldOf(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return "(missing)";
  const std::size_t from = at + key.size() + 4;
  return json.substr(from, json.find_first_of(",}", from) - from);
}

}  // namespace

TEST_GROUP(FaultMonitor){};

TEST(FaultMonitor, CountsFailsafeAndComparesTheRecoveryPeakWithTheSteadyPeak) {
  const FaultPlan p = plan("fault.1.kind = outage\nfault.1.start_s = 1.0\nfault.1.end_s = 1.2\n");
  FaultInjector inj(p, kPeriodUs);
  FaultMonitor mon(inj, kPeriodUs);
  proto::ThrusterCommandEncoder cmd_enc;
  proto::StatusEncoder st_enc;
  std::vector<SampleRow> rows;
  for (long k = 0; k < kPeriods; ++k) {
    proto::ThrusterCommandRaw c;
    c.sample_index = static_cast<std::uint16_t>(k);
    c.count = 6;
    c.cmd[3] = static_cast<std::int16_t>(k == 31 ? -40 : (k < 20 ? 10 : 5));
    CanFrame f[proto::kThrusterFrameMax];
    const std::size_t n = cmd_enc.encode(c, f);
    for (std::size_t i = 0; i < n; ++i) mon.onControllerFrame(k, f[i]);
    const proto::Mode m = (k >= 22 && k < 30) ? proto::Mode::Failsafe : proto::Mode::Running;
    mon.onControllerFrame(k, statusFrame(st_enc, m, k == 25 ? proto::fault::kSensorTimeout : 0));
    mon.endPeriod(k, k < 20 || k >= 30);
    SampleRow r{};
    r.t_s = static_cast<double>(k) * 0.05;
    r.e_m = k < 20 ? 0.001 : static_cast<double>(k) * 1e-3;
    rows.push_back(r);
  }
  const std::string j = mon.jsonFields(rows);
  STRCMP_EQUAL("1", fieldOf(j, "fault_start_s").c_str());
  STRCMP_EQUAL("0.039", fieldOf(j, "max_e_after_fault_m").c_str());
  STRCMP_EQUAL("10", fieldOf(j, "steady_peak_cmd_raw").c_str());
  STRCMP_EQUAL("40", fieldOf(j, "recovery_peak_cmd_raw").c_str());
  STRCMP_EQUAL("4", fieldOf(j, "recovery_peak_ratio").c_str());
  STRCMP_EQUAL("1", fieldOf(j, "failsafe_entries").c_str());
  STRCMP_EQUAL("8", fieldOf(j, "failsafe_periods").c_str());
  STRCMP_EQUAL("10", fieldOf(j, "stale_command_periods").c_str());
  STRCMP_EQUAL("1", fieldOf(j, "status_fault_bits").c_str());
  STRCMP_EQUAL("null", fieldOf(j, "running_during_freeze").c_str());
  STRCMP_EQUAL("null", fieldOf(j, "max_ref_shift_periods").c_str());
  STRCMP_EQUAL("null", fieldOf(j, "ctrl_errors").c_str());
}

TEST(FaultMonitor, FiguresThatDoNotExistAreNullNeverNan) {
  // A window to the end of the run, no command ever: no steady peak, no recovery, no E.
  const FaultPlan p = plan("fault.1.kind = freeze\nfault.1.start_s = 0\n");
  FaultInjector inj(p, kPeriodUs);
  FaultMonitor mon(inj, kPeriodUs);
  for (long k = 0; k < kPeriods; ++k) mon.endPeriod(k, false);
  const std::string j = mon.jsonFields({});
  CHECK_TRUE(j.find("nan") == std::string::npos && j.find("inf") == std::string::npos);
  STRCMP_EQUAL("null", fieldOf(j, "max_e_after_fault_m").c_str());
  STRCMP_EQUAL("null", fieldOf(j, "steady_peak_cmd_raw").c_str());
  STRCMP_EQUAL("null", fieldOf(j, "recovery_peak_cmd_raw").c_str());
  STRCMP_EQUAL("null", fieldOf(j, "recovery_peak_ratio").c_str());
  STRCMP_EQUAL("0", fieldOf(j, "running_during_freeze").c_str());
  STRCMP_EQUAL("0", fieldOf(j, "frozen_acted_on").c_str());
}
