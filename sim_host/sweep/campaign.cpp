// SPDX-License-Identifier: Apache-2.0
#include "campaign.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "auv/sim/input_file.hpp"
#include "auv/sim/scenario_limits.hpp"
#include "draw.hpp"

namespace auv::sweep {

namespace {

// The scenario parser's rule: '#' starts a comment anywhere on a line.
std::string stripComment(const std::string& line) {
  const auto hash = line.find('#');
  return sim::trimBlanks(hash == std::string::npos ? line : line.substr(0, hash));
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

bool validName(const std::string& n) {
  if (n.empty() || n.size() > kMaxConditionName) return false;
  for (char ch : n) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                    ch == '_' || ch == '-' || ch == '.';
    if (!ok) return false;
  }
  return true;
}

// A scenario key as the parser splits it: no blanks, no '=' (the parser would split there).
bool validKey(const std::string& k) {
  return !k.empty() && k.find_first_of(" \t=") == std::string::npos;
}

bool parseWhole(const std::string& s, std::uint64_t& out) {
  if (s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos) return false;
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
  if (errno != 0) return false;
  out = v;
  return true;
}

std::string folderOf(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash == 0 ? 1 : slash);
}

std::string resolve(const std::string& campaign_path, const std::string& p) {
  return !p.empty() && p[0] == '/' ? p : folderOf(campaign_path) + "/" + p;
}

// A base or overlay file's lines; an error names the campaign line that named the file.
bool readLines(const std::string& path, const Origin& named_at, std::vector<sim::ScenarioLine>& out,
               std::string& error) {
  sim::ScenarioText t{path, ""};
  std::string why;
  if (!sim::readInputFile(path, sim::limits::kMaxScenarioBytes, "scenario file", t.text, why)) {
    error = named_at.text() + ": " + why;
    return false;
  }
  out = sim::scenarioLines(t);
  return true;
}

// One condition as the parser collects it, before the campaign-wide lines are merged in.
struct Section {
  Condition c;
  bool has_base = false;
  std::vector<Override> own;
};

}  // namespace

