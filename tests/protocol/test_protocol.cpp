// SPDX-License-Identifier: Apache-2.0
// Protocol codec and receivers through the public API: layout, scalings, round trips, and one
// test per bad-frame case (CRC, counter, length, range, mismatched sample) showing that the frame
// is dropped and counted, never used.
#include <cmath>
#include <cstdint>

#include "auv/core/protocol.hpp"

#include <CppUTest/TestHarness.h>

using auv::CanFrame;
namespace proto = auv::proto;
namespace e2e = auv::e2e;

namespace {

proto::NavSampleRaw rawSample(std::uint16_t index) {
  proto::NavSampleRaw s;
  s.sample_index = index;
  s.x = 123456789;
  s.y = -98765432;
  s.z = 1234567;
  s.theta = -1234;
  s.psi = 31000;
  return s;
}

void checkSameSample(const proto::NavSampleRaw& a, const proto::NavSampleRaw& b) {
  UNSIGNED_LONGS_EQUAL(a.sample_index, b.sample_index);
  LONGS_EQUAL(a.x, b.x);
  LONGS_EQUAL(a.y, b.y);
  LONGS_EQUAL(a.z, b.z);
  LONGS_EQUAL(a.theta, b.theta);
  LONGS_EQUAL(a.psi, b.psi);
}

/// A hand-made frame of message m with arbitrary payload bytes 2..7, correctly protected.
CanFrame craft(proto::Message m, const std::uint8_t (&payload)[6], e2e::ProtectState& st) {
  CanFrame f;
  f.id = proto::info(m).can_id;
  for (int i = 0; i < 6; ++i) f.data[2 + i] = payload[i];
  e2e::protect(e2e::Config{proto::info(m).data_id, 1U}, st, f);
  return f;
}

}  // namespace

TEST_GROUP(ProtocolLayout){};

TEST(ProtocolLayout, CatalogueIdsAreUniqueStandardIdsAndDataIdsFollowTheRule) {
  for (std::size_t i = 0; i < proto::kMessageCount; ++i) {
    const auto& m = proto::kMessages[i];
    CHECK(m.can_id <= auv::kCanStdIdMask);
    UNSIGNED_LONGS_EQUAL(0xA000U | m.can_id, m.data_id);
    UNSIGNED_LONGS_EQUAL(i, static_cast<std::size_t>(m.message));
    for (std::size_t j = i + 1; j < proto::kMessageCount; ++j) {
      CHECK(m.can_id != proto::kMessages[j].can_id);
    }
    proto::Message found{};
    CHECK(proto::messageForId(m.can_id, found));
    CHECK(found == m.message);
  }
  proto::Message found{};
  CHECK_FALSE(proto::messageForId(0x7FF, found));
}

TEST(ProtocolLayout, LittleEndianHelpersPutTheLowByteFirst) {
  std::uint8_t b[4] = {};
  auv::le::storeU32(b, 0x12345678U);
  BYTES_EQUAL(0x78, b[0]);
  BYTES_EQUAL(0x12, b[3]);
  UNSIGNED_LONGS_EQUAL(0x12345678U, auv::le::loadU32(b));
  auv::le::storeI16(b, -2);
  BYTES_EQUAL(0xFE, b[0]);
  BYTES_EQUAL(0xFF, b[1]);
  LONGS_EQUAL(-2, auv::le::loadI16(b));
  auv::le::storeI32(b, -2147483647 - 1);
  LONGS_EQUAL(-2147483647 - 1, auv::le::loadI32(b));
}

