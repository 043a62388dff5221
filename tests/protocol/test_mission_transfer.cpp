// SPDX-License-Identifier: Apache-2.0
// Mission transfer codec (core/include/auv/core/mission_transfer.hpp): records, CRC-32, and
// whole transfers from MissionSender to MissionReceiver and back over MisAck, with lost,
// reordered, duplicated and corrupted frames, timeouts, bad headers, rejections by a validation
// rule and the start command; the mission received is loaded in double, float and Q16.16.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <vector>

#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/core/mission_transfer.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::CanFrame;
using auv::HelixParams;
using auv::Math;
using auv::Q16_16;
using namespace auv::mission;

// The mission of the core suite (hold, line, helix; tests/core/test_mission_support.hpp), in
// double, as a supervisor would hold it.
Mission<double> threeSegments() {
  const double x = 5, y = 15, z = 5, th = 0.03, psi = 0.3, vx = 0.3, vz = 0.05, vpsi = 0.03;
  const double sp = std::sqrt(vx * vx + vz * vz), k = 10.0 / sp;
  Mission<double> m;
  m.push(holdSegment(Pose<double>{x - k * vx, y, z - k * vz, th, psi - k * vpsi}, 5.0));
  m.push(lineSegment(Pose<double>{x, y, z, th, psi}, 1.0, 0.2, 0.0, sp));
  m.push(helixSegment(HelixParams<double>{5, 5, 10, 0.03, z, 0.05, th, psi, 0.03}, 60.0));
  return m;
}

MissionRaw rawOf(const Mission<double>& m) {
  MissionRaw r;
  CHECK(toRaw(m, r));
  return r;
}

/// Sender and receiver joined by a lossy link: filter(n, frame) may drop (false) or alter the
/// n-th frame sent. Acks go back over MisAck. Runs until the receiver has a mission, the
/// transfer is over, or the step budget is spent.
struct Link {
  MissionSender tx;
  MissionReceiver rx;
  MisAckEncoder ack_tx;
  MisAckReceiver ack_rx;
  std::uint64_t now_us = 1000000;
  int sent = 0;
  std::vector<MissionAck> acks;  // every ack the sender received
  std::function<bool(int, CanFrame&)> filter = [](int, CanFrame&) { return true; };

  void deliverAcks() {
    MissionAck a;
    while (rx.popAck(a)) {
      CanFrame f;
      ack_tx.encode(a, f);
      CHECK(ack_rx.push(f) == MisAckReceiver::Result::Taken);
      MissionAck got;
      CHECK(ack_rx.popAck(got));
      acks.push_back(got);
      if (tx.onAck(got)) over = true;
    }
  }

  void send(CanFrame f) {
    now_us += 200;  // a frame every 0.2 ms
    if (filter(sent++, f)) (void)rx.push(f, now_us);
    deliverAcks();
  }

  /// Returns true when a mission was received (out, id).
  bool run(MissionRaw& out, std::uint8_t& id, int budget = 2000) {
    for (int i = 0; i < budget && !over; ++i) {
      if (rx.popMission(out, id)) return true;
      CanFrame f;
      if (tx.next(f)) {
        send(f);
      } else {
        now_us += kFrameGapUs;  // silence: the receiver asks again or gives up
        rx.poll(now_us);
        deliverAcks();
      }
    }
    return rx.popMission(out, id);
  }
  bool over = false;
};

/// Working memory for answerMission(), one per scalar.
template <class T>
Mission<T>& scratchOf(const MissionTrajectory<T>&) {
  static Mission<T> m;
  return m;
}

bool sameRaw(const MissionRaw& a, const MissionRaw& b) {
  if (a.count != b.count) return false;
  for (std::uint8_t i = 0; i < a.count; ++i) {
    std::uint8_t ra[kRecordBytes], rb[kRecordBytes];
    packRecord(a.seg[i], ra);
    packRecord(b.seg[i], rb);
    if (std::memcmp(ra, rb, kRecordBytes) != 0) return false;
  }
  return true;
}

