// SPDX-License-Identifier: Apache-2.0
#include "auv/sim/mission_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "auv/core/mission_transfer.hpp"
#include "auv/sim/scenario.hpp"

namespace auv::sim {

namespace {

constexpr const char* kPrefix = "mission.";

/// Duration of the one helix segment of a scenario without mission.* keys, s: the paper's
/// runs (100 s) and shorter ones fly it whole; a longer run flies on past its end.
constexpr double kImplicitHelixSegmentS = 100.0;

const char* const kPointFields[] = {"x_m", "y_m", "z_m", "theta_rad", "psi_rad"};
const char* const kLineFields[] = {"max_speed_m_s", "max_accel_m_s2", "start_speed_m_s", "end_speed_m_s"};
const char* const kHelixFields[] = {"center_x_m", "center_y_m", "radius_m",  "rate_rad_s",    "z0_m",
                                    "descent_m_s", "pitch_rad",  "yaw0_rad", "yaw_rate_rad_s"};

template <std::size_t N>
bool among(const std::string& f, const char* const (&names)[N]) {
  return std::any_of(std::begin(names), std::end(names), [&](const char* n) { return f == n; });
}

bool fieldOf(const std::string& kind, const std::string& f) {
  if (kind == "hold") return among(f, kPointFields) || f == "duration_s";
  if (kind == "line") return among(f, kPointFields) || among(f, kLineFields);
  return among(f, kHelixFields) || f == "duration_s";  // helix
}

bool knownField(const std::string& f) {
  return among(f, kPointFields) || among(f, kLineFields) || among(f, kHelixFields) || f == "duration_s";
}

}  // namespace

bool isMissionKey(const std::string& key) { return key.rfind(kPrefix, 0) == 0; }

bool parseMissionKey(const std::string& key, const std::string& value, int lineno, MissionKeys& keys,
                     std::string& why) {
  const std::string rest = key.substr(std::string(kPrefix).size());
  const auto dot = rest.find('.');
  const std::string num = rest.substr(0, dot);
  if (dot == std::string::npos || num.empty() || num.size() > 2 ||
      num.find_first_not_of("0123456789") != std::string::npos || num[0] == '0') {
    why = "'" + key + "': expected mission.<n>.<field> with n = 1.." + std::to_string(mission::kMaxSegments);
    return false;
  }
  const int n = std::atoi(num.c_str());
  if (n < 1 || n > static_cast<int>(mission::kMaxSegments)) {
    why = "'" + key + "': segment number " + num + " outside 1.." + std::to_string(mission::kMaxSegments);
    return false;
  }
  const std::string field = rest.substr(dot + 1);
  MissionKeys::Segment& seg = keys.segments[n];
  if (field == "kind") {
    if (value != "hold" && value != "line" && value != "helix") {
      why = "'" + key + "' = " + value + ": expected hold, line or helix";
      return false;
    }
    seg.kind = value;
    seg.kind_line = lineno;
    return true;
  }
  if (!knownField(field)) {
    why = "unknown key '" + key + "'";
    return false;
  }
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !std::isfinite(v)) {
    why = "value of '" + key + "' is not a finite number: '" + value + "'";
    return false;
  }
  seg.values[field] = v;
  seg.lines[field] = lineno;
  return true;
}

