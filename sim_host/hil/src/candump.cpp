// SPDX-License-Identifier: Apache-2.0
#include "auv/host/candump.hpp"

#include <cctype>
#include <cstdio>

namespace auv::host {
namespace {

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

CandumpParse parseCandumpLine(const std::string& line, CandumpLine& out, std::string& why) {
  std::size_t i = 0;
  const std::size_t n = line.size();
  auto skipSpace = [&] {
    while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
  };
  skipSpace();
  if (i == n || line[i] == '\n' || line[i] == '\r' || line[i] == '#') return CandumpParse::Blank;
  if (line[i] != '(') {
    why = "expected '(' before the timestamp";
    return CandumpParse::Malformed;
  }
  ++i;
  std::uint64_t sec = 0, usec = 0;
  std::size_t digits = 0;
  while (i < n && std::isdigit(static_cast<unsigned char>(line[i]))) {
    sec = sec * 10U + static_cast<std::uint64_t>(line[i] - '0');
    ++i;
    ++digits;
  }
  if (digits == 0 || digits > 12 || i == n || line[i] != '.') {
    why = "timestamp must be seconds.microseconds";
    return CandumpParse::Malformed;
  }
  ++i;
  digits = 0;
  while (i < n && std::isdigit(static_cast<unsigned char>(line[i]))) {
    if (digits < 6) usec = usec * 10U + static_cast<std::uint64_t>(line[i] - '0');
    ++i;
    ++digits;
  }
  for (std::size_t d = digits; d < 6; ++d) usec *= 10U;
  if (digits == 0 || i == n || line[i] != ')') {
    why = "timestamp must be seconds.microseconds";
    return CandumpParse::Malformed;
  }
  ++i;
  skipSpace();
  const std::size_t if_start = i;
  while (i < n && line[i] != ' ' && line[i] != '\t') ++i;
  if (i == if_start || i == n) {
    why = "missing interface or frame";
    return CandumpParse::Malformed;
  }
  out.iface = line.substr(if_start, i - if_start);
  skipSpace();
  std::uint32_t id = 0;
  std::size_t id_digits = 0;
  while (i < n && hexDigit(line[i]) >= 0) {
    id = (id << 4U) | static_cast<std::uint32_t>(hexDigit(line[i]));
    ++i;
    ++id_digits;
  }
  if ((id_digits != 3 && id_digits != 8) || i == n || line[i] != '#') {
    why = "id must be 3 or 8 hex digits followed by '#'";
    return CandumpParse::Malformed;
  }
  ++i;
  CanFrame f{};
  if (id_digits == 3) {
    f.id = id & kCanStdIdMask;
  } else if ((id & kCandumpErrFlag) != 0U) {
    f.id = id & kCanExtIdMask & ~kCandumpErrFlag;
    f.flags = kCanFlagError;
  } else {
    if (id > kCanExtIdMask) {
      why = "extended id above 29 bits";
      return CandumpParse::Malformed;
    }
    f.id = id;
    f.flags = kCanFlagExtended;
  }
  if (i < n && line[i] == '#') {
    why = "CAN FD frame";
    return CandumpParse::Unsupported;
  }
  if (i < n && (line[i] == 'R' || line[i] == 'r')) {
    f.flags = static_cast<std::uint8_t>(f.flags | kCanFlagRemote);
    ++i;
    if (i < n && std::isdigit(static_cast<unsigned char>(line[i]))) {
      f.len = static_cast<std::uint8_t>(line[i] - '0');
      ++i;
    }
    if (f.len > kCanMaxLen) {
      why = "remote frame length above 8";
      return CandumpParse::Malformed;
    }
  } else {
    while (i + 1 < n && hexDigit(line[i]) >= 0 && hexDigit(line[i + 1]) >= 0) {
      if (f.len == kCanMaxLen) {
        why = "more than 8 data bytes";
        return CandumpParse::Malformed;
      }
      f.data[f.len++] = static_cast<std::uint8_t>((hexDigit(line[i]) << 4) | hexDigit(line[i + 1]));
      i += 2;
    }
    // can-utils appends "_<dlc>" for a DLC above the length (classic CAN 9..15): data as is.
    if (i < n && line[i] == '_') {
      i += 2;
    }
  }
  while (i < n && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == '\n')) ++i;
  if (i != n) {
    why = "unexpected text after the frame";
    return CandumpParse::Malformed;
  }
  out.time_us = sec * 1000000U + usec;
  f.timestamp_us = out.time_us;
  out.frame = f;
  return CandumpParse::Ok;
}

std::string formatCandumpLine(std::uint64_t time_us, const std::string& iface, const CanFrame& f) {
  char buf[96];
  const unsigned long long sec = time_us / 1000000U, usec = time_us % 1000000U;
  int k = 0;
  if ((f.flags & kCanFlagError) != 0U) {
    k = std::snprintf(buf, sizeof buf, "(%010llu.%06llu) %s %08X#", sec, usec, iface.c_str(),
                      static_cast<unsigned>((f.id & kCanExtIdMask) | kCandumpErrFlag));
  } else if ((f.flags & kCanFlagExtended) != 0U) {
    k = std::snprintf(buf, sizeof buf, "(%010llu.%06llu) %s %08X#", sec, usec, iface.c_str(),
                      static_cast<unsigned>(f.id & kCanExtIdMask));
  } else {
    k = std::snprintf(buf, sizeof buf, "(%010llu.%06llu) %s %03X#", sec, usec, iface.c_str(),
                      static_cast<unsigned>(f.id & kCanStdIdMask));
  }
  std::string s(buf, k > 0 ? static_cast<std::size_t>(k) : 0U);
  if ((f.flags & kCanFlagRemote) != 0U) {
    s += 'R';
    if (f.len > 0U) s += static_cast<char>('0' + (f.len <= kCanMaxLen ? f.len : kCanMaxLen));
  } else {
    static const char kHex[] = "0123456789ABCDEF";
    for (std::size_t b = 0; b < f.len && b < kCanMaxLen; ++b) {
      s += kHex[f.data[b] >> 4U];
      s += kHex[f.data[b] & 0x0FU];
    }
  }
  s += '\n';
  return s;
}

}  // namespace auv::host
