// SPDX-License-Identifier: Apache-2.0
// The simulator's supervisor (the mission computer's part of SupCmd, docs/supervision.md): it
// arms the controller at the start and sends the heartbeat, so every scenario flies through the
// same arming path as a vehicle. Shared by auv-sim (in-memory bus) and auv-plant (SocketCAN).
//
// Per control instant, after that instant's navigation frames (so that the Arm finds a fresh
// sample and the first command answers sample 0 at t = 0): frames(now_us) gives the SupCmd
// frames due, the Arm in the first one (scenario key supervisor.arm), then a heartbeat every
// kHeartbeatPeriodUs until supervisor.heartbeat_end_s. An Arm the controller refuses (CtrlArm,
// fed through onFrame()) is sent again, with a new sequence number, in the next heartbeat,
// until it is accepted once; after that the supervisor never arms again by itself.
// Host code.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "auv/core/can_frame.hpp"
#include "auv/core/protocol_sup.hpp"
#include "auv/sim/scenario.hpp"

namespace auv::sim {

struct SupervisorPlan {
  bool arm = true;                       ///< arm at the start (scenario supervisor.arm)
  std::uint64_t heartbeat_end_us = ~0ULL;  ///< no SupCmd from this time on (never by default)
};

class SupervisorNode {
 public:
  /// The DBC cycle time of SupCmd (GenMsgCycleTime 100 ms).
  static constexpr std::uint64_t kHeartbeatPeriodUs = 100000;

  explicit SupervisorNode(const SupervisorPlan& plan) : plan_(plan) {}

  /// Appends the SupCmd frames due at now_us (call once per control instant, in order).
  void frames(std::uint64_t now_us, std::vector<CanFrame>& out) {
    if (now_us >= plan_.heartbeat_end_us) return;
    if (started_ && now_us < next_us_) return;
    proto::SupervisorCommand c;
    if (plan_.arm && !accepted_ && (!started_ || refused_)) {
      c.command = proto::SupCommand::Arm;
      c.sequence = ++sequence_;
      refused_ = false;
    } else {
      c.sequence = sequence_;  // heartbeat only: a command repeated would change nothing
    }
    started_ = true;
    next_us_ = now_us + kHeartbeatPeriodUs;
    CanFrame f;
    enc_.encode(c, f);
    out.push_back(f);
  }

  /// A frame the controller sent; CtrlArm answers are read, everything else ignored.
  void onFrame(const CanFrame& f) {
    if (rx_.push(f) != proto::FrameStatus::Accepted) return;
    proto::ArmReport r;
    if (!rx_.pop(r)) return;
    last_ = r;
    have_report_ = true;
    if (r.answered != proto::SupCommand::Arm || r.sequence != sequence_) return;
    if (r.refusal == proto::ArmRefusal::None) accepted_ = true;
    else if (!accepted_) refused_ = true;
  }

  bool armAccepted() const { return accepted_; }
  bool haveReport() const { return have_report_; }
  const proto::ArmReport& lastReport() const { return last_; }

 private:
  SupervisorPlan plan_;
  proto::SupCmdEncoder enc_;
  proto::CtrlArmReceiver rx_{proto::kSupMaxDeltaCounter};
  proto::ArmReport last_{};
  std::uint64_t next_us_ = 0;
  std::uint8_t sequence_ = 0;
  bool started_ = false;
  bool accepted_ = false;
  bool refused_ = false;
  bool have_report_ = false;
};


/// The simulated supervisor of a scenario (supervisor_node.hpp).
inline SupervisorPlan supervisorPlanOf(const Scenario& sc) {
  SupervisorPlan p;
  p.arm = sc.supervisor_arm;
  const double end_us = std::round(sc.supervisor_heartbeat_end_s * 1e6);
  p.heartbeat_end_us = end_us >= 1.8e19 ? ~0ULL : static_cast<std::uint64_t>(end_us);
  return p;
}

}  // namespace auv::sim