bool finishMission(const MissionKeys& keys, std::vector<mission::Segment<double>>& out, std::string& why,
                   int& lineno) {
  out.clear();
  lineno = 0;
  if (keys.segments.empty()) return true;
  int expect = 1;
  mission::Mission<double> m;
  for (const auto& [n, seg] : keys.segments) {
    const std::string p = std::string(kPrefix) + std::to_string(n) + ".";
    if (n != expect) {
      why = "mission segment " + std::to_string(expect) + " is missing (segments are numbered from 1 without gaps)";
      lineno = seg.lines.empty() ? seg.kind_line : seg.lines.begin()->second;
      return false;
    }
    ++expect;
    if (seg.kind.empty()) {
      why = "'" + p + "kind' is missing";
      lineno = seg.lines.begin()->second;
      return false;
    }
    for (const auto& [field, v] : seg.values) {
      (void)v;
      if (!fieldOf(seg.kind, field)) {
        why = "'" + p + field + "' does not apply to a " + seg.kind;
        lineno = seg.lines.at(field);
        return false;
      }
    }
    const auto& values = seg.values;  // a lambda may not capture a structured binding in C++17
    const auto get = [&values](const char* f) {
      const auto it = values.find(f);
      return it == values.end() ? 0.0 : it->second;
    };
    mission::Segment<double> s;
    s.kind = seg.kind == "hold" ? mission::SegmentKind::Hold
                                : (seg.kind == "line" ? mission::SegmentKind::Line : mission::SegmentKind::Helix);
    s.point = {get("x_m"), get("y_m"), get("z_m"), get("theta_rad"), get("psi_rad")};
    s.duration_s = get("duration_s");
    s.max_speed_m_s = get("max_speed_m_s");
    s.max_accel_m_s2 = get("max_accel_m_s2");
    s.start_speed_m_s = get("start_speed_m_s");
    s.end_speed_m_s = get("end_speed_m_s");
    s.helix = HelixParams<double>{get("center_x_m"), get("center_y_m"), get("radius_m"),
                                  get("rate_rad_s"), get("z0_m"),       get("descent_m_s"),
                                  get("pitch_rad"),  get("yaw0_rad"),   get("yaw_rate_rad_s")};
    (void)m.push(s);
    out.push_back(s);
  }
  mission::Verdict v;
  if (!verdictOnTheWire(m, v)) {
    why = "a mission value does not fit its field on the bus (docs/missions.md, Transfer protocol)";
    lineno = keys.segments.begin()->second.kind_line;
    return false;
  }
  if (!v.ok()) {
    const auto& seg = std::next(keys.segments.begin(), v.segment)->second;
    why = "mission segment " + std::to_string(v.segment + 1) + " (" + seg.kind + ") breaks the rule " +
          missionCodeName(static_cast<std::uint8_t>(v.error)) + " (docs/missions.md)";
    lineno = seg.kind_line;
    return false;
  }
  return true;
}

bool verdictOnTheWire(const mission::Mission<double>& m, mission::Verdict& v) {
  mission::MissionRaw raw;
  mission::Mission<double> wire;
  if (!mission::toRaw(m, raw)) return false;
  v = mission::fromRaw(raw, wire);
  if (v.ok()) v = mission::validate(wire);
  return true;
}

mission::Mission<double> missionOf(const Scenario& sc) {
  mission::Mission<double> m;
  if (!sc.mission.empty()) {
    for (const auto& s : sc.mission) (void)m.push(s);
    return m;
  }
  mission::Segment<double> s;
  s.kind = mission::SegmentKind::Helix;
  s.helix = HelixParams<double>{sc.ref_center_x_m, sc.ref_center_y_m, sc.ref_radius_m,
                                sc.ref_rate_rad_s, sc.ref_z0_m,       sc.ref_descent_m_s,
                                sc.ref_pitch_rad,  sc.ref_yaw0_rad,   sc.ref_yaw_rate_rad_s};
  // The helix flies on after its segment's end, so the duration changes nothing flown; it only
  // bounds the end pose the rules check. The run's own poses are the scenario limits' to check.
  s.duration_s = std::min(sc.duration_s, kImplicitHelixSegmentS);
  (void)m.push(s);
  return m;
}

const char* missionCodeName(std::uint8_t code) {
  static const char* const kRules[] = {"None",           "NoSegments",        "TooManySegments",
                                       "BadKind",        "FirstSegmentIsLine", "PositionOutOfRange",
                                       "PitchOutOfGuard", "HeadingOutOfRange", "SpeedOutOfRange",
                                       "AccelOutOfRange", "AngularRateOutOfRange", "DurationOutOfRange",
                                       "MissionTooLong", "LineLength",        "LineInfeasible",
                                       "PositionJump",   "RateJump"};
  static const char* const kTransfer[] = {"PayloadCrc", "Timeout", "Format", "UnknownMission", "WhileFlying"};
  if (code < sizeof(kRules) / sizeof(kRules[0])) return kRules[code];
  if (code >= 64 && code - 64U < sizeof(kTransfer) / sizeof(kTransfer[0])) return kTransfer[code - 64U];
  return "unknown code";
}

}  // namespace auv::sim