TEST(ProtocolLayout, NavFramesCarryFieldsAtTheirDbcBytes) {
  proto::NavEncoder enc;
  CanFrame f[proto::kNavFrameCount];
  enc.encode(rawSample(0xBEEF), f);
  UNSIGNED_LONGS_EQUAL(0x100, f[0].id);
  UNSIGNED_LONGS_EQUAL(0x103, f[3].id);
  for (const auto& fr : f) {
    BYTES_EQUAL(8, fr.len);
    BYTES_EQUAL(0, fr.flags);
    UNSIGNED_LONGS_EQUAL(0xBEEF, auv::le::loadU16(&fr.data[6]));
    BYTES_EQUAL(0, fr.data[1] >> 4);
  }
  LONGS_EQUAL(123456789, auv::le::loadI32(&f[0].data[2]));
  LONGS_EQUAL(-98765432, auv::le::loadI32(&f[1].data[2]));
  LONGS_EQUAL(1234567, auv::le::loadI32(&f[2].data[2]));
  LONGS_EQUAL(-1234, auv::le::loadI16(&f[3].data[2]));
  LONGS_EQUAL(31000, auv::le::loadI16(&f[3].data[4]));
}

TEST(ProtocolLayout, OnlyClassicStandardDataFramesAreStandardDataFrames) {
  CanFrame f;
  f.id = 0x123U;
  CHECK_TRUE(auv::isStandardDataFrame(f));
  f.flags = auv::kCanFlagRemote;
  CHECK_FALSE(auv::isStandardDataFrame(f));
  f.flags = auv::kCanFlagExtended;
  CHECK_FALSE(auv::isStandardDataFrame(f));
  f.flags = auv::kCanFlagError;
  CHECK_FALSE(auv::isStandardDataFrame(f));
  f.flags = 0U;
  f.id = auv::kCanStdIdMask + 1U;
  CHECK_FALSE(auv::isStandardDataFrame(f));
}

TEST_GROUP(NavScaling){};

TEST(NavScaling, DoubleRoundTripIsWithinHalfAnLsb) {
  proto::NavSample<double> in;
  in.sample_index = 7;
  in.x_m = 12345.67891;
  in.y_m = -199999.99994;
  in.z_m = 42.00004;
  in.theta_rad = 0.5;
  in.psi_rad = -2.5;
  proto::NavSampleRaw raw;
  CHECK(proto::ValueStatus::Ok == proto::toRaw(in, raw));
  const auto out = proto::toPhysical<double>(raw);
  DOUBLES_EQUAL(in.x_m, out.x_m, 0.5e-4 + 1e-9);
  DOUBLES_EQUAL(in.y_m, out.y_m, 0.5e-4 + 1e-9);
  DOUBLES_EQUAL(in.z_m, out.z_m, 0.5e-4 + 1e-9);
  DOUBLES_EQUAL(in.theta_rad, out.theta_rad, 0.5e-4 + 1e-12);
  DOUBLES_EQUAL(in.psi_rad, out.psi_rad, 0.5e-4 + 1e-12);
}

TEST(NavScaling, HeadingIsWrappedIntoMinusPiExclusivePiInclusive) {
  const double pi = 3.14159265358979323846;
  proto::NavSample<double> in;
  proto::NavSampleRaw raw;
  in.psi_rad = 3.5;
  CHECK(proto::ValueStatus::Ok == proto::toRaw(in, raw));
  LONGS_EQUAL(static_cast<long>(std::lround((3.5 - 2 * pi) / 1e-4)), raw.psi);
  in.psi_rad = -pi;
  CHECK(proto::ValueStatus::Ok == proto::toRaw(in, raw));
  LONGS_EQUAL(31416, raw.psi);
  in.psi_rad = 0.03 * 3600.0;  // the paper's reference heading after one hour
  CHECK(proto::ValueStatus::Ok == proto::toRaw(in, raw));
  DOUBLES_EQUAL(std::remainder(108.0, 2 * pi), raw.psi * 1e-4, 0.5e-4);
}

TEST(NavScaling, OutOfRangeValuesAreClampedAndNonFiniteOnesZeroed) {
  proto::NavSample<double> in;
  proto::NavSampleRaw raw;
  in.theta_rad = 2.0;
  CHECK(proto::ValueStatus::Clamped == proto::toRaw(in, raw));
  LONGS_EQUAL(proto::kPitchRawMax, raw.theta);
  in.theta_rad = 0.0;
  in.z_m = -500.0;
  CHECK(proto::ValueStatus::Clamped == proto::toRaw(in, raw));
  LONGS_EQUAL(proto::kDepthRawMin, raw.z);
  in.z_m = 1.0;
  in.x_m = std::nan("");
  in.y_m = 1e9;
  CHECK(proto::ValueStatus::NotFinite == proto::toRaw(in, raw));
  LONGS_EQUAL(0, raw.x);
  LONGS_EQUAL(proto::kPositionRawMax, raw.y);
}

