// SPDX-License-Identifier: Apache-2.0
// The AUV bus protocol: message catalogue, scalings and codecs. firmware/protocol/auv.dbc is the
// same protocol written for tools; tests/protocol/dbc_check proves that the two agree.
//
// Every message is a classic CAN 2.0A data frame of 8 bytes, little endian, E2E protected
// (auv/core/e2e.hpp: byte 0 CRC, byte 1 alive counter). Catalogue (ids hex, bytes inclusive):
//
//   0x100 NavPosX    NAV->CTRL  x     int32 2..5, 1e-4 m          sample index uint16 6..7
//   0x101 NavPosY    NAV->CTRL  y     int32 2..5, 1e-4 m          sample index uint16 6..7
//   0x102 NavDepth   NAV->CTRL  z     int32 2..5, 1e-4 m [-100, 11000] m, sample index 6..7
//   0x103 NavAtt     NAV->CTRL  theta int16 2..3, psi int16 4..5, 1e-4 rad, sample index 6..7
//   0x120..0x123 ThrCmd01/23/45/67  CTRL->ESC  two commands int16 2..3, 4..5 (raw -8192..8191 =
//                    -100 %..+100 %, DroneCAN esc.RawCommand scale), sample index answered 6..7
//   0x180 CtrlStatus CTRL->all  mode byte 2 bits 0..3, fault flags uint16 3..4, sample index 5..6,
//                    sample age uint8 7
//   0x181 CtrlErrors CTRL->all  saturating uint8 counters: crc, counter, length, range,
//                    mismatch, incomplete (bytes 2..7)
//   0x0C0 SupCmd     SUP->CTRL  command byte 2 bits 0..3, command sequence uint8 3 (the frame
//                    itself is the supervisor's heartbeat); codec in protocol_sup.hpp
//   0x182 CtrlArm    CTRL->SUP  arming state byte 2 bits 0..3, command answered bits 4..7,
//                    refusal reason 3, sequence answered 4, heartbeat age 5, check flags 6
//   0x0D0 MisData    SUP->CTRL  mission transfer, multiplexed by byte 1 bits 4..7 (Header, Data,
//                    Start); codec in mission_transfer.hpp
//   0x184 MisAck     CTRL->SUP  mission transfer answer; codec in mission_transfer.hpp
//   0x0D8 ParamReq   SUP->CTRL  parameter request (op byte 1 bits 4..7, key, binary32 value)
//   0x186 ParamAck   CTRL->SUP  its answer (reason byte 1 bits 4..7); codec in param_protocol.hpp
//   0x1A0..0x1AE Tlm<X|Y|Z|Theta|Psi><A|B|C>  CTRL->SUP  controller telemetry, three frames per
//                    channel; codec in telemetry.hpp
//
// The NAV and ThrCmd messages are sent once per control period (20 Hz or 100 Hz), CtrlStatus,
// CtrlArm and SupCmd every 100 ms, CtrlErrors every 500 ms, a telemetry set every telemetry
// period (100 ms); MisData, MisAck, ParamReq and ParamAck are event messages (cycle_ms 0, DBC
// GenMsgSendType Event), sent only during a transfer or a request. The codec of each message
// keeps its own id constants; tests/protocol/dbc_vectors.cpp checks them against this table at
// compile time and tools/dbc_check.py this table against the DBC.
//
// Physical values are converted by templates on the scalar T (float on the target, double on
// the host); the raw integer structs are exact. Resolution note for T = float (24-bit mantissa):
// a position raw value converts exactly up to |raw| = 2^24 (1677.7216 m); beyond that float's
// spacing is |x| * 6e-8 (1.2 mm at 20 km, 12.8 mm at 200 km). A controller that needs 0.1 mm far
// from the origin passes a local origin to toPhysical(), which subtracts it in integers first.
//
// Receivers never act on a bad frame: each decoder drops it, returns its FrameStatus and counts
// it in its ErrorCounters. No heap, no exceptions, no clock; all calls are O(1).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "auv/core/can_frame.hpp"
#include "auv/core/e2e.hpp"

