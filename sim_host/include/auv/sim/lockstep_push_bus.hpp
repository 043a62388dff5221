// SPDX-License-Identifier: Apache-2.0
// The bus auv-ctl gives the control task in lockstep mode: a port whose push() waits, within a
// wall-clock bound, for room in the interface queue instead of refusing the frame.
//
// In lockstep the task's time is the sample's own (index x period), and so are the deadlines it
// pushes with; they say nothing about the wall clock. The plant waits for every answer, so a
// frame is late only if it never goes. A host that stalls the process between two clock readings
// (a loaded machine, a descheduled VM) or a queue that is full for a moment must not cost a
// command, and must not raise kTxOverflow. So push() ignores the task's deadline and gives each
// frame kLockstepPushWaitUs of the port's clock from the call (hal::pushUntil), as auv-plant
// gives its own lockstep frames. Only a port that takes nothing for that long refuses it
// (WouldBlock, or the port's own error), and the task counts the refusal as on a vehicle.
// Host-only: it blocks.
#pragma once

#include <cstdint>

#include "auv/hal/can.hpp"
#include "auv/hal/posix_clock.hpp"
#include "auv/sim/forwarding_bus.hpp"

namespace auv::sim {

/// Wall time one frame may wait for room in the transmit queue in lockstep, where no deadline is
/// real, in auv-ctl and auv-plant alike: a VM starved of CPU (HIL under TCG on a loaded machine;
/// docs/faults.md saw sends time out after 100 ms at a load of 10 on 2 cores) drains the queue
/// slowly, and the run must wait for it, not fail. Only a bus that takes nothing for this long
/// fails a send.
inline constexpr std::uint64_t kLockstepPushWaitUs = 10000000;

class LockstepPushBus final : public ForwardingCanBus {
 public:
  explicit LockstepPushBus(hal::ICanBus& inner) : ForwardingCanBus(inner) {}
  ~LockstepPushBus() = default;

  /// deadline_us (the task's, on the sample's time) is not used; see above.
  hal::PushResult push(std::uint64_t /*deadline_us*/, const CanFrame& f) noexcept override {
    return hal::pushUntil(inner(), hal::posixMonotonicNowUs() + kLockstepPushWaitUs, f);
  }
};

}  // namespace auv::sim
