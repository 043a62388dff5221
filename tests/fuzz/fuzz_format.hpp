// SPDX-License-Identifier: Apache-2.0
// The byte formats the fuzz targets read, shared by the targets (reader side) and by the seed
// corpus generator make_corpus.cpp (writer side), so the two cannot drift apart. Host-only
// (tests/): the writer side uses std::vector.
//
// A frame is written as [id selector][frame flags][8 data bytes] (+2 id bytes, see below):
//   id selector s:  s < 0xF0: the id of message kMessages[s % kMessageCount];
//                   s >= 0xF0: a raw id in the next two bytes (little endian, masked to 11 bits,
//                   or 29 bits with the extended flag), for ids that are not ours.
//   frame flags f:  f == 0: a classic 8-byte data frame whose CRC byte the reader recomputes
//                   with the data id of its message (so that mutated fields still pass E2E and
//                   reach the range checks); bit 5: keep data[0] as given (no CRC fix-up);
//                   bit 6: len = f & 0x0F (0..15; above 8 is an invalid frame); bit 7: CAN flags
//                   = f & 0x07 (extended, remote, error).
// Missing bytes read as 0: every byte string is a valid input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "auv/core/can_frame.hpp"
#include "auv/core/e2e.hpp"
#include "auv/core/protocol.hpp"

namespace auv::fuzz {

inline constexpr std::uint8_t kRawIdSelector = 0xF0U;
inline constexpr std::uint8_t kKeepCrcFlag = 0x20U;
inline constexpr std::uint8_t kLenFlag = 0x40U;
inline constexpr std::uint8_t kCanFlagsFlag = 0x80U;

/// Reads the fuzzer's bytes front to back; past the end every read gives 0.
class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}
  bool empty() const { return i_ >= n_; }
  std::uint8_t u8() { return i_ < n_ ? p_[i_++] : 0U; }
  std::uint16_t u16() {
    const std::uint8_t lo = u8();
    return static_cast<std::uint16_t>(lo | (u8() << 8U));
  }
  std::uint32_t u32() {
    const std::uint32_t lo = u16();
    return lo | (static_cast<std::uint32_t>(u16()) << 16U);
  }
  std::int8_t i8() { return static_cast<std::int8_t>(u8()); }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }

 private:
  const std::uint8_t* p_;
  std::size_t n_;
  std::size_t i_ = 0;
};

/// The E2E data id of a standard id of ours; false for any other id.
inline bool dataIdFor(std::uint32_t can_id, std::uint16_t& data_id) {
  proto::Message m{};
  if (!proto::messageForId(can_id, m)) return false;
  data_id = proto::info(m).data_id;
  return true;
}

/// Reads one frame in the format of the file comment.
inline CanFrame readFrame(Input& in) {
  CanFrame f;
  const std::uint8_t sel = in.u8();
  const std::uint8_t fl = in.u8();
  if (sel >= kRawIdSelector) {
    f.id = in.u16();
  } else {
    f.id = proto::kMessages[sel % proto::kMessageCount].can_id;
  }
  f.len = static_cast<std::uint8_t>((fl & kLenFlag) != 0U ? (fl & 0x0FU) : 8U);
  if ((fl & kCanFlagsFlag) != 0U) f.flags = static_cast<std::uint8_t>(fl & 0x07U);
  f.id &= (f.flags & kCanFlagExtended) != 0U ? kCanExtIdMask : kCanStdIdMask;
  for (std::uint8_t& b : f.data) b = in.u8();
  std::uint16_t data_id = 0;
  if ((fl & kKeepCrcFlag) == 0U && dataIdFor(f.id, data_id)) f.data[0] = e2e::frameCrc(data_id, f);
  return f;
}

using Bytes = std::vector<std::uint8_t>;

inline void put16(Bytes& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xFFU));
  out.push_back(static_cast<std::uint8_t>(v >> 8U));
}

/// Writes a frame of ours (standard id, 8 bytes) as readFrame() reads it back, bit for bit.
inline void writeFrame(Bytes& out, const CanFrame& f) {
  proto::Message m{};
  const bool ours = proto::messageForId(f.id, m);
  out.push_back(ours ? static_cast<std::uint8_t>(m) : kRawIdSelector);
  out.push_back(0U);  // CRC recomputed by the reader: the same byte for an encoder's frame
  if (!ours) put16(out, static_cast<std::uint16_t>(f.id));
  for (std::uint8_t b : f.data) out.push_back(b);
}

// ---------------------------------------------------------------------------------------------
// fuzz_control_task: [scalar][options][op...]
//   scalar:  % 3: 0 double, 1 float, 2 Q16.16
//   options: bit 0: LADRC instead of NTSM-ADRDC
// Ops (opcode % kTaskOpCount), each followed by its payload:
enum class TaskOp : std::uint8_t {
  Period = 0,   ///< no payload: time += one period, the NAV node sends its next sample (index +1,
                ///< a small drift in every field), then onTick(now)
  Tick = 1,     ///< u16 dt: time += dt * kTickUnitUs, then onTick(now)
  Sample = 2,   ///< i8 index step, i16 dx, dy, dz, i8 dtheta, dpsi (raw LSBs), u8 skip mask (bit
                ///< i: frame i of the four not sent); sent at the current time
  Raw = 3,      ///< one frame (format above), delivered to the task at the current time
  Replay = 4,   ///< u8 samples back (0 = the last one sent), u8 slot mask (0 = all four): sends
                ///< those frames of that sample again, bit for bit (old CRC, old counter)
  Restart = 5,  ///< u16 sample index: the NAV node restarts (new E2E counters from 0)
};
inline constexpr std::uint8_t kTaskOpCount = 6;
inline constexpr std::uint32_t kTickUnitUs = 16;

// fuzz_decoders: [receiver][max_delta_counter][thruster count][op...]
//   receiver % 4: 0 SensorSampleAssembler, 1 ThrusterCommandAssembler, 2 StatusReceiver,
//                 3 e2e::check / e2e::protect alone
//   receivers 0..2, op % 16: 0..11 one frame (format above), 12 reset(); for the sensor
//                 receiver 13 resetSequences(), 14 setIndexWindow(u16 base, u16 max_ahead),
//                 15 clearIndexWindow() (receivers 1 and 2: 13..15 are reset() too)
//   receiver 3, each op: u16 data id, u8 max_delta_counter, u8 last_counter, u8 synced,
//                        u8 candidate (bits 0..6 % 15: the counter, bit 7: have_candidate),
//                        u8 protect counter, one frame
inline constexpr std::uint8_t kDecoderCount = 4;
inline constexpr std::uint8_t kDecoderResetOp = 12;
inline constexpr std::uint8_t kDecoderResetSequencesOp = 13;
inline constexpr std::uint8_t kDecoderSetWindowOp = 14;
inline constexpr std::uint8_t kDecoderClearWindowOp = 15;
inline constexpr std::uint8_t kDecoderOpModulo = 16;
inline constexpr std::uint8_t kCandidateFlag = 0x80U;

}  // namespace auv::fuzz