std::string exactNumber(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::size_t pointCount(const Condition& c) {
  std::size_t n = 1;
  for (const Override& o : c.overrides)
    if (o.kind == Override::Kind::kSweep) n *= o.values.size();
  return n;
}

bool parseCampaign(const std::string& text, const std::string& path, Campaign& out, std::string& error) {
  Campaign c;
  c.path = path;
  c.laws = {auv::LawKind::kNtsm, auv::LawKind::kLadrc, auv::LawKind::kPid};
  Section global;
  std::vector<Section> sections;
  std::set<std::string> settings_seen;
  bool have_seeds = false, have_campaign_seed = false;
  int lineno = 0;
  auto fail = [&](const std::string& what) {
    error = path + ":" + std::to_string(lineno) + ": " + what;
    return false;
  };
  std::istringstream in(text);
  for (std::string raw; std::getline(in, raw);) {
    ++lineno;
    const std::string line = stripComment(raw);
    if (line.empty()) continue;
    Section& sec = sections.empty() ? global : sections.back();
    const Origin here{path, lineno};
    if (line.front() == '[') {
      const std::vector<std::string> w = words(line.substr(1, line.size() - 1));
      if (line.back() != ']' || w.size() != 2 || w[0] != "condition" || w[1].back() != ']')
        return fail("expected '[condition NAME]', got '" + line + "'");
      const std::string name = w[1].substr(0, w[1].size() - 1);
      if (!validName(name)) return fail("condition name '" + name + "' must be 1 to " + std::to_string(kMaxConditionName) +
                                       " letters, digits, '_', '-' or '.'");
      for (const Section& s : sections)
        if (s.c.name == name) return fail("condition '" + name + "' is already defined at " + s.c.at.text());
      Section s;
      s.c.name = name;
      s.c.at = here;
      sections.push_back(s);
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) return fail("expected 'setting = value', 'set|spread|sweep KEY = ...' or '[condition NAME]', got '" + line + "'");
    const std::vector<std::string> lhs = words(line.substr(0, eq));
    const std::string rhs = sim::trimBlanks(line.substr(eq + 1));
    if (lhs.empty()) return fail("missing name before '='");
    const std::string& word = lhs[0];
    if (word == "set" || word == "spread" || word == "sweep") {
      if (lhs.size() != 2 || !validKey(lhs[1])) return fail("expected '" + word + " KEY = ...' with one scenario key");
      Override o;
      o.key = lhs[1];
      o.at = here;
      const std::vector<std::string> v = words(rhs);
      if (word == "set") {
        if (rhs.empty()) return fail("set " + o.key + ": missing value");
        o.kind = Override::Kind::kSet;
        o.value = rhs;
      } else if (word == "sweep") {
        o.kind = Override::Kind::kSweep;
        if (v.empty() || v.size() > kMaxPoints) return fail("sweep " + o.key + ": needs 1 to " + std::to_string(kMaxPoints) + " values");
        for (const std::string& s : v) {
          double d = 0;
          if (!sim::parseScenarioNumber(s, d)) return fail("sweep " + o.key + ": '" + s + "' is not a finite number");
        }
        o.values = v;
      } else {
        o.kind = Override::Kind::kSpread;
        double a = 0, b = 0;
        if (v.size() != 3 || !sim::parseScenarioNumber(v[1], a) || !sim::parseScenarioNumber(v[2], b))
          return fail("spread " + o.key + ": expected 'uniform LO HI', 'normal MEAN STD' or 'scale LO HI' with finite numbers");
        if (v[0] == "uniform" || v[0] == "scale") {
          if (!(a < b)) return fail("spread " + o.key + ": " + v[0] + " needs LO < HI");
          o.spread = v[0] == "uniform" ? SpreadKind::kUniform : SpreadKind::kScale;
        } else if (v[0] == "normal") {
          if (!(b >= 0)) return fail("spread " + o.key + ": normal needs STD >= 0");
          o.spread = SpreadKind::kNormal;
        } else {
          return fail("spread " + o.key + ": unknown distribution '" + v[0] + "' (uniform, normal or scale)");
        }
        o.a = a;
        o.b = b;
      }
      sec.own.push_back(o);
      continue;
    }
    if (lhs.size() != 1) return fail("unknown setting '" + sim::trimBlanks(line.substr(0, eq)) + "'");
    if (word == "overlay") {
      if (rhs.empty()) return fail("overlay needs a file name");
      sec.c.overlays.push_back({resolve(path, rhs), here});
      continue;
    }
    if (word == "base") {
      if (rhs.empty()) return fail("base needs a file name");
      if (sec.has_base) return fail("base is given twice in this section (first at " + sec.c.base_at.text() + ")");
      sec.c.base = resolve(path, rhs);
      sec.c.base_at = here;
      sec.has_base = true;
      continue;
    }
    if (word == "from") {
      if (sections.empty()) return fail("'from' belongs in a [condition] section");
      const std::vector<std::string> names = words(rhs);
      if (names.empty()) return fail("from needs the names of earlier conditions");
      for (const std::string& n : names) {
        const Section* src = nullptr;
        for (std::size_t i = 0; i + 1 < sections.size(); ++i)
          if (sections[i].c.name == n) src = &sections[i];
        if (src == nullptr) return fail("from: no earlier condition named '" + n + "'");
        const Section copy = *src;  // sec may be the same vector's element: copy first
        for (const auto& ov : copy.c.overlays) sec.c.overlays.push_back(ov);
        for (const Override& o : copy.own) sec.own.push_back(o);
      }
      continue;
    }
    // Campaign-wide settings: once, before the first [condition].
    if (word != "controllers" && word != "seeds" && word != "campaign_seed" && word != "seed_key" && word != "scalar")
      return fail("unknown setting '" + word + "'");
    if (!sections.empty()) return fail("'" + word + "' is campaign-wide: give it before the first [condition]");
    if (!settings_seen.insert(word).second) return fail("'" + word + "' is given twice");
    if (word == "controllers") {
      c.laws.clear();
      const std::vector<std::string> names = words(rhs);
      if (names.empty()) return fail("controllers needs at least one of ntsm, ladrc, pid");
      for (const std::string& n : names) {
        auv::LawKind l{};
        if (!sim::parseLaw(n, l)) return fail("controllers: '" + n + "' is not ntsm, ladrc or pid");
        for (auv::LawKind seen : c.laws)
          if (seen == l) return fail("controllers: '" + n + "' is listed twice");
        c.laws.push_back(l);
      }
    } else if (word == "seeds") {
      if (!parseWhole(rhs, c.seeds) || c.seeds < 1 || c.seeds > kMaxSeeds)
        return fail("seeds must be a whole number in [1, " + std::to_string(kMaxSeeds) + "], not '" + rhs + "'");
      have_seeds = true;
    } else if (word == "campaign_seed") {
      if (!parseWhole(rhs, c.campaign_seed)) return fail("campaign_seed must be a whole number in [0, 2^64), not '" + rhs + "'");
      have_campaign_seed = true;
    } else if (word == "seed_key") {
      if (!validKey(rhs)) return fail("seed_key needs one scenario key (e.g. sensors.seed)");
      c.seed_key = rhs;
      c.seed_key_at = here;
    } else {
      if (!sim::parseScalar(rhs, c.scalar)) return fail("scalar must be double, float or fixed, not '" + rhs + "'");
    }
  }
  lineno = 0;
  auto failAt = [&](const Origin& at, const std::string& what) {
    error = at.text() + ": " + what;
    return false;
  };
  if (!have_seeds) return error = path + ": missing 'seeds = N'", false;
  if (!have_campaign_seed) return error = path + ": missing 'campaign_seed = N'", false;
  if (sections.empty()) {  // no [condition]: the campaign-wide lines are the one condition
    Section s;
    s.c.name = "default";
    s.c.at = {path, 1};
    sections.push_back(s);
  }
  for (Section& s : sections) {
    if (!s.has_base) {
      if (!global.has_base) return failAt(s.c.at, "condition '" + s.c.name + "' has no base scenario (base = FILE)");
      s.c.base = global.c.base;
      s.c.base_at = global.c.base_at;
    }
    std::vector<std::pair<std::string, Origin>> overlays = global.c.overlays;
    overlays.insert(overlays.end(), s.c.overlays.begin(), s.c.overlays.end());
    s.c.overlays = overlays;
    s.c.overrides = global.own;
    s.c.overrides.insert(s.c.overrides.end(), s.own.begin(), s.own.end());
    std::map<std::string, Origin> keys;
    if (!c.seed_key.empty()) keys[c.seed_key] = c.seed_key_at;
    for (const Override& o : s.c.overrides) {
      const auto ins = keys.emplace(o.key, o.at);
      if (!ins.second)
        return failAt(o.at, "condition '" + s.c.name + "': key '" + o.key + "' is already given at " +
                                ins.first->second.text() + " (each key once per condition)");
    }
    if (pointCount(s.c) > kMaxPoints)
      return failAt(s.c.at, "condition '" + s.c.name + "' has more than " + std::to_string(kMaxPoints) + " sweep points");
    c.conditions.push_back(s.c);
  }
  out = c;
  return true;
}

bool loadCampaign(const std::string& path, Campaign& out, std::string& error) {
  std::string text;
  if (!sim::readInputFile(path, kMaxCampaignBytes, "campaign file", text, error)) return false;
  return parseCampaign(text, path, out, error);
}

bool prepare(const Campaign& c, Prepared& out, std::string& error) {
  Prepared p;
  p.campaign = c;
  for (const Condition& cond : c.conditions) {
    // The base, the overlays laid over it (a key an overlay sets replaces the base's).
    std::vector<sim::ScenarioLine> all, layer;
    if (!readLines(cond.base, cond.base_at, all, error)) return false;
    for (const auto& ov : cond.overlays) {
      if (!readLines(ov.first, ov.second, layer, error)) return false;
      sim::layOver(all, layer);
    }
    // The base scenario as it stands, for the base values of the scale spreads.
    sim::Scenario base;
    const std::string where = c.path + ": condition '" + cond.name + "': base and overlays";
    if (!sim::parseScenarioLines(all, where, base, error)) {
      error += " (condition '" + cond.name + "', base and overlays)";
      return false;
    }
    std::vector<double> scale_base;
    for (const Override& o : cond.overrides) {
      double v = 0;
      if (o.kind == Override::Kind::kSpread && o.spread == SpreadKind::kScale && !sim::scenarioNumber(base, o.key, v)) {
        error = o.at.text() + ": spread " + o.key + " = scale: '" + o.key +
                "' is not a plain numeric scenario key, so it has no base value to scale";
        return false;
      }
      scale_base.push_back(v);
    }
    p.fixed.push_back(all);
    p.scale_base.push_back(scale_base);
  }
  out = p;
  return true;
}

bool buildRun(const Prepared& p, const RunSpec& spec, RunInput& out, std::string& error) {
  const Campaign& c = p.campaign;
  const Condition& cond = c.conditions[spec.condition];
  RunInput r;
  r.seed = runSeed(c.campaign_seed, cond.name, spec.seed_index);
  Draws draws(r.seed);
  std::vector<sim::ScenarioLine> overrides;
  // The point index in mixed radix over the sweep axes, the first axis the slowest.
  std::vector<std::size_t> axis_index;
  {
    std::size_t rest = spec.point;
    std::vector<std::size_t> sizes;
    for (const Override& o : cond.overrides)
      if (o.kind == Override::Kind::kSweep) sizes.push_back(o.values.size());
    axis_index.assign(sizes.size(), 0);
    for (std::size_t i = sizes.size(); i-- > 0;) {
      axis_index[i] = rest % sizes[i];
      rest /= sizes[i];
    }
  }
  std::size_t axis = 0;
  for (std::size_t i = 0; i < cond.overrides.size(); ++i) {
    const Override& o = cond.overrides[i];
    std::string value;
    switch (o.kind) {
      case Override::Kind::kSet: value = o.value; break;
      case Override::Kind::kSweep: {
        value = o.values[axis_index[axis++]];
        double d = 0;
        (void)sim::parseScenarioNumber(value, d);  // checked by parseCampaign
        r.point.push_back({o.key, d});
        break;
      }
      case Override::Kind::kSpread: {
        double d = 0;
        switch (o.spread) {
          case SpreadKind::kUniform: d = draws.uniform(o.a, o.b); break;
          case SpreadKind::kNormal: d = draws.normal(o.a, o.b); break;
          case SpreadKind::kScale: d = p.scale_base[spec.condition][i] * draws.uniform(o.a, o.b); break;
        }
        value = exactNumber(d);
        r.drawn.push_back({o.key, d});
        break;
      }
    }
    overrides.push_back({o.key + " = " + value, o.at.text()});
  }
  if (!c.seed_key.empty()) overrides.push_back({c.seed_key + " = " + std::to_string(r.seed), c.seed_key_at.text()});
  // The overrides as the last layer: their keys' lines of the base and overlays are blanked.
  std::vector<sim::ScenarioLine> lines = p.fixed[spec.condition];
  sim::layOver(lines, overrides);
  for (const sim::ScenarioLine& l : lines) r.text += l.text + "\n";
  std::string why;
  const std::string run_name = "condition '" + cond.name + "', point " + std::to_string(spec.point) +
                               ", seed index " + std::to_string(spec.seed_index);
  if (!sim::parseScenarioLines(lines, c.path + ": " + run_name, r.scenario, why)) {
    error = why + " (" + run_name + ")";
    return false;
  }
  if (!sim::limits::validateForScalar(r.scenario, c.scalar, why)) {
    error = why + " (" + run_name + ")";
    return false;
  }
  out = r;
  return true;
}

}  // namespace auv::sweep
