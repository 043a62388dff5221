// SPDX-License-Identifier: Apache-2.0
// The receivers of core/protocol at every edge of their documented contract (protocol.hpp):
//   - SensorSampleAssembler: "a frame whose sample index is 1..kStaleWindow behind the newest
//     index seen is stale (Mismatch); a larger step back is taken as a restarted sender and
//     starts a new sample" (kStaleWindow = 4), also across the 16-bit index wrap; every field
//     accepted at both ends of its range and rejected one LSB beyond (OutOfRange);
//   - ThrusterCommandAssembler: both commands of a frame range-checked at both ends;
//   - the encoders: values beyond the range clamped to it, unused command slots zero.
// Frames with out-of-range fields are built by overwriting the fields of an encoded frame and
// protecting it again under the same alive counter.
#include <cstdint>

#include "auv/core/e2e.hpp"
#include "auv/core/protocol.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv;
using proto::FrameStatus;

namespace {

constexpr std::uint16_t kDesignedStaleWindow = 4;

proto::NavSampleRaw sample(std::uint16_t k) {
  proto::NavSampleRaw s;
  s.sample_index = k;
  s.x = 12345;
  s.y = -6789;
  s.z = 40000;
  s.theta = 300;
  s.psi = -1200;
  return s;
}

/// Re-protects f (its fields changed) under the alive counter it already carries.
void reprotect(proto::Message m, CanFrame& f) {
  e2e::ProtectState st{static_cast<std::uint8_t>(f.data[1] & 0x0FU)};
  e2e::protect(e2e::Config{proto::info(m).data_id, 1U}, st, f);
}

/// A fresh assembler that has completed sample `newest`; returns the encoder that sent it.
struct NavRig {
  proto::SensorSampleAssembler rx;
  proto::NavEncoder tx;
  void send(const proto::NavSampleRaw& s, FrameStatus want = FrameStatus::Accepted,
            std::size_t frames = proto::kNavFrameCount) {
    CanFrame f[proto::kNavFrameCount];
    tx.encode(s, f);
    for (std::size_t i = 0; i < frames; ++i) CHECK(want == rx.push(f[i]));
  }
  /// The four frames of s with one field overwritten raw (slot: 0 x, 1 y, 2 z, 3 theta/psi).
  FrameStatus sendField(std::size_t slot, std::int32_t v32, std::int16_t theta, std::int16_t psi) {
    CanFrame f[proto::kNavFrameCount];
    tx.encode(sample(1), f);
    const auto m = static_cast<proto::Message>(static_cast<std::size_t>(proto::Message::NavPosX) + slot);
    if (slot < 3) {
      le::storeI32(&f[slot].data[2], v32);
    } else {
      le::storeI16(&f[slot].data[2], theta);
      le::storeI16(&f[slot].data[4], psi);
    }
    reprotect(m, f[slot]);
    FrameStatus st = FrameStatus::Accepted;
    for (std::size_t i = 0; i < proto::kNavFrameCount; ++i) {
      const FrameStatus r = rx.push(f[i]);
      if (i == slot) st = r;
    }
    return st;
  }
};

}  // namespace

TEST_GROUP(AssemblerBounds){};

TEST(AssemblerBounds, TheStaleWindowIsFourSamples) {
  CHECK_EQUAL(kDesignedStaleWindow, proto::kStaleWindow);
}

TEST(AssemblerBounds, OneToStaleWindowBehindIsStaleOneMoreStartsANewSample) {
  for (std::uint16_t newest : {std::uint16_t{100}, std::uint16_t{2}}) {  // 2: behind wraps to 65534..
    for (std::uint16_t back = 1; back <= kDesignedStaleWindow + 1; ++back) {
      NavRig r;
      r.send(sample(newest));
      proto::NavSampleRaw got;
      CHECK(r.rx.popSample(got));
      const auto idx = static_cast<std::uint16_t>(newest - back);
      const bool stale = back <= kDesignedStaleWindow;
      r.send(sample(idx), stale ? FrameStatus::Mismatch : FrameStatus::Accepted);
      if (stale) {
        CHECK_FALSE(r.rx.popSample(got));
        CHECK_EQUAL(4, r.rx.counters().mismatch);
      } else {
        CHECK(r.rx.popSample(got));
        CHECK_EQUAL(idx, got.sample_index);
        CHECK_EQUAL(0, r.rx.counters().mismatch);
      }
    }
  }
}

