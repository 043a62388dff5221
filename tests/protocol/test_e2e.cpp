// SPDX-License-Identifier: Apache-2.0
// E2E header: CRC-8 SAE J1850 against published check values, protect/check sequences, and
// every rejection path through the public API.
#include <cstdint>
#include <cstring>

#include "auv/core/e2e.hpp"

#include <CppUTest/TestHarness.h>

using auv::CanFrame;
namespace e2e = auv::e2e;

namespace {

CanFrame payloadFrame(std::uint8_t seed) {
  CanFrame f;
  f.id = 0x100;
  f.len = 8;
  for (std::uint8_t i = 2; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(seed * 31U + i);
  return f;
}

const e2e::Config kCfg{0xA100U, 2U};

}  // namespace

TEST_GROUP(Crc8SaeJ1850){};

// Oracle: the CRC catalogue's check value for CRC-8/SAE-J1850 and the AUTOSAR CRC library's
// example table (SWS CRC Library, 8-bit SAE J1850 results).
TEST(Crc8SaeJ1850, MatchesCatalogueCheckValue) {
  const char* s = "123456789";
  BYTES_EQUAL(0x4B, e2e::crc8SaeJ1850(reinterpret_cast<const std::uint8_t*>(s), std::strlen(s)));
}

TEST(Crc8SaeJ1850, MatchesAutosarExampleVectors) {
  const std::uint8_t a[] = {0x00, 0x00, 0x00, 0x00};
  const std::uint8_t b[] = {0xF2, 0x01, 0x83};
  const std::uint8_t c[] = {0x0F, 0xAA, 0x00, 0x55};
  const std::uint8_t d[] = {0x00, 0xFF, 0x55, 0x11};
  const std::uint8_t e[] = {0x33, 0x22, 0x55, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE, 0xFF};
  const std::uint8_t f[] = {0x92, 0x6B, 0x55};
  const std::uint8_t g[] = {0xFF, 0xFF, 0xFF, 0xFF};
  BYTES_EQUAL(0x59, e2e::crc8SaeJ1850(a, sizeof a));
  BYTES_EQUAL(0x37, e2e::crc8SaeJ1850(b, sizeof b));
  BYTES_EQUAL(0x79, e2e::crc8SaeJ1850(c, sizeof c));
  BYTES_EQUAL(0xB8, e2e::crc8SaeJ1850(d, sizeof d));
  BYTES_EQUAL(0xCB, e2e::crc8SaeJ1850(e, sizeof e));
  BYTES_EQUAL(0x8C, e2e::crc8SaeJ1850(f, sizeof f));
  BYTES_EQUAL(0x74, e2e::crc8SaeJ1850(g, sizeof g));
}

TEST(Crc8SaeJ1850, FrameCrcCoversDataIdLowByteFirstThenBytesOneToSeven) {
  CanFrame fr = payloadFrame(3);
  fr.data[1] = 0x05;
  std::uint8_t seq[9] = {0x00, 0xA1};
  for (int i = 1; i < 8; ++i) seq[i + 1] = fr.data[i];
  BYTES_EQUAL(e2e::crc8SaeJ1850(seq, sizeof seq), e2e::frameCrc(0xA100U, fr));
}

TEST_GROUP(E2eProtectCheck) {
  e2e::ProtectState tx;
  e2e::CheckState rx;
  CanFrame next(std::uint8_t seed = 1) {
    CanFrame f = payloadFrame(seed);
    e2e::protect(kCfg, tx, f);
    return f;
  }
};

TEST(E2eProtectCheck, FirstFrameIsInitialThenInSequenceFramesAreOk) {
  CHECK(e2e::Status::Initial == e2e::check(kCfg, rx, next()));
  for (int i = 0; i < 40; ++i) CHECK(e2e::Status::Ok == e2e::check(kCfg, rx, next()));
}

TEST(E2eProtectCheck, CounterRunsZeroToFourteenAndNeverSendsFifteen) {
  for (int i = 0; i < 45; ++i) {
    const CanFrame f = next();
    BYTES_EQUAL(i % 15, f.data[1] & 0x0F);
  }
}

TEST(E2eProtectCheck, ProtectKeepsHighNibbleOfByteOneAndSetsLengthEight) {
  CanFrame f = payloadFrame(1);
  f.len = 3;
  f.data[1] = 0xA0;
  e2e::protect(kCfg, tx, f);
  BYTES_EQUAL(8, f.len);
  BYTES_EQUAL(0xA0, f.data[1]);
}

TEST(E2eProtectCheck, AnySingleBitFlipIsBadCrc) {
  const CanFrame good = next();
  for (int byte = 0; byte < 8; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      e2e::CheckState fresh;
      CanFrame f = good;
      f.data[byte] = static_cast<std::uint8_t>(f.data[byte] ^ (1U << bit));
      CHECK(e2e::Status::BadCrc == e2e::check(kCfg, fresh, f));
    }
  }
}

