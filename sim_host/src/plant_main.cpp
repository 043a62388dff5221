// SPDX-License-Identifier: Apache-2.0
// auv-plant: the plant simulator as its own process on a SocketCAN interface, the other side of
// auv-ctl. The same PlantNode as auv-sim's in-process run, so a lockstep run over vcan gives
// auv-sim's CSV and JSON bit for bit.
//
// lockstep: publish sample k, wait for the command set answering k (a miss after
//           --answer-timeout is counted and the held commands are used), integrate, k+1.
// realtime: sample k is sent at t0 + k * period (absolute deadlines on CLOCK_MONOTONIC); the
//           commands answering it must arrive before the next deadline, else a missed deadline
//           is counted. Latency: kernel receive stamp of our own NavAtt frame (seen on a second
//           socket, loopback) to the kernel receive stamp of the ThrCmd frame that completes the
//           answer (SO_TIMESTAMPNS, converted to CLOCK_MONOTONIC by the SocketCAN port).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "auv/sim/cli.hpp"
#include "auv/core/e2e.hpp"
#include "auv/core/protocol.hpp"
#include "auv/hal/posix_clock.hpp"
#include "auv/hal/socketcan.hpp"
#include "auv/host/scenario_cli.hpp"
#include "auv/sim/fault.hpp"
#include "auv/sim/fault_metrics.hpp"
#include "auv/sim/lockstep_push_bus.hpp"
#include "auv/sim/plant_node.hpp"
#include "auv/sim/report.hpp"
#include "auv/sim/run.hpp"
#include "auv/sim/supervisor_node.hpp"

namespace {

using namespace auv;
using namespace auv::sim;

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitNoInterface = 77;
constexpr std::uint64_t kMaxWaitUs = 100000;
constexpr std::uint64_t kResendUs = 200000;

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void onSignal(int sig) { g_stop_signal = sig; }

void usage(std::FILE* f) {
  std::fprintf(f, R"(usage: auv-plant --can IFACE [options]

The plant side of a hardware-in-the-loop run over SocketCAN: publishes the navigation samples,
receives the controller's thruster commands (auv-ctl, or the vehicle's controller), integrates
the plant, and writes the same CSV (and --json line) as auv-sim. The scenario's fault.* keys
(docs/faults.md) inject faults on the navigation frames it sends and on the commands it gets.

options:
  --can IFACE              SocketCAN interface; required
  --scenario FILE          scenario (default: the built-in defaults, the paper's undisturbed case)
  --controller ntsm|ladrc|pid  the law the controller runs (names the case; default ntsm)
  --scalar double|float|fixed  the controller's scalar (names the case; default double)
  --mode lockstep|realtime lockstep (default) or paced by the monotonic clock
  --rate-hz N              control rate, overrides the scenario's period
  --duration S             simulated time, overrides the scenario's
  --out DIR                output folder (default out): <scenario>_<controller>_<scalar>.csv,
                           and in realtime also ...latency.csv (per sample)
  --json                   print auv-sim's JSON line for the case (realtime adds mode, rate_hz,
                           missed_deadlines, latency_median_us, latency_p99_us, latency_max_us)
  --answer-timeout S       lockstep: wait this long for each answer (default 2)
  --start-timeout S        wait this long for the controller at the start (default 30)
  --max-missed N           exit 1 if more than N samples missed their answer (default 0)
  -h, --help               this text

exit status: 0 done; 1 more misses than --max-missed, an output could not be written, no
controller answered, the plant diverged (JSON "status": "diverged", null figures), or
interrupted; 2 bad input (including a non-regular scenario file or a value the --scalar cannot
hold, docs/configuration.md); 77 the interface cannot be opened.
)");
}

[[noreturn]] void badInput(const std::string& msg) {
  std::fprintf(stderr, "auv-plant: error: %s\n", msg.c_str());
  std::exit(kExitBadInput);
}

struct Options {
  std::string iface, scenario, out_dir = "out";
  LawKind law = LawKind::kNtsm;
  ScalarKind scalar = ScalarKind::kDouble;
  bool realtime = false, json = false;
  double rate_hz = 0, duration_s = 0, answer_s = 2, start_s = 30;
  long max_missed = 0;
};

