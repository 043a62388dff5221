// SPDX-License-Identifier: Apache-2.0
// Mission transfer over the bus: the supervisor (SUP) sends a mission as a sequence of MisData
// frames (CAN 0x0D0), the controller (CTRL) answers on MisAck (CAN 0x184). Frame layouts, the
// protocol and its timing: docs/missions.md; both messages for tools: firmware/protocol/auv.dbc.
//
// Every frame is 8 bytes, E2E protected (auv/core/e2e.hpp: byte 0 CRC-8 with data id
// 0xA000 | can id, byte 1 bits 0..3 alive counter). MisData uses byte 1 bits 4..7 for its
// frame kind:
//
//   Header (0)  byte 2 mission id, byte 3 segment count (1..16), bytes 4..7 CRC-32 of
//               [mission id, segment count, payload] (IEEE 802.3: reflected 0xEDB88320, init and
//               xor-out 0xFFFFFFFF; check value 0xCBF43926 over "123456789")
//   Data (1)    byte 2 frame index (0 .. 8 * count - 1), bytes 3..7 the payload's bytes
//               5 * index .. 5 * index + 4
//   Start (2)   byte 2 mission id, bytes 3..6 start step (uint32, the controller's step count at
//               which the mission's step 0 is flown), byte 7 0
//
// The payload is count records of kRecordBytes (40) bytes, one per segment (layout at
// packRecord(); unused bytes 0). Integers little endian. MisAck: byte 2 mission id, byte 3
// status (AckStatus), byte 4 code (MissionError 1..63 or TransferError 64..), bytes 5..6 frame
// index (Resend: the first data frame to send again), byte 7 0.
//
// The receiver places each data frame by its index: frames may come in any order, twice, or not
// at all (a missing one is asked for again, "resend from frame n"); a corrupted frame fails its
// CRC-8 and is dropped like a lost one, and the CRC-32 over the whole payload catches what the
// CRC-8 does not. For MisData the alive counter's sequence is therefore not a drop criterion
// (a reordered frame steps the counter back): the CRC-8 and the counter value (15 is never sent)
// are checked, and a repeated counter (a copy of the frame before) is only counted.
//
// No heap, no exceptions, no clock: the receiver is given the time (any monotonic
// microseconds) with each frame and by poll(). All calls are O(payload) at most.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "auv/core/can_frame.hpp"
#include "auv/core/e2e.hpp"
#include "auv/core/fixed.hpp"
#include "auv/core/mission.hpp"

