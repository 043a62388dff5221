// SPDX-License-Identifier: Apache-2.0
#include "auv/core/e2e.hpp"

namespace auv::e2e {
namespace {

using detail::crcUpdate;

/// The frame's CRC from the register after the data id (detail::crcSeedOf()).
std::uint8_t frameCrcFrom(std::uint8_t seed, const CanFrame& frame) noexcept {
  std::uint8_t crc = seed;
  for (std::size_t i = 1; i < kProtectedLen; ++i) {
    crc = crcUpdate(crc, frame.data[i]);
  }
  return static_cast<std::uint8_t>(crc ^ kCrcXorOut);
}

}  // namespace

std::uint8_t crc8SaeJ1850(const std::uint8_t* data, std::size_t n) noexcept {
  std::uint8_t crc = kCrcInit;
  for (std::size_t i = 0; i < n; ++i) {
    crc = crcUpdate(crc, data[i]);
  }
  return static_cast<std::uint8_t>(crc ^ kCrcXorOut);
}

std::uint8_t frameCrc(std::uint16_t data_id, const CanFrame& frame) noexcept {
  return frameCrcFrom(detail::crcSeedOf(data_id), frame);
}

namespace {
/// Forward step from a to b modulo the counter modulo, 0..14.
unsigned counterStep(std::uint8_t a, std::uint8_t b) {
  return (static_cast<unsigned>(b) + kCounterModulo - static_cast<unsigned>(a)) % kCounterModulo;
}
}  // namespace

void protect(const Config& config, ProtectState& state, CanFrame& frame) noexcept {
  const std::uint8_t counter = state.counter <= kCounterMax ? state.counter : 0U;
  frame.len = static_cast<std::uint8_t>(kProtectedLen);
  frame.data[1] = static_cast<std::uint8_t>((frame.data[1] & 0xF0U) | counter);
  frame.data[0] = frameCrcFrom(config.crcSeed(), frame);
  // counter <= kCounterMax here: one compare instead of a division by the modulo.
  state.counter = counter < kCounterMax ? static_cast<std::uint8_t>(counter + 1U) : std::uint8_t{0};
}

Status check(const Config& config, CheckState& state, const CanFrame& frame) noexcept {
  if (frame.len != kProtectedLen || (frame.flags & (kCanFlagRemote | kCanFlagError)) != 0U) {
    return Status::WrongLength;
  }
  if (frameCrcFrom(config.crcSeed(), frame) != frame.data[0]) {
    return Status::BadCrc;
  }
  const std::uint8_t counter = static_cast<std::uint8_t>(frame.data[1] & 0x0FU);
  if (counter > kCounterMax) {
    return Status::BadCounter;
  }
  if (!state.synced) {
    state.synced = true;
    state.last_counter = counter;
    state.have_candidate = false;
    return Status::Initial;
  }
  unsigned max_delta = config.max_delta_counter;
  if (max_delta == 0U) max_delta = 1U;
  if (max_delta > kCounterMax) max_delta = kCounterMax;
  const unsigned delta = counterStep(state.last_counter, counter);
  if (delta == 0U) {
    return Status::Repeated;
  }
  if (delta <= max_delta) {
    state.last_counter = counter;
    state.have_candidate = false;
    return delta == 1U ? Status::Ok : Status::OkSomeLost;
  }
  // Out of sequence. Moving the sequence to this frame would make a single late or replayed
  // frame cost the good frame after it; only a second frame in sequence with it resyncs.
  if (state.have_candidate) {
    const unsigned from_candidate = counterStep(state.candidate, counter);
    if (from_candidate != 0U && from_candidate <= max_delta) {
      state.last_counter = counter;
      state.have_candidate = false;
      return Status::Initial;
    }
  }
  state.candidate = counter;
  state.have_candidate = true;
  return Status::Skipped;
}
}  // namespace auv::e2e