TEST(AssemblerBounds, TheCompletedSampleCarriesItsOwnIndex) {
  NavRig r;
  for (std::uint16_t k : {std::uint16_t{7}, std::uint16_t{8}, std::uint16_t{20}}) {
    r.send(sample(k));
    proto::NavSampleRaw got;
    CHECK(r.rx.popSample(got));
    CHECK_EQUAL(k, got.sample_index);
    CHECK_EQUAL(sample(k).psi, got.psi);
  }
}

TEST(AssemblerBounds, EveryNavFieldIsAcceptedAtItsLimitsAndRejectedOneLsbBeyond) {
  struct Case {
    std::size_t slot;
    std::int64_t value;
    bool ok;
  };
  const std::int64_t pmax = proto::kPositionRawMax;
  const Case cases[] = {
      {0, -pmax, true},     {0, -pmax - 1, false},  {0, pmax, true},
      {1, -pmax, true},     {1, -pmax - 1, false},  {1, pmax, true},
      {2, proto::kDepthRawMin, true},  {2, proto::kDepthRawMin - 1, false},
      {2, proto::kDepthRawMax, true},  {2, std::int64_t{proto::kDepthRawMax} + 1, false},
      {2, 109999999, true},  // 10999.9999 m: the designed 11000 m full depth
  };
  for (const Case& c : cases) {
    NavRig r;
    const FrameStatus st = r.sendField(c.slot, static_cast<std::int32_t>(c.value), 0, 0);
    CHECK(st == (c.ok ? FrameStatus::Accepted : FrameStatus::OutOfRange));
    proto::NavSampleRaw got;
    CHECK_EQUAL(c.ok, r.rx.popSample(got));
    CHECK_EQUAL(c.ok ? 0 : 1, r.rx.counters().range);
  }
  const std::int16_t th = proto::kPitchRawMax, ps = proto::kHeadingRawMax;
  const std::int16_t angles[][3] = {
      {th, 0, 1},  {static_cast<std::int16_t>(-th), 0, 1},  {static_cast<std::int16_t>(th + 1), 0, 0},
      {static_cast<std::int16_t>(-th - 1), 0, 0},  {0, ps, 1},  {0, static_cast<std::int16_t>(-ps), 1},
      {0, static_cast<std::int16_t>(ps + 1), 0},  {0, static_cast<std::int16_t>(-ps - 1), 0},
      {0, 20000, 1},  // a heading beyond the pitch limit, inside its own
  };
  for (const auto& a : angles) {
    NavRig r;
    const FrameStatus st = r.sendField(3, 0, a[0], a[1]);
    CHECK(st == (a[2] != 0 ? FrameStatus::Accepted : FrameStatus::OutOfRange));
  }
}

TEST(AssemblerBounds, BothThrusterCommandsOfAFrameAreRangeChecked) {
  const std::int16_t lo = proto::kThrusterRawMin, hi = proto::kThrusterRawMax;
  const std::int16_t values[][3] = {
      {lo, hi, 1}, {hi, lo, 1}, {static_cast<std::int16_t>(lo - 1), 0, 0}, {0, static_cast<std::int16_t>(lo - 1), 0},
      {static_cast<std::int16_t>(hi + 1), 0, 0}, {0, static_cast<std::int16_t>(hi + 1), 0},
  };
  for (const auto& v : values) {
    proto::ThrusterCommandEncoder tx;
    proto::ThrusterCommandAssembler rx{2};
    proto::ThrusterCommandRaw cmd{};
    cmd.sample_index = 5;
    cmd.count = 2;
    CanFrame f[proto::kThrusterFrameMax];
    CHECK_EQUAL(1U, tx.encode(cmd, f));
    le::storeI16(&f[0].data[2], v[0]);
    le::storeI16(&f[0].data[4], v[1]);
    reprotect(proto::Message::ThrCmd01, f[0]);
    CHECK(rx.push(f[0]) == (v[2] != 0 ? FrameStatus::Accepted : FrameStatus::OutOfRange));
    proto::ThrusterCommandRaw got;
    CHECK_EQUAL(v[2] != 0, rx.popCommand(got));
    if (v[2] != 0) {
      CHECK_EQUAL(v[0], got.cmd[0]);
      CHECK_EQUAL(v[1], got.cmd[1]);
    }
  }
}

TEST(AssemblerBounds, EncodersClampToTheRangeTheReceiversAccept) {
  NavRig r;
  proto::NavSampleRaw s = sample(3);
  s.z = proto::kDepthRawMax + 5;
  r.send(s);
  proto::NavSampleRaw got;
  CHECK(r.rx.popSample(got));
  CHECK_EQUAL(proto::kDepthRawMax, got.z);
  s = sample(4);
  s.z = proto::kDepthRawMin - 5;
  r.send(s);
  CHECK(r.rx.popSample(got));
  CHECK_EQUAL(proto::kDepthRawMin, got.z);
}

