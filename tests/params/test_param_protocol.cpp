// SPDX-License-Identifier: Apache-2.0
// The ParamReq / ParamAck codec through its public API, and the integer binary32 conversions
// against the host's own IEEE arithmetic (the oracle: double holds every binary32 and every
// raw * 2^-F below 2^53 exactly, and std::round rounds ties away from zero).
#include <cmath>
#include <cstdint>
#include <cstring>

#include "auv/core/param_protocol.hpp"

#include <CppUTest/TestHarness.h>

using auv::CanFrame;
namespace proto = auv::proto;

namespace {

std::uint32_t bitsOf(float f) { return proto::wireBits(f); }
float floatOf(std::uint32_t b) { return proto::wireFloat(b); }

/// A small deterministic generator (xorshift32) for bit patterns.
struct Bits {
  std::uint32_t s = 0x9E3779B9U;
  std::uint32_t next() {
    s ^= s << 13U;
    s ^= s >> 17U;
    s ^= s << 5U;
    return s;
  }
};

}  // namespace

TEST_GROUP(ParamCodec){};

TEST(ParamCodec, RequestLayoutIsTheDocumentedOne) {
  proto::ParamRequestEncoder enc;
  CanFrame f;
  enc.encode({static_cast<std::uint8_t>(proto::ParamOp::Set), 0x0102U, 0x3F800000U}, f);
  UNSIGNED_LONGS_EQUAL(0x0D8U, f.id);
  UNSIGNED_LONGS_EQUAL(8U, f.len);
  BYTES_EQUAL(0x10, f.data[1]);  // op 1 in the high nibble, counter 0
  BYTES_EQUAL(0x02, f.data[2]);
  BYTES_EQUAL(0x01, f.data[3]);
  BYTES_EQUAL(0x00, f.data[4]);
  BYTES_EQUAL(0x00, f.data[5]);
  BYTES_EQUAL(0x80, f.data[6]);
  BYTES_EQUAL(0x3F, f.data[7]);
  BYTES_EQUAL(auv::e2e::frameCrc(0xA0D8U, f), f.data[0]);
  enc.encode({static_cast<std::uint8_t>(proto::ParamOp::Get), 1U, 0U}, f);
  BYTES_EQUAL(0x01, f.data[1]);  // op 0, counter 1
}

TEST(ParamCodec, AckLayoutIsTheDocumentedOne) {
  proto::ParamAckEncoder enc;
  CanFrame f;
  enc.encode({proto::ParamReason::RefusedArmed, 0x0300U, bitsOf(15.0F)}, f);
  UNSIGNED_LONGS_EQUAL(0x186U, f.id);
  BYTES_EQUAL(0x50, f.data[1]);
  BYTES_EQUAL(0x00, f.data[2]);
  BYTES_EQUAL(0x03, f.data[3]);
  UNSIGNED_LONGS_EQUAL(bitsOf(15.0F), auv::le::loadU32(&f.data[4]));
  BYTES_EQUAL(auv::e2e::frameCrc(0xA186U, f), f.data[0]);
  // A reason beyond the catalogue goes out as BadRequest.
  enc.encode({static_cast<proto::ParamReason>(13), 0U, 0U}, f);
  BYTES_EQUAL(0xA1, f.data[1]);
}

TEST(ParamCodec, RequestsRoundTripAndDuplicatesAreDropped) {
  proto::ParamRequestEncoder enc;
  proto::ParamRequestDecoder dec;
  for (std::uint8_t op = 0; op < 16; ++op) {
    CanFrame f;
    enc.encode({op, static_cast<std::uint16_t>(0x1234U + op), 0xDEADBEEFU - op}, f);
    proto::ParamRequest r;
    CHECK(proto::FrameStatus::Accepted == dec.push(f, r));
    UNSIGNED_LONGS_EQUAL(op, r.op);
    UNSIGNED_LONGS_EQUAL(0x1234U + op, r.key);
    UNSIGNED_LONGS_EQUAL(0xDEADBEEFU - op, r.value_bits);
    proto::ParamRequest untouched{7, 7, 7};
    CHECK(proto::FrameStatus::Repeated == dec.push(f, untouched));
    UNSIGNED_LONGS_EQUAL(7, untouched.key);
  }
  UNSIGNED_LONGS_EQUAL(16, dec.counters().counter);
}

TEST(ParamCodec, RequestDecoderRejectsEveryBadFrameAndIgnoresOthers) {
  proto::ParamRequestEncoder enc;
  proto::ParamRequestDecoder dec;
  CanFrame f;
  enc.encode({0, 1, 2}, f);
  proto::ParamRequest r;
  CanFrame bad = f;
  bad.data[5] ^= 0x01U;
  CHECK(proto::FrameStatus::BadCrc == dec.push(bad, r));
  bad = f;
  bad.len = 7;
  CHECK(proto::FrameStatus::WrongLength == dec.push(bad, r));
  bad = f;
  bad.id = 0x0D9U;
  CHECK(proto::FrameStatus::NotHandled == dec.push(bad, r));
  bad = f;
  bad.flags = auv::kCanFlagExtended;
  CHECK(proto::FrameStatus::NotHandled == dec.push(bad, r));
  // A frame of another message under our id fails our CRC (its data id differs).
  proto::ParamAckEncoder ack;
  ack.encode({proto::ParamReason::Ok, 1, 2}, bad);
  bad.id = proto::kParamReqCanId;
  CHECK(proto::FrameStatus::BadCrc == dec.push(bad, r));
  UNSIGNED_LONGS_EQUAL(2, dec.counters().crc);
  UNSIGNED_LONGS_EQUAL(1, dec.counters().length);
  CHECK(proto::FrameStatus::Accepted == dec.push(f, r));
}