namespace auv::proto {

enum class Message : std::uint8_t {
  NavPosX,
  NavPosY,
  NavDepth,
  NavAtt,
  ThrCmd01,
  ThrCmd23,
  ThrCmd45,
  ThrCmd67,
  CtrlStatus,
  CtrlErrors,
  SupCmd,   ///< supervisor command and heartbeat (protocol_sup.hpp)
  CtrlArm,  ///< controller arming state and answer (protocol_sup.hpp)
  MisData,  ///< mission transfer (mission_transfer.hpp)
  ParamReq, ///< parameter request (param_protocol.hpp)
  MisAck,   ///< mission transfer answer (mission_transfer.hpp)
  ParamAck, ///< parameter answer (param_protocol.hpp)
  TlmXA,    ///< telemetry, channel x, parts A, B, C (telemetry.hpp), then y, z, theta, psi
  TlmXB,
  TlmXC,
  TlmYA,
  TlmYB,
  TlmYC,
  TlmZA,
  TlmZB,
  TlmZC,
  TlmThetaA,
  TlmThetaB,
  TlmThetaC,
  TlmPsiA,
  TlmPsiB,
  TlmPsiC,
};
inline constexpr std::size_t kMessageCount = 31;

struct MessageInfo {
  Message message;
  std::uint32_t can_id;    ///< 11-bit standard id
  std::uint16_t data_id;   ///< E2E data id (DBC attribute E2EDataID); 0xA000 | can_id
  std::uint16_t cycle_ms;  ///< DBC GenMsgCycleTime (at 20 Hz for control-rate messages); 0 for
                           ///< an event message (DBC GenMsgSendType Event)
  bool control_rate;       ///< sent once per control period (DBC AuvRateGroup = ControlRate)
  const char* name;        ///< DBC message name
};

inline constexpr MessageInfo kMessages[kMessageCount] = {
    {Message::NavPosX, 0x100U, 0xA100U, 50U, true, "NavPosX"},
    {Message::NavPosY, 0x101U, 0xA101U, 50U, true, "NavPosY"},
    {Message::NavDepth, 0x102U, 0xA102U, 50U, true, "NavDepth"},
    {Message::NavAtt, 0x103U, 0xA103U, 50U, true, "NavAtt"},
    {Message::ThrCmd01, 0x120U, 0xA120U, 50U, true, "ThrCmd01"},
    {Message::ThrCmd23, 0x121U, 0xA121U, 50U, true, "ThrCmd23"},
    {Message::ThrCmd45, 0x122U, 0xA122U, 50U, true, "ThrCmd45"},
    {Message::ThrCmd67, 0x123U, 0xA123U, 50U, true, "ThrCmd67"},
    {Message::CtrlStatus, 0x180U, 0xA180U, 100U, false, "CtrlStatus"},
    {Message::CtrlErrors, 0x181U, 0xA181U, 500U, false, "CtrlErrors"},
    {Message::SupCmd, 0x0C0U, 0xA0C0U, 100U, false, "SupCmd"},
    {Message::CtrlArm, 0x182U, 0xA182U, 100U, false, "CtrlArm"},
    {Message::MisData, 0x0D0U, 0xA0D0U, 0U, false, "MisData"},
    {Message::ParamReq, 0x0D8U, 0xA0D8U, 0U, false, "ParamReq"},
    {Message::MisAck, 0x184U, 0xA184U, 0U, false, "MisAck"},
    {Message::ParamAck, 0x186U, 0xA186U, 0U, false, "ParamAck"},
    {Message::TlmXA, 0x1A0U, 0xA1A0U, 100U, false, "TlmXA"},
    {Message::TlmXB, 0x1A1U, 0xA1A1U, 100U, false, "TlmXB"},
    {Message::TlmXC, 0x1A2U, 0xA1A2U, 100U, false, "TlmXC"},
    {Message::TlmYA, 0x1A3U, 0xA1A3U, 100U, false, "TlmYA"},
    {Message::TlmYB, 0x1A4U, 0xA1A4U, 100U, false, "TlmYB"},
    {Message::TlmYC, 0x1A5U, 0xA1A5U, 100U, false, "TlmYC"},
    {Message::TlmZA, 0x1A6U, 0xA1A6U, 100U, false, "TlmZA"},
    {Message::TlmZB, 0x1A7U, 0xA1A7U, 100U, false, "TlmZB"},
    {Message::TlmZC, 0x1A8U, 0xA1A8U, 100U, false, "TlmZC"},
    {Message::TlmThetaA, 0x1A9U, 0xA1A9U, 100U, false, "TlmThetaA"},
    {Message::TlmThetaB, 0x1AAU, 0xA1AAU, 100U, false, "TlmThetaB"},
    {Message::TlmThetaC, 0x1ABU, 0xA1ABU, 100U, false, "TlmThetaC"},
    {Message::TlmPsiA, 0x1ACU, 0xA1ACU, 100U, false, "TlmPsiA"},
    {Message::TlmPsiB, 0x1ADU, 0xA1ADU, 100U, false, "TlmPsiB"},
    {Message::TlmPsiC, 0x1AEU, 0xA1AEU, 100U, false, "TlmPsiC"},
};

constexpr const MessageInfo& info(Message m) { return kMessages[static_cast<std::size_t>(m)]; }

/// Finds the message sent under a standard id. False (out untouched) for an id not ours.
constexpr bool messageForId(std::uint32_t can_id, Message& out) {
  for (const MessageInfo& m : kMessages) {
    if (m.can_id == can_id) {
      out = m.message;
      return true;
    }
  }
  return false;
}

// Scalings: physical = raw * LSB. Raw limits are inclusive; anything outside is OutOfRange.
inline constexpr double kPositionLsbM = 1e-4;
inline constexpr double kAngleLsbRad = 1e-4;
inline constexpr double kThrusterLsb = 1.0 / 8192.0;
inline constexpr std::int32_t kPositionRawMax = 2147483647;  ///< +-214748.3647 m; -2^31 reserved
inline constexpr std::int32_t kDepthRawMin = -1000000;       ///< -100 m (above the surface)
inline constexpr std::int32_t kDepthRawMax = 110000000;      ///< 11000 m
inline constexpr std::int16_t kPitchRawMax = 15708;          ///< 1.5708 rad >= pi/2
inline constexpr std::int16_t kHeadingRawMax = 31416;        ///< 3.1416 rad >= pi
inline constexpr std::int16_t kThrusterRawMin = -8192;
inline constexpr std::int16_t kThrusterRawMax = 8191;

/// v clamped to [kThrusterRawMin, kThrusterRawMax], the signed 14-bit range, for any int32 v.
/// On a core with the saturating instructions (ARMv7-M, ARMv7-R) one SSAT: GCC finds it for one
/// clamp, but not for a frame's two, whose compares share their constants' registers (two
/// compares and two conditional moves each). The result is an int32, so that a caller using
/// it both as an int16 command and as an integer (the quantisation's applied force) needs no
/// sign extension. An asm statement rather than __builtin_arm_ssat: with the builtin GCC 12 no
/// longer keeps an encoded frame in registers (docs/timing.md). The firmware self-test checks
/// this path on the targets (codecPass()).
inline std::int32_t saturateCommand(std::int32_t v) noexcept {
  static_assert(kThrusterRawMin == -(1 << 13) && kThrusterRawMax == (1 << 13) - 1,
                "the commands' range is the signed 14-bit range that SSAT #14 saturates to");
#if defined(__ARM_FEATURE_SAT) && defined(__GNUC__)
  std::int32_t r;
  __asm__("ssat %0, #14, %1" : "=r"(r) : "r"(v));
  return r;
#else
  return v < kThrusterRawMin ? kThrusterRawMin : (v > kThrusterRawMax ? kThrusterRawMax : v);
#endif
}

inline constexpr std::size_t kNavFrameCount = 4;
inline constexpr std::size_t kMaxThrusters = 8;
inline constexpr std::size_t kThrusterFrameMax = kMaxThrusters / 2;
/// Without an index window (see SensorSampleAssembler::setIndexWindow), a frame whose sample
/// index is 1..kStaleWindow behind the newest index seen is Mismatch; a larger step back starts
/// a new sample (the receiver decides whether to use it). With a window, only indices inside
/// it are taken at all.
inline constexpr std::uint16_t kStaleWindow = 4;
/// Alive-counter step accepted by default: 1 + the lost frames tolerated. The controller sets
/// its own from its sensor timeout (firmware/app freshness rules); 3 is the step of the first
/// sample after two lost ones, which is inside the default 3-period timeout.
inline constexpr std::uint8_t kDefaultMaxDeltaCounter = 3;

static_assert(kMaxThrusters % 2 == 0 && kThrusterFrameMax == 4, "two thrusters per ThrCmd frame");

// ---------------------------------------------------------------------------------------------
// Values

/// One navigation sample in raw LSBs (exact, what is on the bus).
struct NavSampleRaw {
  std::uint16_t sample_index = 0;
  std::int32_t x = 0;       ///< north, 1e-4 m
  std::int32_t y = 0;       ///< east, 1e-4 m
  std::int32_t z = 0;       ///< depth, positive down, 1e-4 m
  std::int16_t theta = 0;   ///< pitch, 1e-4 rad
  std::int16_t psi = 0;     ///< heading wrapped to (-pi, pi], 1e-4 rad
};

template <class T>
struct NavSample {
  std::uint16_t sample_index = 0;
  T x_m{0};
  T y_m{0};
  T z_m{0};
  T theta_rad{0};
  T psi_rad{0};
};

/// A local origin for toPhysical(): x and y in raw LSBs (1e-4 m).
struct NavOriginRaw {
  std::int32_t x = 0;
  std::int32_t y = 0;
};

enum class ValueStatus : std::uint8_t {
  Ok,
  Clamped,    ///< at least one value was outside its range and was clamped to it
  NotFinite,  ///< at least one value was NaN or infinite and was replaced by 0 (wins over Clamped)
};

/// Physical -> raw, rounding to nearest. psi is first wrapped to (-pi, pi] (any finite value);
/// theta is clamped to +-kPitchRawMax, z to [kDepthRawMin, kDepthRawMax], x and y to
/// +-kPositionRawMax. With T = float, |x| beyond 1677 m loses resolution (see the file comment).
template <class T>
[[nodiscard]] ValueStatus toRaw(const NavSample<T>& in, NavSampleRaw& out) noexcept;

/// Raw -> physical; x and y relative to origin (subtracted in 64-bit integers before the
/// conversion, so float keeps 0.1 mm within 1677 m of the origin). Cannot fail.
template <class T>
[[nodiscard]] NavSample<T> toPhysical(const NavSampleRaw& in, const NavOriginRaw& origin = {}) noexcept;

/// One set of thruster commands in raw units (-8192..8191 = -100 %..+100 %).
struct ThrusterCommandRaw {
  std::uint16_t sample_index = 0;  ///< navigation sample these commands answer
  std::uint8_t count = 0;          ///< thrusters in use, 0..8
  std::int16_t cmd[kMaxThrusters] = {};
};

/// Normalized command u in [-1, 1] -> raw round(u * 8192), clamped to [-8192, 8191];
/// a non-finite u gives 0 and NotFinite.
template <class T>
[[nodiscard]] ValueStatus thrusterToRaw(T u, std::int16_t& raw) noexcept;

template <class T>
[[nodiscard]] constexpr T thrusterToPhysical(std::int16_t raw) noexcept {
  return static_cast<T>(raw) * static_cast<T>(kThrusterLsb);
}

enum class Mode : std::uint8_t { Init = 0, Running = 1, Failsafe = 2, Stopped = 3 };
inline constexpr std::uint8_t kModeMax = 3;

/// Fault flag bits of ControllerStatus::faults (DBC CtrlStatus signals, bit k at bit 24 + k).
namespace fault {
inline constexpr std::uint16_t kSensorTimeout = 1U << 0U;
inline constexpr std::uint16_t kCrcErrorSeen = 1U << 1U;
inline constexpr std::uint16_t kCounterErrorSeen = 1U << 2U;
inline constexpr std::uint16_t kLengthErrorSeen = 1U << 3U;
inline constexpr std::uint16_t kRangeErrorSeen = 1U << 4U;
inline constexpr std::uint16_t kMismatchSeen = 1U << 5U;
inline constexpr std::uint16_t kDecouplingGuard = 1U << 6U;
inline constexpr std::uint16_t kOutputSaturated = 1U << 7U;
inline constexpr std::uint16_t kNonFiniteOutput = 1U << 8U;
inline constexpr std::uint16_t kCycleOverrun = 1U << 9U;
inline constexpr std::uint16_t kBusError = 1U << 10U;
inline constexpr std::uint16_t kTxOverflow = 1U << 11U;
/// A stale, repeated, replayed or out-of-window navigation sample (or frame) was dropped since
/// the previous CtrlStatus frame.
inline constexpr std::uint16_t kStaleSampleSeen = 1U << 12U;
/// A navigation sample older than the latency bound was dropped since the previous CtrlStatus
/// frame (the link's latency is beyond what the controller acts on).
inline constexpr std::uint16_t kLateSampleSeen = 1U << 13U;
inline constexpr std::uint16_t kDefinedMask = 0x3FFFU;  ///< bits 14..15 reserved, sent as 0
}  // namespace fault

struct ControllerStatus {
  Mode mode = Mode::Init;
  std::uint16_t faults = 0;        ///< fault::k* bits
  std::uint16_t sample_index = 0;  ///< last complete navigation sample used
  std::uint8_t sample_age = 0;     ///< control periods since it, saturating at 255
};

/// Receive error counters, each saturating at 255, and the "seen" fault bits of the kinds
/// counted since the owner last cleared them.
struct ErrorCounters {
  std::uint8_t crc = 0;         ///< BadCrc
  std::uint8_t counter = 0;     ///< BadCounter, Repeated, Skipped
  std::uint8_t length = 0;      ///< WrongLength
  std::uint8_t range = 0;       ///< OutOfRange
  std::uint8_t mismatch = 0;    ///< Mismatch
  std::uint8_t incomplete = 0;  ///< samples abandoned before all their frames arrived
  std::uint8_t stale = 0;       ///< Stale: frames outside the receiver's index window
  std::uint8_t repeated_index = 0;  ///< samples whose every frame came again under the window's
                                    ///< base index with fresh alive counters: a stuck sender
  /// Not a counter, and not sent in CtrlErrors: the fault::k*Seen bit of each kind counted
  /// (crc: kCrcErrorSeen, counter: kCounterErrorSeen, length: kLengthErrorSeen, range:
  /// kRangeErrorSeen, mismatch and incomplete: kMismatchSeen, stale and repeated_index:
  /// kStaleSampleSeen), set by every drop, also one that finds its counter at 255. The sensor
  /// assembler's are cleared by its clearSeen(); the other receivers' only accumulate.
  std::uint16_t seen = 0;
};

// ---------------------------------------------------------------------------------------------
// Frame status and counting

enum class FrameStatus : std::uint8_t {
  Accepted,     ///< passed every check; its contents were used
  NotHandled,   ///< not a message this decoder handles (other id, extended id, error frame);
                ///< not counted
  WrongLength,  ///< len != 8 or a remote frame under our id
  BadCrc,
  BadCounter,   ///< alive counter 15
  Repeated,     ///< alive counter not advanced
  Skipped,      ///< alive counter jumped by more than the allowed delta
  OutOfRange,   ///< a field outside its range (or a reserved value)
  Mismatch,     ///< sample index of an older sample, or a second copy of a frame of this one
  Stale,        ///< sample index outside the receiver's index window (old, repeated, replayed
                ///< or implausibly far ahead); its E2E counter is not taken into the sequence
};

/// Increments the counter that st belongs to (saturating at 255) and sets its bit in
/// counters.seen; no-op for Accepted and NotHandled.
void countError(ErrorCounters& counters, FrameStatus st) noexcept;

/// Maps an E2E status to the frame status (Accepted for the accepted E2E statuses).
[[nodiscard]] FrameStatus fromE2e(e2e::Status st) noexcept;

// ---------------------------------------------------------------------------------------------
// Senders. Each holds the E2E counters of its messages; one instance per sending node.

class NavEncoder {
 public:
  /// Fills frames[0..3] with NavPosX, NavPosY, NavDepth, NavAtt (send in this order), E2E
  /// protected. Values outside their raw range are clamped to it (the receiver would drop
  /// them). Cannot fail.
  void encode(const NavSampleRaw& sample, CanFrame (&frames)[kNavFrameCount]) noexcept;

