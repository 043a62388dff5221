// SPDX-License-Identifier: Apache-2.0
// The control task's mission: the MisData receiver, the mission in force and its start
// (auv/core/mission_transfer.hpp for the transfer, auv/core/mission.hpp for the reference;
// docs/missions.md for the protocol as the supervisor sees it).
//
// Contract with the control task (the caller):
//   * onFrame(frame, flying, now_us, ack): every MisData frame (other ids: false, nothing
//     done). A completed transfer is converted, validated and loaded (all or nothing); a start
//     command naming the loaded mission starts it. Returns true when ack holds a MisAck to send
//     now (the receiver's Resend / Rejected, or the answer to a mission or a start).
//   * poll(now_us, ack): time passes (resend requests, the transfer timeout); same return.
//   * flying: the task is armed or holding. A mission or a start command that completes while
//     flying is refused (Rejected, TransferError::WhileFlying) and the mission in force is
//     kept: the reference of a flying vehicle never jumps to another mission's. Frames of a
//     transfer are still taken while flying, so a mission can be sent ahead and is answered
//     once it is complete.
//   * ready(): a mission is loaded and started: the pre-arm check "a valid mission".
//   * reference(step): r, rd, rdd at the task's step count (steps since the accepted Arm, on
//     the controller's clock): the mission's step (step - start_step); before the start step,
//     the mission's reference at its time 0.
// A newly loaded mission is not started: the supervisor starts it (again) with its id.
//
// No heap, no exceptions, no clock; every call is O(payload) at most.
#pragma once

#include <cstdint>

#include "auv/core/mission.hpp"
#include "auv/core/mission_transfer.hpp"

namespace auv::app {

template <class T>
class MissionLink {
 public:
  using Coef = typename Math<T>::Coef;

  /// period_s: the control period, for the mission's time of a step.
  explicit MissionLink(Coef period_s) noexcept : traj_(period_s) {}

  static bool handles(std::uint32_t can_id) { return can_id == mission::kMisDataCanId; }

  [[nodiscard]] bool onFrame(const CanFrame& frame, bool flying, std::uint64_t now_us, CanFrame& ack) noexcept {
    if (!handles(frame.id)) return false;
    (void)rx_.push(frame, now_us);
    mission::MissionAck a;
    mission::StartCommand start;
    std::uint8_t id = 0;
    if (rx_.popMission(raw_, id)) {
      a = flying ? refused(id) : load(id);
    } else if (rx_.popStart(start)) {
      a = flying ? refused(start.mission_id) : startMission(start);
    } else if (!rx_.popAck(a)) {
      return false;
    }
    encoder_.encode(a, ack);
    return true;
  }

  [[nodiscard]] bool poll(std::uint64_t now_us, CanFrame& ack) noexcept {
    rx_.poll(now_us);
    mission::MissionAck a;
    if (!rx_.popAck(a)) return false;
    encoder_.encode(a, ack);
    return true;
  }

  bool ready() const noexcept { return traj_.loaded() && started_; }
  bool loaded() const noexcept { return traj_.loaded(); }
  std::uint8_t missionId() const noexcept { return id_; }
  std::uint32_t startStep() const noexcept { return start_step_; }
  const mission::MissionTrajectory<T>& trajectory() const noexcept { return traj_; }
  const mission::TransferCounters& counters() const noexcept { return rx_.counters(); }

  ReferenceSample<T> reference(std::uint32_t step) const noexcept {
    // Steps before the start give k < 0: the mission's time 0.
    const std::int64_t k = static_cast<std::int64_t>(step) - static_cast<std::int64_t>(start_step_);
    return traj_.sampleStep(static_cast<std::int32_t>(k < INT32_MIN ? INT32_MIN : (k > INT32_MAX ? INT32_MAX : k)));
  }

 private:
  mission::MissionAck load(std::uint8_t id) noexcept {
    const mission::MissionAck a = mission::answerMission(raw_, id, traj_, scratch_);
    if (a.status == mission::AckStatus::Accepted) {
      id_ = id;
      started_ = false;
    }
    return a;
  }

  mission::MissionAck startMission(const mission::StartCommand& s) noexcept {
    const mission::MissionAck a = mission::answerStart(s, traj_.loaded(), id_);
    if (a.status == mission::AckStatus::Started) {
      started_ = true;
      start_step_ = s.start_step;
    }
    return a;
  }

  static mission::MissionAck refused(std::uint8_t id) noexcept {
    mission::MissionAck a;
    a.mission_id = id;
    a.status = mission::AckStatus::Rejected;
    a.code = static_cast<std::uint8_t>(mission::TransferError::WhileFlying);
    return a;
  }

  mission::MissionReceiver rx_;
  mission::MisAckEncoder encoder_;
  mission::MissionTrajectory<T> traj_;
  mission::Mission<T> scratch_;  ///< answerMission()'s working memory (kept off the stack)
  mission::MissionRaw raw_{};
  std::uint8_t id_ = 0;
  std::uint32_t start_step_ = 0;
  bool started_ = false;
};

}  // namespace auv::app
