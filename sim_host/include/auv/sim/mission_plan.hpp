// SPDX-License-Identifier: Apache-2.0
// The mission a scenario flies, and its mission.* keys (docs/configuration.md, Missions).
//
//   mission.<n>.kind = hold | line | helix      n = 1 .. 16, consecutive from 1
//   hold:  mission.<n>.x_m, y_m, z_m, theta_rad, psi_rad (the point), duration_s
//   line:  mission.<n>.x_m, y_m, z_m, theta_rad, psi_rad (the end point), max_speed_m_s,
//          max_accel_m_s2, start_speed_m_s, end_speed_m_s
//   helix: mission.<n>.center_x_m, center_y_m, radius_m, rate_rad_s, z0_m, descent_m_s,
//          pitch_rad, yaw0_rad, yaw_rate_rad_s, duration_s
// A field a segment's kind does not use is an error; one it uses and leaves out is 0. The
// mission is validated by the controller's own rules (auv/core/mission.hpp) when the scenario is
// read, so a scenario that parses is a mission the controller accepts. Without any mission.*
// key the mission is the helix of the reference.* keys, one segment lasting duration_s.
// Host code.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "auv/core/mission.hpp"

namespace auv::sim {

struct Scenario;

/// The mission.* keys of a scenario as read (before validation).
struct MissionKeys {
  struct Segment {
    std::string kind;
    std::map<std::string, double> values;
    std::map<std::string, int> lines;  ///< line number of every key, for errors
    int kind_line = 0;
  };
  std::map<int, Segment> segments;  ///< by n
};

bool isMissionKey(const std::string& key);
/// One mission.* key = value; false with why (no line number) on a malformed key or value.
bool parseMissionKey(const std::string& key, const std::string& value, int lineno, MissionKeys& keys,
                     std::string& why);
/// Builds and validates the mission from the keys (none: nothing to do). False with why and the
/// line of the key at fault (0: none) on a gap in the numbering, a missing kind, a field of
/// another kind, or a rule of mission validation.
bool finishMission(const MissionKeys& keys, std::vector<mission::Segment<double>>& out, std::string& why,
                   int& lineno);

/// The verdict of the controller's rules (auv/core/mission.hpp) on m as the bus carries it
/// (converted to wire units and back) in v; false (v untouched) when a value does not fit its
/// wire field, so that the controller would never see the mission at all.
bool verdictOnTheWire(const mission::Mission<double>& m, mission::Verdict& v);

/// The mission the scenario's supervisor uploads (see the file comment).
mission::Mission<double> missionOf(const Scenario& sc);

/// "PositionJump", "Timeout", ... for a MisAck code (a MissionError or a TransferError).
const char* missionCodeName(std::uint8_t code);

}  // namespace auv::sim