Options parseArgs(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const sim::ArgCursor arg{argc, argv, i, badInput};
    if (a == "-h" || a == "--help") {
      usage(stdout);
      std::exit(kExitOk);
    } else if (a == "--can") {
      o.iface = arg.value("--can");
    } else if (a == "--scenario") {
      o.scenario = arg.value("--scenario");
    } else if (a == "--controller") {
      o.law = arg.law();
    } else if (a == "--scalar") {
      o.scalar = arg.scalar();
    } else if (a == "--mode") {
      const std::string v = arg.value("--mode");
      if (v == "lockstep") o.realtime = false;
      else if (v == "realtime") o.realtime = true;
      else badInput("--mode must be lockstep or realtime, not '" + v + "'");
    } else if (a == "--rate-hz") {
      o.rate_hz = arg.positive("--rate-hz");
    } else if (a == "--duration") {
      o.duration_s = arg.positive("--duration");
    } else if (a == "--out") {
      o.out_dir = arg.value("--out");
      if (o.out_dir.empty()) badInput("--out needs a folder name");
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--answer-timeout") {
      o.answer_s = arg.positive("--answer-timeout");
    } else if (a == "--start-timeout") {
      o.start_s = arg.positive("--start-timeout");
    } else if (a == "--max-missed") {
      const std::string v = arg.value("--max-missed");
      char* end = nullptr;
      o.max_missed = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || o.max_missed < 0) badInput("--max-missed needs a count >= 0, not '" + v + "'");
    } else {
      badInput("unknown argument '" + a + "' (see --help)");
    }
  }
  if (o.iface.empty()) badInput("--can IFACE is required (see --help)");
  return o;
}

std::uint64_t secondsToUs(double s) { return static_cast<std::uint64_t>(s * 1e6 + 0.5); }

bool makeDir(const std::string& d) {
  struct stat st {};
  if (stat(d.c_str(), &st) == 0) return S_ISDIR(st.st_mode);
  return mkdir(d.c_str(), 0755) == 0;
}

hal::PushResult sendSample(hal::SocketCanBus& bus, const std::vector<CanFrame>& frames, std::uint64_t now_us,
                           std::uint64_t wait_us) {
  for (const CanFrame& f : frames) {
    // Each frame gets its own wait from when it is pushed, not from when the sample began: a
    // process (or VM) descheduled between two frames of a sample must not fail the run.
    const std::uint64_t t = std::max(now_us, hal::posixMonotonicNowUs());
    const hal::PushResult r = hal::pushUntil(bus, t + wait_us, f);
    if (r != hal::PushResult::Accepted) return r;
  }
  return hal::PushResult::Accepted;
}

/// Value at quantile q of sorted v (nearest rank).
double quantile(const std::vector<double>& v, double q) {
  if (v.empty()) return 0;
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}

struct RealtimeStats {
  std::vector<double> latency_us;  ///< per sample; negative: no answer
  std::vector<bool> in_time;       ///< per sample: answered before the next deadline
  std::vector<double> late_us;     ///< per sample: how late it was sent after its release time
  long missed = 0;             ///< answers after the next deadline (or none): missed deadlines
  long missed_by_controller = 0;  ///< of those, no answer within one period of the actual send
  bool kernel_stamps = false;
};

class PlantRun {
 public:
  PlantRun(const Options& o, const Scenario& sc, hal::SocketCanBus& bus, hal::SocketCanBus* monitor)
      : o_(o), node_(sc), supervisor_(supervisorPlanOf(sc)), bus_(bus), monitor_(monitor),
        period_us_(static_cast<std::uint64_t>(std::lround(sc.control_period_s * 1e6))),
        cmd_asm_(static_cast<std::uint8_t>(kNumThrusters)), faults_(sc.faults, period_us_),
        fault_monitor_(faults_, period_us_), has_faults_(!sc.faults.empty()) {}