 private:
  e2e::ProtectState state_[kNavFrameCount]{};
};

class ThrusterCommandEncoder {
 public:
  /// Fills frames[0..n-1], n = ceil(min(count, 8) / 2), with ThrCmd01, ThrCmd23, ...; an unused
  /// slot of the last frame carries 0; raw values outside [-8192, 8191] are clamped. Returns n.
  [[nodiscard]] std::size_t encode(const ThrusterCommandRaw& cmd,
                                   CanFrame (&frames)[kThrusterFrameMax]) noexcept;

  /// The number of frames encode() fills for cmd: ceil(min(count, 8) / 2).
  [[nodiscard]] static std::size_t frameCount(const ThrusterCommandRaw& cmd) noexcept;

  /// Frame i of the set alone, the same bits as encode()'s frames[i] (each frame has its own
  /// alive counter): for a sender that pushes each frame as it is made. i must be below
  /// frameCount(cmd); a larger i is taken as the last frame of the set (the first if none).
  void encodeFrame(const ThrusterCommandRaw& cmd, std::size_t i, CanFrame& frame) noexcept;

 private:
  e2e::ProtectState state_[kThrusterFrameMax]{};
};

class StatusEncoder {
 public:
  /// Fault bits outside fault::kDefinedMask are sent as 0; a mode above kModeMax as Failsafe.
  void encodeStatus(const ControllerStatus& status, CanFrame& frame) noexcept;
  void encodeErrors(const ErrorCounters& counters, CanFrame& frame) noexcept;

