// SPDX-License-Identifier: Apache-2.0
// The simulator's supervisor (the mission computer's part of SupCmd, docs/supervision.md): it
// arms the controller at the start and sends the heartbeat, so every scenario flies through the
// same arming path as a vehicle. Shared by auv-sim (in-memory bus) and auv-plant (SocketCAN).
//
// Per control instant, after that instant's navigation frames (so that the Arm finds a fresh
// sample and the first command answers sample 0 at t = 0): frames(now_us) gives the frames due.
// In the first instant: the scenario's mission (mission_plan.hpp) as MisData frames, its start
// command for step 0, and the Arm (scenario key supervisor.arm); then a heartbeat every
// kHeartbeatPeriodUs until supervisor.heartbeat_end_s. The controller answers each MisData
// transfer on MisAck (fed through onFrame()): a Resend sends the frames again from the one
// asked for, in the next instant; a Rejected mission is reported (missionRejected()) and the
// run goes on disarmed, as a vehicle would stay. An Arm the controller refuses (CtrlArm,
// fed through onFrame()) is sent again, with a new sequence number, in the next heartbeat,
// until it is accepted once; after that the supervisor never arms again by itself.
// Host code.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "auv/core/can_frame.hpp"
#include "auv/core/mission_transfer.hpp"
#include "auv/core/protocol_sup.hpp"
#include "auv/sim/mission_plan.hpp"
#include "auv/sim/scenario.hpp"

namespace auv::sim {

struct SupervisorPlan {
  mission::MissionRaw mission{};         ///< uploaded at the start when count > 0
  std::uint8_t mission_id = 1;
  bool arm = true;                       ///< arm at the start (scenario supervisor.arm)
  std::uint64_t heartbeat_end_us = ~0ULL;  ///< no SupCmd from this time on (never by default)
};

class SupervisorNode {
 public:
  /// The DBC cycle time of SupCmd (GenMsgCycleTime 100 ms).
  static constexpr std::uint64_t kHeartbeatPeriodUs = 100000;

  explicit SupervisorNode(const SupervisorPlan& plan) : plan_(plan) {
    uploading_ = plan_.mission.count > 0U && mission_tx_.begin(plan_.mission_id, plan_.mission);
  }

  /// Appends the frames due at now_us (call once per control instant, in order).
  void frames(std::uint64_t now_us, std::vector<CanFrame>& out) {
    if (now_us >= plan_.heartbeat_end_us) return;
    CanFrame m;
    while (uploading_ && mission_tx_.next(m)) out.push_back(m);
    if (uploading_ && !start_sent_) {
      mission_tx_.encodeStart(mission::StartCommand{plan_.mission_id, 0}, m);
      out.push_back(m);
      start_sent_ = true;
    }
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

  /// A frame the controller sent; CtrlArm and MisAck answers are read, everything else ignored.
  void onFrame(const CanFrame& f) {
    mission::MissionAck a;
    if (ack_rx_.push(f) == mission::MisAckReceiver::Result::Taken && ack_rx_.popAck(a)) onMissionAck(a);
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
  /// The controller rejected the mission or its start: the MisAck code (mission_plan.hpp's
  /// missionCodeName()), else 0.
  std::uint8_t missionRejected() const { return rejected_code_; }
  bool missionStarted() const { return mission_started_; }
  bool haveReport() const { return have_report_; }
  const proto::ArmReport& lastReport() const { return last_; }

 private:
  void onMissionAck(const mission::MissionAck& a) {
    if (a.mission_id != plan_.mission_id) return;
    if (a.status == mission::AckStatus::Started) mission_started_ = true;
    // Frames were lost: they go again, and the start after them (the one sent meanwhile is
    // answered UnknownMission, which is then no verdict on the mission).
    if (a.status == mission::AckStatus::Resend) start_sent_ = false;
    const bool stale_start = a.code == static_cast<std::uint8_t>(mission::TransferError::UnknownMission) && !start_sent_;
    if (a.status == mission::AckStatus::Rejected && !stale_start) {
      rejected_code_ = a.code;
      uploading_ = false;
    }
    (void)mission_tx_.onAck(a);  // a Resend moves the sender back to the frame asked for
  }

  SupervisorPlan plan_;
  mission::MissionSender mission_tx_;
  mission::MisAckReceiver ack_rx_;
  bool uploading_ = false;
  bool start_sent_ = false;
  bool mission_started_ = false;
  std::uint8_t rejected_code_ = 0;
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
  // The scenario parser accepted the mission, so it fits the wire.
  (void)mission::toRaw(missionOf(sc), p.mission);
  p.arm = sc.supervisor_arm;
  const double end_us = std::round(sc.supervisor_heartbeat_end_s * 1e6);
  p.heartbeat_end_us = end_us >= 1.8e19 ? ~0ULL : static_cast<std::uint64_t>(end_us);
  return p;
}

}  // namespace auv::sim
