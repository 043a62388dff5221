// SPDX-License-Identifier: Apache-2.0
#include "auv/core/telemetry.hpp"

namespace auv::proto::tlm {

namespace {

// The reserved minimum values stay free for "not available" (and for a future meaning in Ref).
std::int32_t wide(std::int32_t v) { return v < -kPositionRawMax ? -kPositionRawMax : v; }
std::int16_t narrow(std::int16_t v) { return v < -kSmallRawMax ? static_cast<std::int16_t>(-kSmallRawMax) : v; }

// A tool wants every set it can get: any forward counter step is taken.
constexpr std::uint8_t kReceiverMaxDelta = e2e::kCounterMax;

}  // namespace

void TelemetryEncoder::encode(const SetRaw& set, CanFrame (&frames)[kFrameCount]) noexcept {
  for (std::size_t slot = 0; slot < kFrameCount; ++slot) encodeFrame(set, slot, frames[slot]);
}

void TelemetryEncoder::encodeFrame(const SetRaw& set, std::size_t slot, CanFrame& f) noexcept {
  if (slot >= kFrameCount) slot = kFrameCount - 1U;
  const std::size_t c = slot / kPartsPerChannel;
  const std::size_t p = slot % kPartsPerChannel;
  const ChannelRaw& ch = set.ch[c];
  f = CanFrame{};
  f.id = idOf(c, static_cast<Part>(p));
  f.len = static_cast<std::uint8_t>(e2e::kProtectedLen);
  switch (static_cast<Part>(p)) {
    case Part::A:
      le::storeI32(&f.data[2], wide(ch.ref));
      le::storeI16(&f.data[6], narrow(ch.z2));
      break;
    case Part::B:
      le::storeI32(&f.data[2], wide(ch.z1));
      le::storeI16(&f.data[6], narrow(ch.z3));
      break;
    case Part::C:
      // kSigmaNone is a value of its own here, not a clamped number.
      le::storeI16(&f.data[2], ch.sigma == kSigmaNone ? kSigmaNone : narrow(ch.sigma));
      le::storeI16(&f.data[4], narrow(ch.u));
      le::storeU16(&f.data[6], set.sample_index);
      break;
  }
  e2e::protect(e2e::Config{dataIdOf(f.id), 1U}, state_[slot], f);
}

TelemetryReceiver::Result TelemetryReceiver::onFrame(const CanFrame& f) noexcept {
  if ((f.flags & (kCanFlagExtended | kCanFlagError)) != 0U || f.id < kTelemetryFirstId ||
      f.id >= kTelemetryFirstId + kFrameCount) {
    return Result::NotTelemetry;
  }
  const std::size_t slot = f.id - kTelemetryFirstId;
  const std::size_t c = slot / kPartsPerChannel;
  const auto part = static_cast<Part>(slot % kPartsPerChannel);
  e2e::CheckState st = e2e_[slot];
  if (!e2e::accepted(e2e::check(e2e::Config{dataIdOf(f.id), kReceiverMaxDelta}, st, f))) {
    ++rejected_;
    return Result::Rejected;
  }
  const std::uint8_t counter = f.data[1] & 0x0FU;
  if (mask_ != 0U && counter != counter_) {
    ++abandoned_;
    mask_ = 0;
  }
  if (mask_ == 0U) {
    counter_ = counter;
    have_index_ = false;
  }
  if (part == Part::C) {
    const std::uint16_t index = le::loadU16(&f.data[6]);
    if (have_index_ && index != partial_.sample_index) {
      ++rejected_;
      return Result::Rejected;
    }
    partial_.sample_index = index;
    have_index_ = true;
  }
  e2e_[slot] = st;
  ChannelRaw& ch = partial_.ch[c];
  switch (part) {
    case Part::A:
      ch.ref = le::loadI32(&f.data[2]);
      ch.z2 = le::loadI16(&f.data[6]);
      break;
    case Part::B:
      ch.z1 = le::loadI32(&f.data[2]);
      ch.z3 = le::loadI16(&f.data[6]);
      break;
    case Part::C:
      ch.sigma = le::loadI16(&f.data[2]);
      ch.u = le::loadI16(&f.data[4]);
      break;
  }
  mask_ = static_cast<std::uint16_t>(mask_ | (1U << slot));
  if (mask_ != (1U << kFrameCount) - 1U) return Result::Added;
  set_ = partial_;
  mask_ = 0;
  ++completed_;
  return Result::Completed;
}

}  // namespace auv::proto::tlm