template <class T>
void checkLoadsAsDirect(const MissionRaw& raw, std::uint8_t id) {
  MissionTrajectory<T> traj(Math<T>::coefFromDouble(0.05));
  const MissionAck a = answerMission(raw, id, traj, scratchOf(traj));
  LONGS_EQUAL(static_cast<int>(AckStatus::Accepted), static_cast<int>(a.status));
  LONGS_EQUAL(0, a.code);
  LONGS_EQUAL(id, a.mission_id);
  LONGS_EQUAL(3, traj.size());
}

}  // namespace

TEST_GROUP(MissionTransfer){};

TEST(MissionTransfer, Crc32CheckValue) {
  const char* s = "123456789";
  const auto* p = reinterpret_cast<const std::uint8_t*>(s);
  LONGS_EQUAL(0xCBF43926U, crc32Final(crc32Update(kCrc32Init, p, 9)));
  // Split anywhere, the same.
  LONGS_EQUAL(0xCBF43926U, crc32Final(crc32Update(crc32Update(kCrc32Init, p, 4), p + 4, 5)));
}

TEST(MissionTransfer, RecordsRoundTripAndUnusedBytesMustBeZero) {
  const MissionRaw r = rawOf(threeSegments());
  for (std::uint8_t i = 0; i < r.count; ++i) {
    std::uint8_t rec[kRecordBytes];
    packRecord(r.seg[i], rec);
    SegmentRaw back;
    CHECK(unpackRecord(rec, back));
    MissionRaw a, b;
    a.count = b.count = 1;
    a.seg[0] = r.seg[i];
    b.seg[0] = back;
    CHECK(sameRaw(a, b));
    // The first byte a kind does not use, and the last of the record.
    const std::size_t used[3] = {23, 27, 39};
    for (std::size_t k : {used[r.seg[i].kind], kRecordBytes - 1}) {
      std::uint8_t bad[kRecordBytes];
      std::memcpy(bad, rec, kRecordBytes);
      bad[k] = 1;
      CHECK_FALSE(unpackRecord(bad, back));
    }
    // The last byte it uses is taken.
    std::uint8_t edge[kRecordBytes];
    std::memcpy(edge, rec, kRecordBytes);
    edge[used[r.seg[i].kind] - 1] ^= 0x01;
    CHECK(unpackRecord(edge, back));
  }
}

TEST(MissionTransfer, WireValuesOfThePaperHelixAreTheCompiledOnesInEveryScalar) {
  // The scenario's helix through the wire gives the parameters HelixTrajectory is built with
  // today (fromDouble / coefFromDouble of the same decimals), so a mission flown from the bus
  // is the compiled-in reference bit for bit.
  Mission<double> m;
  m.push(helixSegment(HelixParams<double>{5, 5, 10, 0.03, 0, 0.05, 0.03, 0, 0.03}, 100.0));
  const MissionRaw raw = rawOf(m);
  Mission<Q16_16> q;
  CHECK(fromRaw(raw, q).ok());
  using MQ = Math<Q16_16>;
  const HelixParams<Q16_16>& h = q[0].helix;
  CHECK(h.center_x_m == MQ::fromDouble(5) && h.center_y_m == MQ::fromDouble(5) && h.radius_m == MQ::fromDouble(10));
  CHECK(h.rate_rad_s == MQ::coefFromDouble(0.03) && h.descent_m_s == MQ::coefFromDouble(0.05) &&
        h.yaw_rate_rad_s == MQ::coefFromDouble(0.03));
  CHECK(h.pitch_rad == MQ::fromDouble(0.03) && h.z0_m == MQ::fromDouble(0) && h.yaw0_rad == MQ::fromDouble(0));
  CHECK(q[0].duration_s == MQ::fromDouble(100));
  Mission<float> f;
  CHECK(fromRaw(raw, f).ok());
  CHECK(f[0].helix.rate_rad_s == 0.03f && f[0].helix.descent_m_s == 0.05f && f[0].helix.pitch_rad == 0.03f);
  Mission<double> d;
  CHECK(fromRaw(raw, d).ok());
  CHECK(d[0].helix.rate_rad_s == 0.03 && d[0].helix.descent_m_s == 0.05 && d[0].helix.pitch_rad == 0.03);
  // Negative values round to nearest too.
  Mission<double> neg;
  neg.push(holdSegment(Pose<double>{-1.23456, -0.00005, 3, -0.5, -7.25}, 1.5));
  const MissionRaw rn = rawOf(neg);
  LONGS_EQUAL(-12346, rn.seg[0].x);
  LONGS_EQUAL(-1, rn.seg[0].y);  // -0.5 LSB rounds away from zero
  Mission<Q16_16> qn;
  CHECK(fromRaw(rn, qn).ok());
  CHECK(qn[0].point.x_m == MQ::fromDouble(-1.2346) && qn[0].point.psi_rad == MQ::fromDouble(-7.25));
}

