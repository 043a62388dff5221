// SPDX-License-Identifier: Apache-2.0
// The frames ControlTask sends (control_task.hpp, which includes this file at its end; include
// that one): thruster commands and zero sets, CtrlStatus with the "seen" fault bits,
// CtrlArm, telemetry, and the one push every frame goes out through (a missed push raises
// kTxOverflow).
#pragma once

#include "auv/app/control_task.hpp"

namespace auv::app {

template <class T>
inline void ControlTask<T>::sendTelemetry(std::uint64_t now_us) {
  last_tlm_us_ = now_us;
  telemetry_steps_ = steps_run_;
  // Frame by frame: a whole set of frames would be 240 bytes of this call's stack.
  const proto::tlm::SetRaw set = telemetrySet(ctl_, last_.reference, last_.sample_index);
  for (std::size_t slot = 0; slot < proto::tlm::kFrameCount; ++slot) {
    CanFrame f;
    tlm_enc_.encodeFrame(set, slot, f);
    (void)push(f, now_us);
  }
}

template <class T>
void ControlTask<T>::sendZero(std::uint64_t now_us) {
  last_zero_us_ = now_us;
  proto::ThrusterCommandRaw zero{};
  // Numbered as the sample the navigation is at now on our clock (the last one acted on
  // plus the periods since), so that a lockstep plant sees its sample answered; strictly
  // after the last set sent, so that a receiver (which drops a set under an index it has
  // already completed) takes every one. runStep() keeps real sets after these.
  const auto now_index = static_cast<std::uint16_t>(fresh_.lastIndex() + fresh_.periodsSinceLast(now_us));
  zero.sample_index = static_cast<std::int16_t>(static_cast<std::uint16_t>(now_index - last_sent_index_)) > 0
                            ? now_index
                            : static_cast<std::uint16_t>(last_sent_index_ + 1U);
  last_sent_index_ = zero.sample_index;
  zero.count = static_cast<std::uint8_t>(kNumThrusters);
  if (mode_ == proto::Mode::Failsafe) saturatingAdd(health_.failsafe_periods, 1U);
  sendCommands(zero, now_us);
}

template <class T>
void ControlTask<T>::sendArm(std::uint64_t now_us) {
  if (!cfg_.supervision.require_arming) return;
  last_arm_us_ = now_us;
  proto::ArmReport r;
  r.state = sup_.state();
  r.answered = sup_.answered();
  r.refusal = sup_.refusal();
  r.sequence = sup_.sequence();
  const std::uint64_t hb_age = sup_.heartbeatAgeUs(now_us) / cfg_.period_us;
  r.heartbeat_age = hb_age > 255U ? std::uint8_t{255} : static_cast<std::uint8_t>(hb_age);
  const PreArmChecks c = preArmChecks(now_us);
  r.flags = static_cast<std::uint8_t>((sup_.heartbeatLost() ? proto::armflag::kHeartbeatLost : 0U) |
                                      (c.nav_fresh ? proto::armflag::kNavFresh : 0U) |
                                      (c.config_valid ? proto::armflag::kConfigValid : 0U) |
                                      (c.mission_valid ? proto::armflag::kMissionValid : 0U));
  CanFrame f;
  arm_enc_.encode(r, f);
  (void)push(f, now_us);
}

template <class T>
void ControlTask<T>::sendCommands(const proto::ThrusterCommandRaw& cmd, std::uint64_t now_us) {
  // Frame by frame, as telemetry: no whole set of frames on the step's stack. The set is
  // read from a local copy: the frames' byte stores may alias a member, not a local, so each
  // frame would otherwise load the count and the commands again.
  const proto::ThrusterCommandRaw set = cmd;
  const std::size_t n = proto::ThrusterCommandEncoder::frameCount(set);
  const std::uint64_t deadline_us = now_us + cfg_.period_us;
  for (std::size_t i = 0; i < n; ++i) {
    CanFrame f;
    thr_enc_.encodeFrame(set, i, f);
    pushBy(f, deadline_us);
  }
}

template <class T>
void ControlTask<T>::sendStatus(std::uint64_t now_us) {
  proto::ControllerStatus st;
  st.mode = mode_;
  st.faults = faults();
  st.sample_index = last_.sample_index;
  const std::uint32_t age = fresh_.periodsSinceLast(now_us);
  st.sample_age = static_cast<std::uint8_t>(age > 255U ? 255U : age);
  CanFrame f;
  status_enc_.encodeStatus(st, f);
  last_status_us_ = now_us;
  // The "seen" flags are cleared only once a status frame carrying them has left.
  if (push(f, now_us)) {
    assembler_.clearSeen();
    health_seen_ = 0;
  }
}

template <class T>
inline bool ControlTask<T>::push(const CanFrame& f, std::uint64_t now_us) {
  return pushBy(f, now_us + cfg_.period_us);
}

template <class T>
inline bool ControlTask<T>::pushBy(const CanFrame& f, std::uint64_t deadline_us) {
  if (bus_.push(deadline_us, f) == hal::PushResult::Accepted) return true;
  ++tx_failures_;
  faults_ |= proto::fault::kTxOverflow;
  return false;
}

template <class T>
inline std::uint16_t ControlTask<T>::errorFaults() const {
  return static_cast<std::uint16_t>(assembler_.counters().seen | health_seen_);
}

}  // namespace auv::app
