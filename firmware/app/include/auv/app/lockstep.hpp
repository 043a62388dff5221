// SPDX-License-Identifier: Apache-2.0
// Lockstep time for the controller: the time of a navigation sample is its own index times the
// control period, taken from the frames themselves, so that a run gives the same thruster
// commands whatever the wall clock, the scheduler or the bus latency do. Shared by auv-ctl
// (live, over SocketCAN), auv-replay (offline, from a candump log) and the R5F image (auv-fw, in
// the loop): all feed ControlTask the same (frame, now_us) sequence and the same onTick() calls
// for the same input frames.
//
// Rules:
//   - Only a navigation frame (NavPosX..NavAtt) whose E2E CRC is valid moves time; its sample
//     index is unwrapped (16-bit sequence arithmetic) and time never goes back: a frame of an
//     older sample, or a corrupted one, is fed at the current time (the task drops it).
//   - Before the first such frame, time is 0 (ControlTask::start(0)); the first one sets time
//     to its own sample without ticking time 0.
//   - onTick(t) is called once per lockstep time t: right after the step that t's sample ran
//     (the order auv-sim uses in-process: the sample's frames, then onTick), or, if no step ran
//     at t, when the first frame of a later time arrives (before that frame is fed), and at
//     finish(). Out of Running (a failsafe) it is also called after every frame, at the
//     frame's time: ticks are idempotent within a period, and the failsafe's zero set leaves
//     now, not when the next sample begins.
// Firmware-grade: no heap, no clock, no I/O (the caller owns the bus and the task).
#pragma once

#include <cstdint>

#include "auv/app/control_task.hpp"
#include "auv/core/can_frame.hpp"
#include "auv/core/e2e.hpp"
#include "auv/core/protocol.hpp"

namespace auv::app {

class LockstepTime {
 public:
  explicit LockstepTime(std::uint32_t period_us) : period_us_(period_us) {}

  /// True if f is a navigation frame with a valid CRC; it then moves time to its sample when
  /// that sample is newer. Other frames change nothing.
  bool observe(const CanFrame& f) {
    proto::Message m{};
    if (!isStandardDataFrame(f) || f.len != e2e::kProtectedLen || !proto::messageForId(f.id, m)) return false;
    if (m != proto::Message::NavPosX && m != proto::Message::NavPosY &&
        m != proto::Message::NavDepth && m != proto::Message::NavAtt) {
      return false;
    }
    if (e2e::frameCrc(proto::info(m).data_id, f) != f.data[0]) return false;
    const std::uint16_t index = le::loadU16(&f.data[6]);
    if (!started_) {
      started_ = true;
      step_ = index;
    } else {
      const auto d = static_cast<std::int16_t>(static_cast<std::uint16_t>(index - last_index_));
      if (d <= 0) return true;
      step_ += static_cast<std::uint64_t>(d);
    }
    last_index_ = index;
    return true;
  }

  bool started() const { return started_; }
  /// Unwrapped index of the newest sample seen (0 before the first).
  std::uint64_t step() const { return step_; }
  std::uint64_t nowUs() const { return step_ * period_us_; }

 private:
  std::uint32_t period_us_;
  std::uint64_t step_ = 0;
  std::uint16_t last_index_ = 0;
  bool started_ = false;
};

/// Feeds received frames to a ControlTask on lockstep time (the rules above).
template <class T>
class LockstepFeeder {
 public:
  LockstepFeeder(ControlTask<T>& task, std::uint32_t period_us) : task_(task), time_(period_us) {}

  /// Feeds one received frame. Returns true if it completed a sample and a step ran.
  bool feed(const CanFrame& f) {
    const std::uint64_t before = time_.nowUs();
    const bool was_started = time_.started();
    (void)time_.observe(f);
    if (time_.nowUs() != before) {
      if (!ticked_ && was_started) {
        call_us_ = before;
        task_.onTick(before);
      }
      ticked_ = false;
    }
    call_us_ = time_.nowUs();
    const bool stepped = task_.onFrame(f, call_us_);
    // Out of Running (a failsafe, e.g. for a stuck source) no step answers the sample: the tick
    // sends the period's zero set now, as auv-sim's loop does, instead of when the next sample
    // begins (a lockstep plant waits for an answer before it sends that one). Ticks are
    // idempotent within a period.
    if (stepped || task_.mode() == proto::Mode::Failsafe) {
      task_.onTick(call_us_);
      ticked_ = true;
    }
    return stepped;
  }

  /// Ticks the current time if it has not been ticked (end of input).
  void finish() {
    call_us_ = time_.nowUs();
    if (!ticked_) task_.onTick(call_us_);
    ticked_ = true;
  }

  const LockstepTime& time() const { return time_; }
  /// now_us of the task call in progress (or of the last one): the time base of the deadlines
  /// the task passes to its bus during that call.
  const std::uint64_t& callTimeUs() const { return call_us_; }

 private:
  ControlTask<T>& task_;
  LockstepTime time_;
  std::uint64_t call_us_ = 0;
  bool ticked_ = false;
};

}  // namespace auv::app