TEST(MissionTransfer, CleanTransferIsReceivedWholeAndLoadsInEveryScalar) {
  const MissionRaw raw = rawOf(threeSegments());
  Link l;
  CHECK(l.tx.begin(42, raw));
  LONGS_EQUAL(3 * kFramesPerSegment, l.tx.dataFrameCount());
  MissionRaw got;
  std::uint8_t id = 0;
  CHECK(l.run(got, id));
  LONGS_EQUAL(42, id);
  CHECK(sameRaw(raw, got));
  LONGS_EQUAL(1 + 3 * kFramesPerSegment, l.sent);  // no resend
  CHECK(l.acks.empty());
  checkLoadsAsDirect<double>(got, id);
  checkLoadsAsDirect<float>(got, id);
  checkLoadsAsDirect<Q16_16>(got, id);
  // The answer closes the transfer on the sender's side.
  MissionTrajectory<double> traj(0.05);
  CHECK(l.tx.onAck(answerMission(got, id, traj, scratchOf(traj))));
}

TEST(MissionTransfer, LostFramesAreAskedForAgain) {
  const MissionRaw raw = rawOf(threeSegments());
  // A middle frame; several; the last data frame (only the silence tells); the first.
  const std::vector<std::vector<int>> cases = {{4}, {3, 10, 11, 20}, {24}, {1}};
  for (const auto& lost : cases) {
    Link l;
    CHECK(l.tx.begin(7, raw));
    l.filter = [&lost](int n, CanFrame&) {
      for (int k : lost)
        if (n == k) return false;
      return true;
    };
    MissionRaw got;
    std::uint8_t id = 0;
    CHECK(l.run(got, id));
    CHECK(sameRaw(raw, got));
    CHECK_FALSE(l.acks.empty());
    CHECK(l.acks[0].status == AckStatus::Resend);
    LONGS_EQUAL(lost[0] - 1, l.acks[0].frame);  // transmission n carries data frame n - 1
    CHECK(l.rx.counters().resends >= 1U);
  }
}

TEST(MissionTransfer, LostHeaderNeedsARestartOfTheSender) {
  const MissionRaw raw = rawOf(threeSegments());
  Link l;
  CHECK(l.tx.begin(9, raw));
  l.filter = [](int n, CanFrame&) { return n != 0; };
  MissionRaw got;
  std::uint8_t id = 0;
  CHECK_FALSE(l.run(got, id, 100));
  LONGS_EQUAL(3 * kFramesPerSegment, l.rx.counters().unexpected);  // no transfer for them
  CHECK(l.acks.empty());
  l.tx.restart();
  CHECK(l.run(got, id));
  CHECK(sameRaw(raw, got));
}