 private:
  e2e::ProtectState status_state_{};
  e2e::ProtectState errors_state_{};
};

// ---------------------------------------------------------------------------------------------
// Receivers

namespace detail {
/// Sample-index bookkeeping shared by the multi-frame assemblers.
class SampleTracker {
 public:
  enum class Result : std::uint8_t { Added, Completed, Mismatch };
  /// frame_bit: this frame's bit in the sample; full_mask: all bits of a complete sample.
  /// Counts abandoned samples in counters.incomplete.
  [[nodiscard]] Result add(std::uint16_t sample_index, std::uint8_t frame_bit, std::uint8_t full_mask,
                           ErrorCounters& counters) noexcept;
  void reset() noexcept;

 private:
  std::uint16_t newest_ = 0;
  std::uint8_t mask_ = 0;     ///< frames of the pending sample received
  bool have_newest_ = false;  ///< newest_ is valid
  bool completed_ = false;    ///< the sample newest_ has completed
};
}  // namespace detail

/// Collects the four frames of one navigation sample (controller side).
///
/// Per frame: E2E check (per-message counter state), range check of every field, then the
/// sample index: a frame for the sample being assembled is added; a frame of a newer sample
/// abandons the pending one (ErrorCounters::incomplete) and starts that sample; a frame of an
/// older sample, or a repeated frame of this one, is dropped as Mismatch. A sample is complete
/// when all four frames with the same index were accepted.
class SensorSampleAssembler {
 public:
  explicit SensorSampleAssembler(std::uint8_t max_delta_counter = kDefaultMaxDeltaCounter) noexcept;