  /// Returns the exit status so far (0 or 1); the result is in node().
  int lockstep() {
    const std::uint64_t answer_us = secondsToUs(o_.answer_s);
    while (!node_.finished()) {
      const std::vector<CanFrame> frames = navFrames();
      const std::uint16_t index = expected_index_;
      answered_ = false;
      const bool first = node_.sampleIndex() == 0;
      std::uint64_t now = hal::posixMonotonicNowUs();
      const hal::PushResult sent = sendSample(bus_, frames, now, kLockstepPushWaitUs);
      if (sent != hal::PushResult::Accepted) return sendFailed(sent, kLockstepPushWaitUs);
      const std::uint64_t deadline = now + (first ? secondsToUs(o_.start_s) : answer_us);
      std::uint64_t resend = now + kResendUs;
      // With faults, wait only when a complete sample went out (docs/faults.md "auv-plant").
      while (!answered_ && expecting_) {
        if (g_stop_signal != 0) return interrupted();
        now = hal::posixMonotonicNowUs();
        if (now >= deadline) break;
        // Before the controller has answered once, it may not have been listening yet: send the
        // same frames again (byte-identical; a controller that got them drops the copy).
        if (first && now >= resend) {
          const hal::PushResult r = sendSample(bus_, frames, now, kLockstepPushWaitUs);
          if (r != hal::PushResult::Accepted) return sendFailed(r, kLockstepPushWaitUs);
          resend = now + kResendUs;
          ++resends_;
        }
        std::uint64_t wait = std::min(deadline, now + kMaxWaitUs);
        if (first) wait = std::min(wait, resend);
        if (bus_.waitReadable(wait)) drain(&index);
      }
      drain(&index);
      endPeriod();
      if (!answered_ && expecting_) {
        if (first) {
          std::fprintf(stderr, "auv-plant: error: no controller answered sample 0 on %s within %.1f s\n",
                       o_.iface.c_str(), o_.start_s);
          return kExitFailed;
        }
        ++lockstep_missed_;
      }
      node_.advance();
    }
    return kExitOk;
  }

  int realtime(RealtimeStats& st) {
    // Wait for the controller's first status frame (it sends one every 100 ms from start-up).
    const std::uint64_t start_deadline = hal::posixMonotonicNowUs() + secondsToUs(o_.start_s);
    while (!saw_status_) {
      if (g_stop_signal != 0) return interrupted();
      const std::uint64_t now = hal::posixMonotonicNowUs();
      if (now >= start_deadline) {
        std::fprintf(stderr, "auv-plant: error: no controller status frame on %s within %.1f s\n",
                     o_.iface.c_str(), o_.start_s);
        return kExitFailed;
      }
      if (bus_.waitReadable(std::min(start_deadline, now + kMaxWaitUs))) drain(nullptr);
    }
    st.kernel_stamps = monitor_ != nullptr;
    const std::uint64_t t0 = hal::posixMonotonicNowUs() + period_us_;
    hal::PosixMonotonicClock clock;
    while (!node_.finished()) {
      if (g_stop_signal != 0) return interrupted();
      const auto k = static_cast<std::uint64_t>(node_.sampleIndex());
      const std::uint64_t release = t0 + k * period_us_;
      const std::uint64_t deadline = release + period_us_;
      clock.sleepUntilUs(release);  // clock_nanosleep(TIMER_ABSTIME): no drift
      const std::vector<CanFrame> frames = navFrames();
      const auto index = static_cast<std::uint16_t>(k & 0xFFFFU);
      answered_ = false;
      answer_stamp_ = 0;
      nav_stamp_ = 0;
      const std::uint64_t before_send = hal::posixMonotonicNowUs();
      const hal::PushResult pushed = sendSample(bus_, frames, before_send, kMaxWaitUs);
      if (pushed != hal::PushResult::Accepted) return sendFailed(pushed, kMaxWaitUs);
      for (;;) {
        const std::uint64_t now = hal::posixMonotonicNowUs();
        if (now >= deadline || g_stop_signal != 0) break;
        if (bus_.waitReadable(deadline)) drain(&index);
        if (monitor_ != nullptr) drainMonitor(index);
      }
      drain(&index);  // frames stamped before the deadline but not yet popped
      if (monitor_ != nullptr) drainMonitor(index);
      const std::uint64_t sent = nav_stamp_ != 0 ? nav_stamp_ : before_send;
      const bool in_time = answered_ && answer_stamp_ <= deadline;
      if (!in_time) ++st.missed;
      // A deadline missed because this process (or the VM it runs in) sent the sample late is
      // the harness's; one the controller did not answer within a period of receiving is its own.
      if (!in_time && (!answered_ || answer_stamp_ - std::min(answer_stamp_, sent) > period_us_)) {
        ++st.missed_by_controller;
      }
      st.in_time.push_back(in_time);
      st.late_us.push_back(static_cast<double>(before_send - std::min(before_send, release)));
      st.latency_us.push_back(answered_ ? static_cast<double>(answer_stamp_) - static_cast<double>(sent) : -1.0);
      if (nav_stamp_ == 0) st.kernel_stamps = false;
      endPeriod();
      node_.advance();
    }
    return kExitOk;
  }

