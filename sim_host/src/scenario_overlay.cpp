// SPDX-License-Identifier: Apache-2.0
#include "auv/sim/scenario_overlay.hpp"

#include <cstdlib>
#include <set>
#include <sstream>

#include "auv/sim/input_file.hpp"
#include "auv/sim/scenario_limits.hpp"

namespace auv::sim {

std::vector<ScenarioLine> scenarioLines(const ScenarioText& t) {
  std::vector<ScenarioLine> out;
  std::istringstream in(t.text);
  int n = 0;
  for (std::string l; std::getline(in, l);) out.push_back({l, t.source + ":" + std::to_string(++n)});
  return out;
}

std::string scenarioLineKey(const std::string& line) {
  const std::string l = line.substr(0, line.find('#'));
  const auto eq = l.find('=');
  return eq == std::string::npos ? std::string() : trimBlanks(l.substr(0, eq));
}

void layOver(std::vector<ScenarioLine>& lines, const std::vector<ScenarioLine>& later) {
  std::set<std::string> keys;
  for (const ScenarioLine& l : later) {
    const std::string k = scenarioLineKey(l.text);
    if (!k.empty()) keys.insert(k);
  }
  for (ScenarioLine& old : lines)
    if (keys.count(scenarioLineKey(old.text)) != 0) old.text.clear();
  lines.insert(lines.end(), later.begin(), later.end());
}

bool parseScenarioLines(const std::vector<ScenarioLine>& lines, const std::string& source, Scenario& out,
                        std::string& error) {
  std::string merged;
  for (const ScenarioLine& l : lines) merged += l.text + "\n";
  // Parsed under a tag no file is named, so that "tag:N: what" maps back to line N's origin.
  const std::string tag = "\x01layers";
  if (parseScenario(merged, tag, out, error)) {
    out.source = source;
    return true;
  }
  if (error.rfind(tag + ":", 0) == 0) {
    const std::string rest = error.substr(tag.size() + 1);
    char* end = nullptr;
    const long n = std::strtol(rest.c_str(), &end, 10);
    if (end != rest.c_str() && *end == ':' && n >= 1 && std::size_t(n) <= lines.size())
      error = lines[std::size_t(n) - 1].origin + std::string(end);
    else
      error = source + ":" + rest;
  }
  return false;
}

bool parseScenarioWith(const ScenarioText& base, const std::vector<ScenarioText>& fragments, Scenario& out,
                       std::string& error) {
  std::vector<ScenarioLine> lines = scenarioLines(base);
  for (const ScenarioText& f : fragments) layOver(lines, scenarioLines(f));
  return parseScenarioLines(lines, base.source, out, error);
}

bool loadScenarioWith(const std::string& path, const std::vector<std::string>& fragment_paths, Scenario& out,
                      std::string& error) {
  ScenarioText base{path, ""};
  if (!readInputFile(path, limits::kMaxScenarioBytes, "scenario file", base.text, error)) return false;
  std::vector<ScenarioText> fragments;
  for (const std::string& p : fragment_paths) {
    ScenarioText f{p, ""};
    if (!readInputFile(p, limits::kMaxScenarioBytes, "scenario fragment", f.text, error)) return false;
    fragments.push_back(f);
  }
  return parseScenarioWith(base, fragments, out, error);
}

}  // namespace auv::sim