TEST(NavScaling, FloatKeepsTenthMillimetreRelativeToALocalOrigin) {
  proto::NavSampleRaw raw;
  raw.x = 1500001234;  // 150000.1234 m
  raw.y = -1500001234;
  const proto::NavOriginRaw origin{1500000000, -1500000000};
  const auto rel = proto::toPhysical<float>(raw, origin);
  DOUBLES_EQUAL(0.1234, static_cast<double>(rel.x_m), 1e-7);
  DOUBLES_EQUAL(-0.1234, static_cast<double>(rel.y_m), 1e-7);
  // Without the origin, float's spacing at 150 km is ~15.6 mm: documented, not hidden.
  const auto abs = proto::toPhysical<float>(raw);
  DOUBLES_EQUAL(150000.1234, static_cast<double>(abs.x_m), 0.016);
}

TEST(NavScaling, ThrusterCommandsUseTheRawCommandScale) {
  std::int16_t r = 0;
  CHECK(proto::ValueStatus::Ok == proto::thrusterToRaw(0.5f, r));
  LONGS_EQUAL(4096, r);
  CHECK(proto::ValueStatus::Ok == proto::thrusterToRaw(-1.0f, r));
  LONGS_EQUAL(-8192, r);
  CHECK(proto::ValueStatus::Clamped == proto::thrusterToRaw(1.0f, r));
  LONGS_EQUAL(8191, r);
  CHECK(proto::ValueStatus::Clamped == proto::thrusterToRaw(-3.0, r));
  LONGS_EQUAL(-8192, r);
  CHECK(proto::ValueStatus::NotFinite == proto::thrusterToRaw(std::nan(""), r));
  LONGS_EQUAL(0, r);
  DOUBLES_EQUAL(-1.0, proto::thrusterToPhysical<double>(-8192), 0.0);
  DOUBLES_EQUAL(8191.0 / 8192.0, proto::thrusterToPhysical<double>(8191), 0.0);
}

TEST_GROUP(SensorSampleAssembler) {
  proto::NavEncoder enc;
  proto::SensorSampleAssembler asmb;
  CanFrame f[proto::kNavFrameCount];
  proto::NavSampleRaw out;

  void encode(std::uint16_t index) { enc.encode(rawSample(index), f); }
  void pushAll() {
    for (const auto& fr : f) CHECK(proto::FrameStatus::Accepted == asmb.push(fr));
  }
  void checkNoErrors() {
    const auto& c = asmb.counters();
    LONGS_EQUAL(0, c.crc + c.counter + c.length + c.range + c.mismatch + c.incomplete);
  }
};

TEST(SensorSampleAssembler, FourMatchingFramesMakeOneSample) {
  encode(10);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(proto::FrameStatus::Accepted == asmb.push(f[i]));
    CHECK_FALSE(asmb.popSample(out));
  }
  CHECK(proto::FrameStatus::Accepted == asmb.push(f[3]));
  CHECK(asmb.popSample(out));
  checkSameSample(rawSample(10), out);
  CHECK_FALSE(asmb.popSample(out));
  checkNoErrors();
}

TEST(SensorSampleAssembler, FramesMayArriveInAnyOrder) {
  encode(11);
  const int order[] = {3, 1, 0, 2};
  for (int i : order) CHECK(proto::FrameStatus::Accepted == asmb.push(f[i]));
  CHECK(asmb.popSample(out));
  checkSameSample(rawSample(11), out);
}

TEST(SensorSampleAssembler, ManySamplesInSequenceAcrossTheIndexWrap) {
  for (std::uint32_t k = 0; k < 40; ++k) {
    const auto index = static_cast<std::uint16_t>(65520U + k);
    encode(index);
    pushAll();
    CHECK(asmb.popSample(out));
    UNSIGNED_LONGS_EQUAL(index, out.sample_index);
  }
  checkNoErrors();
}

