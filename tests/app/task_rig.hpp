// SPDX-License-Identifier: Apache-2.0
// A test rig for ControlTask: the task on one end of an in-memory bus; on the other end a
// navigation node written byte by byte from the catalogue in protocol.hpp (not with NavEncoder,
// so a bad frame is exactly the one a test means), an ESC and a monitor that decode what the
// task sends (ThrusterCommandAssembler, StatusReceiver).
#pragma once

#include <cstdint>

#include "auv/app/control_task.hpp"
#include "auv/core/e2e.hpp"
#include "auv/core/mission_transfer.hpp"
#include "auv/core/protocol.hpp"
#include "auv/core/protocol_sup.hpp"
#include "auv/hal/memory_can.hpp"

#include <CppUTest/TestHarness.h>

namespace auv::testing {

constexpr std::uint64_t kPeriodUs = 50000;
constexpr std::size_t kNav = proto::kNavFrameCount;
constexpr std::size_t kMaxLog = 256;

/// A navigation node written from the catalogue: per-message alive counters it owns.
class NavSender {
 public:
  CanFrame frame(std::size_t slot, const proto::NavSampleRaw& s) {
    CanFrame f;
    f.id = proto::kMessages[slot].can_id;
    f.len = 8;
    if (slot == 3) {
      le::storeI16(&f.data[2], s.theta);
      le::storeI16(&f.data[4], s.psi);
    } else {
      le::storeI32(&f.data[2], slot == 0 ? s.x : (slot == 1 ? s.y : s.z));
    }
    le::storeU16(&f.data[6], s.sample_index);
    e2e::protect(e2e::Config{proto::kMessages[slot].data_id, 2}, state_[slot], f);
    return f;
  }
  /// Re-protects f with a chosen counter (the sender's own sequence is not advanced).
  static void protectWithCounter(std::size_t slot, std::uint8_t counter, CanFrame& f) {
    e2e::ProtectState st{counter};
    e2e::protect(e2e::Config{proto::kMessages[slot].data_id, 2}, st, f);
  }
  std::uint8_t nextCounter(std::size_t slot) const { return state_[slot].counter; }

 private:
  e2e::ProtectState state_[kNav]{};
};

inline proto::NavSampleRaw sampleAt(std::uint16_t k) {
  proto::NavSampleRaw s;
  s.sample_index = k;
  s.x = 1000 + 100 * static_cast<std::int32_t>(k);  // 0.1 m + 1 cm per sample
  s.y = -2000;
  s.z = 3000;
  s.theta = 100;
  s.psi = -200;
  return s;
}

/// A supervisor written from the catalogue: SupCmd byte by byte, its own alive counter.
struct SupSender {
  CanFrame frame(proto::SupCommand c, std::uint8_t seq) {
    CanFrame f;
    f.id = proto::info(proto::Message::SupCmd).can_id;
    f.len = 8;
    f.data[2] = static_cast<std::uint8_t>(c);
    f.data[3] = seq;
    e2e::protect(e2e::Config{proto::info(proto::Message::SupCmd).data_id, 1}, st, f);
    return f;
  }
  e2e::ProtectState st{};
};

/// The helix h as a one-segment mission of 600 s (it flies on after its end anyway; an hour at
/// the default 0.03 rad/s would turn the heading past the mission's 100 rad).
inline mission::Mission<double> helixMission(const HelixParams<double>& h) {
  mission::Segment<double> s;
  s.kind = mission::SegmentKind::Helix;
  s.helix = h;
  s.duration_s = 600.0;
  mission::Mission<double> m;
  CHECK(m.push(s));
  return m;
}

/// The task on one end of an in-memory bus; on the other end the test's NAV node, an ESC and a
/// monitor. Time is whatever the test passes (sample k at k * 50 ms).
struct Rig {
  /// By default without a supervisor: these suites test the frame path and the freshness rules
  /// of an armed task (test_supervision.cpp passes a supervised configuration and arms it).
  explicit Rig(const app::TaskConfig<double>& c = app::withoutSupervisor(app::defaultTaskConfig<double>(LawKind::kNtsm)))
      : cfg(c) {}

