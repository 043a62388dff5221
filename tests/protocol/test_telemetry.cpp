// SPDX-License-Identifier: Apache-2.0
// The telemetry codec: layout on the bus, reserved values, the shared alive counter that ties a
// set together, and the receiver against lost, corrupted, repeated and foreign frames.
#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <limits>

#include "auv/core/e2e.hpp"
#include "auv/core/telemetry.hpp"

using namespace auv;
using namespace auv::proto::tlm;

namespace {

SetRaw sampleSet(std::uint16_t index, std::int32_t salt) {
  SetRaw s;
  for (std::size_t c = 0; c < kChannels; ++c) {
    const auto k = static_cast<std::int32_t>(c) + salt;
    s.ch[c].ref = 150000 * (k + 1) - 7;
    s.ch[c].z1 = -150000 * (k + 1) + 3;
    s.ch[c].z2 = static_cast<std::int16_t>(1000 * k - 12345);
    s.ch[c].z3 = static_cast<std::int16_t>(-40 * k + 77);
    s.ch[c].sigma = c == 4 ? kSigmaNone : static_cast<std::int16_t>(31000 - k);
    s.ch[c].u = static_cast<std::int16_t>(-32000 + k);
  }
  s.sample_index = index;
  return s;
}

void checkEqual(const SetRaw& a, const SetRaw& b) {
  LONGS_EQUAL(a.sample_index, b.sample_index);
  for (std::size_t c = 0; c < kChannels; ++c) {
    LONGS_EQUAL(a.ch[c].ref, b.ch[c].ref);
    LONGS_EQUAL(a.ch[c].z1, b.ch[c].z1);
    LONGS_EQUAL(a.ch[c].z2, b.ch[c].z2);
    LONGS_EQUAL(a.ch[c].z3, b.ch[c].z3);
    LONGS_EQUAL(a.ch[c].sigma, b.ch[c].sigma);
    LONGS_EQUAL(a.ch[c].u, b.ch[c].u);
  }
}

std::int32_t i32At(const CanFrame& f, std::size_t at) {
  return static_cast<std::int32_t>(std::uint32_t{f.data[at]} | std::uint32_t{f.data[at + 1]} << 8 |
                                   std::uint32_t{f.data[at + 2]} << 16 | std::uint32_t{f.data[at + 3]} << 24);
}
std::int16_t i16At(const CanFrame& f, std::size_t at) {
  return static_cast<std::int16_t>(f.data[at] | f.data[at + 1] << 8);
}

}  // namespace

TEST_GROUP(Telemetry) {
  TelemetryEncoder enc;
  TelemetryReceiver rx;
  CanFrame frames[kFrameCount];
};

TEST(Telemetry, IdsRunFrom0x1A0ChannelMajorAndEveryFrameIsE2EProtected) {
  enc.encode(sampleSet(7, 0), frames);
  for (std::size_t i = 0; i < kFrameCount; ++i) {
    LONGS_EQUAL(0x1A0 + i, frames[i].id);
    LONGS_EQUAL(8, frames[i].len);
    LONGS_EQUAL(e2e::frameCrc(static_cast<std::uint16_t>(0xA000U | frames[i].id), frames[i]), frames[i].data[0]);
  }
  LONGS_EQUAL(0x1AE, idOf(4, Part::C));
  LONGS_EQUAL(0xA1A4, dataIdOf(idOf(1, Part::B)));
}

TEST(Telemetry, FieldsSitWhereTheLayoutSays) {
  const SetRaw s = sampleSet(0xBEEF, 0);
  enc.encode(s, frames);
  for (std::size_t c = 0; c < kChannels; ++c) {
    const CanFrame& a = frames[3 * c];
    const CanFrame& b = frames[3 * c + 1];
    const CanFrame& p = frames[3 * c + 2];
    LONGS_EQUAL(s.ch[c].ref, i32At(a, 2));
    LONGS_EQUAL(s.ch[c].z2, i16At(a, 6));
    LONGS_EQUAL(s.ch[c].z1, i32At(b, 2));
    LONGS_EQUAL(s.ch[c].z3, i16At(b, 6));
    LONGS_EQUAL(s.ch[c].sigma, i16At(p, 2));
    LONGS_EQUAL(s.ch[c].u, i16At(p, 4));
    LONGS_EQUAL(0xBEEF, static_cast<std::uint16_t>(i16At(p, 6)));
    LONGS_EQUAL(0, a.data[1] >> 4);  // reserved nibble
  }
}

TEST(Telemetry, ReservedMinimaAreSentAsTheFieldMinimumButSigmaNoneIsKept) {
  SetRaw s = sampleSet(1, 0);
  s.ch[0].ref = std::numeric_limits<std::int32_t>::min();
  s.ch[0].z1 = std::numeric_limits<std::int32_t>::min();
  s.ch[0].z2 = -32768;
  s.ch[0].z3 = -32768;
  s.ch[0].u = -32768;
  s.ch[1].sigma = kSigmaNone;
  s.ch[2].sigma = -32767;
  enc.encode(s, frames);
  LONGS_EQUAL(-kPositionRawMax, i32At(frames[0], 2));
  LONGS_EQUAL(-32767, i16At(frames[0], 6));
  LONGS_EQUAL(-kPositionRawMax, i32At(frames[1], 2));
  LONGS_EQUAL(-32767, i16At(frames[1], 6));
  LONGS_EQUAL(-32767, i16At(frames[2], 4));
  LONGS_EQUAL(kSigmaNone, i16At(frames[5], 2));
  LONGS_EQUAL(-32767, i16At(frames[8], 2));
}

