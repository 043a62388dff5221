// SPDX-License-Identifier: Apache-2.0
// The HAL's small contracts at their edges (hal/include/auv/hal/can.hpp, hal/memory): the
// largest filter list is accepted and every filter in it is in force; the frame validity rule at
// each id limit; filters never pass a remote frame, always pass an error frame and keep standard
// and extended ids apart; the manual clock never goes backwards.
#include <cstdint>

#include "auv/hal/can.hpp"
#include "auv/hal/manual_clock.hpp"
#include "auv/hal/memory_can.hpp"

#include <CppUTest/TestHarness.h>

using auv::CanFrame;
using namespace auv::hal;

namespace {

CanFrame frameWith(std::uint32_t id, std::uint8_t flags = 0, std::uint8_t len = 8) {
  CanFrame f;
  f.id = id;
  f.flags = flags;
  f.len = len;
  return f;
}

}  // namespace

TEST_GROUP(HalEdges){};

TEST(HalEdges, TheLargestFilterListIsAcceptedAndEveryFilterInItIsInForce) {
  MemoryCanBus<2, 32> bus;
  CanFilter filters[kMaxCanFilters];
  for (std::size_t i = 0; i < kMaxCanFilters; ++i)
    filters[i] = CanFilter{static_cast<std::uint32_t>(0x200 + i), 0x7FF, false};
  CHECK(FilterResult::Ok == bus.endpoint(1).setFilters(filters, kMaxCanFilters));
  for (std::size_t i = 0; i < kMaxCanFilters; ++i)
    CHECK(PushResult::Accepted == bus.endpoint(0).push(~0ULL, frameWith(static_cast<std::uint32_t>(0x200 + i))));
  CHECK(PushResult::Accepted == bus.endpoint(0).push(~0ULL, frameWith(0x200 + kMaxCanFilters)));
  UNSIGNED_LONGS_EQUAL(kMaxCanFilters, bus.endpoint(1).pending());
}

TEST(HalEdges, FrameValidityAtEachIdLimit) {
  CHECK_TRUE(canFrameValid(frameWith(auv::kCanStdIdMask)));
  CHECK_FALSE(canFrameValid(frameWith(auv::kCanStdIdMask + 1)));
  CHECK_TRUE(canFrameValid(frameWith(auv::kCanExtIdMask, auv::kCanFlagExtended)));
  CHECK_FALSE(canFrameValid(frameWith(auv::kCanExtIdMask + 1, auv::kCanFlagExtended)));
  CHECK_TRUE(canFrameValid(frameWith(0x100, 0, auv::kCanMaxLen)));
  CHECK_FALSE(canFrameValid(frameWith(0x100, 0, auv::kCanMaxLen + 1)));
  CHECK_FALSE(canFrameValid(frameWith(0x100, auv::kCanFlagError)));
}

TEST(HalEdges, FiltersRejectRemotePassErrorsAndKeepIdKindsApart) {
  const CanFilter std_all{0x000, 0x000, false};
  CHECK_FALSE(canFilterAccepts(&std_all, 1, frameWith(0x123, auv::kCanFlagRemote)));
  CHECK_TRUE(canFilterAccepts(&std_all, 1, frameWith(0x123)));
  CHECK_FALSE(canFilterAccepts(&std_all, 1, frameWith(0x123, auv::kCanFlagExtended)));
  CHECK_TRUE(canFilterAccepts(&std_all, 0, frameWith(0x4, auv::kCanFlagError)));
  const CanFilter ext{0x123, 0x1FFFFFFF, true};
  CHECK_TRUE(canFilterAccepts(&ext, 1, frameWith(0x123, auv::kCanFlagExtended)));
  CHECK_FALSE(canFilterAccepts(&ext, 1, frameWith(0x123)));
}

TEST(HalEdges, ManualClockNeverGoesBackwards) {
  ManualClock clock{5000};
  clock.sleepUntilUs(4000);
  UNSIGNED_LONGLONGS_EQUAL(5000, clock.nowUs());
  clock.setUs(100);
  UNSIGNED_LONGLONGS_EQUAL(5000, clock.nowUs());
  clock.sleepUntilUs(7000);
  UNSIGNED_LONGLONGS_EQUAL(7000, clock.nowUs());
  clock.setUs(9000);
  UNSIGNED_LONGLONGS_EQUAL(9000, clock.nowUs());
  clock.advanceUs(1);
  UNSIGNED_LONGLONGS_EQUAL(9001, clock.nowUs());
}
