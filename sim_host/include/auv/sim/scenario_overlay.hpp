// SPDX-License-Identifier: Apache-2.0
// Scenario text laid in layers: a base scenario, then fragments over it (a vehicle file of
// sim_host/vehicles/, a sensor suite of sim_host/sensors/, a campaign's overrides). A key a
// later layer sets replaces the same key of every earlier layer (the last one wins); everything
// else adds up; a key twice inside one layer stays the parser's duplicate-key error. The result
// is parsed and checked as one scenario, and an error names the origin of the offending line
// (its file and line). Used by auv-sim --with and by auv-sweep.
#pragma once

#include <string>
#include <vector>

#include "auv/sim/scenario.hpp"

namespace auv::sim {

struct ScenarioText {
  std::string source;  ///< the name errors give (a path)
  std::string text;
};

/// One line of scenario text and where it came from ("file:line", or any label errors give).
struct ScenarioLine {
  std::string text;
  std::string origin;
};

/// The lines of t, labelled "source:1", "source:2", ...
std::vector<ScenarioLine> scenarioLines(const ScenarioText& t);

/// The key a scenario line sets, by the parser's own split ('#' starts a comment, the key ends
/// at the first '='); "" for a blank line, a comment or a line without '='.
std::string scenarioLineKey(const std::string& line);

/// Appends the layer `later` to `lines`, first blanking every line already in `lines` whose key
/// `later` sets (kept as an empty line with its origin, so that positions hold).
void layOver(std::vector<ScenarioLine>& lines, const std::vector<ScenarioLine>& later);

/// Parses the lines as one scenario whose source is `source`. False with `error`: "origin: what"
/// for an error on a line, "source: what" for one across keys without a line.
bool parseScenarioLines(const std::vector<ScenarioLine>& lines, const std::string& source, Scenario& out,
                        std::string& error);

/// Lays the fragments over base in order, then parses: the scenario's source is the base's.
bool parseScenarioWith(const ScenarioText& base, const std::vector<ScenarioText>& fragments, Scenario& out,
                       std::string& error);

/// The same from files (read as loadScenario reads one: same size limit, same refusals).
bool loadScenarioWith(const std::string& path, const std::vector<std::string>& fragment_paths, Scenario& out,
                      std::string& error);

}  // namespace auv::sim
