// SPDX-License-Identifier: Apache-2.0
#include "auv/sim/report.hpp"

#include <cmath>
#include <cstdio>

#include "auv/host/candump.hpp"

namespace auv::sim {

namespace {

// A JSON number, or null where the value is not finite (JSON has no NaN or infinity).
std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

}  // namespace

std::string caseJson(const CaseResult& r, const std::string& extra_fields) {
  const Metrics& m = r.metrics;
  const bool ok = r.status == RunStatus::kOk;
  // Not a result unless the run completed: a failed start or a diverged plant gives null figures.
  auto fig = [&](double v) { return ok ? jsonNumber(v) : std::string("null"); };
  char conv[32] = "null";
  if (ok && m.converge_s >= 0) std::snprintf(conv, sizeof conv, "%.3f", m.converge_s);
  return "{\"scenario\": \"" + r.scenario + "\", \"controller\": \"" + lawName(r.law) +
         "\", \"scalar\": \"" + scalarName(r.scalar) + "\", \"status\": \"" + runStatusName(r.status) +
         "\", \"max_m\": " + fig(m.max_m) + ", \"min_m\": " + fig(m.min_m) + ", \"avg_m\": " +
         fig(m.avg_m) + ", \"converge_s\": " + conv + ", \"window_start_s\": " +
         jsonNumber(m.window_start_s) + ", \"samples_in_window\": " +
         std::to_string(m.samples_in_window) + ", \"max_between_samples_m\": " + fig(m.max_fine_m) +
         r.fault_json + extra_fields + "}";
}

void printJson(const CaseResult& r) { std::printf("%s\n", caseJson(r).c_str()); }

std::string metricsFooter(const std::vector<Scenario>& scenarios) {
  std::string windows, thresholds;
  char b[160];
  for (const Scenario& s : scenarios) {
    std::snprintf(b, sizeof b, "%s%s %g s", windows.empty() ? "" : ", ", s.name.c_str(), s.window_start_s);
    windows += b;
    std::snprintf(b, sizeof b, "%s%s %g m", thresholds.empty() ? "" : ", ", s.name.c_str(),
                  s.converge_threshold_m);
    thresholds += b;
  }
  return "metrics: E at the control instants with t >= window start (" + windows +
         "); conv_s: E < threshold from then on (" + thresholds + ").\n";
}

std::string plotMetricsOptions(const Scenario& sc) {
  char b[160];
  std::snprintf(b, sizeof b, " --window-start %.17g --threshold %.17g --observer-from %.17g", sc.window_start_s,
                sc.converge_threshold_m, kObserverFiguresFromS);
  return b;
}

std::string observerTable(const std::vector<CaseResult>& results) {
  std::string out;
  char b[200];
  for (const CaseResult& r : results) {
    if (r.status != RunStatus::kOk) continue;
    const ObserverFigures o = observerFigures(r);
    if (out.empty()) {
      std::snprintf(b, sizeof b,
                    "\nobservers: RMS over t >= %g s of the plant's disturbance w, of z3 - w and of z3 - (f + w)"
                    " (m/s^2; theta, psi: rad/s^2)\n%-36s %-13s",
                    o.from_s, "case", "");
      out += b;
      for (const char* n : kChannelNames) {
        std::snprintf(b, sizeof b, " %9s", n);
        out += b;
      }
      out += "\n" + std::string(36 + 14 + 5 * 10, '-') + "\n";
    }
    const std::string name = r.scenario + " " + lawName(r.law) + " " + scalarName(r.scalar);
    const struct {
      const char* label;
      const std::array<double, 5>& v;
    } lines[3] = {{"w", o.rms_w}, {"z3 - w", o.rms_z3_minus_w}, {"z3 - (f + w)", o.rms_z3_minus_f}};
    for (const auto& l : lines) {
      std::snprintf(b, sizeof b, "%-36s %-13s", &l == lines ? name.c_str() : "", l.label);
      out += b;
      for (double v : l.v) {
        std::snprintf(b, sizeof b, " %9.5f", v);
        out += b;
      }
      out += "\n";
    }
  }
  return out;
}

namespace {

class CandumpTap final : public IFrameTap {
 public:
  CandumpTap(std::FILE* log, std::string iface) : log_(log), iface_(std::move(iface)) {}
  ~CandumpTap() = default;
  void onFrame(std::uint64_t now_us, const CanFrame& f) override {
    if (log_ != nullptr) (void)std::fputs(host::formatCandumpLine(now_us, iface_, f).c_str(), log_);
  }

 private:
  std::FILE* log_;
  std::string iface_;
};

}  // namespace

CaseResult runCaseLogged(const Scenario& sc, LawKind law, ScalarKind scalar, const std::string& log_path,
                         bool& log_ok, const std::string& iface) {
  std::FILE* log = std::fopen(log_path.c_str(), "w");
  CandumpTap tap(log, iface);
  CaseResult r = runCase(sc, law, scalar, &tap);
  log_ok = log != nullptr && std::fclose(log) == 0;
  return r;
}

}  // namespace auv::sim