TEST(MissionTransfer, ReorderedFramesArePlacedByTheirIndex) {
  const MissionRaw raw = rawOf(threeSegments());
  MissionSender tx;
  CHECK(tx.begin(3, raw));
  std::vector<CanFrame> frames;
  CanFrame f;
  while (tx.next(f)) frames.push_back(f);
  // Header first, then the data frames backwards and pairwise swapped.
  MissionReceiver rx;
  std::uint64_t now = 1000;
  CHECK(rx.push(frames[0], now) == MissionReceiver::Result::Taken);
  for (std::size_t i = frames.size() - 1; i >= 1; --i) CHECK(rx.push(frames[i], now += 100) == MissionReceiver::Result::Taken);
  MissionRaw got;
  std::uint8_t id = 0;
  MissionAck a;
  // The last index came first: a resend was asked for at once; the rest completed it.
  CHECK(rx.popAck(a));
  CHECK(a.status == AckStatus::Resend);
  LONGS_EQUAL(0, a.frame);
  CHECK(rx.popMission(got, id));
  CHECK(sameRaw(raw, got));
  LONGS_EQUAL(0, rx.counters().duplicate);
}

TEST(MissionTransfer, DuplicatedFramesAreDroppedOnce) {
  const MissionRaw raw = rawOf(threeSegments());
  Link l;
  CHECK(l.tx.begin(5, raw));
  // Every data frame delivered twice (the copy re-protected: a gateway repeating it).
  l.filter = [&l](int n, CanFrame& f) {
    if (n > 0 && n < 24) (void)l.rx.push(f, l.now_us);
    return true;
  };
  MissionRaw got;
  std::uint8_t id = 0;
  CHECK(l.run(got, id));
  CHECK(sameRaw(raw, got));
  LONGS_EQUAL(23, l.rx.counters().duplicate);
  LONGS_EQUAL(23, l.rx.counters().counter);  // each copy repeats its counter
}

TEST(MissionTransfer, CorruptedFramesAreDroppedAndSentAgain) {
  const MissionRaw raw = rawOf(threeSegments());
  Link l;
  CHECK(l.tx.begin(6, raw));
  l.filter = [](int n, CanFrame& f) {
    if (n == 6) f.data[4] ^= 0x10;       // payload bit: CRC-8 fails
    if (n == 9) f.data[0] ^= 0x01;       // the CRC byte itself
    if (n == 12) f.len = 7;              // short frame
    if (n == 15) f.data[1] |= 0x0F;      // counter 15 (the CRC fails first: either way dropped)
    return true;
  };
  MissionRaw got;
  std::uint8_t id = 0;
  CHECK(l.run(got, id));
  CHECK(sameRaw(raw, got));
  LONGS_EQUAL(3, l.rx.counters().crc);
  LONGS_EQUAL(1, l.rx.counters().length);
}

TEST(MissionTransfer, CorruptionTheFrameCrcMissesIsCaughtByThePayloadCrc) {
  const MissionRaw raw = rawOf(threeSegments());
  Link l;
  CHECK(l.tx.begin(8, raw));
  // A frame altered before its E2E protection (the CRC-8 is recomputed: only the CRC-32 sees it).
  l.filter = [](int n, CanFrame& f) {
    if (n == 5) {
      f.data[5] ^= 0x01;
      f.data[0] = auv::e2e::frameCrc(kMisDataE2eId, f);
    }
    return true;
  };
  MissionRaw got;
  std::uint8_t id = 0;
  CHECK_FALSE(l.run(got, id));
  CHECK(l.over);
  CHECK(l.acks.back().status == AckStatus::Rejected);
  LONGS_EQUAL(static_cast<int>(TransferError::PayloadCrc), l.acks.back().code);
  LONGS_EQUAL(8, l.acks.back().mission_id);
}