TEST(SensorSampleAssembler, OtherIdsAndExtendedFramesAreNotHandledAndNotCounted) {
  encode(1);
  CanFrame other = f[0];
  other.id = 0x200;
  CHECK(proto::FrameStatus::NotHandled == asmb.push(other));
  CanFrame ext = f[0];
  ext.flags = auv::kCanFlagExtended;
  CHECK(proto::FrameStatus::NotHandled == asmb.push(ext));
  CanFrame err = f[0];
  err.flags = auv::kCanFlagError;
  CHECK(proto::FrameStatus::NotHandled == asmb.push(err));
  CanFrame thr = f[0];
  thr.id = 0x120;
  CHECK(proto::FrameStatus::NotHandled == asmb.push(thr));
  // The range's neighbours (a receiver finds its slot by the id's offset from NavPosX's) and
  // both ends of the standard ids.
  for (const std::uint32_t id : {0x0FFU, 0x104U, 0x000U, 0x7FFU}) {
    CanFrame near = f[0];
    near.id = id;
    CHECK(proto::FrameStatus::NotHandled == asmb.push(near));
  }
  checkNoErrors();
}

TEST(SensorSampleAssembler, FrameWithWrongCrcIsDroppedAndCounted) {
  encode(20);
  f[1].data[3] ^= 0x01;  // one bit of y
  CHECK(proto::FrameStatus::Accepted == asmb.push(f[0]));
  CHECK(proto::FrameStatus::BadCrc == asmb.push(f[1]));
  CHECK(proto::FrameStatus::Accepted == asmb.push(f[2]));
  CHECK(proto::FrameStatus::Accepted == asmb.push(f[3]));
  CHECK_FALSE(asmb.popSample(out));
  LONGS_EQUAL(1, asmb.counters().crc);
}

TEST(SensorSampleAssembler, FrameUnderAnotherNavIdFailsItsCrc) {
  encode(21);
  CanFrame swapped = f[0];
  swapped.id = 0x101;  // x sent under y's id: the data ids differ
  CHECK(proto::FrameStatus::BadCrc == asmb.push(swapped));
  LONGS_EQUAL(1, asmb.counters().crc);
}

TEST(SensorSampleAssembler, RepeatedFrameIsDroppedAndCounted) {
  encode(30);
  pushAll();
  CHECK(asmb.popSample(out));
  CHECK(proto::FrameStatus::Repeated == asmb.push(f[2]));
  CHECK_FALSE(asmb.popSample(out));
  LONGS_EQUAL(1, asmb.counters().counter);
}

TEST(SensorSampleAssembler, StaleCounterAfterTooManyLostFramesIsDroppedAndCounted) {
  encode(40);
  pushAll();
  CHECK(asmb.popSample(out));
  encode(41);  // lost on the bus
  encode(42);  // lost on the bus
  encode(43);  // lost on the bus: counter step 4 > the default 3
  encode(44);
  for (const auto& fr : f) CHECK(proto::FrameStatus::Skipped == asmb.push(fr));
  LONGS_EQUAL(4, asmb.counters().counter);
  CHECK_FALSE(asmb.popSample(out));
  // Each sequence restarts from a frame in sequence with its dropped one: complete again.
  encode(45);
  pushAll();
  CHECK(asmb.popSample(out));
  UNSIGNED_LONGS_EQUAL(45, out.sample_index);
}

TEST(SensorSampleAssembler, OneLostSampleIsToleratedWithTheDefaultMaxDelta) {
  encode(50);
  pushAll();
  CHECK(asmb.popSample(out));
  encode(51);  // lost
  encode(52);
  pushAll();
  CHECK(asmb.popSample(out));
  UNSIGNED_LONGS_EQUAL(52, out.sample_index);
  checkNoErrors();
}

