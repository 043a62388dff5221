// SPDX-License-Identifier: Apache-2.0
// Parameters over the bus: the ParamReq / ParamAck codec and the float32 wire value, integer
// arithmetic only (the Cortex-M3 image has no floating point; the M4F has no double).
//
// Two messages, classic CAN 2.0A, 8 bytes, little endian, E2E protected as every other message
// (auv/core/e2e.hpp: byte 0 CRC-8 over the data id 0xA000 | can id, byte 1 bits 0..3 alive
// counter). firmware/protocol/auv.dbc has the same layout for tools, docs/parameters.md the protocol.
//
//   0x0D8 ParamReq  SUP->CTRL  byte 1 bits 4..7 op (ParamOp), bytes 2..3 uint16 "key",
//                              bytes 4..7 IEEE-754 binary32 value (Set; 0 otherwise)
//   0x186 ParamAck  CTRL->SUP  byte 1 bits 4..7 reason (ParamReason), bytes 2..3 uint16 "key",
//                              bytes 4..7 IEEE-754 binary32 value
//
// The key of each op (request -> ack):
//   Get    param id           -> param id, value in force
//   Set    param id, value    -> param id, value staged as the controller's scalar will hold
//                                it (refused: the value in force)
//   List   table index        -> param id at that index, its value in force
//                                (index past the end: UnknownId, key = number of parameters)
//   Commit number of Sets     -> Ok: number applied, sent once they are in force;
//                                refused: the param id at fault, value = its staged value
//   Abort  0                  -> number of staged sets discarded
// There is no room for the op in the ack (6 bytes of key and value, 4 bits of reason): the
// protocol is stop-and-wait, one request outstanding, and the requester knows what it asked.
//
// The value is the IEEE-754 binary32 bit pattern. Exact for every value a float controller
// holds, every count, and every Q16.16 value with |v| < 256 or that came over the bus (a binary32
// of magnitude >= 256 is a multiple of 2^-15, so Q16.16 holds it exactly). A value in force that
// binary32 cannot carry exactly (a double from a scenario file, such as 15/13; a Q16.16 value
// >= 256 set elsewhere with its last bits used) is sent rounded to nearest-even with the reason
// OkInexact, so the requester always knows whether it sees the exact value.
//
// No heap, no exceptions, no clock; every call is O(1).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "auv/core/can_frame.hpp"
#include "auv/core/e2e.hpp"
#include "auv/core/protocol.hpp"

namespace auv::proto {

// The ids of protocol.hpp's kMessages entries ParamReq and ParamAck (checked equal at compile time
// by tests/protocol/dbc_vectors.cpp).
inline constexpr std::uint32_t kParamReqCanId = 0x0D8U;
inline constexpr std::uint16_t kParamReqDataId = 0xA0D8U;
inline constexpr std::uint32_t kParamAckCanId = 0x186U;
inline constexpr std::uint16_t kParamAckDataId = 0xA186U;
/// The request side accepts any forward alive-counter step (requests are sporadic: a gap says
/// nothing about loss) and drops only a repeated counter (a duplicated frame).
inline constexpr std::uint8_t kParamReqMaxDeltaCounter = e2e::kCounterMax;

enum class ParamOp : std::uint8_t { Get = 0, Set = 1, List = 2, Commit = 3, Abort = 4 };
inline constexpr std::uint8_t kParamOpMax = 4;

enum class ParamReason : std::uint8_t {
  Ok = 0,                 ///< done; the value is exact
  OkInexact = 1,          ///< done; the value in force is not a binary32: the nearest is sent
  UnknownId = 2,          ///< no parameter with this id (List: index past the end)
  OutOfRange = 3,         ///< outside the parameter's range, or not finite
  NotRepresentable = 4,   ///< in range, but the controller's scalar cannot hold it (a count
                          ///< with a fraction; a value that rounds onto an open bound)
  RefusedArmed = 5,       ///< this parameter cannot change while the vehicle is armed
  ArmedStepTooLarge = 6,  ///< armed: the step from the value in force is beyond its bound
  Inconsistent = 7,       ///< the set breaks a rule between parameters (the freshness rules)
  Busy = 8,               ///< a commit is waiting for the control task to apply it
  CountMismatch = 9,      ///< Commit's count differs from the sets staged (a Set was lost):
                          ///< nothing applied, the staged sets are discarded
  BadRequest = 10,        ///< unknown op
};
inline constexpr std::uint8_t kParamReasonMax = 10;

/// True for the reasons that mean the request was carried out.
constexpr bool paramOk(ParamReason r) { return r == ParamReason::Ok || r == ParamReason::OkInexact; }

struct ParamRequest {
  std::uint8_t op = 0;  ///< ParamOp as sent (0..15); the server answers BadRequest above kParamOpMax
  std::uint16_t key = 0;
  std::uint32_t value_bits = 0;
};

struct ParamAck {
  ParamReason reason = ParamReason::Ok;
  std::uint16_t key = 0;
  std::uint32_t value_bits = 0;
};

/// Requester side (host tools). Cannot fail.
class ParamRequestEncoder {
 public:
  /// op is sent in 4 bits (only the low nibble is kept).
  void encode(const ParamRequest& req, CanFrame& frame) noexcept;