TEST(E2eProtectCheck, FrameOfAnotherDataIdIsBadCrc) {
  const CanFrame f = next();
  const e2e::Config other{0xA101U, 2U};
  CHECK(e2e::Status::BadCrc == e2e::check(other, rx, f));
}

TEST(E2eProtectCheck, ShortLongAndRemoteFramesAreWrongLength) {
  CanFrame f = next();
  f.len = 7;
  CHECK(e2e::Status::WrongLength == e2e::check(kCfg, rx, f));
  f.len = 8;
  f.flags = auv::kCanFlagRemote;
  CHECK(e2e::Status::WrongLength == e2e::check(kCfg, rx, f));
}

TEST(E2eProtectCheck, CounterFifteenWithValidCrcIsBadCounter) {
  CanFrame f = payloadFrame(2);
  f.data[1] = 0x0F;
  f.data[0] = e2e::frameCrc(kCfg.dataId(), f);
  CHECK(e2e::Status::BadCounter == e2e::check(kCfg, rx, f));
}

TEST(E2eProtectCheck, RepeatedFrameIsRejectedAndDoesNotDisturbTheSequence) {
  CHECK(e2e::Status::Initial == e2e::check(kCfg, rx, next()));
  const CanFrame f = next();
  CHECK(e2e::Status::Ok == e2e::check(kCfg, rx, f));
  CHECK(e2e::Status::Repeated == e2e::check(kCfg, rx, f));
  CHECK(e2e::Status::Ok == e2e::check(kCfg, rx, next()));
}

TEST(E2eProtectCheck, LostFramesWithinMaxDeltaAreOkSomeLost) {
  CHECK(e2e::Status::Initial == e2e::check(kCfg, rx, next()));
  (void)next();  // lost
  CHECK(e2e::Status::OkSomeLost == e2e::check(kCfg, rx, next()));
}

TEST(E2eProtectCheck, JumpBeyondMaxDeltaIsSkippedAndResyncsOnTheNextFrameInSequenceWithIt) {
  CHECK(e2e::Status::Initial == e2e::check(kCfg, rx, next()));
  (void)next();
  (void)next();  // two lost: delta 3 > 2
  CHECK(e2e::Status::Skipped == e2e::check(kCfg, rx, next()));
  // In sequence with the skipped frame, not with the last accepted one: a restarted sequence.
  CHECK(e2e::Status::Initial == e2e::check(kCfg, rx, next()));
  CHECK(e2e::Status::Ok == e2e::check(kCfg, rx, next()));
}

TEST(E2eProtectCheck, OneLateFrameCostsNoGoodFrameAfterIt) {
  const CanFrame late = next();  // counter 0, delivered late
  CHECK(e2e::Status::Initial == e2e::check(kCfg, rx, next()));   // counter 1
  CHECK(e2e::Status::Ok == e2e::check(kCfg, rx, next()));        // counter 2
  CHECK(e2e::Status::Skipped == e2e::check(kCfg, rx, late));     // goes back: dropped
  CHECK(e2e::Status::Ok == e2e::check(kCfg, rx, next()));        // counter 3: still in sequence
  CHECK(e2e::Status::Ok == e2e::check(kCfg, rx, next()));
}

TEST(E2eProtectCheck, OldFrameReplayedLaterIsSkipped) {
  const CanFrame old = next();
  CHECK(e2e::Status::Initial == e2e::check(kCfg, rx, old));
  for (int i = 0; i < 5; ++i) (void)e2e::check(kCfg, rx, next());
  // The replayed counter lies 10 steps "ahead" modulo 15: far outside max delta.
  CHECK(e2e::Status::Skipped == e2e::check(kCfg, rx, old));
}

TEST(E2eProtectCheck, RejectedFramesLeaveTheStateUntouched) {
  CHECK(e2e::Status::Initial == e2e::check(kCfg, rx, next()));
  CanFrame bad = next();
  bad.data[4] ^= 0x10;
  CHECK(e2e::Status::BadCrc == e2e::check(kCfg, rx, bad));
  // bad carried counter 1; the next good frame (counter 2) is therefore one lost frame.
  CHECK(e2e::Status::OkSomeLost == e2e::check(kCfg, rx, next()));
}

TEST(E2eProtectCheck, MaxDeltaOneAcceptsNoLoss) {
  const e2e::Config strict{kCfg.dataId(), 1U};
  CHECK(e2e::Status::Initial == e2e::check(strict, rx, next()));
  (void)next();
  CHECK(e2e::Status::Skipped == e2e::check(strict, rx, next()));
}

TEST(E2eProtectCheck, CounterWrapFromFourteenToZeroIsOk) {
  for (int i = 0; i < 14; ++i) (void)next();
  const CanFrame f14 = next();
  BYTES_EQUAL(14, f14.data[1] & 0x0F);
  CHECK(e2e::Status::Initial == e2e::check(kCfg, rx, f14));
  const CanFrame f0 = next();
  BYTES_EQUAL(0, f0.data[1] & 0x0F);
  CHECK(e2e::Status::Ok == e2e::check(kCfg, rx, f0));
}