TEST(SensorSampleAssembler, WrongLengthIsDroppedAndCounted) {
  encode(60);
  f[0].len = 6;
  CHECK(proto::FrameStatus::WrongLength == asmb.push(f[0]));
  CanFrame rtr = f[1];
  rtr.flags = auv::kCanFlagRemote;
  CHECK(proto::FrameStatus::WrongLength == asmb.push(rtr));
  LONGS_EQUAL(2, asmb.counters().length);
  CHECK_FALSE(asmb.popSample(out));
}

TEST(SensorSampleAssembler, OutOfRangePitchIsDroppedAndCounted) {
  encode(70);
  for (std::size_t i = 0; i < 3; ++i) CHECK(proto::FrameStatus::Accepted == asmb.push(f[i]));
  e2e::ProtectState st;
  st.counter = static_cast<std::uint8_t>(f[3].data[1] & 0x0F);
  // theta = 15709 (just above pi/2), psi = 0, sample index 70
  const std::uint8_t payload[6] = {0x5D, 0x3D, 0x00, 0x00, 70, 0};
  const CanFrame bad = craft(proto::Message::NavAtt, payload, st);
  CHECK(proto::FrameStatus::OutOfRange == asmb.push(bad));
  CHECK_FALSE(asmb.popSample(out));
  LONGS_EQUAL(1, asmb.counters().range);
}

TEST(SensorSampleAssembler, OutOfRangeDepthHeadingAndReservedPositionAreDropped) {
  e2e::ProtectState sd, sa, sx;
  const std::uint8_t depth[6] = {0xFF, 0xFF, 0xFF, 0xFF, 1, 0};  // z = -1e-4 m: in range
  CHECK(proto::FrameStatus::Accepted == asmb.push(craft(proto::Message::NavDepth, depth, sd)));
  const std::uint8_t deep[6] = {0x00, 0x00, 0x00, 0x7F, 1, 0};  // 2^31 - 2^24 raw: > 11000 m
  CHECK(proto::FrameStatus::OutOfRange == asmb.push(craft(proto::Message::NavDepth, deep, sd)));
  const std::uint8_t head[6] = {0, 0, 0xB9, 0x7A, 1, 0};  // psi = 31417
  CHECK(proto::FrameStatus::OutOfRange == asmb.push(craft(proto::Message::NavAtt, head, sa)));
  const std::uint8_t xmin[6] = {0x00, 0x00, 0x00, 0x80, 1, 0};  // -2^31, reserved
  CHECK(proto::FrameStatus::OutOfRange == asmb.push(craft(proto::Message::NavPosX, xmin, sx)));
  LONGS_EQUAL(3, asmb.counters().range);
}

TEST(SensorSampleAssembler, SampleWhoseFramesCarryDifferentIndicesIsNeverReported) {
  proto::NavEncoder other;
  CanFrame g[proto::kNavFrameCount];
  encode(80);
  other.encode(rawSample(81), g);
  CHECK(proto::FrameStatus::Accepted == asmb.push(f[0]));
  CHECK(proto::FrameStatus::Accepted == asmb.push(f[1]));
  CHECK(proto::FrameStatus::Accepted == asmb.push(g[2]));   // index 81: 80 is abandoned
  CHECK(proto::FrameStatus::Mismatch == asmb.push(f[3]));   // late frame of 80: dropped
  CHECK_FALSE(asmb.popSample(out));
  LONGS_EQUAL(1, asmb.counters().incomplete);
  LONGS_EQUAL(1, asmb.counters().mismatch);
}

TEST(SensorSampleAssembler, SecondCopyOfAFrameWithinOneSampleIsAMismatch) {
  // A sender that emits NavPosX twice for one sample (fresh counters, so E2E passes).
  e2e::ProtectState sx;
  const std::uint8_t a[6] = {1, 0, 0, 0, 90, 0};
  const std::uint8_t b[6] = {2, 0, 0, 0, 90, 0};
  CHECK(proto::FrameStatus::Accepted == asmb.push(craft(proto::Message::NavPosX, a, sx)));
  CHECK(proto::FrameStatus::Mismatch == asmb.push(craft(proto::Message::NavPosX, b, sx)));
  LONGS_EQUAL(1, asmb.counters().mismatch);
}

