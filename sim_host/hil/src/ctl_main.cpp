// SPDX-License-Identifier: Apache-2.0
// auv-ctl: the vehicle's controller as a Linux process on a SocketCAN interface. The firmware's
// ControlTask, unchanged, between the SocketCAN port and the POSIX clock: wait for a frame or
// the next deadline, feed the frames, tick.
//
// Host-only wiring: the controller side of a scenario is read with the host simulator's
// scenario parser (auv_sim); an MCU image links neither.
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "auv/sim/cli.hpp"
#include "auv/sim/lockstep_push_bus.hpp"
#include "auv/app/control_task.hpp"
#include "auv/app/lockstep.hpp"
#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/hal/posix_clock.hpp"
#include "auv/hal/socketcan.hpp"
#include "auv/host/scenario_cli.hpp"
#include "auv/sim/run.hpp"
#include "auv/sim/task_config.hpp"

namespace {

using namespace auv;

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitNoInterface = 77;
// Longest single wait: signals are noticed within this (the port's waits retry on EINTR).
constexpr std::uint64_t kMaxWaitUs = 100000;

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void onSignal(int sig) { g_stop_signal = sig; }

void usage(std::FILE* f) {
  std::fprintf(f, R"(usage: auv-ctl --can IFACE [options]

Runs the vehicle's control task (the firmware's ControlTask) on a SocketCAN interface: receives
the navigation frames, runs one control step per complete sample and sends the thruster
commands and the status frames.

options:
  --can IFACE              SocketCAN interface (vcan0, can0, ...); required
  --scalar double|float|fixed  controller scalar (default double; fixed = Q16.16)
  --controller ntsm|ladrc|pid  control law (default ntsm)
  --scenario FILE          controller side of a scenario: reference, tuning, period, limits
                           (default: the built-in defaults, the paper's undisturbed case)
  --rate-hz N              control rate, overrides the scenario's period
  --mode lockstep|realtime lockstep (default): time is the sample's own index times the period,
                           from the frames, so a run is deterministic; realtime: the POSIX
                           monotonic clock, and the sensor timeout is real
  --duration S             stop after S seconds of wall-clock time
  --idle-timeout S         stop when no navigation frame came for S seconds after the first
                           (default 2)
  --start-timeout S        fail when no navigation frame came within S seconds (default 60)
  --quiet                  no summary on stderr
  -h, --help               this text

It stops cleanly on SIGINT or SIGTERM, after --duration, or when the plant has gone quiet.
exit status: 0 stopped as above; 1 a run-time failure (nothing received, bus error);
2 bad input (including a non-regular scenario file or a value the --scalar cannot hold,
docs/configuration.md); 77 the interface cannot be opened (the message says why).
)");
}

[[noreturn]] void badInput(const std::string& msg) {
  std::fprintf(stderr, "auv-ctl: error: %s\n", msg.c_str());
  std::exit(kExitBadInput);
}

struct Options {
  std::string iface;
  sim::ScalarKind scalar = sim::ScalarKind::kDouble;
  LawKind law = LawKind::kNtsm;
  std::string scenario;
  double rate_hz = 0;
  bool realtime = false;
  double duration_s = 0;
  double idle_s = 2;
  double start_s = 60;
  bool quiet = false;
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
    } else if (a == "--scalar") {
      o.scalar = arg.scalar();
    } else if (a == "--controller") {
      o.law = arg.law();
    } else if (a == "--scenario") {
      o.scenario = arg.value("--scenario");
    } else if (a == "--rate-hz") {
      o.rate_hz = arg.positive("--rate-hz");
    } else if (a == "--mode") {
      const std::string v = arg.value("--mode");
      if (v == "lockstep") o.realtime = false;
      else if (v == "realtime") o.realtime = true;
      else badInput("--mode must be lockstep or realtime, not '" + v + "'");
    } else if (a == "--duration") {
      o.duration_s = arg.positive("--duration");
    } else if (a == "--idle-timeout") {
      o.idle_s = arg.positive("--idle-timeout");
    } else if (a == "--start-timeout") {
      o.start_s = arg.positive("--start-timeout");
    } else if (a == "--quiet") {
      o.quiet = true;
    } else {
      badInput("unknown argument '" + a + "' (see --help)");
    }
  }
  if (o.iface.empty()) badInput("--can IFACE is required (see --help)");
  return o;
}

std::uint64_t secondsToUs(double s) { return static_cast<std::uint64_t>(s * 1e6 + 0.5); }

const char* modeName(proto::Mode m) {
  switch (m) {
    case proto::Mode::Init: return "Init";
    case proto::Mode::Running: return "Running";
    case proto::Mode::Failsafe: return "Failsafe";
    case proto::Mode::Stopped: return "Stopped";
  }
  return "?";
}

