// SPDX-License-Identifier: Apache-2.0
// auv-replay: feeds a recorded candump log to the controller offline and reproduces its
// thruster commands. The firmware's ControlTask runs over the in-memory bus on lockstep time
// taken from the frames (auv/app/lockstep.hpp, the rules auv-ctl --mode lockstep follows), so
// a lockstep run's commands come out bit for bit, E2E counters and CRCs included.
//
// Host-only wiring (reads a log file; links the host scenario parser).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "auv/sim/cli.hpp"
#include "auv/app/control_task.hpp"
#include "auv/app/lockstep.hpp"
#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/hal/memory_can.hpp"
#include "auv/host/candump.hpp"
#include "auv/host/scenario_cli.hpp"
#include "auv/sim/fault.hpp"
#include "auv/sim/input_file.hpp"
#include "auv/sim/run.hpp"
#include "auv/sim/task_config.hpp"

namespace {

using namespace auv;

constexpr int kExitOk = 0;
constexpr int kExitMismatch = 1;
constexpr int kExitBadInput = 2;
/// Input bounds: a candump -L line is at most about 60 bytes (CAN 2.0 frames); a log of a
/// 100 s run at 20 Hz is about 1 MB.
constexpr std::size_t kMaxLogLineBytes = 256;
constexpr long kMaxLogBytes = 1L << 30;
constexpr std::size_t kMaxReported = 10;

void usage(std::FILE* f) {
  std::fprintf(f, R"(usage: auv-replay --log CANDUMP_LOG [options]

Replays the navigation frames of a candump -L log (as recorded by `candump -L IFACE`) into the
controller, offline, on lockstep time from the frames' sample indices, and prints the thruster
command frames it produces as candump lines; with --expect-commands it compares them instead
with the ThrCmd frames in the log, in order and byte for byte.

With fault.* keys in the scenario (docs/faults.md) it runs auv-sim's loop period by period on
the log's lockstep time, injecting those faults between the log's frames and the controller;
a log of `auv-sim --log` with the same scenario then replays bit for bit. Without
--expect-commands it also prints the commands after command-side faults ("replay-faulted").

options:
  --log FILE               candump -L log (a regular file, lines up to 256 bytes); required
  --scalar double|float|fixed  controller scalar (default double; fixed = Q16.16)
  --controller ntsm|ladrc|pid  control law (default ntsm)
  --scenario FILE          the scenario the controller ran with (default: built-in defaults)
  --rate-hz N              control rate, overrides the scenario's period
  --iface NAME             use only the log's lines of this interface (default: all)
  --expect-commands        compare with the log's thruster commands; report mismatches
  -h, --help               this text

exit status: 0 replayed (with --expect-commands: identical, and at least one command set);
1 the commands differ or the control task did not start; 2 bad input (unreadable,
non-regular or malformed log or scenario, a scenario value the --scalar cannot hold
(docs/configuration.md), bad option).
)");
}

[[noreturn]] void badInput(const std::string& msg) {
  std::fprintf(stderr, "auv-replay: error: %s\n", msg.c_str());
  std::exit(kExitBadInput);
}

struct Options {
  std::string log, scenario, iface;
  sim::ScalarKind scalar = sim::ScalarKind::kDouble;
  LawKind law = LawKind::kNtsm;
  double rate_hz = 0;
  bool expect = false;
};

bool isThrCmd(const CanFrame& f) {
  return isStandardDataFrame(f) && f.id >= proto::info(proto::Message::ThrCmd01).can_id &&
         f.id <= proto::info(proto::Message::ThrCmd67).can_id;
}

/// Frames the controller sends: never fed back to it.
bool fromController(const CanFrame& f) {
  return isThrCmd(f) || (isStandardDataFrame(f) && (f.id == proto::info(proto::Message::CtrlStatus).can_id ||
                                                    f.id == proto::info(proto::Message::CtrlErrors).can_id ||
                                                    f.id == proto::info(proto::Message::CtrlArm).can_id));
}

/// "ID#DATA" of a frame, as candump writes it.
std::string hexOf(const CanFrame& f) {
  std::string s = host::formatCandumpLine(0, "-", f);
  s = s.substr(s.rfind(' ') + 1);
  if (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

template <class T>
int run(const Options& o, const sim::Scenario& sc, const std::vector<host::CandumpLine>& lines) {
  hal::MemoryCanBus<2, 64> bus;
  hal::ICanBus& nav_port = bus.endpoint(0);
  hal::ICanBus& ctl_port = bus.endpoint(1);
  const app::TaskConfig<T> cfg = sim::taskConfigFromScenario<T>(sc, o.law);
  app::TaskStore<T> store(cfg);
  app::ControlTask<T> task(ctl_port, store);
  if (!task.start(0)) {
    std::fprintf(stderr, "auv-replay: error: the control task did not start with this scenario\n");
    return kExitMismatch;
  }
  app::LockstepFeeder<T> feeder(task, cfg.period_us);

  std::vector<CanFrame> expected;
  std::vector<CanFrame> produced;
  std::size_t fed = 0;
  auto pushLogged = [&](const CanFrame& f) {
    ++fed;
    if ((f.flags & kCanFlagError) != 0U) {
      bus.endpoint(1).injectErrorFrame(f.id);
    } else if (nav_port.push(~0ULL, f) != hal::PushResult::Accepted) {
      badInput("a frame of the log is not a valid CAN frame: " + hexOf(f));
    }
  };
  if (!sc.faults.empty()) {
    // Faults (docs/faults.md): the run loop of auv-sim, period by period on the log's lockstep
    // time, with the scenario's faults between the log's frames and the controller, and on the
    // commands it produces. The thruster frames compared or printed are the controller's, before
    // command-side faults, as auv-sim --log records them; the faulted ones go to the
    // "replay-faulted" lines.
    sim::FaultInjector faults(sc.faults, cfg.period_us);
    app::LockstepTime time(cfg.period_us);
    std::vector<std::vector<CanFrame>> periods;
    for (const host::CandumpLine& l : lines) {
      if (fromController(l.frame)) {
        if (isThrCmd(l.frame)) expected.push_back(l.frame);
        continue;
      }
      (void)time.observe(l.frame);
      if (periods.size() <= time.step()) periods.resize(time.step() + 1);
      periods[time.step()].push_back(l.frame);
    }
    std::vector<CanFrame> nav, sent, cmd;
    for (std::size_t k = 0; k < periods.size(); ++k) {
      const std::uint64_t now_us = k * cfg.period_us;
      nav.clear();
      std::vector<CanFrame> own, others;
      for (const CanFrame& f : periods[k]) (sim::inFaultDirection(sim::FaultDirection::kNav, f) ? own : others).push_back(f);
      faults.apply(sim::FaultDirection::kNav, now_us, own.data(), own.size(), nav);
      // The supervisor's frames after the period's navigation frames, as auv-sim sends them.
      nav.insert(nav.end(), others.begin(), others.end());
      for (const CanFrame& f : nav) pushLogged(f);
      CanFrame f;
      while (ctl_port.pop(f) == hal::PopResult::Received) (void)task.onFrame(f, now_us);
      task.onTick(now_us);
      sent.clear();
      while (nav_port.pop(f) == hal::PopResult::Received)
        if (isThrCmd(f)) sent.push_back(f);
      produced.insert(produced.end(), sent.begin(), sent.end());
      cmd.clear();
      faults.apply(sim::FaultDirection::kCmd, now_us, sent.data(), sent.size(), cmd);
      if (!o.expect)
        for (const CanFrame& c : cmd) std::fputs(host::formatCandumpLine(now_us, "replay-faulted", c).c_str(), stdout);
    }
  } else {
    auto drain = [&] {
      CanFrame f;
      while (ctl_port.pop(f) == hal::PopResult::Received) feeder.feed(f);
      while (nav_port.pop(f) == hal::PopResult::Received) {
        if (isThrCmd(f)) produced.push_back(f);
      }
    };
    for (const host::CandumpLine& l : lines) {
      const CanFrame& f = l.frame;
      if (fromController(f)) {
        if (isThrCmd(f)) expected.push_back(f);
        continue;
      }
      pushLogged(f);
      drain();
    }
    feeder.finish();
    drain();
  }

  if (!o.expect) {
    for (const CanFrame& f : produced) std::fputs(host::formatCandumpLine(0, "replay", f).c_str(), stdout);
    std::fprintf(stderr, "auv-replay: fed %zu frames, %u steps, %zu thruster frames produced\n", fed,
                 task.stepsRun(), produced.size());
    return kExitOk;
  }
  std::size_t mismatches = 0;
  const std::size_t n = expected.size() < produced.size() ? expected.size() : produced.size();
  for (std::size_t i = 0; i < n; ++i) {
    const CanFrame& e = expected[i];
    const CanFrame& p = produced[i];
    bool same = e.id == p.id && e.len == p.len && e.flags == p.flags;
    for (std::size_t b = 0; same && b < e.len; ++b) same = e.data[b] == p.data[b];
    if (!same) {
      if (mismatches < kMaxReported) {
        std::fprintf(stderr, "auv-replay: mismatch at thruster frame %zu (sample %u): log %s, replay %s\n",
                     i, static_cast<unsigned>(le::loadU16(&e.data[6])), hexOf(e).c_str(), hexOf(p).c_str());
      }
      ++mismatches;
    }
  }
  if (expected.size() != produced.size()) {
    std::fprintf(stderr, "auv-replay: the log holds %zu thruster frames, the replay produced %zu\n",
                 expected.size(), produced.size());
  }
  const bool ok = mismatches == 0 && expected.size() == produced.size() && !expected.empty();
  if (expected.empty()) std::fprintf(stderr, "auv-replay: the log holds no thruster commands\n");
  std::printf("auv-replay: %s: %zu frames fed, %u steps, %zu/%zu thruster frames compared, %zu "
              "mismatches: %s\n",
              o.log.c_str(), fed, task.stepsRun(), n, expected.size(), mismatches,
              ok ? "identical" : "DIFFERENT");
  return ok ? kExitOk : kExitMismatch;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const sim::ArgCursor arg{argc, argv, i, badInput};
    if (a == "-h" || a == "--help") {
      usage(stdout);
      return kExitOk;
    } else if (a == "--log") {
      o.log = arg.value("--log");
    } else if (a == "--scenario") {
      o.scenario = arg.value("--scenario");
    } else if (a == "--iface") {
      o.iface = arg.value("--iface");
    } else if (a == "--scalar") {
      o.scalar = arg.scalar();
    } else if (a == "--controller") {
      o.law = arg.law();
    } else if (a == "--rate-hz") {
      o.rate_hz = arg.positive("--rate-hz");
    } else if (a == "--expect-commands") {
      o.expect = true;
    } else {
      badInput("unknown argument '" + a + "' (see --help)");
    }
  }
  if (o.log.empty()) badInput("--log CANDUMP_LOG is required (see --help)");
  sim::Scenario sc;
  std::string err;
  if (!host::loadHostScenario(o.scenario, o.rate_hz, 0, o.scalar, sc, err)) badInput(err);

  std::FILE* log = sim::openInputFile(o.log, kMaxLogBytes, "candump log", err);
  if (log == nullptr) badInput(err);
  sim::LineReader in(log, kMaxLogLineBytes);
  std::vector<host::CandumpLine> lines;
  std::string text;
  for (long no = 1;; ++no) {
    const sim::LineReader::Result got = in.next(text);
    if (got == sim::LineReader::Result::kEnd) break;
    if (got == sim::LineReader::Result::kTooLong)
      badInput(o.log + ":" + std::to_string(no) + ": line longer than " +
               std::to_string(kMaxLogLineBytes) + " bytes (not a candump -L log)");
    if (got == sim::LineReader::Result::kReadError) badInput(o.log + ": cannot read candump log");
    if (text.rfind("DROPCOUNT", 0) == 0) {  // candump -d: the recorder lost frames
      badInput(o.log + ":" + std::to_string(no) + ": the log is incomplete: " + text);
    }
    host::CandumpLine l;
    std::string why;
    switch (host::parseCandumpLine(text, l, why)) {
      case host::CandumpParse::Ok:
        if (o.iface.empty() || l.iface == o.iface) lines.push_back(l);
        break;
      case host::CandumpParse::Blank:
        break;
      case host::CandumpParse::Unsupported:
      case host::CandumpParse::Malformed:
        badInput(o.log + ":" + std::to_string(no) + ": " + why);
    }
  }
  switch (o.scalar) {
    case sim::ScalarKind::kFloat: return run<float>(o, sc, lines);
    case sim::ScalarKind::kFixed: return run<Q16_16>(o, sc, lines);
    case sim::ScalarKind::kDouble: break;
  }
  return run<double>(o, sc, lines);
}
