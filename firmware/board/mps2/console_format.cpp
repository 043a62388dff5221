// SPDX-License-Identifier: Apache-2.0
// Integer formatting for the console, on top of the port's consoleWrite(). Port-independent.
#include <cstddef>
#include <cstdint>

#include "auv/hal/console.hpp"

namespace auv::hal {

void consolePrint(const char* text) noexcept {
  if (text == nullptr) return;
  std::size_t n = 0;
  while (text[n] != '\0') ++n;
  consoleWrite(text, n);
}

void consoleWriteDec(std::int64_t value) noexcept {
  // Magnitude in unsigned arithmetic, so that INT64_MIN needs no special case.
  std::uint64_t magnitude = static_cast<std::uint64_t>(value);
  if (value < 0) magnitude = ~magnitude + 1u;
  char buf[21];  // 19 digits of 2^63 plus sign, one spare
  std::size_t pos = sizeof buf;
  do {
    buf[--pos] = static_cast<char>('0' + static_cast<int>(magnitude % 10u));
    magnitude /= 10u;
  } while (magnitude != 0u);
  if (value < 0) buf[--pos] = '-';
  consoleWrite(buf + pos, sizeof buf - pos);
}

void consoleWriteHex(std::uint32_t value) noexcept {
  static constexpr char kDigits[] = "0123456789abcdef";
  char buf[10] = {'0', 'x'};
  for (std::size_t i = 0; i < 8; ++i) {
    buf[9 - i] = kDigits[value & 0xFu];
    value >>= 4;
  }
  consoleWrite(buf, sizeof buf);
}

}  // namespace auv::hal