template <class T>
int run(const Options& o, const sim::Scenario& sc) {
  hal::SocketCanBus bus;
  const hal::CanOpenResult open = bus.open(o.iface.c_str());
  if (open.status != hal::CanOpenStatus::Ok) {
    std::fprintf(stderr, "auv-ctl: skip: cannot open CAN interface '%s': %s (%s: %s)\n",
                 o.iface.c_str(), hal::toString(open.status), open.step, std::strerror(open.error));
    return kExitNoInterface;
  }
  hal::PosixMonotonicClock clock;
  const app::TaskConfig<T> cfg = sim::taskConfigFromScenario<T>(sc, o.law);
  sim::LockstepPushBus lockstep_bus(bus);
  app::TaskStore<T> store(cfg);
  app::ControlTask<T> task(o.realtime ? static_cast<hal::ICanBus&>(bus) : lockstep_bus, store);
  const std::uint64_t t0 = clock.nowUs();
  if (!task.start(o.realtime ? t0 : 0)) {
    std::fprintf(stderr, "auv-ctl: error: the control task did not start (vehicle description or "
                         "bus filters rejected)\n");
    return kExitFailed;
  }
  app::LockstepFeeder<T> feeder(task, cfg.period_us);

  const std::uint64_t end_us = o.duration_s > 0 ? t0 + secondsToUs(o.duration_s) : ~0ULL;
  const std::uint64_t idle_us = secondsToUs(o.idle_s);
  const std::uint64_t start_deadline_us = t0 + secondsToUs(o.start_s);
  std::uint64_t next_tick_us = t0 + cfg.period_us;
  std::uint64_t last_rx_us = 0;
  std::uint64_t frames = 0, io_errors = 0, overruns = 0;
  int consecutive_io_errors = 0;
  int rc = kExitOk;
  const char* why = "";

  while (true) {
    const std::uint64_t now = clock.nowUs();
    if (g_stop_signal != 0) {
      why = g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM";
      break;
    }
    if (now >= end_us) {
      why = "--duration reached";
      break;
    }
    if (last_rx_us == 0 && now >= start_deadline_us) {
      std::fprintf(stderr, "auv-ctl: error: no navigation frame on %s within %.1f s\n", o.iface.c_str(),
                   o.start_s);
      rc = kExitFailed;
      why = "nothing received";
      break;
    }
    if (last_rx_us != 0 && now - last_rx_us >= idle_us) {
      why = "the plant went quiet";
      break;
    }
    std::uint64_t deadline = now + kMaxWaitUs;
    if (o.realtime && next_tick_us < deadline) deadline = next_tick_us;
    if (bus.waitReadable(deadline)) {
      CanFrame f;
      for (;;) {
        const hal::PopResult r = bus.pop(f);
        if (r == hal::PopResult::Empty) break;
        if (r != hal::PopResult::Received) {
          ++io_errors;
          if (++consecutive_io_errors > 100) {
            std::fprintf(stderr, "auv-ctl: error: %s keeps failing: %s\n", o.iface.c_str(),
                         std::strerror(bus.lastErrno()));
            rc = kExitFailed;
            break;
          }
          continue;
        }
        consecutive_io_errors = 0;
        ++frames;
        if ((f.flags & kCanFlagError) == 0U) last_rx_us = clock.nowUs();
        if (o.realtime) {
          (void)task.onFrame(f, clock.nowUs());
        } else {
          (void)feeder.feed(f);
        }
      }
      if (rc != kExitOk) break;
    }
    if (o.realtime) {
      const std::uint64_t t = clock.nowUs();
      if (t >= next_tick_us) {
        task.onTick(t);
        next_tick_us += cfg.period_us;
        if (next_tick_us <= t) {  // fell behind by a whole period: skip, do not burst
          ++overruns;
          next_tick_us = t + cfg.period_us;
        }
      }
    }
  }
  if (!o.realtime) feeder.finish();

  if (!o.quiet) {
    const proto::ErrorCounters& c = task.counters();
    std::fprintf(stderr,
                 "auv-ctl: %s (%s), %s %s/%s on %s: %u steps, last sample %u, mode %s, faults 0x%03X, "
                 "frames %llu, rx errors crc %u counter %u length %u range %u mismatch %u "
                 "incomplete %u, tx failures %u (interface queue full %u times), io errors %llu, "
                 "tick overruns %llu\n",
                 rc == kExitOk ? "stopped" : "failed", why, o.realtime ? "realtime" : "lockstep",
                 sim::lawName(o.law), sim::scalarName(o.scalar), o.iface.c_str(), task.stepsRun(),
                 static_cast<unsigned>(task.lastStep().sample_index), modeName(task.mode()),
                 static_cast<unsigned>(task.faults()), static_cast<unsigned long long>(frames),
                 c.crc, c.counter, c.length, c.range, c.mismatch, c.incomplete, task.txFailures(),
                 bus.stats().tx_would_block,
                 static_cast<unsigned long long>(io_errors), static_cast<unsigned long long>(overruns));
  }
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parseArgs(argc, argv);
  sim::Scenario sc;
  std::string err;
  if (!host::loadHostScenario(o.scenario, o.rate_hz, 0, o.scalar, sc, err)) badInput(err);

  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a wait returns (and retries) so the loop sees the flag
  (void)sigaction(SIGINT, &sa, nullptr);
  (void)sigaction(SIGTERM, &sa, nullptr);

  switch (o.scalar) {
    case sim::ScalarKind::kFloat: return run<float>(o, sc);
    case sim::ScalarKind::kFixed: return run<Q16_16>(o, sc);
    case sim::ScalarKind::kDouble: break;
  }
  return run<double>(o, sc);
}
