// SPDX-License-Identifier: Apache-2.0
// The `candump -L` log format (can-utils' "log file" format), one frame per line:
//
//   (1699999999.123456) vcan0 100#00112233445566AA
//
// Timestamp in seconds with six decimals, interface name, then the id in hex (3 digits for a
// standard id, 8 for an extended one; an error frame has 8 digits with CAN_ERR_FLAG 0x20000000
// set), '#', and the data as hex byte pairs ("R" for a remote frame, optionally followed by its
// length digit). CAN FD lines ("##") are not ours and are reported as unsupported.
//
// Host-only wiring (auv-sim --log, auv-replay): never in an MCU image.
#pragma once

#include <cstdint>
#include <string>

#include "auv/core/can_frame.hpp"

namespace auv::host {

inline constexpr std::uint32_t kCandumpErrFlag = 0x20000000U;

enum class CandumpParse : std::uint8_t {
  Ok,
  Blank,        ///< empty or whitespace-only line, or a '#' comment: skip it
  Malformed,    ///< not "(sec.usec) iface ID#DATA"
  Unsupported,  ///< a CAN FD frame ("##")
};

struct CandumpLine {
  std::uint64_t time_us = 0;  ///< the line's timestamp
  std::string iface;
  CanFrame frame{};           ///< timestamp_us = time_us
};

/// Parses one line (without or with its trailing newline). On Malformed/Unsupported, why says
/// what is wrong; out is unspecified.
[[nodiscard]] CandumpParse parseCandumpLine(const std::string& line, CandumpLine& out, std::string& why);

/// Formats one frame as a candump -L line, with a trailing newline.
[[nodiscard]] std::string formatCandumpLine(std::uint64_t time_us, const std::string& iface,
                                            const CanFrame& frame);

}  // namespace auv::host