 private:
  e2e::ProtectState state_{};
};

/// Controller side: E2E check of one frame. Accepted fills out; any other status leaves it
/// untouched and is counted in counters() (NotHandled: another id, not counted).
class ParamRequestDecoder {
 public:
  [[nodiscard]] FrameStatus push(const CanFrame& frame, ParamRequest& out) noexcept;
  /// Forgets the alive-counter sequence: the next good frame is Initial. Call when no request
  /// came for a while (a restarted requester counts from 0 again).
  void resetSequence() noexcept { state_ = e2e::CheckState{}; }
  [[nodiscard]] const ErrorCounters& counters() const noexcept { return counters_; }

 private:
  e2e::CheckState state_{};
  ErrorCounters counters_{};
};

/// Controller side. A reason above kParamReasonMax is sent as BadRequest. Cannot fail.
class ParamAckEncoder {
 public:
  void encode(const ParamAck& ack, CanFrame& frame) noexcept;

 private:
  e2e::ProtectState state_{};
};

/// Requester side. A reason nibble above kParamReasonMax is OutOfRange (dropped, counted).
class ParamAckDecoder {
 public:
  explicit ParamAckDecoder(std::uint8_t max_delta_counter = e2e::kCounterMax) noexcept
      : max_delta_counter_(max_delta_counter) {}
  [[nodiscard]] FrameStatus push(const CanFrame& frame, ParamAck& out) noexcept;
  void resetSequence() noexcept { state_ = e2e::CheckState{}; }
  [[nodiscard]] const ErrorCounters& counters() const noexcept { return counters_; }

 private:
  std::uint8_t max_delta_counter_;
  e2e::CheckState state_{};
  ErrorCounters counters_{};
};

// ---------------------------------------------------------------------------------------------
// The binary32 wire value, in integers.

enum class WireStatus : std::uint8_t {
  Exact,      ///< converted without rounding
  Rounded,    ///< converted, rounded to nearest (ties away from zero into fixed point, ties to
              ///< even into binary32)
  NotFinite,  ///< NaN or infinity: no value
  TooLarge,   ///< |v| * 2^frac_bits >= 2^62: no value
};

/// binary32 bits -> round(v * 2^frac_bits) (frac_bits 0..30; 0 gives an integer). Rounds to
/// nearest, ties away from zero (Fixed<F>'s rule). raw is untouched for NotFinite / TooLarge.
[[nodiscard]] WireStatus wireToScaled(std::uint32_t bits, int frac_bits, std::int64_t& raw) noexcept;

/// raw * 2^-frac_bits (frac_bits 0..30) -> binary32 bits, nearest-even. |raw| < 2^63.
/// status: Exact or Rounded.
[[nodiscard]] std::uint32_t scaledToWire(std::int64_t raw, int frac_bits, WireStatus& status) noexcept;

/// Total order of finite binary32 values by their bits: a < b as numbers iff key(a) < key(b);
/// +0 and -0 have the same key. Not meaningful for NaN.
[[nodiscard]] constexpr std::int64_t wireOrderKey(std::uint32_t bits) noexcept {
  const std::int64_t mag = static_cast<std::int64_t>(bits & 0x7FFFFFFFU);
  return (bits & 0x80000000U) != 0U ? -mag : mag;
}

/// The binary32 bits of f, and the float of bits: a copy of the bits, no arithmetic.
[[nodiscard]] inline std::uint32_t wireBits(float f) noexcept {
  std::uint32_t b = 0;
  std::memcpy(&b, &f, sizeof b);
  return b;
}
[[nodiscard]] inline float wireFloat(std::uint32_t bits) noexcept {
  float f = 0.0F;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

/// True unless the bits are a NaN or an infinity.
[[nodiscard]] constexpr bool wireFinite(std::uint32_t bits) noexcept {
  return ((bits >> 23U) & 0xFFU) != 0xFFU;
}

}  // namespace auv::proto
