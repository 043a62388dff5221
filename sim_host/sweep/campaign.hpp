// SPDX-License-Identifier: Apache-2.0
// Sweep campaigns (docs/sweep.md): a small text file that names a base scenario, overlay
// fragments, the controllers, the number of seeds, a campaign seed and, per condition, the
// scenario keys it sets, spreads (draws per seed) and sweeps (a grid axis). Each run's scenario
// is built as text (base + overlays with every overridden key's line removed, then one
// `key = value` line per override) and parsed by the simulator's own parser, so every value is
// checked by the same rules as a scenario file; an error names the file and line it came from.
// Host only (sim_host): may use the standard library freely.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "auv/sim/run.hpp"
#include "auv/sim/scenario.hpp"
#include "auv/sim/scenario_overlay.hpp"

namespace auv::sweep {

/// Most seeds a campaign may ask for, and most values of one sweep axis / points of a condition
/// (bounds on a wrong input, far above the 1000-run campaigns this is meant for).
inline constexpr std::uint64_t kMaxSeeds = 1000000;
inline constexpr std::size_t kMaxPoints = 10000;
/// Largest campaign file read.
inline constexpr long kMaxCampaignBytes = 1L << 20;
/// Longest condition name (it names the runs in the JSON lines and the summary table).
inline constexpr std::size_t kMaxConditionName = 64;

/// Where a line came from: "file:line".
struct Origin {
  std::string file;
  int line = 0;
  std::string text() const { return file + ":" + std::to_string(line); }
};

enum class SpreadKind {
  kUniform,  ///< uniform a b: a value in [a, b)
  kNormal,   ///< normal a b: mean a, standard deviation b
  kScale,    ///< scale a b: the base scenario's value times a factor in [a, b)
};

/// One key every run of a condition sets.
struct Override {
  enum class Kind { kSet, kSpread, kSweep };
  Kind kind = Kind::kSet;
  std::string key;
  std::string value;                ///< kSet: the value text, verbatim
  SpreadKind spread = SpreadKind::kUniform;
  double a = 0, b = 0;              ///< kSpread: the distribution's two numbers
  std::vector<std::string> values;  ///< kSweep: the axis' values as written
  Origin at;
};

struct Condition {
  std::string name;
  Origin at;
  std::string base;  ///< resolved path of the base scenario
  Origin base_at;
  std::vector<std::pair<std::string, Origin>> overlays;  ///< resolved paths, in order
  std::vector<Override> overrides;                       ///< the campaign's, then the condition's
};

struct Campaign {
  std::string path;
  std::vector<auv::LawKind> laws;
  std::uint64_t seeds = 0;
  std::uint64_t campaign_seed = 0;
  std::string seed_key;  ///< empty: no per-run seed key is set
  Origin seed_key_at;
  sim::ScalarKind scalar = sim::ScalarKind::kDouble;
  std::vector<Condition> conditions;
};

/// Parses campaign text read from path (paths in it are relative to path's folder). On error
/// returns false with one line "path:line: what". Checks the format only; the scenario keys
/// and values are checked by prepare() and buildRun().
bool parseCampaign(const std::string& text, const std::string& path, Campaign& out, std::string& error);
/// Reads (a regular file of at most kMaxCampaignBytes) and parses.
bool loadCampaign(const std::string& path, Campaign& out, std::string& error);

/// Points of a condition: the product of its sweep axes' lengths (1 without a sweep).
std::size_t pointCount(const Condition& c);

/// A campaign with its files read: per condition, the lines of the base with the overlays laid
/// over it (sim/scenario_overlay.hpp; each run lays its overrides over them), and the base value
/// of each scale spread.
struct Prepared {
  Campaign campaign;
  std::vector<std::vector<sim::ScenarioLine>> fixed;  ///< per condition
  std::vector<std::vector<double>> scale_base; ///< per condition, per override (0 if not scale)
};

/// Reads every base and overlay file and parses each condition's base + overlays (so that a
/// scale spread knows its base value, via sim::scenarioNumber). false with one line on error.
bool prepare(const Campaign& c, Prepared& out, std::string& error);

/// The identity of a run apart from its controller.
struct RunSpec {
  std::size_t condition = 0;
  std::size_t point = 0;
  std::uint64_t seed_index = 0;
};

/// Everything one run needs that does not depend on the controller.
struct RunInput {
  std::uint64_t seed = 0;                              ///< runSeed(campaign seed, condition, index)
  std::vector<std::pair<std::string, double>> point;   ///< sweep key -> value, axis order
  std::vector<std::pair<std::string, double>> drawn;   ///< spread key -> value drawn, file order
  std::string text;                                    ///< the scenario text
  sim::Scenario scenario;                              ///< parsed and checked for the scalar
};

/// Builds and parses run spec's scenario (const: safe from several threads at once). false
/// with one line naming the campaign, base or overlay line the bad value came from and the run.
bool buildRun(const Prepared& p, const RunSpec& spec, RunInput& out, std::string& error);

/// A number as written into scenarios and JSON: %.17g, read back exactly by strtod.
std::string exactNumber(double v);

}  // namespace auv::sweep
