// SPDX-License-Identifier: Apache-2.0
// The board console: a byte sink for banners, results and fault reports. One implementation per
// port, chosen at link time (firmware/board/mps2: the CMSDK APB UART0 at 0x40004000, which QEMU
// prints on its stdout with -nographic).
//
// Contract: every call blocks until all bytes are handed to the transmitter (polling, no
// interrupts, no buffering beyond the UART's own), so it is safe from fault handlers. None of the
// calls can fail; before boardInit() they write nothing. No heap, no stdio: the formatting below
// is integer-only on purpose (newlib's printf needs a heap and soft-double for %f).
#pragma once

#include <cstddef>
#include <cstdint>

namespace auv::hal {

/// Writes `size` bytes from `data` (not NUL-terminated, may contain NUL). `data` may be null
/// only when `size` is 0.
void consoleWrite(const char* data, std::size_t size) noexcept;

/// Writes a NUL-terminated string (without the NUL). A null pointer writes nothing.
void consolePrint(const char* text) noexcept;

/// Writes `value` in decimal, with a leading '-' for negative values. Every int64 is exact,
/// including INT64_MIN.
void consoleWriteDec(std::int64_t value) noexcept;

/// Writes `value` as "0x" followed by exactly 8 lower-case hex digits.
void consoleWriteHex(std::uint32_t value) noexcept;

}  // namespace auv::hal