namespace auv::mission {

// ---------------------------------------------------------------------------------------------
// Bus constants

inline constexpr std::uint32_t kMisDataCanId = 0x0D0U;   ///< SUP -> CTRL
inline constexpr std::uint16_t kMisDataE2eId = 0xA0D0U;  ///< 0xA000 | can id
inline constexpr std::uint32_t kMisAckCanId = 0x184U;    ///< CTRL -> SUP
inline constexpr std::uint16_t kMisAckE2eId = 0xA184U;

inline constexpr std::size_t kRecordBytes = 40;        ///< one segment on the wire
inline constexpr std::size_t kDataBytesPerFrame = 5;   ///< payload bytes of a data frame
inline constexpr std::size_t kFramesPerSegment = kRecordBytes / kDataBytesPerFrame;  ///< 8
inline constexpr std::size_t kMaxPayloadBytes = kMaxSegments * kRecordBytes;        ///< 640
inline constexpr std::size_t kMaxDataFrames = kMaxSegments * kFramesPerSegment;     ///< 128
static_assert(kRecordBytes % kDataBytesPerFrame == 0U, "a record is a whole number of frames");
static_assert(kMaxDataFrames <= 256U, "the frame index is one byte");

/// Receiver timing (docs/missions.md, "Transfer"): a transfer with frames missing and no frame
/// for kFrameGapUs asks for them again; after kMaxResendRequests requests, or kTransferTimeoutUs
/// after its header, it is given up (Rejected, Timeout).
inline constexpr std::uint64_t kFrameGapUs = 200000U;
inline constexpr std::uint64_t kTransferTimeoutUs = 10000000U;
inline constexpr std::uint8_t kMaxResendRequests = 8U;
/// The largest alive-counter step MisAck's receiver takes (loss of frames between two acks).
inline constexpr std::uint8_t kMisAckMaxDeltaCounter = 14U;

/// Wire scalings: physical = raw / per-unit.
inline constexpr std::int64_t kPositionPerM = 10000;    ///< int32, 1e-4 m (also the helix radius)
inline constexpr std::int64_t kAnglePerRad = 10000;     ///< theta int16, psi int32, 1e-4 rad
inline constexpr std::int64_t kSpeedPerMS = 10000;      ///< uint16, 1e-4 m/s (and m/s^2): 6.5535 max
inline constexpr std::int64_t kRatePerUnit = 1000000000;  ///< int32, 1e-9 rad/s or m/s: +-2.147 max
inline constexpr std::int64_t kDurationPerS = 1000;     ///< uint32, ms

enum class FrameKind : std::uint8_t { Header = 0, Data = 1, Start = 2 };

enum class AckStatus : std::uint8_t {
  Accepted = 0,  ///< the mission was received whole and passed validation: it is the mission now
  Rejected = 1,  ///< code says why (a MissionError rule or a TransferError)
  Resend = 2,    ///< send the data frames again from frame (the first one missing)
  Started = 3,   ///< the start command was taken
};
inline constexpr std::uint8_t kAckStatusMax = 3;

/// Codes of the transfer itself, in the MisAck code byte beside the MissionError rules.
enum class TransferError : std::uint8_t {
  None = 0,
  PayloadCrc = 64,      ///< the CRC-32 does not match the payload received
  Timeout = 65,         ///< frames still missing after the resend requests or the transfer timeout
  Format = 66,          ///< a record's unused bytes are not 0
  UnknownMission = 67,  ///< a start command for a mission id that is not the one loaded
  WhileFlying = 68,     ///< a mission or start command completed while the controller is armed
};

struct MissionAck {
  std::uint8_t mission_id = 0;
  AckStatus status = AckStatus::Accepted;
  std::uint8_t code = 0;    ///< 0, a MissionError or a TransferError value
  std::uint16_t frame = 0;  ///< Resend: first data frame index to send again
};

struct StartCommand {
  std::uint8_t mission_id = 0;
  std::uint32_t start_step = 0;
};

// ---------------------------------------------------------------------------------------------
// Segments on the wire

/// One segment in wire units (the integers of the record). Fields a kind does not use are 0.
struct SegmentRaw {
  std::uint8_t kind = 0;  ///< SegmentKind value (anything else is BadKind when converted)
  // Hold: the point; Line: the end point.
  std::int32_t x = 0, y = 0, z = 0;  ///< 1e-4 m
  std::int16_t theta = 0;            ///< 1e-4 rad
  std::int32_t psi = 0;              ///< 1e-4 rad
  std::uint32_t duration_ms = 0;     ///< Hold, Helix
  // Line: 1e-4 m/s, 1e-4 m/s^2.
  std::uint16_t max_speed = 0, max_accel = 0, start_speed = 0, end_speed = 0;
  // Helix: 1e-4 m, 1e-4 rad, 1e-9 rad/s or m/s.
  std::int32_t cx = 0, cy = 0, radius = 0, z0 = 0, yaw0 = 0;
  std::int16_t pitch = 0;
  std::int32_t rate = 0, descent = 0, yaw_rate = 0;
};

struct MissionRaw {
  std::uint8_t count = 0;
  SegmentRaw seg[kMaxSegments]{};
};

/// Writes the record of s (kRecordBytes at rec, unused bytes 0). Layout, bytes inclusive:
///   0      kind
///   Hold   1..4 x, 5..8 y, 9..12 z (int32), 13..14 theta (int16), 15..18 psi, 19..22 duration_ms
///   Line   1..4 x, 5..8 y, 9..12 z, 13..14 theta, 15..18 psi, 19..20 max_speed, 21..22
///          max_accel, 23..24 start_speed, 25..26 end_speed (uint16)
///   Helix  1..4 cx, 5..8 cy, 9..12 radius, 13..14 pitch, 15..18 yaw0, 19..22 duration_ms,
///          23..26 z0, 27..30 rate, 31..34 descent, 35..38 yaw_rate
/// An unknown kind writes the kind byte only.
void packRecord(const SegmentRaw& s, std::uint8_t* rec) noexcept;

/// Reads a record. False (out holds what was read) when a byte that the kind does not use is
/// not 0 (an unknown kind's bytes are not checked: conversion rejects it as BadKind).
[[nodiscard]] bool unpackRecord(const std::uint8_t* rec, SegmentRaw& out) noexcept;

/// CRC-32 (IEEE 802.3) of n bytes, continuing from crc (start with kCrc32Init, finish with
/// crc32Final). data may be null when n == 0.
inline constexpr std::uint32_t kCrc32Init = 0xFFFFFFFFU;
[[nodiscard]] std::uint32_t crc32Update(std::uint32_t crc, const std::uint8_t* data, std::size_t n) noexcept;
[[nodiscard]] constexpr std::uint32_t crc32Final(std::uint32_t crc) { return crc ^ 0xFFFFFFFFU; }

/// The header's CRC-32: over [mission_id, count, payload bytes 0 .. count * kRecordBytes - 1].
[[nodiscard]] std::uint32_t payloadCrc(std::uint8_t mission_id, std::uint8_t count, const std::uint8_t* payload) noexcept;

namespace detail {
/// raw / per_unit in T, rounded to nearest: for double and float a division of two exact
/// values, hence correctly rounded when |raw| < 2^24 (float) or 2^53 (double); for Fixed an
/// integer division (no floating point on the target), saturating.
template <class T>
struct WireScalar {
  static T fromScaled(std::int64_t raw, std::int64_t per_unit) {
    return static_cast<T>(raw) / static_cast<T>(per_unit);
  }
};
template <int F>
struct WireScalar<Fixed<F>> {
  static Fixed<F> fromScaled(std::int64_t raw, std::int64_t per_unit) {
    const std::int64_t num = raw * (std::int64_t{1} << F);
    const std::int64_t half = per_unit / 2;
    const std::int64_t q = num >= 0 ? (num + half) / per_unit : -((-num + half) / per_unit);
    return Fixed<F>::fromRaw(Fixed<F>::saturate(q));
  }
};

/// round(x * per_unit) within [lo, hi]; false when outside or not finite.
template <class T>
bool toScaled(T x, std::int64_t per_unit, std::int64_t lo, std::int64_t hi, std::int64_t& out) {
  const double v = static_cast<double>(x) * static_cast<double>(per_unit);
  if (!std::isfinite(v)) return false;
  const double r = std::round(v);
  if (r < static_cast<double>(lo) || r > static_cast<double>(hi)) return false;
  out = static_cast<std::int64_t>(r);
  return true;
}
}  // namespace detail

/// Wire -> model. BadKind for an unknown kind (out untouched); converts every field otherwise,
/// without validating (MissionTrajectory::load() validates).
template <class T>
MissionError fromRaw(const SegmentRaw& in, Segment<T>& out) noexcept {
  using W = detail::WireScalar<T>;
  using C = detail::WireScalar<typename Math<T>::Coef>;
  if (in.kind >= kSegmentKindCount) return MissionError::BadKind;
  Segment<T> s;
  s.kind = static_cast<SegmentKind>(in.kind);
  s.point = Pose<T>{W::fromScaled(in.x, kPositionPerM), W::fromScaled(in.y, kPositionPerM),
                    W::fromScaled(in.z, kPositionPerM), W::fromScaled(in.theta, kAnglePerRad),
                    W::fromScaled(in.psi, kAnglePerRad)};
  s.duration_s = W::fromScaled(in.duration_ms, kDurationPerS);
  s.max_speed_m_s = W::fromScaled(in.max_speed, kSpeedPerMS);
  s.max_accel_m_s2 = W::fromScaled(in.max_accel, kSpeedPerMS);
  s.start_speed_m_s = W::fromScaled(in.start_speed, kSpeedPerMS);
  s.end_speed_m_s = W::fromScaled(in.end_speed, kSpeedPerMS);
  s.helix = HelixParams<T>{W::fromScaled(in.cx, kPositionPerM),  W::fromScaled(in.cy, kPositionPerM),
                           W::fromScaled(in.radius, kPositionPerM), C::fromScaled(in.rate, kRatePerUnit),
                           W::fromScaled(in.z0, kPositionPerM),  C::fromScaled(in.descent, kRatePerUnit),
                           W::fromScaled(in.pitch, kAnglePerRad), W::fromScaled(in.yaw0, kAnglePerRad),
                           C::fromScaled(in.yaw_rate, kRatePerUnit)};
  out = s;
  return MissionError::None;
}

/// Wire -> model for a whole mission: NoSegments / TooManySegments for a count outside
/// 1..kMaxSegments, BadKind for an unknown kind (out is then partly filled); not validated.
template <class T>
Verdict fromRaw(const MissionRaw& in, Mission<T>& out) noexcept {
  out.clear();
  if (in.count == 0U) return {MissionError::NoSegments, 0};
  if (in.count > kMaxSegments) return {MissionError::TooManySegments, 0};
  for (std::uint8_t i = 0; i < in.count; ++i) {
    Segment<T> s;
    const MissionError e = fromRaw(in.seg[i], s);
    if (e != MissionError::None) return {e, i};
    (void)out.push(s);
  }
  return {};
}

/// Model -> wire (the supervisor's side; double or float only, host code). Rounds to the wire's
/// resolution; false (out partly written) when a value does not fit its field or is not finite.
template <class T>
bool toRaw(const Segment<T>& in, SegmentRaw& out) noexcept {
  static_assert(std::is_floating_point<T>::value, "toRaw is the sender's conversion (double or float)");
  out = SegmentRaw{};
  out.kind = static_cast<std::uint8_t>(in.kind);
  std::int64_t v[16] = {};
  const auto i32 = [](T x, std::int64_t per, std::int64_t& o) {
    return detail::toScaled(x, per, INT32_MIN, INT32_MAX, o);
  };
  const auto i16 = [](T x, std::int64_t per, std::int64_t& o) {
    return detail::toScaled(x, per, INT16_MIN, INT16_MAX, o);
  };
  const auto u16 = [](T x, std::int64_t per, std::int64_t& o) { return detail::toScaled(x, per, 0, UINT16_MAX, o); };
  const auto u32 = [](T x, std::int64_t per, std::int64_t& o) { return detail::toScaled(x, per, 0, UINT32_MAX, o); };
  switch (in.kind) {
    case SegmentKind::Hold:
    case SegmentKind::Line: {
      if (!i32(in.point.x_m, kPositionPerM, v[0]) || !i32(in.point.y_m, kPositionPerM, v[1]) ||
          !i32(in.point.z_m, kPositionPerM, v[2]) || !i16(in.point.theta_rad, kAnglePerRad, v[3]) ||
          !i32(in.point.psi_rad, kAnglePerRad, v[4]))
        return false;
      out.x = static_cast<std::int32_t>(v[0]);
      out.y = static_cast<std::int32_t>(v[1]);
      out.z = static_cast<std::int32_t>(v[2]);
      out.theta = static_cast<std::int16_t>(v[3]);
      out.psi = static_cast<std::int32_t>(v[4]);
      if (in.kind == SegmentKind::Hold) {
        if (!u32(in.duration_s, kDurationPerS, v[5])) return false;
        out.duration_ms = static_cast<std::uint32_t>(v[5]);
        return true;
      }
      if (!u16(in.max_speed_m_s, kSpeedPerMS, v[6]) || !u16(in.max_accel_m_s2, kSpeedPerMS, v[7]) ||
          !u16(in.start_speed_m_s, kSpeedPerMS, v[8]) || !u16(in.end_speed_m_s, kSpeedPerMS, v[9]))
        return false;
      out.max_speed = static_cast<std::uint16_t>(v[6]);
      out.max_accel = static_cast<std::uint16_t>(v[7]);
      out.start_speed = static_cast<std::uint16_t>(v[8]);
      out.end_speed = static_cast<std::uint16_t>(v[9]);
      return true;
    }
    case SegmentKind::Helix: {
      const HelixParams<T>& h = in.helix;
      if (!i32(h.center_x_m, kPositionPerM, v[0]) || !i32(h.center_y_m, kPositionPerM, v[1]) ||
          !i32(h.radius_m, kPositionPerM, v[2]) || !i16(h.pitch_rad, kAnglePerRad, v[3]) ||
          !i32(h.yaw0_rad, kAnglePerRad, v[4]) || !u32(in.duration_s, kDurationPerS, v[5]) ||
          !i32(h.z0_m, kPositionPerM, v[6]) || !i32(h.rate_rad_s, kRatePerUnit, v[7]) ||
          !i32(h.descent_m_s, kRatePerUnit, v[8]) || !i32(h.yaw_rate_rad_s, kRatePerUnit, v[9]))
        return false;
      out.cx = static_cast<std::int32_t>(v[0]);
      out.cy = static_cast<std::int32_t>(v[1]);
      out.radius = static_cast<std::int32_t>(v[2]);
      out.pitch = static_cast<std::int16_t>(v[3]);
      out.yaw0 = static_cast<std::int32_t>(v[4]);
      out.duration_ms = static_cast<std::uint32_t>(v[5]);
      out.z0 = static_cast<std::int32_t>(v[6]);
      out.rate = static_cast<std::int32_t>(v[7]);
      out.descent = static_cast<std::int32_t>(v[8]);
      out.yaw_rate = static_cast<std::int32_t>(v[9]);
      return true;
    }
    default: return false;
  }
}

/// Model -> wire for a whole mission (see toRaw(Segment)); false when a segment does not fit.
template <class T>
bool toRaw(const Mission<T>& in, MissionRaw& out) noexcept {
  out = MissionRaw{};
  out.count = static_cast<std::uint8_t>(in.size());
  for (std::size_t i = 0; i < in.size(); ++i)
    if (!toRaw(in[i], out.seg[i])) return false;
  return true;
}

// ---------------------------------------------------------------------------------------------
// Sender (supervisor side)

/// Sends one mission: the header, then the data frames in order; after a Resend ack, from the
/// frame asked for. One instance per sending node (it holds MisData's alive counter, which the
/// start command shares).
class MissionSender {
 public:
  /// Packs m for sending as mission_id; false (nothing to send) for a count outside
  /// 1..kMaxSegments. next() then gives the header first.
  [[nodiscard]] bool begin(std::uint8_t mission_id, const MissionRaw& m) noexcept;