TEST(AssemblerBounds, AnOddThrusterCountSendsItsLastFrameWithAZeroPad) {
  proto::ThrusterCommandEncoder tx;
  proto::ThrusterCommandRaw cmd{};
  cmd.sample_index = 9;
  cmd.count = 5;
  for (std::int16_t i = 0; i < 8; ++i) cmd.cmd[i] = static_cast<std::int16_t>(100 + i);
  CanFrame f[proto::kThrusterFrameMax];
  CHECK_EQUAL(3U, tx.encode(cmd, f));
  CHECK_EQUAL(104, le::loadI16(&f[2].data[2]));
  CHECK_EQUAL(0, le::loadI16(&f[2].data[4]));
}

TEST(AssemblerBounds, StatusModeByteAtItsLimitAndReservedBitsIgnored) {
  const std::uint8_t modes[][2] = {{3, 1}, {4, 0}, {0x13, 1}, {0xF2, 1}, {0x0F, 0}};
  for (const auto& m : modes) {
    proto::StatusEncoder tx;
    proto::StatusReceiver rx;
    proto::ControllerStatus st;
    st.mode = proto::Mode::Running;
    CanFrame f;
    tx.encodeStatus(st, f);
    f.data[2] = m[0];
    reprotect(proto::Message::CtrlStatus, f);
    CHECK(rx.push(f) == (m[1] != 0 ? FrameStatus::Accepted : FrameStatus::OutOfRange));
    proto::ControllerStatus got;
    CHECK_EQUAL(m[1] != 0, rx.popStatus(got));
    if (m[1] != 0) CHECK_EQUAL(m[0] & 0x0F, static_cast<int>(got.mode));
  }
}

TEST(AssemblerBounds, EveryDefinedFaultBitIsSentAndNoReservedOne) {
  proto::StatusEncoder tx;
  proto::StatusReceiver rx;
  for (unsigned bit = 0; bit < 16; ++bit) {
    proto::ControllerStatus st;
    st.faults = static_cast<std::uint16_t>(1U << bit);
    CanFrame f;
    tx.encodeStatus(st, f);
    const std::uint16_t on_wire = le::loadU16(&f.data[3]);
    CHECK_EQUAL(bit < 14 ? st.faults : 0U, on_wire);  // bits 14..15 reserved
    CHECK(rx.push(f) == FrameStatus::Accepted);
    proto::ControllerStatus got;
    CHECK(rx.popStatus(got));
    CHECK_EQUAL(on_wire, got.faults);
  }
}

TEST(AssemblerBounds, AnInvalidModeGoesOnTheBusAsFailsafe) {
  proto::StatusEncoder tx;
  proto::ControllerStatus st;
  st.mode = static_cast<proto::Mode>(7);
  CanFrame f;
  tx.encodeStatus(st, f);
  CHECK_EQUAL(static_cast<int>(proto::Mode::Failsafe), f.data[2]);
  st.mode = proto::Mode::Stopped;  // the largest valid mode is sent as it is
  tx.encodeStatus(st, f);
  CHECK_EQUAL(static_cast<int>(proto::Mode::Stopped), f.data[2]);
}

TEST(AssemblerBounds, TheAliveCounterRuns0To14AndNeverSends15) {
  e2e::ProtectState st{};
  const e2e::Config cfg{proto::info(proto::Message::NavPosX).data_id, 1U};
  for (unsigned i = 0; i < 3U * e2e::kCounterModulo; ++i) {
    CanFrame f;
    f.id = proto::info(proto::Message::NavPosX).can_id;
    e2e::protect(cfg, st, f);
    CHECK_EQUAL(i % 15U, f.data[1] & 0x0FU);
  }
}

TEST(AssemblerBounds, MaxDeltaCounterZeroMeansOne) {
  const e2e::Config cfg{proto::info(proto::Message::NavPosX).data_id, 0U};
  e2e::ProtectState tx{};
  e2e::CheckState rx{};
  CanFrame f;
  f.id = proto::info(proto::Message::NavPosX).can_id;
  e2e::protect(cfg, tx, f);
  CHECK(e2e::Status::Initial == e2e::check(cfg, rx, f));
  e2e::protect(cfg, tx, f);
  CHECK(e2e::Status::Ok == e2e::check(cfg, rx, f));
  e2e::protect(cfg, tx, f);  // this one is lost
  e2e::protect(cfg, tx, f);
  CHECK(e2e::Status::Skipped == e2e::check(cfg, rx, f));
}