TEST(MissionTransfer, SilenceAsksAgainThenTimesOut) {
  const MissionRaw raw = rawOf(threeSegments());
  MissionSender tx;
  CHECK(tx.begin(1, raw));
  MissionReceiver rx;
  CanFrame f;
  std::uint64_t now = 5000;
  CHECK(tx.next(f));
  CHECK(rx.push(f, now) == MissionReceiver::Result::Taken);
  CHECK(tx.next(f));
  CHECK(rx.push(f, now) == MissionReceiver::Result::Taken);  // data frame 0, then nothing
  LONGS_EQUAL(23, rx.missingFrames());
  MissionAck a;
  rx.poll(now + kFrameGapUs - 1);
  CHECK_FALSE(rx.popAck(a));
  for (std::uint8_t r = 0; r < kMaxResendRequests; ++r) {
    now += kFrameGapUs;
    rx.poll(now);
    CHECK(rx.popAck(a));
    CHECK(a.status == AckStatus::Resend);
    LONGS_EQUAL(1, a.frame);
  }
  now += kFrameGapUs;
  rx.poll(now);
  CHECK(rx.popAck(a));
  CHECK(a.status == AckStatus::Rejected);
  LONGS_EQUAL(static_cast<int>(TransferError::Timeout), a.code);
  CHECK_FALSE(rx.receiving());
  // The whole transfer's bound: frames keep coming, slowly, but not all of them in time.
  MissionReceiver rx2;
  MissionSender tx2;
  CHECK(tx2.begin(2, raw));
  now = 0;
  CHECK(tx2.next(f));
  CHECK(rx2.push(f, now) == MissionReceiver::Result::Taken);
  for (int i = 0; i < 19; ++i) {  // each just inside the gap
    CHECK(tx2.next(f));
    now += kFrameGapUs - 1;
    CHECK(rx2.push(f, now) == MissionReceiver::Result::Taken);
    rx2.poll(now);
  }
  rx2.poll(kTransferTimeoutUs - 1);
  CHECK(rx2.receiving());
  while (rx2.popAck(a)) {
  }
  rx2.poll(kTransferTimeoutUs);
  CHECK(rx2.popAck(a));
  CHECK(a.status == AckStatus::Rejected);
  LONGS_EQUAL(static_cast<int>(TransferError::Timeout), a.code);
}

TEST(MissionTransfer, HeaderWithACountOutOfRangeIsRejected) {
  MissionRaw raw = rawOf(threeSegments());
  MissionSender tx;
  raw.count = 0;
  CHECK_FALSE(tx.begin(1, raw));
  raw.count = kMaxSegments + 1;
  CHECK_FALSE(tx.begin(1, raw));
  // Headers made by hand: count 0, 17, then 16 (taken).
  MissionReceiver rx;
  auv::e2e::ProtectState ps;
  for (const std::size_t count : {std::size_t{0}, kMaxSegments + 1, kMaxSegments}) {
    CanFrame f;
    f.id = kMisDataCanId;
    f.data[2] = 11;
    f.data[3] = static_cast<std::uint8_t>(count);
    auv::e2e::protect(auv::e2e::Config{kMisDataE2eId, 1}, ps, f);
    CHECK(rx.push(f, 0) == MissionReceiver::Result::Taken);
    MissionAck a;
    if (count == kMaxSegments) {
      CHECK_FALSE(rx.popAck(a));
      CHECK(rx.receiving());
      LONGS_EQUAL(kMaxDataFrames, rx.missingFrames());
    } else {
      CHECK(rx.popAck(a));
      CHECK(a.status == AckStatus::Rejected);
      LONGS_EQUAL(static_cast<int>(count == 0 ? MissionError::NoSegments : MissionError::TooManySegments), a.code);
      CHECK_FALSE(rx.receiving());
    }
  }
}