  PlantNode& node() { return node_; }
  /// The fault metrics for the JSON line (empty without fault.* keys).
  std::string faultJson(const CaseResult& r) const { return has_faults_ ? fault_monitor_.jsonFields(r.rows) : ""; }
  long lockstepMissed() const { return lockstep_missed_; }
  long resends() const { return resends_; }

 private:
  /// This period's navigation frames after the nav-side faults. Notes the sample the controller
  /// is expected to answer in lockstep: the newest one whose four frames all went out with a
  /// valid CRC, if it is newer than the last one expected (without faults: this period's).
  std::vector<CanFrame> navFrames() {
    CanFrame frames[proto::kNavFrameCount];
    node_.sensorFrames(frames);
    std::vector<CanFrame> out;
    faults_.apply(FaultDirection::kNav, periodUs(), frames, proto::kNavFrameCount, out);
    const auto now_index = static_cast<std::uint16_t>(node_.sampleIndex() & 0xFFFF);
    expecting_ = false;
    const std::uint16_t last_expected = expected_index_;
    long best_lag = 0x8000;
    for (const CanFrame& f : out) {
      if (f.len != e2e::kProtectedLen) continue;
      const std::uint16_t idx = le::loadU16(&f.data[6]);
      const long lag = static_cast<std::uint16_t>(now_index - idx);
      const long since = static_cast<std::int16_t>(static_cast<std::uint16_t>(idx - last_expected));
      if (lag >= best_lag || (have_expected_ && since <= 0)) continue;
      unsigned ids = 0;
      for (const CanFrame& g : out) {
        proto::Message m{};
        if (g.len == e2e::kProtectedLen && le::loadU16(&g.data[6]) == idx && proto::messageForId(g.id, m) &&
            inFaultDirection(FaultDirection::kNav, g) && e2e::frameCrc(proto::info(m).data_id, g) == g.data[0])
          ids |= 1U << (g.id & 3U);
      }
      if (ids == 0xFU) {
        best_lag = lag;
        expected_index_ = idx;
        expecting_ = true;
      }
    }
    have_expected_ = have_expected_ || expecting_;
    // The supervisor's frames (arm at the start, the heartbeat) after the sample's, so that the
    // Arm finds it fresh (docs/supervision.md); never faulted.
    supervisor_.frames(periodUs(), out);
    return out;
  }

  /// End of the period: the controller's thruster frames of this period, after the command-side
  /// faults, reach the plant.
  void endPeriod() {
    std::vector<CanFrame> out;
    faults_.apply(FaultDirection::kCmd, periodUs(), sent_cmd_.data(), sent_cmd_.size(), out);
    sent_cmd_.clear();
    for (const CanFrame& f : out) (void)node_.onFrame(f);
    fault_monitor_.endPeriod(node_.sampleIndex(), node_.commandsForCurrentSample());
  }

  std::uint64_t periodUs() const { return static_cast<std::uint64_t>(node_.sampleIndex()) * period_us_; }

  /// Pops every frame waiting; with index, notes when the command set answering it completes.
  /// Thruster frames are kept for endPeriod(); the others go to the plant node at once.
  void drain(const std::uint16_t* index) {
    CanFrame f;
    for (;;) {
      const hal::PopResult r = bus_.pop(f);
      if (r == hal::PopResult::Empty) return;
      if (r != hal::PopResult::Received) {
        ++io_errors_;
        return;
      }
      if (isStandardDataFrame(f) && f.id == proto::info(proto::Message::CtrlStatus).can_id) saw_status_ = true;
      fault_monitor_.onControllerFrame(node_.sampleIndex(), f);
      if (inFaultDirection(FaultDirection::kCmd, f)) sent_cmd_.push_back(f);
      else (void)node_.onFrame(f);
      supervisor_.onFrame(f);
      if (index != nullptr && cmd_asm_.push(f) == proto::FrameStatus::Accepted) {
        proto::ThrusterCommandRaw c;
        if (cmd_asm_.popCommand(c) && c.sample_index == *index && !answered_) {
          answered_ = true;
          answer_stamp_ = f.timestamp_us;
        }
      }
    }
  }