  /// The next frame of the transfer, E2E protected; false (out untouched) when all were sent.
  [[nodiscard]] bool next(CanFrame& out) noexcept;

  /// Continue from data frame n (a Resend ack); n at or beyond the end sends nothing more.
  void resendFrom(std::uint16_t n) noexcept;
  /// From the header again (e.g. no answer for a while: the header may have been lost).
  void restart() noexcept;

  /// Handles an ack of this mission: Resend moves to its frame; true when the transfer is over
  /// (Accepted or Rejected). An ack of another mission id is ignored (false).
  [[nodiscard]] bool onAck(const MissionAck& ack) noexcept;

  /// The start command (mission id, start step), E2E protected.
  void encodeStart(const StartCommand& cmd, CanFrame& out) noexcept;

  [[nodiscard]] std::uint16_t dataFrameCount() const noexcept { return data_frames_; }
  [[nodiscard]] std::uint8_t missionId() const noexcept { return id_; }

 private:
  void protect(CanFrame& f, FrameKind kind) noexcept;

  e2e::ProtectState e2e_{};
  std::uint8_t payload_[kMaxPayloadBytes] = {};
  std::uint8_t id_ = 0;
  std::uint8_t count_ = 0;
  std::uint32_t crc_ = 0;
  std::uint16_t data_frames_ = 0;
  std::uint16_t next_ = 0;      ///< next data frame
  bool header_due_ = false;
  bool active_ = false;
};

/// Decodes MisAck (supervisor side): E2E (the usual sequence rules), status and code range.
class MisAckReceiver {
 public:
  enum class Result : std::uint8_t { Taken, NotHandled, Dropped };
  [[nodiscard]] Result push(const CanFrame& frame) noexcept;
  /// True once per ack taken (the newest; out untouched otherwise).
  [[nodiscard]] bool popAck(MissionAck& out) noexcept;