  /// Feeds one received frame (any id). Bad frames are counted and dropped.
  [[nodiscard]] FrameStatus push(const CanFrame& frame) noexcept;

  /// True once for each newly completed sample, which it copies to out; false otherwise (out
  /// untouched). Only the newest complete sample is kept.
  [[nodiscard]] bool popSample(NavSampleRaw& out) noexcept;

  /// Forgets the pending sample, the completed-index memory and the E2E sequences, not the
  /// counters or the window.
  void reset() noexcept;

  /// Forgets only the E2E sequences. Call after a sensor timeout: the next frame of each
  /// message is then accepted as Initial, while a sample index already completed stays
  /// completed (a navigation source stuck on one index is never taken twice).
  void resetSequences() noexcept;

  /// Takes only frames whose sample index is base + 1 .. base + max_ahead (modulo 2^16); every
  /// other frame is Stale, counted in counters().stale, and leaves no state behind (its E2E
  /// counter does not enter the sequence, it does not abandon the pending sample).
  /// max_ahead 0 rejects every frame.
  void setIndexWindow(std::uint16_t base, std::uint16_t max_ahead) noexcept;
  /// Takes frames of any index again (the rules of kStaleWindow).
  void clearIndexWindow() noexcept;
  /// The E2E alive-counter step of the navigation frames from the next frame on (a parameter
  /// change); sequences, counters and the pending sample are kept.
  void setMaxDeltaCounter(std::uint8_t max_delta_counter) noexcept;

