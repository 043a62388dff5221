// SPDX-License-Identifier: Apache-2.0
// auv-ctl's lockstep bus (sim_host lockstep_push_bus.hpp), over a scripted port: a frame the
// port refuses for a moment waits and goes, whatever the task's deadline; a port that stays
// full, or fails, still refuses it, so the task counts the refusal.
#include <cstdint>

#include "auv/hal/posix_clock.hpp"
#include "auv/sim/lockstep_push_bus.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::CanFrame;
using auv::hal::PushResult;
using auv::sim::LockstepPushBus;

/// A port that answers push() from a script: `refusals` WouldBlocks, then `final_result`.
/// waitWritable() answers `room`, and counts.
class ScriptedPort final : public auv::hal::ICanBus {
 public:
  ScriptedPort() = default;
  ~ScriptedPort() = default;

  int refusals = 0;
  PushResult final_result = PushResult::Accepted;
  bool room = true;
  int pushes = 0;
  int waits = 0;
  std::uint64_t first_deadline_us = 0;
  std::uint64_t last_deadline_us = 0;
  CanFrame last{};

  PushResult push(std::uint64_t deadline_us, const CanFrame& f) noexcept override {
    if (pushes++ == 0) first_deadline_us = deadline_us;
    last_deadline_us = deadline_us;
    last = f;
    if (refusals > 0) {
      --refusals;
      return PushResult::WouldBlock;
    }
    return final_result;
  }
  auv::hal::PopResult pop(CanFrame&) noexcept override { return auv::hal::PopResult::Empty; }
  auv::hal::FilterResult setFilters(const auv::hal::CanFilter*, std::size_t) noexcept override {
    return auv::hal::FilterResult::Ok;
  }
  bool waitReadable(std::uint64_t) noexcept override { return false; }
  bool waitWritable(std::uint64_t) noexcept override {
    ++waits;
    return room;
  }
  auv::hal::CanBusStats stats() const noexcept override { return {}; }
};

CanFrame frame() {
  CanFrame f;
  f.id = 0x120;
  f.len = 3;
  f.data[0] = 1;
  f.data[1] = 2;
  f.data[2] = 3;
  return f;
}

}  // namespace

TEST_GROUP(LockstepPushBus){};

TEST(LockstepPushBus, TheTasksDeadlineIsNotTheWallClocks) {
  ScriptedPort port;
  LockstepPushBus bus(port);
  const std::uint64_t before = auv::hal::posixMonotonicNowUs();
  // The sample's time: 0, long before the port's clock.
  CHECK(PushResult::Accepted == bus.push(0, frame()));
  const std::uint64_t after = auv::hal::posixMonotonicNowUs();
  CHECK_EQUAL(1, port.pushes);
  CHECK(port.first_deadline_us >= before + auv::sim::kLockstepPushWaitUs);
  CHECK(port.first_deadline_us <= after + auv::sim::kLockstepPushWaitUs);
  CHECK_EQUAL(0x120U, port.last.id);
  CHECK_EQUAL(3U, port.last.len);
  CHECK_EQUAL(3U, port.last.data[2]);
}

TEST(LockstepPushBus, AFullQueueIsWaitedFor) {
  ScriptedPort port;
  port.refusals = 3;
  LockstepPushBus bus(port);
  CHECK(PushResult::Accepted == bus.push(0, frame()));
  CHECK_EQUAL(4, port.pushes);
  CHECK_EQUAL(3, port.waits);
  // One deadline for all the attempts: the wait is bounded from the first.
  CHECK_EQUAL(port.first_deadline_us, port.last_deadline_us);
}

TEST(LockstepPushBus, AQueueThatStaysFullStillRefuses) {
  ScriptedPort port;
  port.refusals = 1000;
  port.room = false;
  LockstepPushBus bus(port);
  CHECK(PushResult::WouldBlock == bus.push(0, frame()));
  CHECK_EQUAL(1, port.pushes);
  CHECK_EQUAL(1, port.waits);
}

TEST(LockstepPushBus, APortErrorIsNotRetried) {
  ScriptedPort port;
  port.final_result = PushResult::IoError;
  LockstepPushBus bus(port);
  CHECK(PushResult::IoError == bus.push(0, frame()));
  CHECK_EQUAL(1, port.pushes);
  CHECK_EQUAL(0, port.waits);
}
