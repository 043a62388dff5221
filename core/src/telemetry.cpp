// SPDX-License-Identifier: Apache-2.0
#include "auv/core/telemetry.hpp"

namespace auv::proto::tlm {

namespace {

void putI32(CanFrame& f, std::size_t at, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  for (std::size_t i = 0; i < 4U; ++i) f.data[at + i] = static_cast<std::uint8_t>(u >> (8U * i));
}
void putI16(CanFrame& f, std::size_t at, std::int16_t v) {
  const auto u = static_cast<std::uint16_t>(v);
  f.data[at] = static_cast<std::uint8_t>(u);
  f.data[at + 1U] = static_cast<std::uint8_t>(u >> 8U);
}
std::int32_t getI32(const CanFrame& f, std::size_t at) {
  std::uint32_t u = 0;
  for (std::size_t i = 0; i < 4U; ++i) u |= std::uint32_t{f.data[at + i]} << (8U * i);
  return static_cast<std::int32_t>(u);
}
std::uint16_t getU16(const CanFrame& f, std::size_t at) {
  return static_cast<std::uint16_t>(f.data[at] | (f.data[at + 1U] << 8U));
}
std::int16_t getI16(const CanFrame& f, std::size_t at) { return static_cast<std::int16_t>(getU16(f, at)); }

// The reserved minimum values stay free for "not available" (and for a future meaning in Ref).
std::int32_t wide(std::int32_t v) { return v < -kPositionRawMax ? -kPositionRawMax : v; }
std::int16_t narrow(std::int16_t v) { return v < -kSmallRawMax ? static_cast<std::int16_t>(-kSmallRawMax) : v; }

// A tool wants every set it can get: any forward counter step is taken.
constexpr std::uint8_t kReceiverMaxDelta = e2e::kCounterMax;

}  // namespace

void TelemetryEncoder::encode(const SetRaw& set, CanFrame (&frames)[kFrameCount]) noexcept {
  for (std::size_t c = 0; c < kChannels; ++c) {
    const ChannelRaw& ch = set.ch[c];
    for (std::size_t p = 0; p < kPartsPerChannel; ++p) {
      const std::size_t slot = c * kPartsPerChannel + p;
      CanFrame& f = frames[slot];
      f = CanFrame{};
      f.id = idOf(c, static_cast<Part>(p));
      f.len = static_cast<std::uint8_t>(e2e::kProtectedLen);
      switch (static_cast<Part>(p)) {
        case Part::A:
          putI32(f, 2U, wide(ch.ref));
          putI16(f, 6U, narrow(ch.z2));
          break;
        case Part::B:
          putI32(f, 2U, wide(ch.z1));
          putI16(f, 6U, narrow(ch.z3));
          break;
        case Part::C:
          // kSigmaNone is a value of its own here, not a clamped number.
          putI16(f, 2U, ch.sigma == kSigmaNone ? kSigmaNone : narrow(ch.sigma));
          putI16(f, 4U, narrow(ch.u));
          putI16(f, 6U, static_cast<std::int16_t>(set.sample_index));
          break;
      }
      e2e::protect(e2e::Config{dataIdOf(f.id), 1U}, state_[slot], f);
    }
  }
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
    const std::uint16_t index = getU16(f, 6U);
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
      ch.ref = getI32(f, 2U);
      ch.z2 = getI16(f, 6U);
      break;
    case Part::B:
      ch.z1 = getI32(f, 2U);
      ch.z3 = getI16(f, 6U);
      break;
    case Part::C:
      ch.sigma = getI16(f, 2U);
      ch.u = getI16(f, 4U);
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
