// SPDX-License-Identifier: Apache-2.0
// The control path from navigation frame to thruster frame never touches the heap: the control
// task, over the in-memory bus, runs a start, a stream of complete samples, a sensor timeout into
// failsafe and the recovery, in double, float and Q16.16, inside a NoHeapScope. The probe itself
// is checked first: CppUTest's own allocations still happen and are seen.
#include <cstdint>

#include "auv/app/control_task.hpp"
#include "auv/core/mission_transfer.hpp"
#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/core/protocol.hpp"
#include "auv/hal/memory_can.hpp"
#include "heap_probe.hpp"

#include "auv/core/protocol_sup.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv;

namespace {

constexpr std::uint64_t kPeriodUs = 50000;

template <class T>
std::uint32_t runWithoutHeap(LawKind law) {
  hal::MemoryCanBus<2, 64> bus;
  app::TaskConfig<T> cfg = app::defaultTaskConfig<T>(law);
  app::TaskStore<T> store(cfg);
  app::ControlTask<T> task(bus.endpoint(1), store);
  proto::NavEncoder nav;
  proto::SupCmdEncoder sup;  // the supervisor arms with sample 0 and sends its heartbeat
  // The supervisor's mission: the configured helix, converted on the host before the scope.
  mission::Segment<double> seg;
  seg.kind = mission::SegmentKind::Helix;
  seg.helix = app::defaultTaskConfig<double>(law).reference;
  seg.duration_s = 100.0;
  mission::Mission<double> m;
  CHECK(m.push(seg));
  mission::MissionRaw raw;
  CHECK(mission::toRaw(m, raw));
  mission::MissionSender tx;
  AUV_NO_HEAP_SCOPE(no_heap);
  CHECK(task.start(0));
  std::uint64_t now_us = 0;
  CanFrame in[proto::kNavFrameCount];
  CanFrame f;
  // Received, validated, loaded and started without the heap too.
  CHECK(tx.begin(1, raw));
  while (tx.next(f)) (void)bus.endpoint(0).push(kPeriodUs, f);
  tx.encodeStart(mission::StartCommand{1, 0}, f);
  (void)bus.endpoint(0).push(kPeriodUs, f);
  for (std::uint16_t k = 0; k < 60; ++k) {
    now_us = std::uint64_t{k} * kPeriodUs;
    const bool sensor_gap = k >= 20 && k < 30;  // ten periods without samples: failsafe
    if (!sensor_gap) {
      proto::NavSampleRaw s;
      s.sample_index = k;
      s.x = 1000 + 100 * k;
      s.y = -2000 + 50 * k;
      s.z = 3000;
      s.theta = 100;
      s.psi = static_cast<std::int16_t>(-200 + 10 * k);
      nav.encode(s, in);
      for (const CanFrame& g : in) (void)bus.endpoint(0).push(now_us + kPeriodUs, g);
    }
    sup.encode(proto::SupervisorCommand{proto::SupCommand::Arm, 1}, f);
    (void)bus.endpoint(0).push(now_us + kPeriodUs, f);
    while (bus.endpoint(1).pop(f) == hal::PopResult::Received) (void)task.onFrame(f, now_us);
    task.onTick(now_us);
    while (bus.endpoint(0).pop(f) == hal::PopResult::Received) {
    }
  }
  return task.stepsRun();
}

}  // namespace

TEST_GROUP(NoHeap){};

TEST(NoHeap, ProbeSeesCppUTestAllocations) {
  const unsigned before = test::heapAllocationCount();
  int* p = new int(7);
  char* q = new char[16];
  CHECK_EQUAL(7, *p);
  delete p;
  delete[] q;
  CHECK_EQUAL(before + 2U, test::heapAllocationCount());
}

TEST(NoHeap, ControlPathDoesNotAllocateInDouble) {
  CHECK(runWithoutHeap<double>(LawKind::kNtsm) > 40U);
  CHECK(runWithoutHeap<double>(LawKind::kLadrc) > 40U);
}

TEST(NoHeap, ControlPathDoesNotAllocateInFloat) { CHECK(runWithoutHeap<float>(LawKind::kNtsm) > 40U); }

TEST(NoHeap, ControlPathDoesNotAllocateInFixedPoint) {
  CHECK(runWithoutHeap<Q16_16>(LawKind::kNtsm) > 40U);
}