 private:
  e2e::CheckState e2e_{};
  MissionAck ack_{};
  bool fresh_ = false;
};

// ---------------------------------------------------------------------------------------------
// Receiver (controller side)

/// Frame counters of the receiver, each saturating at 255.
struct TransferCounters {
  std::uint8_t crc = 0;          ///< CRC-8 failures
  std::uint8_t length = 0;       ///< not 8 bytes, remote frame
  std::uint8_t counter = 0;      ///< alive counter 15 (dropped) or repeated (a copy: taken by its index)
  std::uint8_t format = 0;       ///< unknown frame kind, index out of range, reserved byte set
  std::uint8_t duplicate = 0;    ///< a data frame already held
  std::uint8_t unexpected = 0;   ///< a data frame with no transfer in progress
  std::uint8_t resends = 0;      ///< resend requests made
};

/// Assembles MisData frames into a mission. Outputs, each taken once: popMission() (received
/// whole, CRC-32 good, records well formed: the application converts, loads and acknowledges it,
/// see answerMission()), popStart() (a start command), popAck() (the receiver's own answers:
/// Resend, and Rejected for a bad header, a CRC-32 mismatch, a malformed record or a timeout).
class MissionReceiver {
 public:
  enum class Result : std::uint8_t {
    Taken,       ///< header, new data frame or start command used
    Duplicate,   ///< data frame already held (dropped)
    NotHandled,  ///< not MisData (other id, extended, error frame)
    Dropped,     ///< bad E2E (length, CRC, counter 15), bad layout, or no transfer for it
  };