TEST(SensorSampleAssembler, FrameOfAnAlreadyCompletedSampleIsAMismatch) {
  e2e::ProtectState sx;
  encode(100);
  pushAll();
  CHECK(asmb.popSample(out));
  const std::uint8_t a[6] = {1, 0, 0, 0, 100, 0};
  sx.counter = 1;  // in sequence after the encoder's first frame
  CHECK(proto::FrameStatus::Mismatch == asmb.push(craft(proto::Message::NavPosX, a, sx)));
  CHECK_FALSE(asmb.popSample(out));
}

TEST(SensorSampleAssembler, SenderRestartFarBehindStartsANewSample) {
  encode(5000);
  pushAll();
  CHECK(asmb.popSample(out));
  proto::NavEncoder restarted;
  restarted.encode(rawSample(0), f);
  asmb.reset();  // the caller's sensor timeout
  pushAll();
  CHECK(asmb.popSample(out));
  UNSIGNED_LONGS_EQUAL(0, out.sample_index);
}

TEST(SensorSampleAssembler, ResetForgetsThePendingSampleAndAcceptsAnyCounterAsInitial) {
  encode(200);
  CHECK(proto::FrameStatus::Accepted == asmb.push(f[0]));
  for (int i = 0; i < 7; ++i) encode(static_cast<std::uint16_t>(201 + i));  // outage
  asmb.reset();
  pushAll();
  CHECK(asmb.popSample(out));
  UNSIGNED_LONGS_EQUAL(207, out.sample_index);
  checkNoErrors();
}

TEST(SensorSampleAssembler, CountersSaturateAt255) {
  encode(1);
  CanFrame bad = f[0];
  bad.data[2] ^= 0xFF;
  for (int i = 0; i < 300; ++i) CHECK(proto::FrameStatus::BadCrc == asmb.push(bad));
  LONGS_EQUAL(255, asmb.counters().crc);
}

TEST_GROUP(ThrusterCommands) {
  proto::ThrusterCommandEncoder enc;
  CanFrame f[proto::kThrusterFrameMax];
  proto::ThrusterCommandRaw out;

  proto::ThrusterCommandRaw command(std::uint8_t count, std::uint16_t index) {
    proto::ThrusterCommandRaw c;
    c.count = count;
    c.sample_index = index;
    for (std::uint8_t i = 0; i < proto::kMaxThrusters; ++i) {
      c.cmd[i] = static_cast<std::int16_t>(1000 * (i + 1) * ((i % 2) != 0 ? -1 : 1));
    }
    return c;
  }
};

TEST(ThrusterCommands, FiveThrustersTakeThreeFramesAndRoundTrip) {
  proto::ThrusterCommandAssembler asmb(5);
  const auto cmd = command(5, 321);
  const std::size_t n = enc.encode(cmd, f);
  UNSIGNED_LONGS_EQUAL(3, n);
  UNSIGNED_LONGS_EQUAL(0x120, f[0].id);
  UNSIGNED_LONGS_EQUAL(0x122, f[2].id);
  LONGS_EQUAL(0, auv::le::loadI16(&f[2].data[4]));  // unused slot of the last frame
  for (std::size_t i = 0; i < n; ++i) CHECK(proto::FrameStatus::Accepted == asmb.push(f[i]));
  CHECK(asmb.popCommand(out));
  UNSIGNED_LONGS_EQUAL(321, out.sample_index);
  UNSIGNED_LONGS_EQUAL(5, out.count);
  for (int i = 0; i < 5; ++i) LONGS_EQUAL(cmd.cmd[i], out.cmd[i]);
  for (int i = 5; i < 8; ++i) LONGS_EQUAL(0, out.cmd[i]);
}

TEST(ThrusterCommands, EncoderClampsRawValuesOutsideTheScale) {
  auto cmd = command(2, 1);
  cmd.cmd[0] = 20000;
  cmd.cmd[1] = -20000;
  CHECK(1 == enc.encode(cmd, f));
  LONGS_EQUAL(8191, auv::le::loadI16(&f[0].data[2]));
  LONGS_EQUAL(-8192, auv::le::loadI16(&f[0].data[4]));
}

