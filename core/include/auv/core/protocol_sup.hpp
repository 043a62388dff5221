// SPDX-License-Identifier: Apache-2.0
// The supervisor's messages: SupCmd (supervisor -> controller: a command and the heartbeat)
// and CtrlArm (controller -> supervisor: the arming state and the answer to the last command).
// Catalogue entries are in protocol.hpp (kMessages); firmware/protocol/auv.dbc describes the
// same layout for tools and tools/dbc_check.py proves that the two agree.
//
//   0x0C0 SupCmd   SUP->CTRL, every 100 ms (the frame itself is the heartbeat):
//                  byte 2 bits 0..3 command (SupCommand), bits 4..7 reserved (sent 0, ignored);
//                  byte 3 command sequence 0..255; bytes 4..7 reserved (sent 0, ignored).
//   0x182 CtrlArm  CTRL->SUP, every 100 ms and at once on every change of state or answer:
//                  byte 2 bits 0..3 arming state (ArmState), bits 4..7 the command answered;
//                  byte 3 refusal reason (ArmRefusal) of that command; byte 4 its sequence;
//                  byte 5 heartbeat age in control periods (saturating at 255); byte 6 flags:
//                  bit 0 heartbeat lost, bit 1 navigation fresh, bit 2 configuration valid,
//                  bit 3 mission valid (bits 4..7 reserved); byte 7 reserved.
//
// A command is acted on once, when its sequence is 1..127 ahead (modulo 256) of the last one
// answered: a supervisor may repeat a frame against losses, and an old frame replayed changes
// nothing; command None with any sequence is a heartbeat only.
// Both messages carry the E2E header of every message (byte 0 CRC, byte 1 alive counter).
// A value outside its range is OutOfRange: dropped, counted, never acted on.
// No heap, no exceptions, no clock; all calls O(1).
#pragma once

#include <cstdint>

#include "auv/core/can_frame.hpp"
#include "auv/core/e2e.hpp"
#include "auv/core/protocol.hpp"

namespace auv::proto {

/// SupCmd Command signal.
enum class SupCommand : std::uint8_t {
  None = 0,    ///< heartbeat only
  Arm = 1,     ///< arm: run the controller, if the pre-arm checks pass
  Disarm = 2,  ///< disarm: zero thrust; also clears Stopped and Failsafe
  Stop = 3,    ///< commanded stop: zero thrust, latched until Disarm
  Hold = 4,    ///< hold position at the last reference (while armed)
};
inline constexpr std::uint8_t kSupCommandMax = 4;

/// CtrlArm ArmState signal (firmware/app/include/auv/app/supervisor.hpp has the machine).
enum class ArmState : std::uint8_t { Disarmed = 0, Armed = 1, Hold = 2, Stopped = 3, Failsafe = 4 };
inline constexpr std::uint8_t kArmStateMax = 4;

/// CtrlArm Refusal signal: why the command answered was refused (None: accepted).
enum class ArmRefusal : std::uint8_t {
  None = 0,
  NavNotFresh = 1,     ///< arm: no complete navigation sample within the last control period
  ConfigInvalid = 2,   ///< arm: the task's configuration was rejected at start
  MissionInvalid = 3,  ///< arm: no valid mission (trajectory) to fly
  Stopped = 4,         ///< arm: a commanded stop is latched; disarm first
  Failsafe = 5,        ///< arm: a supervisor failsafe is latched; disarm first
  NotArmed = 6,        ///< hold: the controller is not armed
};
inline constexpr std::uint8_t kArmRefusalMax = 6;

/// CtrlArm Flags bits.
namespace armflag {
inline constexpr std::uint8_t kHeartbeatLost = 1U << 0U;
inline constexpr std::uint8_t kNavFresh = 1U << 1U;
inline constexpr std::uint8_t kConfigValid = 1U << 2U;
inline constexpr std::uint8_t kMissionValid = 1U << 3U;
inline constexpr std::uint8_t kDefinedMask = 0x0FU;  ///< bits 4..7 reserved, sent as 0
}  // namespace armflag

/// The alive-counter step a SupCmd receiver accepts: any forward step (a heartbeat receiver
/// must not drop the first frame after lost ones; only a repeated frame is dropped).
inline constexpr std::uint8_t kSupMaxDeltaCounter = 14;

struct SupervisorCommand {
  SupCommand command = SupCommand::None;
  std::uint8_t sequence = 0;
};

struct ArmReport {
  ArmState state = ArmState::Disarmed;
  SupCommand answered = SupCommand::None;  ///< the last command acted on
  ArmRefusal refusal = ArmRefusal::None;   ///< its answer
  std::uint8_t sequence = 0;               ///< its sequence number
  std::uint8_t heartbeat_age = 0;          ///< control periods since the last SupCmd, <= 255
  std::uint8_t flags = 0;                  ///< armflag::k* bits
};

/// Supervisor side: encodes SupCmd frames. A command above kSupCommandMax is sent as None.
class SupCmdEncoder {
 public:
  void encode(const SupervisorCommand& cmd, CanFrame& frame) noexcept;

 private:
  e2e::ProtectState state_{};
};

/// Controller side: checks SupCmd frames (E2E with kSupMaxDeltaCounter, the command range).
class SupCmdReceiver {
 public:
  /// NotHandled for any other frame; a bad SupCmd frame is counted and leaves no trace.
  [[nodiscard]] FrameStatus push(const CanFrame& frame) noexcept;
  /// True once per newly accepted frame (copied to out).
  [[nodiscard]] bool pop(SupervisorCommand& out) noexcept;
  /// Forgets the E2E sequence (the next frame is Initial), not the counters.
  void reset() noexcept;
  [[nodiscard]] const ErrorCounters& counters() const noexcept { return counters_; }

 private:
  e2e::CheckState e2e_{};
  SupervisorCommand latest_{};
  bool fresh_ = false;
  ErrorCounters counters_{};
};

/// Controller side: encodes CtrlArm frames. Fields above their range are sent as the nearest
/// safe value: state as Failsafe, command as None, refusal as None; reserved flag bits as 0.
class CtrlArmEncoder {
 public:
  void encode(const ArmReport& report, CanFrame& frame) noexcept;

 private:
  e2e::ProtectState state_{};
};

/// Supervisor / monitor side: checks CtrlArm frames (E2E, every field's range).
class CtrlArmReceiver {
 public:
  explicit CtrlArmReceiver(std::uint8_t max_delta_counter = kDefaultMaxDeltaCounter) noexcept
      : max_delta_counter_(max_delta_counter) {}
  [[nodiscard]] FrameStatus push(const CanFrame& frame) noexcept;
  [[nodiscard]] bool pop(ArmReport& out) noexcept;
  void reset() noexcept;
  [[nodiscard]] const ErrorCounters& counters() const noexcept { return counters_; }

 private:
  e2e::CheckState e2e_{};
  std::uint8_t max_delta_counter_;
  ArmReport latest_{};
  bool fresh_ = false;
  ErrorCounters counters_{};
};

}  // namespace auv::proto