  [[nodiscard]] const ErrorCounters& counters() const noexcept { return counters_; }
  /// Clears counters().seen (a status frame carrying those bits has left); the counts stay.
  void clearSeen() noexcept { counters_.seen = 0; }
  /// True once after the push() that found a repeated sample (every frame of the window's base
  /// index again under fresh alive counters: a stuck sender, counted in
  /// counters().repeated_index), then false until the next one. Unlike the count, which stops
  /// at 255, it reports every one.
  [[nodiscard]] bool takeRepeatedSample() noexcept {
    if (!repeated_sample_) return false;  // the common case: a load, no store
    repeated_sample_ = false;
    return true;
  }

 private:
  e2e::CheckState e2e_[kNavFrameCount]{};
  std::uint16_t window_base_ = 0;
  std::uint16_t window_ahead_ = 0;
  bool window_ = false;
  std::uint8_t repeated_mask_ = 0;  ///< messages that repeated the window's base index
  bool repeated_sample_ = false;    ///< for takeRepeatedSample()
  e2e::Config config_[kNavFrameCount]{};
  detail::SampleTracker tracker_{};
  NavSampleRaw partial_{};
  NavSampleRaw latest_{};
  bool fresh_ = false;
  ErrorCounters counters_{};
};

/// Collects the ThrCmd frames of one command set (ESC / plant-simulator side) for a vehicle
/// with thruster_count thrusters (1..8; frames for thrusters beyond it are NotHandled). Same
/// rules as SensorSampleAssembler.
class ThrusterCommandAssembler {
 public:
  explicit ThrusterCommandAssembler(std::uint8_t thruster_count,
                                    std::uint8_t max_delta_counter = kDefaultMaxDeltaCounter) noexcept;

