// SPDX-License-Identifier: Apache-2.0
#include "auv/core/protocol_sup.hpp"

namespace auv::proto {
namespace {

CanFrame blank(Message m) {
  CanFrame f;
  f.id = info(m).can_id;
  f.len = static_cast<std::uint8_t>(e2e::kProtectedLen);
  return f;
}

/// Our message m as a standard data frame (extended and error frames are never ours).
bool isOurs(const CanFrame& f, Message m) {
  return (f.flags & (kCanFlagExtended | kCanFlagError)) == 0U && f.id == info(m).can_id;
}

/// E2E check against a copy of the live state; the caller commits it only for a frame it takes
/// (a frame dropped by the range check leaves no trace), except that a Skipped frame becomes the
/// resync candidate as for every other receiver.
FrameStatus checkE2e(Message m, std::uint8_t max_delta, e2e::CheckState& live, e2e::CheckState& seq,
                     const CanFrame& f, ErrorCounters& counters) {
  seq = live;
  const FrameStatus st = fromE2e(e2e::check(e2e::Config{info(m).data_id, max_delta}, seq, f));
  if (st != FrameStatus::Accepted) {
    if (st == FrameStatus::Skipped) live = seq;
    countError(counters, st);
  }
  return st;
}

}  // namespace

void SupCmdEncoder::encode(const SupervisorCommand& cmd, CanFrame& f) noexcept {
  f = blank(Message::SupCmd);
  const auto c = static_cast<std::uint8_t>(cmd.command);
  f.data[2] = c <= kSupCommandMax ? c : static_cast<std::uint8_t>(SupCommand::None);
  f.data[3] = cmd.sequence;
  e2e::protect(e2e::Config{info(Message::SupCmd).data_id, 1U}, state_, f);
}

FrameStatus SupCmdReceiver::push(const CanFrame& f) noexcept {
  if (!isOurs(f, Message::SupCmd)) return FrameStatus::NotHandled;
  e2e::CheckState seq;
  const FrameStatus st = checkE2e(Message::SupCmd, kSupMaxDeltaCounter, e2e_, seq, f, counters_);
  if (st != FrameStatus::Accepted) return st;
  const auto c = static_cast<std::uint8_t>(f.data[2] & 0x0FU);  // bits 4..7 reserved, ignored
  if (c > kSupCommandMax) {
    countError(counters_, FrameStatus::OutOfRange);
    return FrameStatus::OutOfRange;
  }
  e2e_ = seq;
  latest_.command = static_cast<SupCommand>(c);
  latest_.sequence = f.data[3];
  fresh_ = true;
  return FrameStatus::Accepted;
}

bool SupCmdReceiver::pop(SupervisorCommand& out) noexcept {
  if (!fresh_) return false;
  out = latest_;
  fresh_ = false;
  return true;
}

void SupCmdReceiver::reset() noexcept {
  e2e_ = e2e::CheckState{};
  fresh_ = false;
}

void CtrlArmEncoder::encode(const ArmReport& r, CanFrame& f) noexcept {
  f = blank(Message::CtrlArm);
  const auto s = static_cast<std::uint8_t>(r.state);
  const auto c = static_cast<std::uint8_t>(r.answered);
  const auto why = static_cast<std::uint8_t>(r.refusal);
  const std::uint8_t state = s <= kArmStateMax ? s : static_cast<std::uint8_t>(ArmState::Failsafe);
  const std::uint8_t cmd = c <= kSupCommandMax ? c : static_cast<std::uint8_t>(SupCommand::None);
  f.data[2] = static_cast<std::uint8_t>(state | (cmd << 4U));
  f.data[3] = why <= kArmRefusalMax ? why : static_cast<std::uint8_t>(ArmRefusal::None);
  f.data[4] = r.sequence;
  f.data[5] = r.heartbeat_age;
  f.data[6] = static_cast<std::uint8_t>(r.flags & armflag::kDefinedMask);
  e2e::protect(e2e::Config{info(Message::CtrlArm).data_id, 1U}, state_, f);
}

FrameStatus CtrlArmReceiver::push(const CanFrame& f) noexcept {
  if (!isOurs(f, Message::CtrlArm)) return FrameStatus::NotHandled;
  e2e::CheckState seq;
  const FrameStatus st = checkE2e(Message::CtrlArm, max_delta_counter_, e2e_, seq, f, counters_);
  if (st != FrameStatus::Accepted) return st;
  const auto state = static_cast<std::uint8_t>(f.data[2] & 0x0FU);
  const auto cmd = static_cast<std::uint8_t>(f.data[2] >> 4U);
  if (state > kArmStateMax || cmd > kSupCommandMax || f.data[3] > kArmRefusalMax) {
    countError(counters_, FrameStatus::OutOfRange);
    return FrameStatus::OutOfRange;
  }
  e2e_ = seq;
  latest_.state = static_cast<ArmState>(state);
  latest_.answered = static_cast<SupCommand>(cmd);
  latest_.refusal = static_cast<ArmRefusal>(f.data[3]);
  latest_.sequence = f.data[4];
  latest_.heartbeat_age = f.data[5];
  latest_.flags = static_cast<std::uint8_t>(f.data[6] & armflag::kDefinedMask);
  fresh_ = true;
  return FrameStatus::Accepted;
}

bool CtrlArmReceiver::pop(ArmReport& out) noexcept {
  if (!fresh_) return false;
  out = latest_;
  fresh_ = false;
  return true;
}

void CtrlArmReceiver::reset() noexcept {
  e2e_ = e2e::CheckState{};
  fresh_ = false;
}

}  // namespace auv::proto
