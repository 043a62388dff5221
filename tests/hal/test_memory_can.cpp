// SPDX-License-Identifier: Apache-2.0
// The in-memory bus through ICanBus: delivery, filters, overflow, deadlines, invalid frames,
// back-pressure, and the protocol end to end between two endpoints on virtual time; the bus with
// transmit FIFOs, whose frames wait for transfer().
#include <cstdint>

#include "auv/core/protocol.hpp"
#include "auv/hal/manual_clock.hpp"
#include "auv/hal/memory_can.hpp"

#include <CppUTest/TestHarness.h>

using auv::CanFrame;
using namespace auv::hal;

namespace {
CanFrame frame(std::uint32_t id, std::uint8_t seed = 0, std::uint8_t flags = 0) {
  CanFrame f;
  f.id = id;
  f.flags = flags;
  f.len = 8;
  for (std::uint8_t i = 0; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(seed + i);
  return f;
}
constexpr std::uint64_t kFar = ~0ULL;
}  // namespace

TEST_GROUP(MemoryCanBus) {
  ManualClock clock{1000};
  MemoryCanBus<3, 4> bus{&clock};
  ICanBus& a() { return bus.endpoint(0); }
  ICanBus& b() { return bus.endpoint(1); }
  ICanBus& c() { return bus.endpoint(2); }
};

TEST(MemoryCanBus, FramePushedOnOneEndpointReachesEveryOtherButNotTheSender) {
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x100, 7)));
  CanFrame got;
  CHECK(PopResult::Received == b().pop(got));
  UNSIGNED_LONGS_EQUAL(0x100, got.id);
  BYTES_EQUAL(7, got.data[0]);
  CHECK(PopResult::Received == c().pop(got));
  CHECK(PopResult::Empty == a().pop(got));
  CHECK(PopResult::Empty == b().pop(got));
  UNSIGNED_LONGS_EQUAL(1, a().stats().tx_frames);
  UNSIGNED_LONGS_EQUAL(1, b().stats().rx_frames);
}

TEST(MemoryCanBus, FramesKeepTheirOrderAndCarryTheClockAtPushAsTimestamp) {
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x101)));
  clock.advanceUs(250);
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x102)));
  CanFrame got;
  CHECK(b().waitReadable(0));
  CHECK(PopResult::Received == b().pop(got));
  UNSIGNED_LONGS_EQUAL(0x101, got.id);
  UNSIGNED_LONGS_EQUAL(1000, got.timestamp_us);
  CHECK(PopResult::Received == b().pop(got));
  UNSIGNED_LONGS_EQUAL(0x102, got.id);
  UNSIGNED_LONGS_EQUAL(1250, got.timestamp_us);
  CHECK_FALSE(b().waitReadable(0));
}

TEST(MemoryCanBus, FullReceiveRingDropsTheNewFrameAndCountsIt) {
  for (std::uint8_t i = 0; i < 6; ++i) CHECK(PushResult::Accepted == a().push(kFar, frame(0x100, i)));
  UNSIGNED_LONGS_EQUAL(2, b().stats().rx_dropped);
  UNSIGNED_LONGS_EQUAL(4, b().stats().rx_frames);
  CanFrame got;
  for (std::uint8_t i = 0; i < 4; ++i) {
    CHECK(PopResult::Received == b().pop(got));
    BYTES_EQUAL(i, got.data[0]);  // the oldest survive
  }
}

TEST(MemoryCanBus, FiltersSelectByIdMaskAndIdKind) {
  const CanFilter f[] = {{0x100, 0x7F0, false}, {0x18FF0000, 0x1FFF0000, true}};
  CHECK(FilterResult::Ok == b().setFilters(f, 2));
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x10A)));
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x200)));
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x10A, 0, auv::kCanFlagExtended)));
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x18FF1234, 0, auv::kCanFlagExtended)));
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x10B, 0, auv::kCanFlagRemote)));
  CanFrame got;
  CHECK(PopResult::Received == b().pop(got));
  UNSIGNED_LONGS_EQUAL(0x10A, got.id);
  BYTES_EQUAL(0, got.flags);
  CHECK(PopResult::Received == b().pop(got));
  UNSIGNED_LONGS_EQUAL(0x18FF1234, got.id);
  CHECK(PopResult::Empty == b().pop(got));
  UNSIGNED_LONGS_EQUAL(4, bus.endpoint(2).pending());  // c accepts everything; its ring holds 4
}