TEST(Telemetry, TheFramesOfASetShareTheirAliveCounterAndEverySetAdvancesIt) {
  for (int k = 0; k < 31; ++k) {
    enc.encode(sampleSet(static_cast<std::uint16_t>(k), k), frames);
    for (const CanFrame& f : frames) LONGS_EQUAL(k % 15, f.data[1] & 0x0F);
  }
}

TEST(Telemetry, SetsRoundTripAcrossTheCounterWrap) {
  for (int k = 0; k < 40; ++k) {
    const SetRaw s = sampleSet(static_cast<std::uint16_t>(65530 + k), k);
    enc.encode(s, frames);
    for (std::size_t i = 0; i < kFrameCount; ++i) {
      const auto r = rx.onFrame(frames[i]);
      CHECK(r == (i + 1 == kFrameCount ? TelemetryReceiver::Result::Completed : TelemetryReceiver::Result::Added));
    }
    checkEqual(s, rx.set());
  }
  LONGS_EQUAL(40, rx.completed());
  LONGS_EQUAL(0, rx.rejected());
  LONGS_EQUAL(0, rx.abandoned());
}

TEST(Telemetry, ALostFrameAbandonsItsSetAndTheNextSetCompletes) {
  const SetRaw first = sampleSet(10, 0);
  enc.encode(first, frames);
  for (std::size_t i = 0; i < kFrameCount; ++i) {
    if (i != 4) CHECK(rx.onFrame(frames[i]) == TelemetryReceiver::Result::Added);
  }
  const SetRaw second = sampleSet(11, 5);
  enc.encode(second, frames);
  for (std::size_t i = 0; i + 1 < kFrameCount; ++i) CHECK(rx.onFrame(frames[i]) == TelemetryReceiver::Result::Added);
  CHECK(rx.onFrame(frames[kFrameCount - 1]) == TelemetryReceiver::Result::Completed);
  checkEqual(second, rx.set());
  LONGS_EQUAL(1, rx.abandoned());
  LONGS_EQUAL(1, rx.completed());
}

TEST(Telemetry, CorruptedRepeatedAndForeignFramesLeaveNoTrace) {
  const SetRaw s = sampleSet(3, 2);
  enc.encode(s, frames);
  CanFrame bad = frames[0];
  bad.data[3] ^= 0x10;
  CHECK(rx.onFrame(bad) == TelemetryReceiver::Result::Rejected);
  CanFrame shortf = frames[0];
  shortf.len = 7;
  CHECK(rx.onFrame(shortf) == TelemetryReceiver::Result::Rejected);
  CanFrame other = frames[0];
  other.id = 0x180;
  CHECK(rx.onFrame(other) == TelemetryReceiver::Result::NotTelemetry);
  other.id = 0x1AF;
  CHECK(rx.onFrame(other) == TelemetryReceiver::Result::NotTelemetry);
  CanFrame ext = frames[0];
  ext.flags = kCanFlagExtended;
  CHECK(rx.onFrame(ext) == TelemetryReceiver::Result::NotTelemetry);
  CHECK(rx.onFrame(frames[0]) == TelemetryReceiver::Result::Added);
  CHECK(rx.onFrame(frames[0]) == TelemetryReceiver::Result::Rejected);  // repeated counter
  for (std::size_t i = 1; i + 1 < kFrameCount; ++i) CHECK(rx.onFrame(frames[i]) == TelemetryReceiver::Result::Added);
  CHECK(rx.onFrame(frames[kFrameCount - 1]) == TelemetryReceiver::Result::Completed);
  checkEqual(s, rx.set());
  LONGS_EQUAL(3, rx.rejected());
}

TEST(Telemetry, APartCOfAnotherSampleUnderTheSameCounterIsRejected) {
  enc.encode(sampleSet(20, 0), frames);
  CHECK(rx.onFrame(frames[2]) == TelemetryReceiver::Result::Added);  // x part C, index 20
  // A forged y part C claiming index 21 under the same counter, with a right CRC.
  CanFrame forged = frames[5];
  forged.data[6] = 21;
  forged.data[7] = 0;
  forged.data[0] = e2e::frameCrc(dataIdOf(forged.id), forged);
  CHECK(rx.onFrame(forged) == TelemetryReceiver::Result::Rejected);
  CHECK(rx.onFrame(frames[5]) == TelemetryReceiver::Result::Added);  // the real one still fits
}

TEST(Telemetry, FrameByFrameEncodingGivesTheBitsOfTheWholeSetAndASlotPastTheEndIsTheLast) {
  TelemetryEncoder single;
  for (int k = 0; k < 20; ++k) {
    const SetRaw set = sampleSet(static_cast<std::uint16_t>(3 * k), k);
    enc.encode(set, frames);
    for (std::size_t slot = 0; slot < kFrameCount; ++slot) {
      CanFrame f;
      single.encodeFrame(set, slot, f);
      LONGS_EQUAL(frames[slot].id, f.id);
      LONGS_EQUAL(frames[slot].len, f.len);
      LONGS_EQUAL(frames[slot].flags, f.flags);
      MEMCMP_EQUAL(frames[slot].data, f.data, sizeof f.data);
    }
  }
  // Out of range: the last slot (TlmPsiC), with that slot's own next counter.
  CanFrame last;
  CanFrame past;
  TelemetryEncoder a;
  TelemetryEncoder b;
  const SetRaw set = sampleSet(9, 1);
  a.encodeFrame(set, kFrameCount - 1U, last);
  b.encodeFrame(set, kFrameCount + 7U, past);
  LONGS_EQUAL(idOf(kChannels - 1U, Part::C), past.id);
  MEMCMP_EQUAL(last.data, past.data, sizeof past.data);
}