  /// Feeds one frame received at now_us.
  [[nodiscard]] Result push(const CanFrame& frame, std::uint64_t now_us) noexcept;
  /// Time passes: asks for missing frames after kFrameGapUs of silence, gives up after
  /// kMaxResendRequests requests or kTransferTimeoutUs.
  void poll(std::uint64_t now_us) noexcept;

  [[nodiscard]] bool popMission(MissionRaw& out, std::uint8_t& mission_id) noexcept;
  [[nodiscard]] bool popStart(StartCommand& out) noexcept;
  /// The newest pending answer (an older one not yet taken is replaced).
  [[nodiscard]] bool popAck(MissionAck& out) noexcept;

  /// True while a transfer is in progress (header taken, frames missing).
  [[nodiscard]] bool receiving() const noexcept { return receiving_; }
  /// Data frames of the transfer in progress still missing.
  [[nodiscard]] std::uint16_t missingFrames() const noexcept;
  [[nodiscard]] const TransferCounters& counters() const noexcept { return counters_; }
  /// Back to idle, counters kept.
  void reset() noexcept;

 private:
  void onHeader(const CanFrame& f, std::uint64_t now_us) noexcept;
  Result onData(const CanFrame& f, std::uint64_t now_us) noexcept;
  void complete() noexcept;
  void reject(std::uint8_t code) noexcept;
  void askResend() noexcept;
  [[nodiscard]] bool have(std::uint16_t i) const noexcept;
  [[nodiscard]] std::uint16_t firstMissing() const noexcept;