TEST(MemoryCanBus, EmptyFilterListPassesNoDataFrameButErrorFramesStillArrive) {
  CHECK(FilterResult::Ok == b().setFilters(nullptr, 0));
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x100)));
  bus.endpoint(1).injectErrorFrame(0x40);
  CanFrame got;
  CHECK(PopResult::Received == b().pop(got));
  BYTES_EQUAL(auv::kCanFlagError, got.flags);
  UNSIGNED_LONGS_EQUAL(0x40, got.id);
  CHECK(PopResult::Empty == b().pop(got));
  UNSIGNED_LONGS_EQUAL(1, b().stats().error_frames);
}

TEST(MemoryCanBus, TooManyFiltersAreRefusedAndThePreviousOnesStay) {
  const CanFilter one{0x100, 0x7FF, false};
  CHECK(FilterResult::Ok == b().setFilters(&one, 1));
  CanFilter many[kMaxCanFilters + 1] = {};
  CHECK(FilterResult::TooMany == b().setFilters(many, kMaxCanFilters + 1));
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x100)));
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x000)));
  UNSIGNED_LONGS_EQUAL(1, bus.endpoint(1).pending());
}

TEST(MemoryCanBus, PushAfterTheDeadlineIsRefused) {
  CHECK(PushResult::DeadlinePassed == a().push(999, frame(0x100)));
  CHECK(PushResult::Accepted == a().push(1000, frame(0x100)));
  UNSIGNED_LONGS_EQUAL(1, bus.endpoint(1).pending());
}

TEST(MemoryCanBus, InvalidFramesAreRefused) {
  CanFrame f = frame(0x100);
  f.len = 9;
  CHECK(PushResult::InvalidFrame == a().push(kFar, f));
  CHECK(PushResult::InvalidFrame == a().push(kFar, frame(0x800)));
  CHECK(PushResult::InvalidFrame == a().push(kFar, frame(0x20000000, 0, auv::kCanFlagExtended)));
  CHECK(PushResult::InvalidFrame == a().push(kFar, frame(0x1, 0, auv::kCanFlagError)));
  UNSIGNED_LONGS_EQUAL(0, bus.endpoint(1).pending());
}

TEST(MemoryCanBus, BlockedTransmitterReportsWouldBlockAndPushUntilGivesUpWithoutSpinning) {
  bus.endpoint(0).setTxBlocked(true);
  CHECK(PushResult::WouldBlock == a().push(kFar, frame(0x100)));
  CHECK_FALSE(a().waitWritable(kFar));
  CHECK(PushResult::WouldBlock == pushUntil(a(), kFar, frame(0x100)));
  UNSIGNED_LONGS_EQUAL(2, a().stats().tx_would_block);
  bus.endpoint(0).setTxBlocked(false);
  CHECK(PushResult::Accepted == pushUntil(a(), kFar, frame(0x100)));
}

TEST(MemoryCanBus, WithoutAClockDeadlinesAreNotCheckedAndTimestampsAreZero) {
  MemoryCanBus<2, 2> plain;
  CHECK(PushResult::Accepted == plain.endpoint(0).push(0, frame(0x100)));
  CanFrame got;
  CHECK(PopResult::Received == plain.endpoint(1).pop(got));
  UNSIGNED_LONGS_EQUAL(0, got.timestamp_us);
}

TEST(MemoryCanBus, NavigationSamplesCrossTheBusIntoTheAssembler) {
  const CanFilter nav{0x100, 0x7FC, false};
  CHECK(FilterResult::Ok == b().setFilters(&nav, 1));
  auv::proto::NavEncoder enc;
  auv::proto::SensorSampleAssembler asmb;
  auv::proto::StatusEncoder status;
  for (std::uint16_t k = 0; k < 50; ++k) {
    auv::proto::NavSampleRaw s;
    s.sample_index = k;
    s.x = 1000 * k;
    s.psi = static_cast<std::int16_t>(-31416 + 1000 * k);
    CanFrame f[auv::proto::kNavFrameCount];
    enc.encode(s, f);
    for (const auto& fr : f) CHECK(PushResult::Accepted == a().push(clock.nowUs() + 1000, fr));
    CanFrame st;
    status.encodeStatus(auv::proto::ControllerStatus{}, st);
    CHECK(PushResult::Accepted == a().push(clock.nowUs() + 1000, st));  // filtered out at b
    CanFrame got;
    while (b().pop(got) == PopResult::Received) CHECK(auv::proto::FrameStatus::Accepted == asmb.push(got));
    auv::proto::NavSampleRaw out;
    CHECK(asmb.popSample(out));
    UNSIGNED_LONGS_EQUAL(k, out.sample_index);
    LONGS_EQUAL(s.x, out.x);
    LONGS_EQUAL(s.psi, out.psi);
    // The status frames fill c's ring, which holds 4: it drops the rest and counts them.
    while (c().pop(got) == PopResult::Received) {
    }
    clock.advanceUs(50000);
  }
  UNSIGNED_LONGS_EQUAL(0, b().stats().rx_dropped);
  CHECK(c().stats().rx_dropped > 0);
}