  hal::MemoryCanBus<2, 64> bus;
  app::TaskConfig<double> cfg;
  app::TaskStore<double> store{cfg};
  app::ControlTask<double> task{bus.endpoint(1), store};
  NavSender nav;
  proto::ThrusterCommandAssembler esc{static_cast<std::uint8_t>(kNumThrusters)};
  proto::StatusReceiver monitor;
  proto::ThrusterCommandRaw commands[kMaxLog];
  std::size_t n_commands = 0;
  proto::ControllerStatus statuses[kMaxLog];
  std::size_t n_statuses = 0;
  proto::ErrorCounters errors{};
  std::size_t n_errors = 0;
  proto::CtrlArmReceiver arm_rx{proto::kSupMaxDeltaCounter};
  proto::ArmReport report{};  ///< the last CtrlArm frame
  std::size_t n_reports = 0;
  bool stepped = false;       ///< a step ran during the last feed()
  CanFrame seen[kMaxLog]{};   ///< every frame the task sent, until a test empties it (n_seen = 0)
  std::size_t n_seen = 0;
  mission::MissionSender mission_tx;
  mission::MisAckReceiver mission_rx;
  mission::MissionAck mission_ack{};  ///< the last MisAck frame
  std::size_t n_mission_acks = 0;

  /// Sends m as mission id in one go (every frame at now_us), then, if start, the start command
  /// for start_step. Returns the last MisAck (the start's, or the mission's answer).
  mission::MissionAck upload(const mission::Mission<double>& m, std::uint8_t id, std::uint64_t now_us,
                             bool start = true, std::uint32_t start_step = 0) {
    mission::MissionRaw raw;
    CHECK(mission::toRaw(m, raw));
    CHECK(mission_tx.begin(id, raw));
    CanFrame f;
    while (mission_tx.next(f)) feed(f, now_us);
    if (start) {
      mission_tx.encodeStart(mission::StartCommand{id, start_step}, f);
      feed(f, now_us);
    }
    return mission_ack;
  }

  bool start() { return task.start(0); }

  void feed(const CanFrame& f, std::uint64_t now_us) {
    CHECK(hal::PushResult::Accepted == bus.endpoint(0).push(~0ULL, f));
    CanFrame got;
    stepped = false;
    while (bus.endpoint(1).pop(got) == hal::PopResult::Received) stepped = task.onFrame(got, now_us) || stepped;
    collect();
  }
  void sendSample(const proto::NavSampleRaw& s, std::uint64_t now_us) {
    for (std::size_t i = 0; i < kNav; ++i) feed(nav.frame(i, s), now_us);
  }
  /// Sample k at its time, then the period's tick (the order auv-sim and auv-ctl use).
  void period(std::uint16_t k) {
    sendSample(sampleAt(k), k * kPeriodUs);
    tick(k * kPeriodUs);
  }
  void tick(std::uint64_t now_us) {
    task.onTick(now_us);
    collect();
  }
  void collect() {
    CanFrame f;
    while (bus.endpoint(0).pop(f) == hal::PopResult::Received) {
      if (n_seen < kMaxLog) seen[n_seen++] = f;
      (void)esc.push(f);
      (void)monitor.push(f);
      proto::ThrusterCommandRaw c;
      if (esc.popCommand(c) && n_commands < kMaxLog) commands[n_commands++] = c;
      proto::ControllerStatus st;
      if (monitor.popStatus(st) && n_statuses < kMaxLog) statuses[n_statuses++] = st;
      proto::ErrorCounters e;
      if (monitor.popErrors(e)) {
        errors = e;
        ++n_errors;
      }
      mission::MissionAck a;
      if (mission_rx.push(f) == mission::MisAckReceiver::Result::Taken && mission_rx.popAck(a)) {
        mission_ack = a;
        ++n_mission_acks;
      }
      proto::ArmReport r;
      if (arm_rx.push(f) == proto::FrameStatus::Accepted && arm_rx.pop(r)) {
        report = r;
        ++n_reports;
      }
    }
  }
  bool answered(std::uint16_t k) const {
    for (std::size_t i = 0; i < n_commands; ++i)
      if (commands[i].sample_index == k) return true;
    return false;
  }
  /// Fault bits of every status frame received so far, or-ed.
  std::uint16_t faultsSeen() const {
    std::uint16_t f = 0;
    for (std::size_t i = 0; i < n_statuses; ++i) f = static_cast<std::uint16_t>(f | statuses[i].faults);
    return f;
  }
  /// Runs ticks up to the next CtrlErrors frame (sent every 500 ms) after time from_us.
  void tickUntilErrorsFrame(std::uint64_t from_us) {
    const std::size_t before = n_errors;
    for (std::uint64_t t = from_us; n_errors == before && t < from_us + 2000000; t += kPeriodUs) tick(t);
  }
};


}  // namespace auv::testing
