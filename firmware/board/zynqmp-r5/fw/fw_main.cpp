// SPDX-License-Identifier: Apache-2.0
// auv-fw: the vehicle's control task (the firmware's ControlTask, the same as in auv-ctl,
// auv-sim and the MPS2 images) on the Cortex-R5F of the ZynqMP RPU, talking on CAN0 (the CANPS
// driver, hal/canps) and timed by the board's polled TTC clock. Its configuration is compiled in
// (kLaw and app::defaultTaskConfig: the default vehicle, the paper's helix, and the supervisor's
// arming and mission upload required, as auv-ctl runs it; auv-plant's simulated supervisor arms
// it and uploads the helix).
//
// Main loop: poll the bus (waitReadable up to the next deadline), feed every frame, and
//   - lockstep (AUV_FW_LOCKSTEP=1, the default): time is each navigation sample's own index times
//     the period (auv/app/lockstep.hpp, as auv-ctl --mode lockstep), so the commands do not
//     depend on the emulator's speed; the task's push deadlines are decided on that time too
//     (LockstepDeadlineBus);
//   - realtime (AUV_FW_LOCKSTEP=0): frames on the board clock, onTick() every period.
// It ends (for tests and FIL runs; a flight image would not) when no navigation frame came
// within kStartTimeoutUs of start (exit 1), or when the bus went quiet for kIdleTimeoutUs after
// traffic (exit 0), printing a one-line summary. The CAN controller failing to start is exit 3.
#include <cstdint>

#include "auv/app/control_task.hpp"
#include "auv/app/lockstep.hpp"
#include "auv/app/task_config.hpp"
#include "auv/board/zynqmp_r5.hpp"
#include "auv/hal/board.hpp"
#include "auv/hal/canps.hpp"
#include "auv/hal/console.hpp"

#ifndef AUV_FW_LOCKSTEP
#define AUV_FW_LOCKSTEP 1
#endif

namespace {

using namespace auv;
using Scalar = float;

/// The compiled-in configuration: the paper's NTSM-ADRDC law (AUV_FW_LAW_LADRC=1: LADRC).
#if defined(AUV_FW_LAW_LADRC) && AUV_FW_LAW_LADRC
constexpr LawKind kLaw = LawKind::kLadrc;
constexpr const char* kLawName = "ladrc";
#else
constexpr LawKind kLaw = LawKind::kNtsm;
constexpr const char* kLawName = "ntsm";
#endif
/// Give up if no navigation frame arrives within this time of start-up (the plant is started
/// separately; nested under TCG the boot alone takes up to 10 s).
constexpr std::uint64_t kStartTimeoutUs = 120000000U;
/// End the run once the bus has been quiet this long after traffic (auv-ctl's --idle).
constexpr std::uint64_t kIdleTimeoutUs = 5000000U;
/// Longest single wait on the bus, so that the time-outs above are checked.
constexpr std::uint64_t kMaxWaitUs = 100000U;
constexpr int kExitNothingReceived = 1;
constexpr int kExitCanInit = 3;

app::TaskConfig<Scalar> fwConfig() { return app::defaultTaskConfig<Scalar>(kLaw); }

/// The task's deadlines are on the task's time (lockstep: the sample's own). A deadline is only
/// checked on entry (ICanBus), so this decides it on that time, as the in-process bus does
/// (passed: task now > deadline), and hands the port a deadline it cannot miss. Re-basing the
/// slack onto the board clock instead failed a push in a FIL run: under nested TCG the emulated
/// clock can jump by more than the slack (one period) between two reads.
class LockstepDeadlineBus final : public hal::ICanBus {
 public:
  explicit LockstepDeadlineBus(hal::ICanBus& inner) : inner_(inner) {}
  ~LockstepDeadlineBus() = default;
  void setTaskNow(const std::uint64_t* task_now_us) { task_now_us_ = task_now_us; }

  hal::PushResult push(std::uint64_t deadline_us, const CanFrame& f) noexcept override {
    const std::uint64_t task_now = task_now_us_ != nullptr ? *task_now_us_ : 0U;
    if (task_now > deadline_us) return hal::PushResult::DeadlinePassed;
    return inner_.push(kNoDeadlineUs, f);
  }
  hal::PopResult pop(CanFrame& out) noexcept override { return inner_.pop(out); }
  hal::FilterResult setFilters(const hal::CanFilter* f, std::size_t n) noexcept override { return inner_.setFilters(f, n); }
  bool waitReadable(std::uint64_t deadline_us) noexcept override { return inner_.waitReadable(deadline_us); }
  bool waitWritable(std::uint64_t deadline_us) noexcept override { return inner_.waitWritable(deadline_us); }
  hal::CanBusStats stats() const noexcept override { return inner_.stats(); }