// The bus with transmit FIFOs (the benchmark's): push() fills the sender's FIFO, transfer()
// carries the frames.
TEST_GROUP(MemoryCanBusWithTxFifo) {
  ManualClock clock{1000};
  MemoryCanBus<3, 4, 2> bus{&clock};
  ICanBus& a() { return bus.endpoint(0); }
  ICanBus& b() { return bus.endpoint(1); }
  ICanBus& c() { return bus.endpoint(2); }
};

TEST(MemoryCanBusWithTxFifo, APushedFrameWaitsInTheSendersFifoUntilTransfer) {
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x100, 7)));
  UNSIGNED_LONGS_EQUAL(1, bus.endpoint(0).pendingTx());
  UNSIGNED_LONGS_EQUAL(1, a().stats().tx_frames);
  CanFrame got;
  CHECK_FALSE(b().waitReadable(0));
  CHECK(PopResult::Empty == b().pop(got));
  clock.advanceUs(40);
  bus.transfer();
  UNSIGNED_LONGS_EQUAL(0, bus.endpoint(0).pendingTx());
  CHECK(PopResult::Received == b().pop(got));
  UNSIGNED_LONGS_EQUAL(0x100, got.id);
  BYTES_EQUAL(7, got.data[0]);
  UNSIGNED_LONGS_EQUAL(1040, got.timestamp_us);  // the clock when the wire carried it
  CHECK(PopResult::Received == c().pop(got));
  CHECK(PopResult::Empty == a().pop(got));
  bus.transfer();  // nothing left to carry
  CHECK(PopResult::Empty == b().pop(got));
}

TEST(MemoryCanBusWithTxFifo, AFullFifoRefusesThePushUntilTheWireHasCarriedIt) {
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x101)));
  CHECK(a().waitWritable(kFar));
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x102)));
  CHECK_FALSE(a().waitWritable(kFar));
  CHECK(PushResult::WouldBlock == a().push(kFar, frame(0x103)));
  UNSIGNED_LONGS_EQUAL(1, a().stats().tx_would_block);
  UNSIGNED_LONGS_EQUAL(2, a().stats().tx_frames);
  CHECK(b().waitWritable(kFar));  // each endpoint has its own FIFO
  bus.transfer();
  CHECK(a().waitWritable(kFar));
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x104)));
  bus.transfer();
  CanFrame got;
  const std::uint32_t want[] = {0x101, 0x102, 0x104};
  for (std::uint32_t id : want) {
    CHECK(PopResult::Received == b().pop(got));
    UNSIGNED_LONGS_EQUAL(id, got.id);
  }
  CHECK(PopResult::Empty == b().pop(got));
}

TEST(MemoryCanBusWithTxFifo, TheWireCarriesEndpointByEndpointInPushOrderThroughTheFilters) {
  const CanFilter f{0x200, 0x700, false};
  CHECK(FilterResult::Ok == c().setFilters(&f, 1));
  CHECK(PushResult::Accepted == b().push(kFar, frame(0x201)));
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x202)));
  CHECK(PushResult::Accepted == a().push(kFar, frame(0x103)));
  bus.transfer();
  CanFrame got;
  CHECK(PopResult::Received == c().pop(got));
  UNSIGNED_LONGS_EQUAL(0x202, got.id);  // endpoint 0's frames first
  CHECK(PopResult::Received == c().pop(got));
  UNSIGNED_LONGS_EQUAL(0x201, got.id);
  CHECK(PopResult::Empty == c().pop(got));  // 0x103 filtered out
  CHECK(PopResult::Received == b().pop(got));
  UNSIGNED_LONGS_EQUAL(0x202, got.id);
  CHECK(PopResult::Received == b().pop(got));
  UNSIGNED_LONGS_EQUAL(0x103, got.id);
  CHECK(PopResult::Received == a().pop(got));
  UNSIGNED_LONGS_EQUAL(0x201, got.id);
}

TEST(MemoryCanBusWithTxFifo, DeadlinesInvalidFramesAndABlockedTransmitterAreCheckedAtPush) {
  CHECK(PushResult::DeadlinePassed == a().push(999, frame(0x100)));
  CanFrame bad = frame(0x100);
  bad.len = 9;
  CHECK(PushResult::InvalidFrame == a().push(kFar, bad));
  bus.endpoint(0).setTxBlocked(true);
  CHECK(PushResult::WouldBlock == a().push(kFar, frame(0x100)));
  CHECK_FALSE(a().waitWritable(kFar));
  UNSIGNED_LONGS_EQUAL(0, bus.endpoint(0).pendingTx());
  UNSIGNED_LONGS_EQUAL(0, a().stats().tx_frames);
}
