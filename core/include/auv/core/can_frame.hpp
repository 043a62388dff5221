// SPDX-License-Identifier: Apache-2.0
// The one CAN frame type of the project, shared by the codec (core/) and every CAN port (hal/).
// Plain data, no invariants enforced by the type: producers keep len <= 8 and id within 11 bits
// (29 bits with kCanFlagExtended); consumers check (the E2E check rejects len != 8).
//
// Byte order helpers: every multi-byte field on our bus is little endian (DBC "@1", Intel).
// They read or write exactly the named number of bytes at p; p must point into a buffer that
// holds them (a contract, not checked). They cannot fail.
#pragma once

#include <cstddef>
#include <cstdint>

namespace auv {

inline constexpr std::uint8_t kCanFlagExtended = 0x01U;  ///< 29-bit id (we send standard ids only)
inline constexpr std::uint8_t kCanFlagRemote = 0x02U;    ///< remote transmission request
inline constexpr std::uint8_t kCanFlagError = 0x04U;     ///< error frame reported by the port
inline constexpr std::uint32_t kCanStdIdMask = 0x7FFU;
inline constexpr std::uint32_t kCanExtIdMask = 0x1FFFFFFFU;
inline constexpr std::size_t kCanMaxLen = 8U;

struct CanFrame {
  std::uint32_t id = 0;            ///< 11-bit (standard) or 29-bit (kCanFlagExtended) identifier
  std::uint8_t flags = 0;          ///< kCanFlag* bits
  std::uint8_t len = 0;            ///< 0..8 data bytes (classic CAN: len == dlc)
  std::uint8_t data[kCanMaxLen] = {};
  std::uint64_t timestamp_us = 0;  ///< receive time on the port's monotonic clock; 0 = none
};

/// True for a classic data frame with a standard (11-bit) id: the only kind our protocol uses.
constexpr bool isStandardDataFrame(const CanFrame& f) {
  return (f.flags & (kCanFlagExtended | kCanFlagRemote | kCanFlagError)) == 0U &&
         f.id <= kCanStdIdMask;
}

namespace le {

constexpr void storeU16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xFFU);
  p[1] = static_cast<std::uint8_t>((v >> 8U) & 0xFFU);
}
constexpr void storeU32(std::uint8_t* p, std::uint32_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xFFU);
  p[1] = static_cast<std::uint8_t>((v >> 8U) & 0xFFU);
  p[2] = static_cast<std::uint8_t>((v >> 16U) & 0xFFU);
  p[3] = static_cast<std::uint8_t>((v >> 24U) & 0xFFU);
}
/// Two's complement on the wire.
constexpr void storeI16(std::uint8_t* p, std::int16_t v) { storeU16(p, static_cast<std::uint16_t>(v)); }
constexpr void storeI32(std::uint8_t* p, std::int32_t v) { storeU32(p, static_cast<std::uint32_t>(v)); }

constexpr std::uint16_t loadU16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(static_cast<std::uint16_t>(p[0]) |
                                    static_cast<std::uint16_t>(static_cast<std::uint16_t>(p[1]) << 8U));
}
constexpr std::uint32_t loadU32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8U) |
         (static_cast<std::uint32_t>(p[2]) << 16U) | (static_cast<std::uint32_t>(p[3]) << 24U);
}
/// Two's complement on the wire; the conversion is well defined in C++17 on every target we
/// build for (two's complement, modular unsigned-to-signed conversion, guaranteed from C++20).
constexpr std::int16_t loadI16(const std::uint8_t* p) { return static_cast<std::int16_t>(loadU16(p)); }
constexpr std::int32_t loadI32(const std::uint8_t* p) { return static_cast<std::int32_t>(loadU32(p)); }

}  // namespace le
}  // namespace auv
