// SPDX-License-Identifier: Apache-2.0
// The candump -L line parser and formatter (sim_host/hil/src/candump.cpp, auv-replay's input and
// auv-sim --log's output) at every edge of the format documented in candump.hpp: the timestamp
// (1 to 12 digits of seconds, microseconds padded or cut to 6), 3- or 8-digit ids, the 29-bit
// limit, error frames, remote frames and their length, 0 to 8 data bytes, CAN FD reported as
// unsupported, trailing text refused; and format -> parse giving the same frame back.
#include <string>

#include "auv/host/candump.hpp"

#include <CppUTest/TestHarness.h>

using auv::host::CandumpLine;
using auv::host::CandumpParse;

namespace {

CandumpParse parse(const std::string& text, CandumpLine& out) {
  std::string why;
  const CandumpParse r = auv::host::parseCandumpLine(text, out, why);
  if (r == CandumpParse::Malformed || r == CandumpParse::Unsupported) CHECK(!why.empty());
  return r;
}

CandumpParse parse(const std::string& text) {
  CandumpLine out;
  return parse(text, out);
}

}  // namespace

TEST_GROUP(CandumpParser){};

TEST(CandumpParser, TimestampSecondsAndMicroseconds) {
  CandumpLine l;
  CHECK(CandumpParse::Ok == parse("(1699999999.123456) vcan0 100#00", l));
  CHECK_EQUAL(1699999999123456ULL, l.time_us);
  CHECK_EQUAL(l.time_us, l.frame.timestamp_us);
  STRCMP_EQUAL("vcan0", l.iface.c_str());
  CHECK(CandumpParse::Ok == parse("(12.5) vcan0 100#", l));  // short fraction: tenths
  CHECK_EQUAL(12500000ULL, l.time_us);
  CHECK(CandumpParse::Ok == parse("(3.1234567) vcan0 100#", l));  // beyond 6 digits: cut
  CHECK_EQUAL(3123456ULL, l.time_us);
  CHECK(CandumpParse::Ok == parse("(999999999999.000001) vcan0 100#", l));  // 12 digits
  CHECK_EQUAL(999999999999000001ULL, l.time_us);
  CHECK(CandumpParse::Malformed == parse("(1000000000000.0) vcan0 100#"));  // 13 digits
  CHECK(CandumpParse::Malformed == parse("(.5) vcan0 100#"));
  CHECK(CandumpParse::Malformed == parse("(5.) vcan0 100#"));
  CHECK(CandumpParse::Malformed == parse("5.0 vcan0 100#"));
}

TEST(CandumpParser, IdsOfThreeOrEightHexDigitsInEitherCase) {
  CandumpLine l;
  CHECK(CandumpParse::Ok == parse("(1.0) can0 7FF#", l));
  CHECK_EQUAL(0x7FFU, l.frame.id);
  CHECK_EQUAL(0, l.frame.flags);
  CHECK(CandumpParse::Ok == parse("(1.0) can0 7ff#", l));
  CHECK_EQUAL(0x7FFU, l.frame.id);
  CHECK(CandumpParse::Ok == parse("(1.0) can0 1FFFFFFF#", l));
  CHECK_EQUAL(0x1FFFFFFFU, l.frame.id);
  CHECK_EQUAL(auv::kCanFlagExtended, l.frame.flags);
  CHECK(CandumpParse::Malformed == parse("(1.0) can0 1F#"));
  CHECK(CandumpParse::Malformed == parse("(1.0) can0 1FFF#"));
  CHECK(CandumpParse::Ok == parse("(1.0) can0 0001FFFF#", l));  // 8 digits: extended
  CHECK(CandumpParse::Malformed == parse("(1.0) can0 100"));
}

TEST(CandumpParser, ErrorFramesAndThe29BitLimit) {
  CandumpLine l;
  CHECK(CandumpParse::Ok == parse("(1.0) can0 20000004#0004000000000000", l));
  CHECK_EQUAL(auv::kCanFlagError, l.frame.flags);
  CHECK_EQUAL(0x4U, l.frame.id);
  // An 8-digit id above 29 bits without the error flag is not a CAN id.
  CHECK(CandumpParse::Malformed == parse("(1.0) can0 40000000#"));
  CHECK(CandumpParse::Malformed == parse("(1.0) can0 DFFFFFFF#"));
}