  e2e::CheckState e2e_{};
  std::uint8_t payload_[kMaxPayloadBytes] = {};
  std::uint8_t have_[kMaxDataFrames / 8U] = {};
  std::uint8_t id_ = 0;
  std::uint8_t count_ = 0;
  std::uint32_t crc_ = 0;
  std::uint16_t data_frames_ = 0;
  std::uint16_t received_ = 0;
  std::uint64_t start_us_ = 0;
  std::uint64_t last_us_ = 0;
  std::uint8_t requests_ = 0;
  bool receiving_ = false;
  MissionRaw mission_{};
  std::uint8_t mission_id_ = 0;
  bool mission_fresh_ = false;
  StartCommand start_{};
  bool start_fresh_ = false;
  MissionAck ack_{};
  bool ack_fresh_ = false;
  TransferCounters counters_{};
};

/// Encodes MisAck (controller side); holds its alive counter.
class MisAckEncoder {
 public:
  void encode(const MissionAck& ack, CanFrame& out) noexcept;

 private:
  e2e::ProtectState e2e_{};
};

/// The application's answer to a received mission: converts it into scratch, loads it into traj
/// (validated, all or nothing) and returns Accepted, or Rejected with the rule's code and the
/// segment in frame (traj unchanged). scratch is working memory (a Mission is 1.3 KiB in float:
/// kept off the stack), left holding the converted mission.
template <class T>
MissionAck answerMission(const MissionRaw& raw, std::uint8_t mission_id, MissionTrajectory<T>& traj,
                         Mission<T>& scratch) noexcept {
  MissionAck ack;
  ack.mission_id = mission_id;
  Mission<T>& m = scratch;
  Verdict v = fromRaw(raw, m);
  if (v.ok()) v = traj.load(m);
  ack.status = v.ok() ? AckStatus::Accepted : AckStatus::Rejected;
  ack.code = static_cast<std::uint8_t>(v.error);
  ack.frame = v.segment;
  return ack;
}

/// The application's answer to a start command: Started when it names the mission loaded
/// (loaded_id, loaded true), Rejected UnknownMission otherwise.
[[nodiscard]] MissionAck answerStart(const StartCommand& cmd, bool loaded, std::uint8_t loaded_id) noexcept;

}  // namespace auv::mission