TEST(ThrusterCommands, EncoderClampsAtTheScalesEdgesInBothSlotsOfAFrame) {
  // Each value in the first and in the second slot of a frame (the two halves of one store).
  const std::int16_t in[] = {-32768, -8193, -8192, -8191, -1, 0, 1, 8190, 8191, 8192, 32767};
  for (const std::int16_t a : in) {
    for (const std::int16_t b : in) {
      auto cmd = command(2, 1);
      cmd.cmd[0] = a;
      cmd.cmd[1] = b;
      CHECK(1 == enc.encode(cmd, f));
      const auto clamp = [](std::int16_t v) { return v < -8192 ? -8192 : (v > 8191 ? 8191 : int{v}); };
      LONGS_EQUAL(clamp(a), auv::le::loadI16(&f[0].data[2]));
      LONGS_EQUAL(clamp(b), auv::le::loadI16(&f[0].data[4]));
    }
  }
}

TEST(ThrusterCommands, FramesForThrustersBeyondTheConfiguredCountAreNotHandled) {
  proto::ThrusterCommandAssembler asmb(4);
  CHECK(4 == enc.encode(command(8, 2), f));
  CHECK(proto::FrameStatus::NotHandled == asmb.push(f[2]));
  CHECK(proto::FrameStatus::Accepted == asmb.push(f[0]));
  CHECK(proto::FrameStatus::Accepted == asmb.push(f[1]));
  CHECK(asmb.popCommand(out));
}

TEST(ThrusterCommands, IdsBesideTheThrCmdRangeAreNotHandled) {
  proto::ThrusterCommandAssembler asmb(8);
  CHECK(4 == enc.encode(command(8, 2), f));
  for (const std::uint32_t id : {0x11FU, 0x124U, 0x100U}) {
    CanFrame near = f[0];
    near.id = id;
    CHECK(proto::FrameStatus::NotHandled == asmb.push(near));
  }
  for (const CanFrame& fr : f) CHECK(proto::FrameStatus::Accepted == asmb.push(fr));
  CHECK(asmb.popCommand(out));
}

TEST(ThrusterCommands, OutOfRangeCommandIsDroppedAndCounted) {
  proto::ThrusterCommandAssembler asmb(2);
  e2e::ProtectState st;
  const std::uint8_t payload[6] = {0x00, 0x20, 0x00, 0x00, 1, 0};  // +8192: above 8191
  CHECK(proto::FrameStatus::OutOfRange == asmb.push(craft(proto::Message::ThrCmd01, payload, st)));
  CHECK_FALSE(asmb.popCommand(out));
  LONGS_EQUAL(1, asmb.counters().range);
}

TEST(ThrusterCommands, BadCrcAndMismatchedIndicesAreDropped) {
  proto::ThrusterCommandAssembler asmb(6);
  CanFrame g[proto::kThrusterFrameMax];
  CHECK(3 == enc.encode(command(6, 10), f));
  CHECK(3 == enc.encode(command(6, 11), g));
  CanFrame bad = f[1];
  bad.data[7] ^= 0x80;
  CHECK(proto::FrameStatus::BadCrc == asmb.push(bad));
  CHECK(proto::FrameStatus::Accepted == asmb.push(f[0]));   // sample 10
  CHECK(proto::FrameStatus::Accepted == asmb.push(g[1]));   // sample 11: 10 abandoned
  CHECK(proto::FrameStatus::Mismatch == asmb.push(f[2]));   // late frame of 10
  CHECK_FALSE(asmb.popCommand(out));
  LONGS_EQUAL(1, asmb.counters().crc);
  LONGS_EQUAL(1, asmb.counters().mismatch);
  LONGS_EQUAL(1, asmb.counters().incomplete);
}