TEST(CandumpParser, DataBytesZeroToEight) {
  CandumpLine l;
  CHECK(CandumpParse::Ok == parse("(1.0) can0 123#", l));
  CHECK_EQUAL(0, l.frame.len);
  CHECK(CandumpParse::Ok == parse("(1.0) can0 123#0123456789ABCDEF", l));
  CHECK_EQUAL(8, l.frame.len);
  const std::uint8_t want[8] = {0x01, 0x23, 0x45, 0x67, 0x89, 0xAB, 0xCD, 0xEF};
  for (int i = 0; i < 8; ++i) CHECK_EQUAL(want[i], l.frame.data[i]);
  CHECK(CandumpParse::Ok == parse("(1.0) can0 123#fafbfcfdfeff", l));
  CHECK_EQUAL(6, l.frame.len);
  CHECK_EQUAL(0xFF, l.frame.data[5]);
  CHECK(CandumpParse::Malformed == parse("(1.0) can0 123#000102030405060708"));
  CHECK(CandumpParse::Malformed == parse("(1.0) can0 123#0"));  // half a byte
  CHECK(CandumpParse::Malformed == parse("(1.0) can0 123#00 extra"));
  CHECK(CandumpParse::Ok == parse("(1.0) can0 123#0011\n", l));
  CHECK(CandumpParse::Ok == parse("(1.0) can0 123#0011 \r\n", l));
}

TEST(CandumpParser, RemoteFramesAndTheirLength) {
  CandumpLine l;
  CHECK(CandumpParse::Ok == parse("(1.0) can0 123#R", l));
  CHECK_EQUAL(auv::kCanFlagRemote, l.frame.flags);
  CHECK_EQUAL(0, l.frame.len);
  CHECK(CandumpParse::Ok == parse("(1.0) can0 123#R8", l));
  CHECK_EQUAL(8, l.frame.len);
  CHECK(CandumpParse::Malformed == parse("(1.0) can0 123#R9"));
}

TEST(CandumpParser, CanFdIsUnsupportedAndBlankLinesAreSkipped) {
  CHECK(CandumpParse::Unsupported == parse("(1.0) can0 123##1001122"));
  CHECK(CandumpParse::Blank == parse(""));
  CHECK(CandumpParse::Blank == parse("   \t"));
  CHECK(CandumpParse::Blank == parse("# a comment"));
  CHECK(CandumpParse::Malformed == parse("(1.0) can0"));
}

TEST(CandumpParser, FormatThenParseGivesTheSameFrame) {
  auv::CanFrame frames[4];
  frames[0].id = 0x181;
  frames[0].len = 8;
  for (int i = 0; i < 8; ++i) frames[0].data[i] = static_cast<std::uint8_t>(0xF0 + i);
  frames[1].id = 0x1ABCDEF;
  frames[1].flags = auv::kCanFlagExtended;
  frames[1].len = 2;
  frames[1].data[0] = 0xAF;
  frames[2].id = 0x10;
  frames[2].flags = auv::kCanFlagError;
  frames[2].len = 8;
  frames[3].id = 0x7FF;
  frames[3].flags = auv::kCanFlagRemote;
  frames[3].len = 3;
  for (const auv::CanFrame& f : frames) {
    const std::string text = auv::host::formatCandumpLine(1234567890123ULL, "vcan1", f);
    CandumpLine l;
    CHECK(CandumpParse::Ok == parse(text, l));
    CHECK_EQUAL(1234567890123ULL, l.time_us);
    STRCMP_EQUAL("vcan1", l.iface.c_str());
    CHECK_EQUAL(f.id, l.frame.id);
    CHECK_EQUAL(f.flags, l.frame.flags);
    CHECK_EQUAL(f.len, l.frame.len);
    if ((f.flags & auv::kCanFlagRemote) == 0U)
      for (int i = 0; i < f.len; ++i) CHECK_EQUAL(f.data[i], l.frame.data[i]);
  }
}