  void drainMonitor(std::uint16_t index) {
    CanFrame f;
    while (monitor_->pop(f) == hal::PopResult::Received) {
      if (isStandardDataFrame(f) && f.len == 8 && le::loadU16(&f.data[6]) == index && nav_stamp_ == 0) {
        nav_stamp_ = f.timestamp_us;
      }
    }
  }

  int busFailed(const char* what) {
    std::fprintf(stderr, "auv-plant: error: %s on %s failed: %s\n", what, o_.iface.c_str(),
                 std::strerror(bus_.lastErrno()));
    return kExitFailed;
  }
  /// A queue that stayed full is no errno: say so instead of "failed: Success".
  int sendFailed(hal::PushResult r, std::uint64_t waited_us) {
    if (r == hal::PushResult::WouldBlock || r == hal::PushResult::DeadlinePassed) {
      std::fprintf(stderr, "auv-plant: error: send on %s: the transmit queue stayed full for %.1f s\n",
                   o_.iface.c_str(), static_cast<double>(waited_us) * 1e-6);
      return kExitFailed;
    }
    return busFailed("send");
  }
  int interrupted() {
    std::fprintf(stderr, "auv-plant: interrupted at sample %ld\n", node_.sampleIndex());
    return kExitFailed;
  }

  const Options& o_;
  PlantNode node_;
  SupervisorNode supervisor_;
  hal::SocketCanBus& bus_;
  hal::SocketCanBus* monitor_;
  std::uint64_t period_us_;
  proto::ThrusterCommandAssembler cmd_asm_;
  FaultInjector faults_;
  FaultMonitor fault_monitor_;
  bool has_faults_;
  bool expecting_ = true;
  bool have_expected_ = false;
  std::uint16_t expected_index_ = 0;
  std::vector<CanFrame> sent_cmd_;
  bool saw_status_ = false;
  bool answered_ = false;
  std::uint64_t answer_stamp_ = 0;
  std::uint64_t nav_stamp_ = 0;
  long lockstep_missed_ = 0;
  long resends_ = 0;
  long io_errors_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  const Options o = parseArgs(argc, argv);
  Scenario sc;
  std::string err;
  if (!host::loadHostScenario(o.scenario, o.rate_hz, o.duration_s, o.scalar, sc, err)) badInput(err);
  if (!makeDir(o.out_dir)) badInput("cannot create output folder '" + o.out_dir + "'");

  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  (void)sigaction(SIGINT, &sa, nullptr);
  (void)sigaction(SIGTERM, &sa, nullptr);

  hal::SocketCanBus bus;
  const hal::CanOpenResult open = bus.open(o.iface.c_str());
  if (open.status != hal::CanOpenStatus::Ok) {
    std::fprintf(stderr, "auv-plant: skip: cannot open CAN interface '%s': %s (%s: %s)\n", o.iface.c_str(),
                 hal::toString(open.status), open.step, std::strerror(open.error));
    return kExitNoInterface;
  }
  const hal::CanFilter filters[] = {
      {proto::info(proto::Message::ThrCmd01).can_id, 0x7FCU, false},   // ThrCmd01..67
      {proto::info(proto::Message::CtrlStatus).can_id, 0x7FEU, false}, // CtrlStatus, CtrlErrors
  };
  if (bus.setFilters(filters, 2) != hal::FilterResult::Ok) {
    std::fprintf(stderr, "auv-plant: error: cannot set the receive filters on %s\n", o.iface.c_str());
    return kExitFailed;
  }
  // Realtime: a second socket sees our own NavAtt frames (loopback) with the kernel's stamp.
  hal::SocketCanBus monitor;
  bool have_monitor = false;
  if (o.realtime && monitor.open(o.iface.c_str()).status == hal::CanOpenStatus::Ok) {
    const hal::CanFilter nav_att{proto::info(proto::Message::NavAtt).can_id, 0x7FFU, false};
    have_monitor = monitor.setFilters(&nav_att, 1) == hal::FilterResult::Ok;
  }