  [[nodiscard]] FrameStatus push(const CanFrame& frame) noexcept;
  [[nodiscard]] bool popCommand(ThrusterCommandRaw& out) noexcept;
  void reset() noexcept;
  [[nodiscard]] const ErrorCounters& counters() const noexcept { return counters_; }

 private:
  e2e::CheckState e2e_[kThrusterFrameMax]{};
  e2e::Config config_[kThrusterFrameMax]{};
  detail::SampleTracker tracker_{};
  ThrusterCommandRaw partial_{};
  ThrusterCommandRaw latest_{};
  std::uint8_t count_ = 0;
  std::uint8_t frames_ = 0;
  bool fresh_ = false;
  ErrorCounters counters_{};
};

/// Decodes CtrlStatus and CtrlErrors (monitor / simulator side).
class StatusReceiver {
 public:
  explicit StatusReceiver(std::uint8_t max_delta_counter = kDefaultMaxDeltaCounter) noexcept;

  [[nodiscard]] FrameStatus push(const CanFrame& frame) noexcept;
  /// True once per newly received frame of that message.
  [[nodiscard]] bool popStatus(ControllerStatus& out) noexcept;
  [[nodiscard]] bool popErrors(ErrorCounters& out) noexcept;
  void reset() noexcept;
  [[nodiscard]] const ErrorCounters& counters() const noexcept { return counters_; }

