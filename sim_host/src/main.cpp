// SPDX-License-Identifier: Apache-2.0
// auv-sim: runs the paper's cases (or the user's scenarios) and prints the paper's tables.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "auv/sim/cli.hpp"
#include "auv/sim/report.hpp"
#include "auv/sim/run.hpp"
#include "auv/sim/scenario.hpp"
#include "auv/sim/scenario_overlay.hpp"
#include "auv/sim/scenario_limits.hpp"

#ifndef AUV_SCENARIO_DIR
#error "AUV_SCENARIO_DIR must point at the shipped scenarios"
#endif
#ifndef AUV_TOOLS_DIR
#error "AUV_TOOLS_DIR must point at tools/"
#endif

namespace {

using namespace auv;
using namespace auv::sim;

constexpr int kExitBadInput = 2;

void usage(std::FILE* f) {
  std::fprintf(f,
R"(usage: auv-sim [options] [SCENARIO_FILE...]

Runs NTSM-ADRDC and the LADRC baseline on each scenario (default: the paper's two,
paper-undisturbed and paper-disturbed), prints the paper's Table 2/3 beside ours, and writes
per-case CSV time series and PNG figures into the output folder.

options:
  --controller ntsm|ladrc|pid  run only this controller (default: ntsm and ladrc, the paper's two)
  --scalar double|float|fixed  scalar of the controller (default: double; fixed =
                            Q16.16); the plant is always double
  --with FRAGMENT           lay a scenario fragment over every scenario (repeatable; a key
                            it sets replaces the scenario's): a vehicle file of
                            sim_host/vehicles/, a sensor suite of sim_host/sensors/
  --out DIR                 output folder for CSV and PNG (default: out)
  --no-plots                write CSV only
  --json                    print one JSON object per case on stdout instead of the table
  --log DIR                 also write every bus frame of each case to
                            DIR/<scenario>_<controller>_<scalar>.log (candump -L format,
                            for auv-replay, auv-log and canplayer)
  --log-iface NAME          interface name written into the log (default mem0); give the
                            bus's (e.g. vcan0) to replay it there with canplayer -I
  -h, --help                this text

exit status: 0 success, 1 a run failed (the control task did not start, the plant
diverged: JSON "status" says which, its figures are null) or an output failed, 2 bad input
(including a value the chosen --scalar cannot represent; docs/configuration.md).
scenario keys: see README.md "Scenario files"; shipped: %s
)", AUV_SCENARIO_DIR);
}

// Linux's IFNAMSIZ is 16 with the terminating zero; candump's log syntax ends the name at a space.
bool validInterfaceName(const std::string& name) {
  if (name.empty() || name.size() > 15U) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

[[noreturn]] void badInput(const std::string& msg) {
  std::fprintf(stderr, "auv-sim: error: %s\n", msg.c_str());
  std::exit(kExitBadInput);
}

std::string fmt(double v, const char* f = "%.5f") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string fmtOpt(const std::optional<double>& v, const char* f = "%.5f") {
  return v ? fmt(*v, f) : std::string("-");
}

std::string convergeText(double c) { return c < 0 ? std::string("never") : fmt(c, "%.2f"); }

bool makeDir(const std::string& d) {
  struct stat st {};
  if (stat(d.c_str(), &st) == 0) return S_ISDIR(st.st_mode);
  return mkdir(d.c_str(), 0755) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<LawKind> laws = {LawKind::kNtsm, LawKind::kLadrc};
  ScalarKind scalar = ScalarKind::kDouble;
  std::string out_dir = "out";
  std::string log_dir;
  std::string log_iface = "mem0";
  bool json = false, plots = true;
  std::vector<std::string> files, fragments;

  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const sim::ArgCursor arg{argc, argv, i, badInput};
    if (a == "-h" || a == "--help") {
      usage(stdout);
      return 0;
    } else if (a == "--controller") {
      laws = {arg.law()};
    } else if (a == "--scalar") {
      scalar = arg.scalar();
    } else if (a == "--with") {
      fragments.push_back(arg.value("--with"));
      if (fragments.back().empty()) badInput("--with needs a fragment file");
    } else if (a == "--out") {
      out_dir = arg.value("--out");
      if (out_dir.empty()) badInput("--out needs a folder name");
    } else if (a == "--log") {
      log_dir = arg.value("--log");
      if (log_dir.empty()) badInput("--log needs a folder name");
    } else if (a == "--log-iface") {
      log_iface = arg.value("--log-iface");
      if (!validInterfaceName(log_iface)) {
        badInput("--log-iface needs an interface name of 1 to 15 letters, digits, '_', '-' or '.'");
      }
    } else if (a == "--json") {
      json = true;
    } else if (a == "--no-plots") {
      plots = false;
    } else if (!a.empty() && a[0] == '-') {
      badInput("unknown option '" + a + "' (see --help)");
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) {
    files = {std::string(AUV_SCENARIO_DIR) + "/paper-undisturbed.scn",
             std::string(AUV_SCENARIO_DIR) + "/paper-disturbed.scn"};
  }
  std::vector<Scenario> scenarios;
  for (const auto& f : files) {
    Scenario s;
    std::string err;
    if (!loadScenarioWith(f, fragments, s, err)) badInput(err);
    if (!limits::validateForScalar(s, scalar, err)) badInput(err);
    scenarios.push_back(s);
  }
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (scenarios[j].name == scenarios[i].name) {
        badInput(files[j] + " and " + files[i] + " are both named '" + scenarios[i].name +
                 "': their outputs would overwrite each other (give one another name = ...)");
      }
    }
  }
  // An output that cannot be written is exit status 1 (as for a file that fails later), not 2.
  for (const std::string& d : {out_dir, log_dir}) {
    if (!d.empty() && !makeDir(d)) {
      std::fprintf(stderr, "auv-sim: error: cannot create output folder '%s'\n", d.c_str());
      return 1;
    }
  }

  int status = 0;
  std::vector<CaseResult> results;
  for (const Scenario& s : scenarios) {
    std::vector<std::string> csvs;
    for (LawKind l : laws) {
      std::fprintf(stderr, "auv-sim: running %s / %s / %s (%.0f s)...\n", s.name.c_str(),
                   lawName(l), scalarName(scalar), s.duration_s);
      const std::string stem = s.name + "_" + lawName(l) + "_" + scalarName(scalar);
      bool log_ok = true;
      CaseResult r = log_dir.empty() ? runCase(s, l, scalar)
                                     : runCaseLogged(s, l, scalar, log_dir + "/" + stem + ".log", log_ok, log_iface);
      if (r.status != RunStatus::kOk) {
        std::fprintf(stderr, "auv-sim: error: %s / %s / %s: %s\n", s.name.c_str(), lawName(l),
                     scalarName(scalar),
                     r.status == RunStatus::kStartFailed
                         ? "the control task did not start (ControlTask::start() refused the configuration)"
                         : "the plant diverged (its state became NaN or infinite); no figures");
        status = 1;
      }
      if (!log_ok) {
        std::fprintf(stderr, "auv-sim: error: cannot write %s/%s.log\n", log_dir.c_str(), stem.c_str());
        status = 1;
      }
      const std::string csv = out_dir + "/" + stem + ".csv";
      if (!writeCsv(r, csv)) {
        std::fprintf(stderr, "auv-sim: error: cannot write %s\n", csv.c_str());
        status = 1;
      } else {
        csvs.push_back(csv);
      }
      if (json) printJson(r);
      results.push_back(std::move(r));
    }
    if (plots && !csvs.empty()) {
      std::string cmd = "/usr/bin/python3 '" + std::string(AUV_TOOLS_DIR) +
                        "/plot_case.py' --out '" + out_dir + "' --name '" + s.name + "_" +
                        scalarName(scalar) + "'" + plotMetricsOptions(s);
      for (const auto& c : csvs) cmd += " '" + c + "'";
      if (std::system(cmd.c_str()) != 0) {
        std::fprintf(stderr, "auv-sim: warning: plotting failed (is python3-matplotlib "
                             "installed? tools/setup.sh installs it); CSV files are written\n");
        status = 1;
      }
    }
  }

  if (!json) {
    std::printf("\n%-20s %-6s %-6s | %-9s %-9s %-9s %-8s | %-9s %-9s %-9s %-8s\n", "scenario",
                "ctrl", "scalar", "max_m", "min_m", "avg_m", "conv_s", "paper max", "min",
                "avg", "conv");
    std::printf("%s\n", std::string(118, '-').c_str());
    for (const CaseResult& r : results) {
      const Scenario* s = nullptr;
      for (const auto& sc : scenarios)
        if (sc.name == r.scenario) s = &sc;
      static const PaperFigures kNone{};  // the paper has no PID row
      const PaperFigures& p = r.law == LawKind::kNtsm ? s->paper_ntsm : (r.law == LawKind::kLadrc ? s->paper_ladrc : kNone);
      if (r.status != RunStatus::kOk) {
        std::printf("%-20s %-6s %-6s | %s\n", r.scenario.c_str(), lawName(r.law),
                    scalarName(r.scalar), runStatusName(r.status));
        continue;
      }
      std::printf("%-20s %-6s %-6s | %-9s %-9s %-9s %-8s | %-9s %-9s %-9s %-8s\n",
                  r.scenario.c_str(), lawName(r.law), scalarName(r.scalar),
                  fmt(r.metrics.max_m).c_str(), fmt(r.metrics.min_m).c_str(),
                  fmt(r.metrics.avg_m).c_str(), convergeText(r.metrics.converge_s).c_str(),
                  fmtOpt(p.max_m).c_str(), fmtOpt(p.min_m).c_str(), fmtOpt(p.avg_m).c_str(),
                  fmtOpt(p.converge_s, "%.0f").c_str());
    }
    std::printf("%s", observerTable(results).c_str());
    std::printf("\n%soutputs: %s/\n", metricsFooter(scenarios).c_str(), out_dir.c_str());
  }
  return status;
}