 private:
  static constexpr std::uint64_t kNoDeadlineUs = ~0ULL;
  hal::ICanBus& inner_;
  const std::uint64_t* task_now_us_ = nullptr;
};

hal::IMonotonicClock& g_clock = board::boardClock();
hal::CanpsBus<hal::CanpsMmio> g_can(hal::CanpsMmio(board::kCan0Base), g_clock);
LockstepDeadlineBus g_lockstep_bus(g_can);
app::TaskStore<Scalar> g_store(fwConfig());
app::ControlTask<Scalar> g_task(AUV_FW_LOCKSTEP != 0 ? static_cast<hal::ICanBus&>(g_lockstep_bus) : g_can, g_store);
app::LockstepFeeder<Scalar> g_feeder(g_task, fwConfig().period_us);

void printSummary(const char* why, std::uint64_t frames, std::uint64_t errors) {
  using namespace hal;
  const CanBusStats s = g_can.stats();
  const CanpsErrorCounters c = g_can.errorCounters();
  consolePrint("auv-fw: stopped (");
  consolePrint(why);
  consolePrint("): steps ");
  consoleWriteDec(g_task.stepsRun());
  consolePrint(", frames in ");
  consoleWriteDec(static_cast<std::int64_t>(frames));
  consolePrint(", error frames ");
  consoleWriteDec(static_cast<std::int64_t>(errors));
  consolePrint(", tx ");
  consoleWriteDec(s.tx_frames);
  consolePrint(", tx would-block ");
  consoleWriteDec(s.tx_would_block);
  consolePrint(", rx dropped ");
  consoleWriteDec(s.rx_dropped);
  consolePrint(", tx failures ");
  consoleWriteDec(g_task.txFailures());
  consolePrint(", tec ");
  consoleWriteDec(c.tec);
  consolePrint(", rec ");
  consoleWriteDec(c.rec);
  consolePrint(", bus-off ");
  consoleWriteDec(g_can.busOffCount());
  consolePrint(", faults ");
  consoleWriteHex(g_task.faults());
  consolePrint(", stack ");
  consoleWriteDec(boardStackUsedBytes());
  consolePrint(" of ");
  consoleWriteDec(boardStackSizeBytes());
  consolePrint(" B\n");
}

}  // namespace

int main() {
  using namespace hal;
  boardInit();
  consolePrint("auv-fw on ");
  consolePrint(boardName());
  consolePrint(": ControlTask<float> ");
  consolePrint(kLawName);
  consolePrint(AUV_FW_LOCKSTEP != 0 ? ", lockstep, CAN0" : ", realtime, CAN0");
  consolePrint(kCanpsBuildPacking == CanpsPacking::Qemu72 ? " (QEMU 7.2 packing)\n" : "\n");
  if (g_can.init() != CanpsInitResult::Ok) {
    consolePrint("auv-fw: error: CAN0 did not start\n");
    return kExitCanInit;
  }
  const std::uint64_t t0 = g_clock.nowUs();
  const bool lockstep = AUV_FW_LOCKSTEP != 0;
  if (!g_task.start(lockstep ? 0U : t0)) {
    consolePrint("auv-fw: error: the control task did not start (configuration or filters rejected)\n");
    return kExitNothingReceived;
  }
  g_lockstep_bus.setTaskNow(&g_feeder.callTimeUs());
  consolePrint("auv-fw: ready\n");

  const std::uint32_t period_us = fwConfig().period_us;
  std::uint64_t next_tick_us = t0 + period_us;
  std::uint64_t last_rx_us = 0;
  std::uint64_t frames = 0;
  std::uint64_t errors = 0;
  for (;;) {
    const std::uint64_t now = g_clock.nowUs();
    if (last_rx_us == 0U && now - t0 >= kStartTimeoutUs) {
      consolePrint("auv-fw: error: no navigation frame on CAN0\n");
      printSummary("nothing received", frames, errors);
      return kExitNothingReceived;
    }
    if (last_rx_us != 0U && now - last_rx_us >= kIdleTimeoutUs) break;
    std::uint64_t deadline = now + kMaxWaitUs;
    if (!lockstep && next_tick_us < deadline) deadline = next_tick_us;
    if (g_can.waitReadable(deadline)) {
      CanFrame f;
      while (g_can.pop(f) == PopResult::Received) {
        ++frames;
        if ((f.flags & kCanFlagError) != 0U) {
          ++errors;
          continue;
        }
        last_rx_us = g_clock.nowUs();
        if (lockstep) {
          (void)g_feeder.feed(f);
        } else {
          (void)g_task.onFrame(f, last_rx_us);
        }
      }
    }
    if (!lockstep) {
      const std::uint64_t t = g_clock.nowUs();
      if (t >= next_tick_us) {
        g_task.onTick(t);
        next_tick_us += period_us;
        if (next_tick_us <= t) next_tick_us = t + period_us;  // fell behind: skip, do not burst
      }
    }
  }
  if (lockstep) g_feeder.finish();
  printSummary("the bus went quiet", frames, errors);
  return 0;
}