  PlantRun run(o, sc, bus, have_monitor ? &monitor : nullptr);
  RealtimeStats st;
  int rc = o.realtime ? run.realtime(st) : run.lockstep();
  const bool complete = run.node().finished();

  const CaseResult r = run.node().result(o.law, o.scalar);
  const std::string stem = o.out_dir + "/" + sc.name + "_" + lawName(o.law) + "_" + scalarName(o.scalar);
  if (!writeCsv(r, stem + ".csv")) {
    std::fprintf(stderr, "auv-plant: error: cannot write %s.csv\n", stem.c_str());
    rc = kExitFailed;
  }
  std::string extra;
  long missed = run.lockstepMissed();
  if (o.realtime) {
    missed = st.missed;
    std::vector<double> lat;
    for (double v : st.latency_us)
      if (v >= 0) lat.push_back(v);
    std::sort(lat.begin(), lat.end());
    const double med = quantile(lat, 0.5), p99 = quantile(lat, 0.99), mx = lat.empty() ? 0 : lat.back();
    double late_max = 0;
    for (double v : st.late_us) late_max = std::max(late_max, v);
    char buf[600];
    std::snprintf(buf, sizeof buf,
                  ", \"mode\": \"realtime\", \"rate_hz\": %.6g, \"samples\": %zu, \"missed_deadlines\": %ld, "
                  "\"missed_by_controller\": %ld, \"release_late_max_us\": %.1f, \"held_samples\": %u, "
                  "\"latency_median_us\": %.1f, \"latency_p99_us\": %.1f, \"latency_max_us\": %.1f, "
                  "\"latency_stamps\": \"%s\"",
                  1.0 / sc.control_period_s, st.latency_us.size(), st.missed, st.missed_by_controller, late_max,
                  run.node().missedSamples(), med, p99, mx, st.kernel_stamps ? "kernel" : "clock");
    extra = buf;
    std::fprintf(stderr,
                 "auv-plant: realtime %.6g Hz, %zu samples: %ld missed deadlines (%ld not answered within a "
                 "period of the send), latency median %.1f us, p99 %.1f us, max %.1f us (%s stamps); "
                 "samples sent up to %.1f us after their release time\n",
                 1.0 / sc.control_period_s, st.latency_us.size(), st.missed, st.missed_by_controller, med, p99,
                 mx, st.kernel_stamps ? "kernel receive" : "clock", late_max);
    std::FILE* f = std::fopen((stem + ".latency.csv").c_str(), "w");
    bool ok = f != nullptr;
    if (f != nullptr) {
      std::fprintf(f, "sample,latency_us,in_time,sent_late_us\n");
      for (std::size_t k = 0; k < st.latency_us.size(); ++k) {
        std::fprintf(f, "%zu,%.1f,%d,%.1f\n", k, st.latency_us[k], st.in_time[k] ? 1 : 0, st.late_us[k]);
      }
      ok = std::fclose(f) == 0;
    }
    if (!ok) {
      std::fprintf(stderr, "auv-plant: error: cannot write %s.latency.csv\n", stem.c_str());
      rc = kExitFailed;
    }
  } else {
    std::fprintf(stderr, "auv-plant: lockstep, %ld samples: %ld missed answers, sample 0 sent again %ld times\n",
                 run.node().sampleIndex(), missed, run.resends());
  }
  if (o.json && complete) std::printf("%s\n", caseJson(r, run.faultJson(r) + extra).c_str());
  if (r.status == RunStatus::kDiverged) {
    std::fprintf(stderr, "auv-plant: error: the plant diverged (its state became NaN or infinite); no figures\n");
    rc = kExitFailed;
  }
  if (missed > o.max_missed) {
    std::fprintf(stderr, "auv-plant: error: %ld samples missed their answer (allowed %ld)\n", missed,
                 o.max_missed);
    rc = kExitFailed;
  }
  return rc;
}
