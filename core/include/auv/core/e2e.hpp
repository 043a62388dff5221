// SPDX-License-Identifier: Apache-2.0
// End-to-end protection of one CAN message, in the manner of AUTOSAR E2E profile 1/11
// (data id mode "both bytes"). Layout of every protected frame (8 bytes, see auv.dbc):
//
//   byte 0       CRC-8 SAE J1850: polynomial 0x1D, init 0xFF, xor-out 0xFF, not reflected
//                (check value 0x4B over ASCII "123456789"), computed over the byte sequence
//                [data_id & 0xFF, data_id >> 8, byte 1, byte 2, ..., byte 7].
//   byte 1 0..3  alive counter 0..14, +1 per transmission of the message, 14 wraps to 0;
//                15 is never sent and is rejected (BadCounter).
//   byte 1 4..7  left to the message (our messages keep it 0); covered by the CRC.
//
// Each message has its own 16-bit data id, unknown to the bus: a frame of message A received
// under message B's identifier fails B's CRC.
//
// Pure functions and plain state structs: no allocation, no clock. Timeouts are the caller's
// business (reset the check state when a message has been missing for longer than allowed, so
// that the next frame is taken as Initial).
#pragma once

#include <cstddef>
#include <cstdint>

#include "auv/core/can_frame.hpp"

namespace auv::e2e {

inline constexpr std::uint8_t kCrcPoly = 0x1DU;
inline constexpr std::uint8_t kCrcInit = 0xFFU;
inline constexpr std::uint8_t kCrcXorOut = 0xFFU;
inline constexpr std::uint8_t kCounterMax = 14U;      ///< largest counter value sent
inline constexpr std::uint8_t kCounterModulo = 15U;   ///< counters wrap 14 -> 0
inline constexpr std::size_t kProtectedLen = 8U;      ///< protected frames are always 8 bytes

namespace detail {

constexpr std::uint8_t crcStepBitwise(std::uint8_t crc, std::uint8_t byte) {
  crc = static_cast<std::uint8_t>(crc ^ byte);
  for (int bit = 0; bit < 8; ++bit) {
    crc = (crc & 0x80U) != 0U ? static_cast<std::uint8_t>((crc << 1U) ^ kCrcPoly)
                              : static_cast<std::uint8_t>(crc << 1U);
  }
  return crc;
}

struct CrcTable {
  std::uint8_t v[256];
};

constexpr CrcTable makeCrcTable() {
  CrcTable t{};
  for (unsigned i = 0; i < 256U; ++i) {
    t.v[i] = crcStepBitwise(0U, static_cast<std::uint8_t>(i));
  }
  return t;
}

// 256 bytes of flash, one copy (an inline variable); a table step costs one load per byte
// instead of eight shifts. In the header so that a constant data id's seed folds at compile time.
inline constexpr CrcTable kCrcTable = makeCrcTable();
static_assert(kCrcTable.v[1] == kCrcPoly, "table generator");

constexpr std::uint8_t crcUpdate(std::uint8_t crc, std::uint8_t byte) {
  return kCrcTable.v[static_cast<std::uint8_t>(crc ^ byte)];
}

/// The CRC register after the data id's two bytes (low, high), before the frame's.
constexpr std::uint8_t crcSeedOf(std::uint16_t data_id) {
  return crcUpdate(crcUpdate(kCrcInit, static_cast<std::uint8_t>(data_id & 0xFFU)),
                   static_cast<std::uint8_t>(data_id >> 8U));
}

}  // namespace detail

/// CRC-8 SAE J1850 of n bytes (init 0xFF, xor-out 0xFF). data may be null when n == 0.
[[nodiscard]] std::uint8_t crc8SaeJ1850(const std::uint8_t* data, std::size_t n) noexcept;

/// The E2E CRC of a frame: over data id (low, high byte) and data[1..7]. Ignores data[0].
[[nodiscard]] std::uint8_t frameCrc(std::uint16_t data_id, const CanFrame& frame) noexcept;

/// One message's protection: its data id, with the CRC over the id's two bytes computed once
/// here (every frame's CRC goes on from it), and the counter step a receiver accepts.
class Config {
 public:
  /// max_delta: the largest accepted counter step (max_delta_counter, below).
  constexpr Config(std::uint16_t data_id = 0, std::uint8_t max_delta = 2) noexcept
      : max_delta_counter(max_delta), crc_seed_(detail::crcSeedOf(data_id)), data_id_(data_id) {}

  constexpr std::uint16_t dataId() const noexcept { return data_id_; }
  /// detail::crcSeedOf(dataId()).
  constexpr std::uint8_t crcSeed() const noexcept { return crc_seed_; }

  /// Largest accepted counter step: 1 accepts no lost frame in between, 2 one lost frame, ...
  /// Meaningful range 1..14; 0 is taken as 1 and anything above 14 as 14.
  std::uint8_t max_delta_counter;

 private:
  // The id only with its seed: set together, by the constructor. 4 bytes in all.
  std::uint8_t crc_seed_;
  std::uint16_t data_id_;
};
static_assert(sizeof(Config) == 4, "Config: four bytes, as the id and counter step alone");

struct ProtectState {
  std::uint8_t counter = 0;  ///< counter of the next frame sent
};

struct CheckState {
  std::uint8_t last_counter = 0;
  bool synced = false;  ///< false: the next frame with a valid CRC and counter is Initial
  /// Counter of the last Skipped frame: a frame in sequence after it (step 1..max_delta from
  /// it, but not from last_counter) resynchronises the sequence, as a restarted sender does.
  std::uint8_t candidate = 0;
  bool have_candidate = false;
};

/// Writes the counter into the low nibble of data[1] (keeps the high nibble), the CRC into
/// data[0], and advances the counter. Sets frame.len = 8 (the protected length); bytes 2..7 must
/// be filled before the call. Cannot fail.
void protect(const Config& config, ProtectState& state, CanFrame& frame) noexcept;

enum class Status : std::uint8_t {
  Ok,             ///< counter advanced by exactly 1
  OkSomeLost,     ///< counter advanced by 2..max_delta_counter: some frames were lost
  Initial,        ///< first frame after reset (or after Skipped): accepted, sequence restarts
  WrongLength,    ///< len != 8, or a remote/error frame
  BadCrc,         ///< CRC mismatch (corruption, or a frame of another message)
  BadCounter,     ///< counter value 15, never sent
  Repeated,       ///< same counter as the last accepted frame: a duplicate or a stuck sender
  Skipped,        ///< counter jumped by more than max_delta_counter (or went back): the frame
                  ///< is dropped and the sequence does NOT move, so one late or replayed frame
                  ///< costs no good frame after it; the frame becomes the resync candidate
};

/// True for the statuses whose frame may be used: Ok, OkSomeLost, Initial.
constexpr bool accepted(Status s) {
  return s == Status::Ok || s == Status::OkSomeLost || s == Status::Initial;
}

/// Checks one received frame. Order: length, CRC, counter value, counter sequence. State is
/// changed only by accepted frames (last_counter) and by Skipped (the candidate); a frame failing
/// length, CRC or counter value checks leaves it untouched. A frame whose counter is 1..max_delta
/// after the candidate (and not in sequence with last_counter) restarts the sequence from it and
/// is Initial: a sender that really restarted costs one frame per message.
/// A receiver that applies further checks (the sample index) checks against a copy of the state
/// and keeps the copy only for frames it accepts, so a frame dropped later leaves no trace.
/// Cannot fail otherwise.
[[nodiscard]] Status check(const Config& config, CheckState& state, const CanFrame& frame) noexcept;

}  // namespace auv::e2e
