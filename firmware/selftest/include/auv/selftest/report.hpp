// SPDX-License-Identifier: Apache-2.0
// Output helpers of the self-test and benchmark images: FNV-1a digests, the bit pattern of a
// scalar, and a line buffer written to the board console (integer formatting only: no printf on
// the target). The host reference program links the same code with a stdout console.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "auv/hal/console.hpp"

namespace auv::selftest {

/// 32-bit FNV-1a over bytes fed in order; multi-byte values little endian.
class Fnv1a {
 public:
  void byte(std::uint8_t b) {
    h_ ^= b;
    h_ *= 16777619u;
  }
  void u16(std::uint16_t v) {
    byte(static_cast<std::uint8_t>(v & 0xFFu));
    byte(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) byte(static_cast<std::uint8_t>((v >> (8 * i)) & 0xFFu));
  }
  std::uint32_t value() const { return h_; }

 private:
  std::uint32_t h_ = 2166136261u;
};

/// Bit pattern of a float (IEEE-754 single).
inline std::uint32_t scalarBits(float x) {
  std::uint32_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

/// One console line, built in a fixed buffer (longer lines are cut at kCapacity).
class Line {
 public:
  static constexpr std::size_t kCapacity = 200;

  Line& str(const char* s) {
    while (*s != '\0') put(*s++);
    return *this;
  }
  Line& dec(std::uint32_t v) {
    char tmp[10];
    std::size_t n = 0;
    do {
      tmp[n++] = static_cast<char>('0' + v % 10u);
      v /= 10u;
    } while (v != 0u);
    while (n > 0) put(tmp[--n]);
    return *this;
  }
  Line& sdec(std::int32_t v) {
    if (v < 0) {
      put('-');
      return dec(static_cast<std::uint32_t>(-(static_cast<std::int64_t>(v))));
    }
    return dec(static_cast<std::uint32_t>(v));
  }
  /// Exactly `digits` lower-case hex digits of the low bits of v.
  Line& hex(std::uint32_t v, int digits = 8) {
    for (int i = digits - 1; i >= 0; --i) put("0123456789abcdef"[(v >> (4 * i)) & 0xFu]);
    return *this;
  }
  Line& sp() {
    put(' ');
    return *this;
  }
  /// Writes the line and a newline to the console and empties the buffer.
  void end() {
    put('\n');
    hal::consoleWrite(buf_, n_);
    n_ = 0;
  }

 private:
  void put(char c) {
    if (n_ < kCapacity) buf_[n_++] = c;
  }
  char buf_[kCapacity + 1];
  std::size_t n_ = 0;
};

}  // namespace auv::selftest