TEST(ParamCodec, RequestSequenceRestartsOnlyAfterReset) {
  proto::ParamRequestEncoder first;
  proto::ParamRequestDecoder dec;
  CanFrame f;
  first.encode({0, 1, 0}, f);
  proto::ParamRequest r;
  CHECK(proto::FrameStatus::Accepted == dec.push(f, r));
  proto::ParamRequestEncoder restarted;  // a new tool run: counter 0 again
  CanFrame g;
  restarted.encode({0, 2, 0}, g);
  CHECK(proto::FrameStatus::Repeated == dec.push(g, r));
  dec.resetSequence();
  CHECK(proto::FrameStatus::Accepted == dec.push(g, r));
  UNSIGNED_LONGS_EQUAL(2, r.key);
}

TEST(ParamCodec, AckDecoderRejectsReasonBeyondCatalogueWithoutTrace) {
  proto::ParamAckEncoder enc;
  proto::ParamAckDecoder dec;
  CanFrame f;
  enc.encode({proto::ParamReason::BadRequest, 9, 10}, f);
  proto::ParamAck a;
  CHECK(proto::FrameStatus::Accepted == dec.push(f, a));
  CHECK(proto::ParamReason::BadRequest == a.reason);
  UNSIGNED_LONGS_EQUAL(9, a.key);
  UNSIGNED_LONGS_EQUAL(10, a.value_bits);
  // Counter 1 with reason 11: out of range, and the sequence does not move, so the next good
  // frame with counter 1 is still in sequence.
  CanFrame bad = f;
  bad.data[1] = 0xB1;
  auv::e2e::ProtectState st{1};
  auv::e2e::protect(auv::e2e::Config{proto::kParamAckDataId, 1}, st, bad);
  CHECK(proto::FrameStatus::OutOfRange == dec.push(bad, a));
  UNSIGNED_LONGS_EQUAL(1, dec.counters().range);
  enc.encode({proto::ParamReason::Ok, 3, 4}, f);
  CHECK(proto::FrameStatus::Accepted == dec.push(f, a));
  CHECK(proto::FrameStatus::Repeated == dec.push(f, a));
  UNSIGNED_LONGS_EQUAL(3, a.key);
}

TEST(ParamCodec, ParamOkIsOkAndOkInexactOnly) {
  for (std::uint8_t r = 0; r <= proto::kParamReasonMax; ++r) {
    CHECK_EQUAL(r <= 1, proto::paramOk(static_cast<proto::ParamReason>(r)));
  }
}

TEST_GROUP(ParamWire){};

TEST(ParamWire, ToScaledMatchesHostRoundingForEveryExponent) {
  Bits g;
  for (int i = 0; i < 200000; ++i) {
    const std::uint32_t b = g.next();
    const bool finite = ((b >> 23U) & 0xFFU) != 0xFFU;
    const float v = finite ? floatOf(b) : 0.0F;  // a signalling NaN would raise FE_INVALID
    for (int frac : {0, 16, 30}) {
      std::int64_t raw = 12345;
      const proto::WireStatus st = proto::wireToScaled(b, frac, raw);
      if (!finite) {
        CHECK(proto::WireStatus::NotFinite == st);
        LONGS_EQUAL(12345, raw);
        continue;
      }
      const double scaled = std::ldexp(static_cast<double>(v), frac);
      if (std::fabs(scaled) >= std::ldexp(1.0, 62)) {
        CHECK(proto::WireStatus::TooLarge == st);
        LONGS_EQUAL(12345, raw);
        continue;
      }
      const double want = std::round(scaled);
      CHECK(static_cast<double>(raw) == want);
      CHECK((want == scaled) == (st == proto::WireStatus::Exact));
    }
  }
}