 private:
  e2e::CheckState status_e2e_{};
  e2e::CheckState errors_e2e_{};
  std::uint8_t max_delta_counter_;
  ControllerStatus status_{};
  ErrorCounters errors_{};
  bool status_fresh_ = false;
  bool errors_fresh_ = false;
  ErrorCounters counters_{};
};

// ---------------------------------------------------------------------------------------------
// Template definitions (instantiated for float and double in core/src/protocol.cpp)

namespace detail {
template <class T>
struct RoundResult {
  std::int64_t raw;
  ValueStatus status;
};

/// round(v / lsb) clamped to [lo, hi]; non-finite -> 0.
template <class T>
RoundResult<T> quantize(T v, double lsb, std::int64_t lo, std::int64_t hi) noexcept {
  if (!std::isfinite(v)) {
    return {0, ValueStatus::NotFinite};
  }
  // Scale in double: exact enough for every field (|raw| < 2^31) whatever T is.
  const double r = std::round(static_cast<double>(v) / lsb);
  if (r < static_cast<double>(lo)) return {lo, ValueStatus::Clamped};
  if (r > static_cast<double>(hi)) return {hi, ValueStatus::Clamped};
  return {static_cast<std::int64_t>(r), ValueStatus::Ok};
}

constexpr ValueStatus worse(ValueStatus a, ValueStatus b) {
  return static_cast<std::uint8_t>(a) > static_cast<std::uint8_t>(b) ? a : b;
}
}  // namespace detail

template <class T>
ValueStatus toRaw(const NavSample<T>& in, NavSampleRaw& out) noexcept {
  ValueStatus st = ValueStatus::Ok;
  const auto x = detail::quantize(in.x_m, kPositionLsbM, -kPositionRawMax, kPositionRawMax);
  const auto y = detail::quantize(in.y_m, kPositionLsbM, -kPositionRawMax, kPositionRawMax);
  const auto z = detail::quantize(in.z_m, kPositionLsbM, kDepthRawMin, kDepthRawMax);
  const auto th = detail::quantize(in.theta_rad, kAngleLsbRad, -kPitchRawMax, kPitchRawMax);
  double psi = static_cast<double>(in.psi_rad);
  if (std::isfinite(psi)) {
    constexpr double kPi = 3.14159265358979323846;
    psi = std::remainder(psi, 2.0 * kPi);  // [-pi, pi]
    if (psi <= -kPi) psi += 2.0 * kPi;     // (-pi, pi]
  }
  const auto ps = detail::quantize(psi, kAngleLsbRad, -kHeadingRawMax, kHeadingRawMax);
  st = detail::worse(st, x.status);
  st = detail::worse(st, y.status);
  st = detail::worse(st, z.status);
  st = detail::worse(st, th.status);
  st = detail::worse(st, ps.status);
  out.sample_index = in.sample_index;
  out.x = static_cast<std::int32_t>(x.raw);
  out.y = static_cast<std::int32_t>(y.raw);
  out.z = static_cast<std::int32_t>(z.raw);
  out.theta = static_cast<std::int16_t>(th.raw);
  out.psi = static_cast<std::int16_t>(ps.raw);
  return st;
}

template <class T>
NavSample<T> toPhysical(const NavSampleRaw& in, const NavOriginRaw& origin) noexcept {
  const T pos = static_cast<T>(kPositionLsbM);
  const T ang = static_cast<T>(kAngleLsbRad);
  NavSample<T> out;
  out.sample_index = in.sample_index;
  out.x_m = static_cast<T>(static_cast<std::int64_t>(in.x) - static_cast<std::int64_t>(origin.x)) * pos;
  out.y_m = static_cast<T>(static_cast<std::int64_t>(in.y) - static_cast<std::int64_t>(origin.y)) * pos;
  out.z_m = static_cast<T>(in.z) * pos;
  out.theta_rad = static_cast<T>(in.theta) * ang;
  out.psi_rad = static_cast<T>(in.psi) * ang;
  return out;
}

template <class T>
ValueStatus thrusterToRaw(T u, std::int16_t& raw) noexcept {
  // In T, not double: the controller calls this every period, and a Cortex-M4F has no double
  // FPU. Exact for float: u * 8192 is a power-of-two scaling and |raw| <= 8192 < 2^24.
  if (!std::isfinite(u)) {
    raw = 0;
    return ValueStatus::NotFinite;
  }
  const T r = std::round(u * static_cast<T>(8192));
  if (r < static_cast<T>(kThrusterRawMin)) {
    raw = kThrusterRawMin;
    return ValueStatus::Clamped;
  }
  if (r > static_cast<T>(kThrusterRawMax)) {
    raw = kThrusterRawMax;
    return ValueStatus::Clamped;
  }
  raw = static_cast<std::int16_t>(r);
  return ValueStatus::Ok;
}

extern template ValueStatus toRaw<float>(const NavSample<float>&, NavSampleRaw&) noexcept;
extern template ValueStatus toRaw<double>(const NavSample<double>&, NavSampleRaw&) noexcept;
extern template NavSample<float> toPhysical<float>(const NavSampleRaw&, const NavOriginRaw&) noexcept;
extern template NavSample<double> toPhysical<double>(const NavSampleRaw&, const NavOriginRaw&) noexcept;
extern template ValueStatus thrusterToRaw<float>(float, std::int16_t&) noexcept;
extern template ValueStatus thrusterToRaw<double>(double, std::int16_t&) noexcept;

}  // namespace auv::proto
