// SPDX-License-Identifier: Apache-2.0
// Controller telemetry on the bus: what each channel's observer and law computed in one step, so
// that a test engineer can see the ADRC claim (z3 follows the real disturbance) on a vehicle.
//
// One telemetry set = 15 frames, three per channel c (0 x, 1 y, 2 z, 3 theta, 4 psi), CAN id
// kTelemetryFirstId + 3c + part, every frame 8 bytes, little endian, E2E protected like every
// message of the bus (auv/core/e2e.hpp: byte 0 CRC, byte 1 alive counter, data id 0xA000 | id):
//
//   part A  Ref   int32 2..5  1e-4 m | rad   the reference r of the step
//           Z2    int16 6..7  1e-3 m/s | rad/s   observer rate estimate
//   part B  Z1    int32 2..5  1e-4 m | rad   observer output estimate
//           Z3    int16 6..7  1e-3 m/s^2 | rad/s^2   observer total-disturbance estimate
//   part C  Sigma int16 2..3  1e-3 m | rad   the NTSM law's sliding variable s; kSigmaNone when
//                                            the law has none (LADRC)
//           U     int16 4..5  1e-3 m/s^2 | rad/s^2   the virtual control applied
//           SampleIndex uint16 6..7          the navigation sample the step acted on
//
// Values outside a field's range are clamped to it (the int16 fields saturate at +-32.767, a
// start-up transient may reach that; the set says so by ValueStatus). The psi channel carries
// the controller's unwrapped heading branch (z1 and r may leave (-pi, pi]). The control task
// sends a set every telemetry period (app::AppDefaults), not every control period: the bus load
// per set is in docs/protocol.md. No heap, no exceptions, no clock; all calls O(1).
#pragma once

#include <cstddef>
#include <cstdint>

#include "auv/core/can_frame.hpp"
#include "auv/core/e2e.hpp"

namespace auv::proto::tlm {

inline constexpr std::size_t kChannels = 5;
inline constexpr std::size_t kPartsPerChannel = 3;
inline constexpr std::size_t kFrameCount = kChannels * kPartsPerChannel;  ///< frames per set
inline constexpr std::uint32_t kTelemetryFirstId = 0x1A0U;  ///< TlmXA; TlmPsiC = 0x1AE
inline constexpr std::uint16_t kDataIdBase = 0xA000U;       ///< data id = kDataIdBase | id

inline constexpr double kPositionLsb = 1e-4;      ///< Ref, Z1: m or rad
inline constexpr double kRateLsb = 1e-3;          ///< Z2: m/s or rad/s
inline constexpr double kAccelerationLsb = 1e-3;  ///< Z3, U: m/s^2 or rad/s^2
inline constexpr double kSigmaLsb = 1e-3;         ///< Sigma: m or rad
inline constexpr std::int32_t kPositionRawMax = 2147483647;  ///< -2^31 reserved
inline constexpr std::int16_t kSmallRawMax = 32767;          ///< Z2, Z3, Sigma, U; -32768 reserved
inline constexpr std::int16_t kSigmaNone = -32768;           ///< "the law has no sliding variable"

enum class Part : std::uint8_t { A = 0, B = 1, C = 2 };

/// CAN id of a channel's part: kTelemetryFirstId + 3 channel + part. channel must be < 5.
constexpr std::uint32_t idOf(std::size_t channel, Part part) {
  return kTelemetryFirstId + static_cast<std::uint32_t>(channel * kPartsPerChannel) +
         static_cast<std::uint32_t>(part);
}
constexpr std::uint16_t dataIdOf(std::uint32_t can_id) {
  return static_cast<std::uint16_t>(kDataIdBase | can_id);
}

/// One channel in raw LSBs (exact, what is on the bus).
struct ChannelRaw {
  std::int32_t ref = 0;
  std::int32_t z1 = 0;
  std::int16_t z2 = 0;
  std::int16_t z3 = 0;
  std::int16_t sigma = kSigmaNone;
  std::int16_t u = 0;
};

struct SetRaw {
  ChannelRaw ch[kChannels]{};
  std::uint16_t sample_index = 0;
};

class TelemetryEncoder {
 public:
  /// Fills frames[0..14] (channel-major: x A, x B, x C, y A, ...), E2E protected; send them in
  /// this order. A reserved raw value (-2^31 in Ref or Z1, -32768 in Z2, Z3 or U) is sent as the
  /// field's minimum instead. Cannot fail.
  void encode(const SetRaw& set, CanFrame (&frames)[kFrameCount]) noexcept;
  /// Frame `slot` (0..14, the order of encode()) of the set alone, the same bits as encode()'s
  /// frames[slot] (each slot has its own alive counter): for a sender that pushes each frame as
  /// it is made, without 15 frames on its stack. A slot above 14 is taken as 14.
  void encodeFrame(const SetRaw& set, std::size_t slot, CanFrame& frame) noexcept;

 private:
  e2e::ProtectState state_[kFrameCount]{};
};

/// Receiver of telemetry sets (for host tools and tests; the controller only sends). The 15
/// frames of one set share their alive counter (each frame has its own E2E sequence and every
/// set advances all of them by one), which is how parts A and B, which carry no sample index,
/// are matched to their set.
class TelemetryReceiver {
 public:
  enum class Result : std::uint8_t {
    NotTelemetry,  ///< another id, or an extended / error frame
    Rejected,      ///< E2E check failed (length, CRC, counter) or a part C whose sample index
                   ///< differs from the set's; the frame is dropped
    Added,         ///< taken into the set being assembled
    Completed,     ///< the last frame of a set: set() holds it, complete and consistent
  };

  /// A frame whose alive counter differs from the set being assembled starts a new set (the
  /// old one, incomplete, is abandoned and counted).
  Result onFrame(const CanFrame& frame) noexcept;
  const SetRaw& set() const { return set_; }
  std::uint32_t completed() const { return completed_; }
  std::uint32_t rejected() const { return rejected_; }
  std::uint32_t abandoned() const { return abandoned_; }

 private:
  e2e::CheckState e2e_[kFrameCount]{};
  SetRaw partial_{};
  SetRaw set_{};
  std::uint16_t mask_ = 0;  ///< bit per frame of partial_
  std::uint8_t counter_ = 0;
  bool have_index_ = false;
  std::uint32_t completed_ = 0;
  std::uint32_t rejected_ = 0;
  std::uint32_t abandoned_ = 0;
};

}  // namespace auv::proto::tlm