TEST(ThrusterCommands, FrameByFrameEncodingGivesTheBitsOfTheWholeSet) {
  proto::ThrusterCommandEncoder single;
  for (std::uint8_t count = 0; count <= 9; ++count) {
    for (std::uint16_t k = 0; k < 17; ++k) {
      auto cmd = command(count, static_cast<std::uint16_t>(100 + k));
      cmd.cmd[0] = static_cast<std::int16_t>(9000 - 700 * k);  // clamped above 8191 at first
      const std::size_t n = enc.encode(cmd, f);
      UNSIGNED_LONGS_EQUAL(n, proto::ThrusterCommandEncoder::frameCount(cmd));
      for (std::size_t i = 0; i < n; ++i) {
        CanFrame g;
        single.encodeFrame(cmd, i, g);
        UNSIGNED_LONGS_EQUAL(f[i].id, g.id);
        UNSIGNED_LONGS_EQUAL(f[i].len, g.len);
        MEMCMP_EQUAL(f[i].data, g.data, sizeof g.data);
      }
    }
  }
  // Past the set: its last frame (ThrCmd45 of six thrusters), never a frame of another id.
  CanFrame g;
  single.encodeFrame(command(6, 1), 7, g);
  UNSIGNED_LONGS_EQUAL(0x122, g.id);
  single.encodeFrame(command(0, 1), 3, g);
  UNSIGNED_LONGS_EQUAL(0x120, g.id);
}

TEST_GROUP(ControllerStatus) {
  proto::StatusEncoder enc;
  proto::StatusReceiver rx;
  CanFrame f;
};

TEST(ControllerStatus, StatusAndErrorsRoundTrip) {
  proto::ControllerStatus s;
  s.mode = proto::Mode::Failsafe;
  s.faults = proto::fault::kSensorTimeout | proto::fault::kOutputSaturated | proto::fault::kTxOverflow;
  s.sample_index = 4242;
  s.sample_age = 17;
  enc.encodeStatus(s, f);
  UNSIGNED_LONGS_EQUAL(0x180, f.id);
  CHECK(proto::FrameStatus::Accepted == rx.push(f));
  proto::ControllerStatus got;
  CHECK(rx.popStatus(got));
  CHECK(got.mode == proto::Mode::Failsafe);
  UNSIGNED_LONGS_EQUAL(s.faults, got.faults);
  UNSIGNED_LONGS_EQUAL(4242, got.sample_index);
  UNSIGNED_LONGS_EQUAL(17, got.sample_age);
  CHECK_FALSE(rx.popStatus(got));

  proto::ErrorCounters c{1, 2, 3, 4, 5, 6};
  enc.encodeErrors(c, f);
  UNSIGNED_LONGS_EQUAL(0x181, f.id);
  CHECK(proto::FrameStatus::Accepted == rx.push(f));
  proto::ErrorCounters gc;
  CHECK(rx.popErrors(gc));
  LONGS_EQUAL(1, gc.crc);
  LONGS_EQUAL(6, gc.incomplete);
}

TEST(ControllerStatus, IdsBesideStatusAndErrorsAreNotHandled) {
  enc.encodeStatus(proto::ControllerStatus{}, f);
  for (const std::uint32_t id : {0x17FU, 0x182U}) {  // 0x182 is CtrlArm, another receiver's
    CanFrame near = f;
    near.id = id;
    CHECK(proto::FrameStatus::NotHandled == rx.push(near));
  }
  CHECK(proto::FrameStatus::Accepted == rx.push(f));
}

TEST(ControllerStatus, UndefinedFaultBitsAreNotSentAndUnknownModeIsOutOfRange) {
  proto::ControllerStatus s;
  s.faults = 0xFFFF;
  enc.encodeStatus(s, f);
  UNSIGNED_LONGS_EQUAL(proto::fault::kDefinedMask, auv::le::loadU16(&f.data[3]));
  e2e::ProtectState st;
  const std::uint8_t payload[6] = {7, 0, 0, 0, 0, 0};  // mode 7
  CHECK(proto::FrameStatus::OutOfRange == rx.push(craft(proto::Message::CtrlStatus, payload, st)));
  LONGS_EQUAL(1, rx.counters().range);
}
