// SPDX-License-Identifier: Apache-2.0
#include "auv/sim/scenario_overlay.hpp"

#include <cstdlib>
#include <sstream>

#include "auv/sim/input_file.hpp"
#include "auv/sim/scenario_limits.hpp"

namespace auv::sim {

namespace {

struct Line {
  std::string text;
  std::size_t part;  ///< 0 = base, i = fragment i
  int line;          ///< in its own file
};

// The key of a scenario line, "" for a blank or comment line (parseScenario's own rules).
std::string keyOf(const std::string& raw) {
  std::string line = raw.substr(0, raw.find('#'));
  const auto eq = line.find('=');
  if (eq == std::string::npos) return "";
  return trimBlanks(line.substr(0, eq));
}

}  // namespace

bool parseScenarioWith(const ScenarioText& base, const std::vector<ScenarioText>& fragments, Scenario& out,
                       std::string& error) {
  std::vector<Line> lines;
  auto add = [&](const ScenarioText& t, std::size_t part) {
    std::istringstream in(t.text);
    std::string l;
    int n = 0;
    while (std::getline(in, l)) {
      ++n;
      const std::string key = keyOf(l);
      // A key set again by a later part replaces the earlier line (kept blank, so that the
      // merged text's line numbers still map back).
      if (part > 0 && !key.empty())
        for (Line& old : lines)
          if (old.part < part && keyOf(old.text) == key) old.text.clear();
      lines.push_back({l, part, n});
    }
  };
  add(base, 0);
  for (std::size_t i = 0; i < fragments.size(); ++i) add(fragments[i], i + 1);
  std::string merged;
  for (const Line& l : lines) merged += l.text + "\n";
  const std::string tag = "\x01merged";
  if (parseScenario(merged, tag, out, error)) {
    out.source = base.source;
    return true;
  }
  // "tag:N: what" back to "file:line: what"; "tag: what" (no line) to the base's name.
  if (error.rfind(tag + ":", 0) == 0) {
    const std::string rest = error.substr(tag.size() + 1);
    char* end = nullptr;
    const long n = std::strtol(rest.c_str(), &end, 10);
    if (end != rest.c_str() && *end == ':' && n >= 1 && std::size_t(n) <= lines.size()) {
      const Line& l = lines[std::size_t(n) - 1];
      const std::string& src = l.part == 0 ? base.source : fragments[l.part - 1].source;
      error = src + ":" + std::to_string(l.line) + std::string(end);
    } else {
      error = base.source + rest;
    }
  }
  return false;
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
