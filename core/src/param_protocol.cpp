// SPDX-License-Identifier: Apache-2.0
#include "auv/core/param_protocol.hpp"

namespace auv::proto {

namespace {

constexpr std::uint8_t kNibble = 0x0FU;
constexpr unsigned kHighNibbleShift = 4U;
constexpr std::uint32_t kMantissaMask = 0x007FFFFFU;
constexpr std::uint32_t kHiddenBit = 0x00800000U;
constexpr int kExpBias = 127;
constexpr int kMantissaBits = 23;
/// A binary32's significand has 24 bits, so a shift up to 38 keeps |raw| < 2^62.
constexpr int kMaxLeftShift = 38;

CanFrame blank(std::uint32_t can_id) {
  CanFrame f;
  f.id = can_id;
  f.len = static_cast<std::uint8_t>(e2e::kProtectedLen);
  return f;
}

void fill(CanFrame& f, std::uint8_t nibble, std::uint16_t key, std::uint32_t value_bits) {
  // The counter goes into the low nibble in protect(); the high nibble is ours.
  f.data[1] = static_cast<std::uint8_t>((nibble & kNibble) << kHighNibbleShift);
  le::storeU16(&f.data[2], key);
  le::storeU32(&f.data[4], value_bits);
}

/// Index (0-based) of the highest set bit of v > 0.
int highestBit(std::uint64_t v) {
  int p = 0;
  while (v > 1U) {
    v >>= 1U;
    ++p;
  }
  return p;
}

}  // namespace

void ParamRequestEncoder::encode(const ParamRequest& req, CanFrame& frame) noexcept {
  frame = blank(kParamReqCanId);
  fill(frame, req.op, req.key, req.value_bits);
  e2e::protect(e2e::Config{kParamReqDataId, 1U}, state_, frame);
}

FrameStatus ParamRequestDecoder::push(const CanFrame& frame, ParamRequest& out) noexcept {
  if (frame.id != kParamReqCanId || (frame.flags & (kCanFlagExtended | kCanFlagError)) != 0U) {
    return FrameStatus::NotHandled;
  }
  const FrameStatus st =
      fromE2e(e2e::check(e2e::Config{kParamReqDataId, kParamReqMaxDeltaCounter}, state_, frame));
  if (st != FrameStatus::Accepted) {
    countError(counters_, st);
    return st;
  }
  out.op = static_cast<std::uint8_t>(frame.data[1] >> kHighNibbleShift);
  out.key = le::loadU16(&frame.data[2]);
  out.value_bits = le::loadU32(&frame.data[4]);
  return FrameStatus::Accepted;
}

void ParamAckEncoder::encode(const ParamAck& ack, CanFrame& frame) noexcept {
  const auto r = static_cast<std::uint8_t>(ack.reason);
  frame = blank(kParamAckCanId);
  fill(frame, r > kParamReasonMax ? static_cast<std::uint8_t>(ParamReason::BadRequest) : r, ack.key,
       ack.value_bits);
  e2e::protect(e2e::Config{kParamAckDataId, 1U}, state_, frame);
}

FrameStatus ParamAckDecoder::push(const CanFrame& frame, ParamAck& out) noexcept {
  if (frame.id != kParamAckCanId || (frame.flags & (kCanFlagExtended | kCanFlagError)) != 0U) {
    return FrameStatus::NotHandled;
  }
  // Checked against a copy: a frame dropped for its range leaves no trace in the sequence.
  e2e::CheckState seq = state_;
  FrameStatus st = fromE2e(e2e::check(e2e::Config{kParamAckDataId, max_delta_counter_}, seq, frame));
  if (st == FrameStatus::Skipped) state_ = seq;
  if (st == FrameStatus::Accepted && (frame.data[1] >> kHighNibbleShift) > kParamReasonMax) {
    st = FrameStatus::OutOfRange;
  }
  if (st != FrameStatus::Accepted) {
    countError(counters_, st);
    return st;
  }
  state_ = seq;
  out.reason = static_cast<ParamReason>(frame.data[1] >> kHighNibbleShift);
  out.key = le::loadU16(&frame.data[2]);
  out.value_bits = le::loadU32(&frame.data[4]);
  return FrameStatus::Accepted;
}

WireStatus wireToScaled(std::uint32_t bits, int frac_bits, std::int64_t& raw) noexcept {
  const int e = static_cast<int>((bits >> 23U) & 0xFFU);
  if (e == 0xFF) return WireStatus::NotFinite;
  const bool negative = (bits & 0x80000000U) != 0U;
  const std::uint32_t m = bits & kMantissaMask;
  // Normal: (hidden bit | m) * 2^(e - 150); subnormal: m * 2^(-149), i.e. exponent field 1.
  const std::uint64_t sig = e == 0 ? m : (m | kHiddenBit);
  const int shift = (e == 0 ? 1 : e) - kExpBias - kMantissaBits + frac_bits;
  std::uint64_t mag = 0;
  WireStatus st = WireStatus::Exact;
  if (shift >= 0) {
    if (sig != 0U && shift > kMaxLeftShift) return WireStatus::TooLarge;
    mag = sig << static_cast<unsigned>(shift);
  } else {
    const int n = -shift;
    if (n > 25) {
      // sig < 2^24: the value is below half an LSB.
      mag = 0;
      if (sig != 0U) st = WireStatus::Rounded;
    } else {
      const std::uint64_t half = std::uint64_t{1} << static_cast<unsigned>(n - 1);
      const std::uint64_t rem = sig & ((std::uint64_t{1} << static_cast<unsigned>(n)) - 1U);
      mag = (sig + half) >> static_cast<unsigned>(n);  // ties away from zero on the magnitude
      if (rem != 0U) st = WireStatus::Rounded;
    }
  }
  raw = negative ? -static_cast<std::int64_t>(mag) : static_cast<std::int64_t>(mag);
  return st;
}

std::uint32_t scaledToWire(std::int64_t raw, int frac_bits, WireStatus& status) noexcept {
  status = WireStatus::Exact;
  if (raw == 0) return 0U;
  const std::uint32_t sign = raw < 0 ? 0x80000000U : 0U;
  std::uint64_t mag = raw < 0 ? 0U - static_cast<std::uint64_t>(raw) : static_cast<std::uint64_t>(raw);
  int p = highestBit(mag);
  std::uint64_t sig = 0;
  if (p <= kMantissaBits) {
    sig = mag << static_cast<unsigned>(kMantissaBits - p);
  } else {
    const auto n = static_cast<unsigned>(p - kMantissaBits);
    const std::uint64_t half = std::uint64_t{1} << (n - 1U);
    const std::uint64_t rem = mag & ((std::uint64_t{1} << n) - 1U);
    sig = mag >> n;
    // Nearest, ties to even: binary32's own rule, so a host's float() of the value agrees.
    if (rem > half || (rem == half && (sig & 1U) != 0U)) ++sig;
    if (sig == (std::uint64_t{1} << 24U)) {
      sig >>= 1U;
      ++p;
    }
    if (rem != 0U) status = WireStatus::Rounded;
  }
  // value = sig * 2^(p - 23 - frac_bits); p <= 62 and frac_bits <= 30 keep it normal and finite.
  const auto exponent = static_cast<std::uint32_t>(p + kExpBias - frac_bits);
  return sign | (exponent << 23U) | (static_cast<std::uint32_t>(sig) & kMantissaMask);
}

}  // namespace auv::proto
