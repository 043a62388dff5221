// SPDX-License-Identifier: Apache-2.0
// The firmware's whole control path, driven from a test bench: a navigation node encodes a raw
// sample into its four E2E-protected frames (proto::NavEncoder) on endpoint 0 of an in-memory
// bus; the ControlTask on endpoint 1 assembles them, runs the control step and sends the
// ThrCmd frames back, which a ThrusterCommandAssembler on endpoint 0 decodes. This is the one
// path from sensor frame to thruster frame that runs on the MCU.
//
// The bus has transmit FIFOs (hal::MemoryCanBus's kTxDepth): the task's push() fills its FIFO,
// as it would fill a CAN controller's mailboxes, and the replay carries the frames
// (Bus::transfer(), the wire's work) after the task returns. The measured step is then the MCU's
// work alone; the bench measures the transfer on its own (case bus.transfer).
//
// Used by the self-test images (digest of every command set, compared with the host) and by the
// benchmark images (instruction count of each step). No heap; the object is large (the task
// holds the controller, the allocator and the bus rings): give it static storage.
#pragma once

#include <cstddef>
#include <cstdint>

#include "auv/app/control_task.hpp"
#include "auv/core/protocol.hpp"
#include "auv/core/telemetry.hpp"
#include "auv/hal/memory_can.hpp"

namespace auv::selftest {

/// Runs no extra code around the step (the self-test).
struct NoMark {
  void begin() const noexcept {}
  void end() const noexcept {}
};

template <class T>
class Replay {
 public:
  /// Transmit FIFO depth: every frame the task can send between two transfers, i.e. in one
  /// onTick (a command set, a mission acknowledgement, CtrlStatus, CtrlErrors, CtrlArm and a
  /// telemetry set). A frame it cannot hold counts in the task's txFailures(), and step() and
  /// tick() then report failure.
  static constexpr std::size_t kTxDepth = 32;
  /// The one-frame messages of a tick: the mission acknowledgement, CtrlStatus, CtrlErrors,
  /// CtrlArm.
  static constexpr std::size_t kSingleFramesPerTick = 4;
  static_assert(kTxDepth >= proto::kThrusterFrameMax + kSingleFramesPerTick + proto::tlm::kFrameCount,
                "the transmit FIFO must hold one period's frames");
  using Bus = hal::MemoryCanBus<2, 8, kTxDepth>;
  static constexpr std::uint64_t kPeriodUs = app::AppDefaults::kPeriodUs;

  /// The paper's controller (NTSM-ADRDC) on the default vehicle.
  Replay() : Replay(app::withoutSupervisor(app::defaultTaskConfig<T>(LawKind::kNtsm))) {}
  /// Any configuration of the task (the self-test's second pass: another law and vehicle).
  explicit Replay(const app::TaskConfig<T>& cfg) : store_(cfg), task_(bus_.endpoint(1), store_), thr_(6) {}
  Replay(const Replay&) = delete;
  Replay& operator=(const Replay&) = delete;

  /// Starts the task at time 0. False if the task refuses its configuration.
  [[nodiscard]] bool start() { return task_.start(0); }

  /// Sends `sample` at now_us and lets the task run; `mark.begin()` / `mark.end()` bracket the
  /// task's handling of the frame that completes the sample (the control step); `wire.begin()` /
  /// `wire.end()` bracket the transfer of what the task sent while handling the frames. Then calls
  /// onTick(now_us). True if a command set came back (copied to cmd) and every frame the task
  /// sent was taken by the bus.
  template <class Mark = NoMark, class WireMark = NoMark>
  bool step(const proto::NavSampleRaw& sample, std::uint64_t now_us, proto::ThrusterCommandRaw& cmd,
            const Mark& mark = Mark{}, const WireMark& wire = WireMark{}) {
    CanFrame frames[proto::kNavFrameCount];
    nav_.encode(sample, frames);
    for (const CanFrame& f : frames) {
      if (bus_.endpoint(0).push(now_us + kPeriodUs, f) != hal::PushResult::Accepted) return false;
    }
    bus_.transfer();
    CanFrame rx;
    std::size_t n = 0;
    while (bus_.endpoint(1).pop(rx) == hal::PopResult::Received) {
      ++n;
      if (n == proto::kNavFrameCount) {
        mark.begin();
        (void)feed(rx, now_us);
        mark.end();
      } else {
        (void)feed(rx, now_us);
      }
    }
    wire.begin();
    bus_.transfer();
    wire.end();
    task_.onTick(now_us);
    return collect(cmd);
  }

  /// Housekeeping only (no sample this period): onTick(now_us), bracketed by mark. True if a
  /// command set came back (the failsafe's zero commands) and every frame sent was taken.
  template <class Mark = NoMark>
  bool tick(std::uint64_t now_us, proto::ThrusterCommandRaw& cmd, const Mark& mark = Mark{}) {
    mark.begin();
    task_.onTick(now_us);
    mark.end();
    return collect(cmd);
  }

  /// ControlTask::onFrame, kept out of line so that the stack analysis (tools/stack-usage.py)
  /// finds the task's frame handling as one function of its own.
  [[gnu::noinline]] bool feed(const CanFrame& frame, std::uint64_t now_us) {
    return task_.onFrame(frame, now_us);
  }

  app::ControlTask<T>& task() { return task_; }
  /// The task's configuration (the paper's controller and helix, the default vehicle).
  const app::TaskConfig<T>& config() const { return task_.config(); }

 private:
  bool collect(proto::ThrusterCommandRaw& cmd) {
    bus_.transfer();
    CanFrame rx;
    bool got = false;
    while (bus_.endpoint(0).pop(rx) == hal::PopResult::Received) {
      (void)thr_.push(rx);
      if (thr_.popCommand(cmd)) got = true;
    }
    return got && task_.txFailures() == 0U;
  }

  app::TaskStore<T> store_;
  Bus bus_;
  app::ControlTask<T> task_;
  proto::NavEncoder nav_;
  proto::ThrusterCommandAssembler thr_;
};

}  // namespace auv::selftest