TEST(MissionTransfer, ARepeatedHeaderKeepsTheFramesANewOneStartsOver) {
  const MissionRaw raw = rawOf(threeSegments());
  MissionSender tx;
  CHECK(tx.begin(4, raw));
  std::vector<CanFrame> frames;
  CanFrame f;
  while (tx.next(f)) frames.push_back(f);
  MissionReceiver rx;
  for (std::size_t i = 0; i < 10; ++i) CHECK(rx.push(frames[i], 0) == MissionReceiver::Result::Taken);
  LONGS_EQUAL(15, rx.missingFrames());
  tx.restart();
  CHECK(tx.next(f));  // the same header again (new counter)
  CHECK(rx.push(f, 1) == MissionReceiver::Result::Taken);
  LONGS_EQUAL(15, rx.missingFrames());
  // Another mission's header: everything received is forgotten.
  MissionSender tx2;
  CHECK(tx2.begin(5, raw));
  CHECK(tx2.next(f));
  CHECK(rx.push(f, 2) == MissionReceiver::Result::Taken);
  LONGS_EQUAL(24, rx.missingFrames());
}

TEST(MissionTransfer, AMissionBreakingARuleIsRejectedWithItsCode) {
  Mission<double> m = threeSegments();
  Mission<double> bad;
  bad.push(m[0]);
  bad.push(m[1]);
  Segment<double> h = m[2];
  h.helix.pitch_rad = 1.4;  // the pitch guard
  bad.push(h);
  Link l;
  CHECK(l.tx.begin(12, rawOf(bad)));
  MissionRaw got;
  std::uint8_t id = 0;
  CHECK(l.run(got, id));
  MissionTrajectory<Q16_16> traj(Math<Q16_16>::coefFromDouble(0.05));
  const MissionAck a = answerMission(got, id, traj, scratchOf(traj));
  CHECK(a.status == AckStatus::Rejected);
  LONGS_EQUAL(static_cast<int>(MissionError::PitchOutOfGuard), a.code);
  LONGS_EQUAL(2, a.frame);  // the segment
  CHECK_FALSE(traj.loaded());
  // An unknown kind on the wire.
  MissionRaw k = rawOf(threeSegments());
  k.seg[1] = SegmentRaw{};
  k.seg[1].kind = 3;
  MissionTrajectory<float> tf(0.05f);
  const MissionAck b = answerMission(k, 1, tf, scratchOf(tf));
  LONGS_EQUAL(static_cast<int>(MissionError::BadKind), b.code);
  LONGS_EQUAL(1, b.frame);
}

TEST(MissionTransfer, AMalformedRecordIsRejected) {
  const MissionRaw raw = rawOf(threeSegments());
  // A record with an unused byte set under a CRC-32 that matches it (a sender that packs
  // badly): built by hand.
  MissionReceiver rx;
  auv::e2e::ProtectState ps;
  std::uint8_t payload[3 * kRecordBytes];
  for (std::uint8_t s = 0; s < 3; ++s) packRecord(raw.seg[s], payload + s * kRecordBytes);
  payload[kRecordBytes + 29] = 0x55;
  CanFrame f;
  f.id = kMisDataCanId;
  f.data[1] = 0x00;
  f.data[2] = 13;
  f.data[3] = 3;
  auv::le::storeU32(f.data + 4, payloadCrc(13, 3, payload));
  auv::e2e::protect(auv::e2e::Config{kMisDataE2eId, 1}, ps, f);
  CHECK(rx.push(f, 0) == MissionReceiver::Result::Taken);
  for (std::uint8_t i = 0; i < 24; ++i) {
    CanFrame d;
    d.id = kMisDataCanId;
    d.data[1] = 0x10;
    d.data[2] = i;
    std::memcpy(d.data + 3, payload + i * kDataBytesPerFrame, kDataBytesPerFrame);
    auv::e2e::protect(auv::e2e::Config{kMisDataE2eId, 1}, ps, d);
    CHECK(rx.push(d, 0) == MissionReceiver::Result::Taken);
  }
  MissionAck a;
  CHECK(rx.popAck(a));
  CHECK(a.status == AckStatus::Rejected);
  LONGS_EQUAL(static_cast<int>(TransferError::Format), a.code);
  LONGS_EQUAL(1, a.frame);
  MissionRaw got;
  std::uint8_t id = 0;
  CHECK_FALSE(rx.popMission(got, id));
}

