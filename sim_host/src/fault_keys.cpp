// SPDX-License-Identifier: Apache-2.0
// The fault.* and expect.* scenario keys (docs/faults.md "Keys"). parseScenario() hands every
// such key here; errors come back as one line naming the key, to which it adds file and line.
#include <algorithm>
#include <cmath>

#include "auv/core/protocol.hpp"
#include "auv/sim/fault.hpp"
#include "auv/sim/scenario.hpp"

namespace auv::sim {
namespace {

// Parameter keys of a fault, one bit each, and which kinds use them.
enum Param : unsigned {
  kPKind = 1U << 0U,
  kPDirection = 1U << 1U,
  kPMessage = 1U << 2U,
  kPStart = 1U << 3U,
  kPEnd = 1U << 4U,
  kPPeriods = 1U << 5U,
  kPEvery = 1U << 6U,
  kPProbability = 1U << 7U,
  kPUnit = 1U << 8U,
  kPFreeze = 1U << 9U,
  kPCount = 1U << 10U,
};
constexpr unsigned kPCommon = kPKind | kPDirection | kPMessage | kPStart | kPEnd;
constexpr unsigned kPSelect = kPEvery | kPProbability;

struct KindInfo {
  FaultKind kind;
  const char* name;
  unsigned params;  ///< keys this kind reads besides the common ones
};

constexpr KindInfo kKinds[] = {
    {FaultKind::kDrop, "drop", kPSelect | kPUnit},
    {FaultKind::kDelay, "delay", kPPeriods},
    {FaultKind::kFreeze, "freeze", kPFreeze},
    {FaultKind::kDuplicate, "duplicate", kPSelect},
    {FaultKind::kReorder, "reorder", kPSelect},
    {FaultKind::kBitFlip, "bitflip", kPSelect},
    {FaultKind::kReplay, "replay", kPPeriods},
    {FaultKind::kOutage, "outage", 0},
    {FaultKind::kGarbage, "garbage", kPSelect | kPCount},
};

// The assertions the catalogue checker knows (tests/faults/check_faults.py); a typo is an error.
constexpr const char* kExpectations[] = {
    "max_e_after_fault_m",     "recovery_peak_ratio_max", "never_running_during_freeze",
    "late_flagged",            "stale_flagged",           "max_ref_shift_periods",
    "frozen_acted_on_max",
};

bool number(const std::string& v, double& out) { return parseScenarioNumber(v, out); }

bool wholeIn(const std::string& v, double lo, double hi, double& out) {
  return number(v, out) && out == std::floor(out) && out >= lo && out <= hi;
}

FaultSpec& specFor(FaultPlan& plan, int n) {
  for (FaultSpec& f : plan.faults)
    if (f.number == n) return f;
  plan.faults.emplace_back();
  plan.faults.back().number = n;
  return plan.faults.back();
}

}  // namespace

const char* faultKindName(FaultKind k) {
  for (const KindInfo& i : kKinds)
    if (i.kind == k) return i.name;
  return "?";
}

bool isFaultKey(const std::string& key) { return key.rfind("fault.", 0) == 0 || key.rfind("expect.", 0) == 0; }

bool parseFaultKey(const std::string& key, const std::string& value, int line, FaultPlan& plan,
                   std::string& error) {
  auto bad = [&](const std::string& what) {
    error = "'" + key + "' = " + value + ": " + what;
    return false;
  };
  double d = 0;
  if (key.rfind("expect.", 0) == 0) {
    const std::string name = key.substr(7);
    if (std::find_if(std::begin(kExpectations), std::end(kExpectations),
                     [&](const char* e) { return name == e; }) == std::end(kExpectations))
      return bad("unknown expectation (see docs/faults.md)");
    if (!number(value, d)) return bad("must be a finite number");
    plan.expectations[name] = d;
    return true;
  }
  if (key == "fault.seed") {
    if (!wholeIn(value, 0, 9007199254740992.0, d)) return bad("must be a whole number in [0, 2^53]");
    plan.seed = static_cast<std::uint64_t>(d);
    plan.seed_line = line;
    return true;
  }
  // fault.<n>.<param>, n = 1..kMaxFaults without leading zeros
  const std::size_t dot = key.find('.', 6);
  const std::string num = key.substr(6, dot == std::string::npos ? std::string::npos : dot - 6);
  if (dot == std::string::npos || num.empty() || num.size() > 2 || num[0] == '0' ||
      num.find_first_not_of("0123456789") != std::string::npos || std::stoi(num) > kMaxFaults) {
    error = "unknown key '" + key + "' (fault keys are fault.seed and fault.<1.." +
            std::to_string(kMaxFaults) + ">.<parameter>)";
    return false;
  }
  const int n = std::stoi(num);
  const std::string p = key.substr(dot + 1);
  FaultSpec& f = specFor(plan, n);
  unsigned bit = 0;
  if (p == "kind") {
    bit = kPKind;
    const KindInfo* k = nullptr;
    for (const KindInfo& i : kKinds)
      if (value == i.name) k = &i;
    if (k == nullptr)
      return bad("must be drop, delay, freeze, duplicate, reorder, bitflip, replay, outage or garbage");
    f.kind = k->kind;
    f.has_kind = true;
    f.line = line;
  } else if (p == "direction") {
    bit = kPDirection;
    if (value == "nav") f.direction = FaultDirection::kNav;
    else if (value == "cmd") f.direction = FaultDirection::kCmd;
    else return bad("must be nav or cmd");
    f.has_direction = true;
  } else if (p == "message") {
    bit = kPMessage;
    proto::Message m{};
    bool found = value == "all";
    for (const proto::MessageInfo& i : proto::kMessages)
      if (value == i.name) {
        m = i.message;
        found = true;
      }
    // Only the navigation and thruster messages cross a fault direction (the catalogue also
    // holds the status, supervisor, mission, parameter and telemetry messages).
    if (!found || (value != "all" && static_cast<std::size_t>(m) > static_cast<std::size_t>(proto::Message::ThrCmd67)))
      return bad("must be all, NavPosX, NavPosY, NavDepth, NavAtt, ThrCmd01, ThrCmd23, ThrCmd45 or ThrCmd67");
    f.can_id = value == "all" ? 0U : proto::info(m).can_id;
  } else if (p == "start_s" || p == "end_s") {
    bit = p == "start_s" ? kPStart : kPEnd;
    if (!number(value, d) || d < 0 || d > kMaxFaultTimeS) return bad("must be a time in [0, 1e9] s");
    (p == "start_s" ? f.start_s : f.end_s) = d;
  } else if (p == "periods") {
    bit = kPPeriods;
    if (!wholeIn(value, 1, kMaxFaultPeriods, d))
      return bad("must be a whole number in [1, " + std::to_string(kMaxFaultPeriods) + "]");
    f.periods = static_cast<int>(d);
  } else if (p == "every") {
    bit = kPEvery;
    if (!wholeIn(value, 1, kMaxFaultEvery, d))
      return bad("must be a whole number in [1, " + std::to_string(kMaxFaultEvery) + "]");
    f.every = static_cast<int>(d);
  } else if (p == "probability") {
    bit = kPProbability;
    if (!number(value, d) || d < 0 || d > 1) return bad("must be in [0, 1]");
    f.probability = d;
  } else if (p == "unit") {
    bit = kPUnit;
    if (value == "frame") f.unit = FaultUnit::kFrame;
    else if (value == "sample") f.unit = FaultUnit::kSample;
    else return bad("must be frame or sample");
  } else if (p == "freeze") {
    bit = kPFreeze;
    if (value == "index") f.freeze = FreezePart::kIndex;
    else if (value == "data") f.freeze = FreezePart::kData;
    else if (value == "both") f.freeze = FreezePart::kBoth;
    else return bad("must be index, data or both");
  } else if (p == "count") {
    bit = kPCount;
    if (!wholeIn(value, 1, kMaxGarbageFrames, d))
      return bad("must be a whole number in [1, " + std::to_string(kMaxGarbageFrames) + "]");
    f.count = static_cast<int>(d);
  } else {
    error = "unknown key '" + key + "' (parameters: kind, direction, message, start_s, end_s, periods, "
            "every, probability, unit, freeze, count)";
    return false;
  }
  if (f.line == 0) f.line = line;
  f.keys_set |= bit;
  return true;
}

bool finishFaultPlan(FaultPlan& plan, std::string& error, int& line) {
  std::sort(plan.faults.begin(), plan.faults.end(),
            [](const FaultSpec& a, const FaultSpec& b) { return a.number < b.number; });
  for (FaultSpec& f : plan.faults) {
    const std::string pre = "fault." + std::to_string(f.number) + ".";
    line = f.line;
    if (!f.has_kind) {
      error = pre + "kind is missing (every fault needs one)";
      return false;
    }
    const KindInfo* k = nullptr;
    for (const KindInfo& i : kKinds)
      if (i.kind == f.kind) k = &i;
    const unsigned extra = f.keys_set & ~(kPCommon | k->params);
    if (extra != 0) {
      static const char* const kNames[] = {"kind", "direction", "message", "start_s", "end_s", "periods",
                                           "every", "probability", "unit", "freeze", "count"};
      unsigned b = 0;
      while ((extra & (1U << b)) == 0) ++b;
      error = pre + kNames[b] + " is not a parameter of kind " + k->name;
      return false;
    }
    if (!(f.end_s > f.start_s)) {
      error = pre + "end_s must be after start_s";
      return false;
    }
    if (f.can_id != 0) {
      const bool nav = f.can_id <= proto::info(proto::Message::NavAtt).can_id;
      const FaultDirection d = nav ? FaultDirection::kNav : FaultDirection::kCmd;
      if (f.has_direction && d != f.direction) {
        error = pre + "message is not of direction " + (f.direction == FaultDirection::kNav ? "nav" : "cmd");
        return false;
      }
      f.direction = d;
    }
    if (f.kind == FaultKind::kReorder && f.can_id != 0) {
      error = pre + "message must be all for kind reorder (it reorders the frames of a sample)";
      return false;
    }
  }
  return true;
}

}  // namespace auv::sim
