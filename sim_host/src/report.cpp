#include "auv/sim/report.hpp"

#include <cmath>
#include <cstdio>

#include "auv/hal/memory_can.hpp"
#include "auv/host/candump.hpp"
#include "auv/sim/plant_node.hpp"
#include "auv/sim/task_config.hpp"

namespace auv::sim {

std::string caseJson(const CaseResult& r, const std::string& extra_fields) {
  const Metrics& m = r.metrics;
  char conv[32] = "null";
  if (m.converge_s >= 0) std::snprintf(conv, sizeof conv, "%.3f", m.converge_s);
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "{\"scenario\": \"%s\", \"controller\": \"%s\", \"scalar\": \"%s\", \"max_m\": %.9g, "
                "\"min_m\": %.9g, \"avg_m\": %.9g, \"converge_s\": %s, \"window_start_s\": %.9g, "
                "\"samples_in_window\": %d, \"max_between_samples_m\": %.9g",
                r.scenario.c_str(), lawName(r.law), scalarName(r.scalar), m.max_m, m.min_m, m.avg_m, conv,
                m.window_start_s, m.samples_in_window, m.max_fine_m);
  return std::string(buf) + extra_fields + "}";
}

void printJson(const CaseResult& r) { std::printf("%s\n", caseJson(r).c_str()); }

namespace {

/// Writes each frame pushed through it to the log, then forwards it.
class LoggingBus final : public hal::ICanBus {
 public:
  LoggingBus(hal::ICanBus& inner, std::FILE* log, const std::uint64_t& now_us)
      : inner_(inner), log_(log), now_us_(now_us) {}
  ~LoggingBus() = default;

  hal::PushResult push(std::uint64_t deadline_us, const CanFrame& f) noexcept override {
    const hal::PushResult r = inner_.push(deadline_us, f);
    if (r == hal::PushResult::Accepted && log_ != nullptr) {
      (void)std::fputs(host::formatCandumpLine(now_us_, "mem0", f).c_str(), log_);
    }
    return r;
  }
  hal::PopResult pop(CanFrame& out) noexcept override { return inner_.pop(out); }
  hal::FilterResult setFilters(const hal::CanFilter* f, std::size_t n) noexcept override {
    return inner_.setFilters(f, n);
  }
  bool waitReadable(std::uint64_t d) noexcept override { return inner_.waitReadable(d); }
  bool waitWritable(std::uint64_t d) noexcept override { return inner_.waitWritable(d); }
  hal::CanBusStats stats() const noexcept override { return inner_.stats(); }

 private:
  hal::ICanBus& inner_;
  std::FILE* log_;
  const std::uint64_t& now_us_;
};

// The loop of run.cpp's runTyped(), with both endpoints behind a LoggingBus.
template <class T>
CaseResult runLoggedTyped(const Scenario& sc, LawKind law, ScalarKind scalar, std::FILE* log) {
  hal::MemoryCanBus<2, 64> bus;
  std::uint64_t now_us = 0;
  LoggingBus plant_port(bus.endpoint(0), log, now_us);
  LoggingBus ctl_port(bus.endpoint(1), log, now_us);
  app::ControlTask<T> task(ctl_port, taskConfigFromScenario<T>(sc, law));
  PlantNode node(sc);
  if (!task.start(0)) return node.result(law, scalar);
  const std::uint64_t period_us = static_cast<std::uint64_t>(std::lround(sc.control_period_s * 1e6));
  while (!node.finished()) {
    now_us = static_cast<std::uint64_t>(node.sampleIndex()) * period_us;
    CanFrame frames[proto::kNavFrameCount];
    node.sensorFrames(frames);
    for (const CanFrame& f : frames) (void)plant_port.push(now_us + period_us, f);
    CanFrame f;
    while (ctl_port.pop(f) == hal::PopResult::Received) task.onFrame(f, now_us);
    task.onTick(now_us);
    while (plant_port.pop(f) == hal::PopResult::Received) node.onFrame(f);
    node.advance();
  }
  return node.result(law, scalar);
}

}  // namespace

CaseResult runCaseLogged(const Scenario& sc, LawKind law, ScalarKind scalar, const std::string& log_path,
                         bool& log_ok) {
  if (scalar != ScalarKind::kDouble && scalar != ScalarKind::kFloat) {
    log_ok = false;  // a scalar this logger does not know: the plain run, no log
    return runCase(sc, law, scalar);
  }
  std::FILE* log = std::fopen(log_path.c_str(), "w");
  CaseResult r = scalar == ScalarKind::kFloat ? runLoggedTyped<float>(sc, law, scalar, log)
                                              : runLoggedTyped<double>(sc, law, scalar, log);
  log_ok = log != nullptr && std::fclose(log) == 0;
  return r;
}

}  // namespace auv::sim