TEST(MissionTransfer, StartCommandAndItsAnswer) {
  MissionSender tx;
  MissionReceiver rx;
  CanFrame f;
  tx.encodeStart(StartCommand{21, 123456789U}, f);
  LONGS_EQUAL(kMisDataCanId, f.id);
  LONGS_EQUAL(8, f.len);
  CHECK(rx.push(f, 0) == MissionReceiver::Result::Taken);
  StartCommand s;
  CHECK(rx.popStart(s));
  CHECK_FALSE(rx.popStart(s));
  LONGS_EQUAL(21, s.mission_id);
  LONGS_EQUAL(123456789U, s.start_step);
  const MissionAck ok = answerStart(s, true, 21);
  CHECK(ok.status == AckStatus::Started);
  const MissionAck other = answerStart(s, true, 20);
  CHECK(other.status == AckStatus::Rejected);
  LONGS_EQUAL(static_cast<int>(TransferError::UnknownMission), other.code);
  CHECK(answerStart(s, false, 21).status == AckStatus::Rejected);
  // A start frame with its reserved byte set is dropped.
  tx.encodeStart(StartCommand{21, 1}, f);
  f.data[7] = 1;
  f.data[0] = auv::e2e::frameCrc(kMisDataE2eId, f);
  CHECK(rx.push(f, 0) == MissionReceiver::Result::Dropped);
  CHECK_FALSE(rx.popStart(s));
}

TEST(MissionTransfer, AckFramesRoundTripAndBadOnesAreDropped) {
  MisAckEncoder enc;
  MisAckReceiver dec;
  CanFrame f;
  enc.encode(MissionAck{200, AckStatus::Resend, 0, 77}, f);
  LONGS_EQUAL(kMisAckCanId, f.id);
  CHECK(dec.push(f) == MisAckReceiver::Result::Taken);
  MissionAck a;
  CHECK(dec.popAck(a));
  CHECK_FALSE(dec.popAck(a));
  LONGS_EQUAL(200, a.mission_id);
  CHECK(a.status == AckStatus::Resend);
  LONGS_EQUAL(77, a.frame);
  enc.encode(MissionAck{1, AckStatus::Rejected, 16, 3}, f);
  f.data[2] ^= 1;  // corrupted
  CHECK(dec.push(f) == MisAckReceiver::Result::Dropped);
  enc.encode(MissionAck{1, AckStatus::Accepted, 0, 0}, f);
  f.data[3] = kAckStatusMax + 1;  // a status that does not exist
  f.data[0] = auv::e2e::frameCrc(kMisAckE2eId, f);
  CHECK(dec.push(f) == MisAckReceiver::Result::Dropped);
  enc.encode(MissionAck{1, AckStatus::Started, 0, 0}, f);
  CHECK(dec.push(f) == MisAckReceiver::Result::Taken);
  CHECK(dec.push(f) == MisAckReceiver::Result::Dropped);  // the same frame again: Repeated
  f.id = 0x185;
  CHECK(dec.push(f) == MisAckReceiver::Result::NotHandled);
  // MisData frames are not acks, and acks are not MisData.
  MissionReceiver rx;
  enc.encode(MissionAck{1, AckStatus::Started, 0, 0}, f);
  CHECK(rx.push(f, 0) == MissionReceiver::Result::NotHandled);
  f.id = kMisDataCanId;
  CHECK(rx.push(f, 0) == MissionReceiver::Result::Dropped);  // wrong data id: CRC fails
  f.flags = auv::kCanFlagExtended;
  CHECK(rx.push(f, 0) == MissionReceiver::Result::NotHandled);
}