TEST(ParamWire, ToScaledEdges) {
  std::int64_t raw = 0;
  // Ties away from zero (Fixed<F>'s rule), not to even.
  CHECK(proto::WireStatus::Rounded == proto::wireToScaled(bitsOf(0.5F), 0, raw));
  LONGS_EQUAL(1, raw);
  CHECK(proto::WireStatus::Rounded == proto::wireToScaled(bitsOf(-2.5F), 0, raw));
  LONGS_EQUAL(-3, raw);
  CHECK(proto::WireStatus::Rounded == proto::wireToScaled(bitsOf(0.49999997F), 0, raw));
  LONGS_EQUAL(0, raw);
  // The smallest subnormal, and the largest one, are below half a Q16.16 LSB.
  CHECK(proto::WireStatus::Rounded == proto::wireToScaled(1U, 16, raw));
  LONGS_EQUAL(0, raw);
  CHECK(proto::WireStatus::Rounded == proto::wireToScaled(0x807FFFFFU, 30, raw));
  LONGS_EQUAL(0, raw);
  CHECK(proto::WireStatus::Exact == proto::wireToScaled(bitsOf(-0.0F), 16, raw));
  LONGS_EQUAL(0, raw);
  CHECK(proto::WireStatus::Exact == proto::wireToScaled(bitsOf(65535.0F), 0, raw));
  LONGS_EQUAL(65535, raw);
  // 2^61 is the largest power of two taken; 2^62 is TooLarge.
  CHECK(proto::WireStatus::Exact == proto::wireToScaled(bitsOf(std::ldexp(1.0F, 45)), 16, raw));
  CHECK(raw == (std::int64_t{1} << 61));
  CHECK(proto::WireStatus::TooLarge == proto::wireToScaled(bitsOf(std::ldexp(1.0F, 46)), 16, raw));
}

TEST(ParamWire, ToWireMatchesHostConversion) {
  Bits g;
  for (int i = 0; i < 200000; ++i) {
    const std::int64_t raw = static_cast<std::int32_t>(g.next()) >> (i % 31);
    for (int frac : {0, 16, 28}) {
      proto::WireStatus st = proto::WireStatus::NotFinite;
      const std::uint32_t b = proto::scaledToWire(raw, frac, st);
      const double exact = std::ldexp(static_cast<double>(raw), -frac);
      const float want = static_cast<float>(exact);
      UNSIGNED_LONGS_EQUAL(bitsOf(want), b);
      CHECK((static_cast<double>(want) == exact) == (st == proto::WireStatus::Exact));
    }
  }
  proto::WireStatus st = proto::WireStatus::NotFinite;
  UNSIGNED_LONGS_EQUAL(0U, proto::scaledToWire(0, 16, st));
  CHECK(proto::WireStatus::Exact == st);
  // 2^24 + 1 has 25 significant bits; 2^24 + 3 rounds up to even.
  UNSIGNED_LONGS_EQUAL(bitsOf(16777216.0F), proto::scaledToWire(16777217, 0, st));
  CHECK(proto::WireStatus::Rounded == st);
  UNSIGNED_LONGS_EQUAL(bitsOf(16777220.0F), proto::scaledToWire(16777219, 0, st));
  UNSIGNED_LONGS_EQUAL(bitsOf(-16777220.0F), proto::scaledToWire(-16777219, 0, st));
  // The rounding carry into the next power of two.
  UNSIGNED_LONGS_EQUAL(bitsOf(33554432.0F), proto::scaledToWire(33554431, 0, st));
}

TEST(ParamWire, Q16ValuesRoundTripExactlyBelow256AndFromTheWire) {
  for (std::int64_t raw = -(256LL << 16) + 1; raw < (256LL << 16); raw += 4099) {
    proto::WireStatus st = proto::WireStatus::NotFinite;
    const std::uint32_t b = proto::scaledToWire(raw, 16, st);
    CHECK(proto::WireStatus::Exact == st);
    std::int64_t back = 0;
    CHECK(proto::WireStatus::Exact == proto::wireToScaled(b, 16, back));
    LONGS_EQUAL(raw, back);
  }
  // A binary32 of magnitude >= 256 is a multiple of 2^-15: Q16.16 holds it exactly.
  Bits g;
  for (int i = 0; i < 10000; ++i) {
    const float v = 256.0F + static_cast<float>(g.next() % 32000000U) * (1.0F / 1024.0F);
    std::int64_t raw = 0;
    CHECK(proto::WireStatus::Exact == proto::wireToScaled(bitsOf(v), 16, raw));
    proto::WireStatus st = proto::WireStatus::NotFinite;
    UNSIGNED_LONGS_EQUAL(bitsOf(v), proto::scaledToWire(raw, 16, st));
    CHECK(proto::WireStatus::Exact == st);
  }
}

TEST(ParamWire, OrderKeyOrdersFiniteValues) {
  const float v[] = {-1e30F, -2.0F, -1.0F, -1e-40F, 0.0F, 1e-40F, 1e-3F, 1.0F, 1.0000001F, 2.0F, 3e38F};
  for (std::size_t i = 0; i + 1 < sizeof v / sizeof v[0]; ++i) {
    CHECK(proto::wireOrderKey(bitsOf(v[i])) < proto::wireOrderKey(bitsOf(v[i + 1])));
  }
  LONGS_EQUAL(proto::wireOrderKey(bitsOf(0.0F)), proto::wireOrderKey(bitsOf(-0.0F)));
  CHECK(proto::wireFinite(bitsOf(3e38F)));
  CHECK(!proto::wireFinite(0x7F800000U));
  CHECK(!proto::wireFinite(0xFFC00000U));
}
