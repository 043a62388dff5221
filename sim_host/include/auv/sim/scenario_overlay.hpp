// SPDX-License-Identifier: Apache-2.0
// A scenario with fragments laid over it: a vehicle file (sim_host/vehicles/), a sensor suite
// (sim_host/sensors/) or any other scenario text. A key a fragment sets replaces the same key
// of the base and of earlier fragments (the last one wins); everything else adds up. The
// result is parsed and checked as one scenario, and an error names the file and line where the
// offending key was written.
#pragma once

#include <string>
#include <vector>

#include "auv/sim/scenario.hpp"

namespace auv::sim {

struct ScenarioText {
  std::string source;  ///< the name errors give (a path)
  std::string text;
};

/// Lays the fragments over base in order, then parseScenario(). The scenario's source is the
/// base's. False with `error` ("file:line: what") on any problem of any part.
bool parseScenarioWith(const ScenarioText& base, const std::vector<ScenarioText>& fragments, Scenario& out,
                       std::string& error);

/// The same from files (read as loadScenario reads one: same size limit, same refusals).
bool loadScenarioWith(const std::string& path, const std::vector<std::string>& fragment_paths, Scenario& out,
                      std::string& error);

}  // namespace auv::sim
