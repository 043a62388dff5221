// SPDX-License-Identifier: Apache-2.0
// auv-selftest: replays the recorded navigation samples (recorded.hpp) through the firmware's
// control path (replay.hpp: NavEncoder -> in-memory bus -> ControlTask -> ThrCmd frames) and
// prints, per step, the raw thruster commands and the bit patterns of tau, then FNV-1a digests
// of both. The same source is built for the target (firmware_target_image) and for the host
// (tests/target: host_board.cpp), and CTest compares the two outputs.
//
// Two passes over the samples. The first flies the paper's controller (NTSM-ADRDC) on the
// ideal vehicle; the second, the PID baseline on a real vehicle's thrusters (100 N, the
// quadratic curve with dead band and weaker reverse that the task inverts; the curve of
// sim_host/vehicles/small-auv.scn), so that the law and the inverse curve are bit-identical on
// the targets too.
//
// Output lines, per pass P ("s" for the first, "v" for the second): "P <k> <6 commands, 4 hex
// digits> <5 tau bit patterns, 8 hex digits> <status>", then "digest: ..." (first pass) or
// "digest-vehicle: ..." (second), each "commands=<hex> tau=<hex> steps=<n>". Then "c <k> <6
// commands>": the encoder's clamp of out-of-range commands (codecPass()). Lines starting with
// "info:" differ between host and target (sizes, stack) and are not compared. Exit 0 if every
// sample produced a command set and the encoder clamped every command, 1 otherwise.
//
// Scalar: float by default; Q16.16 fixed point with AUV_SELFTEST_FIXED defined.
#include <cstddef>
#include <cstdint>

#include "auv/core/can_frame.hpp"
#include "auv/core/protocol.hpp"
#include "auv/hal/board.hpp"
#include "auv/selftest/recorded.hpp"
#include "auv/selftest/replay.hpp"
#include "auv/selftest/report.hpp"

#if defined(AUV_SELFTEST_FIXED)
#include "auv/core/fixed.hpp"
#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"
#endif

namespace auv::selftest {

#if defined(AUV_SELFTEST_FIXED)
using Scalar = Q16_16;
constexpr const char* kScalarName = "q16.16";
inline std::uint32_t scalarBits(Q16_16 x) { return static_cast<std::uint32_t>(x.raw()); }
#else
using Scalar = float;
constexpr const char* kScalarName = "float";
#endif

namespace {

Replay<Scalar> g_replay;

// The second pass's task: PID on the real vehicle's thrusters.
app::TaskConfig<Scalar> vehicleConfig() {
  app::TaskConfig<Scalar> c = app::withoutSupervisor(app::defaultTaskConfig<Scalar>(LawKind::kPid, sc<Scalar>(100.0)));
  c.thrust_curve.conversion = ThrustConversion::kQuadratic;
  c.thrust_curve.dead_band = sc<Scalar>(0.06);
  c.thrust_curve.reverse_ratio = sc<Scalar>(0.77);
  return c;
}

Replay<Scalar> g_vehicle(vehicleConfig());

/// One pass over the recorded samples: its step lines (tag "s" or "v") and its digest line.
bool pass(Replay<Scalar>& replay, const char* tag, const char* digest_name, Line& line) {
  if (!replay.start()) {
    line.str("auv-selftest: FAILED: the task refused its configuration").end();
    return false;
  }
  Fnv1a commands;
  Fnv1a tau;
  std::uint32_t steps = 0;
  for (std::size_t k = 0; k < kRecordedNavCount; ++k) {
    proto::ThrusterCommandRaw cmd;
    const std::uint64_t now_us = static_cast<std::uint64_t>(k) * Replay<Scalar>::kPeriodUs;
    if (!replay.step(recordedSample(k), now_us, cmd)) {
      line.str("auv-selftest: FAILED: no command set for sample ").dec(static_cast<std::uint32_t>(k))
          .str(" (frames the bus refused: ").dec(replay.task().txFailures()).str(")").end();
      return false;
    }
    ++steps;
    const auto& last = replay.task().lastStep();
    line.str(tag).sp().dec(static_cast<std::uint32_t>(k));
    commands.u16(cmd.sample_index);
    for (std::size_t i = 0; i < cmd.count; ++i) {
      const auto raw = static_cast<std::uint16_t>(cmd.cmd[i]);
      commands.u16(raw);
      line.sp().hex(raw, 4);
    }
    for (Eigen::Index i = 0; i < 5; ++i) {
      const std::uint32_t b = scalarBits(last.output.tau(i));
      tau.u32(b);
      line.sp().hex(b);
    }
    line.sp().hex(last.output.status, 2).end();
  }
  line.str(digest_name).str(" commands=").hex(commands.value()).str(" tau=").hex(tau.value())
      .str(" steps=").dec(steps).end();
  return true;
}

/// The thruster-command encoder's clamp on the target's own instructions (saturateCommand(),
/// an SSAT on ARMv7, protocol.hpp): sets of raw commands around and beyond [kThrusterRawMin,
/// kThrusterRawMax], encoded, read back from the frames' bytes and checked against the clamp.
/// One "c" line a set, the commands as sent, compared with the host's like the step lines.
bool codecPass(Line& line) {
  constexpr std::int16_t kCases[][kNumThrusters] = {
      {-32768, -20000, -8193, -8192, -8191, -1},
      {0, 1, 8190, 8191, 8192, 8193},
      {32767, 20000, -32767, 16384, -16384, 4096},
  };
  proto::ThrusterCommandEncoder enc;
  for (std::size_t k = 0; k < sizeof kCases / sizeof kCases[0]; ++k) {
    proto::ThrusterCommandRaw cmd;
    cmd.sample_index = static_cast<std::uint16_t>(k);
    cmd.count = static_cast<std::uint8_t>(kNumThrusters);
    for (std::size_t i = 0; i < kNumThrusters; ++i) cmd.cmd[i] = kCases[k][i];
    CanFrame frames[proto::kThrusterFrameMax];
    const std::size_t n = enc.encode(cmd, frames);
    if (n * 2U < kNumThrusters) {
      line.str("auv-selftest: FAILED: the encoder made ").dec(static_cast<std::uint32_t>(n))
          .str(" frames for a set of ").dec(static_cast<std::uint32_t>(kNumThrusters)).end();
      return false;
    }
    line.str("c").sp().dec(static_cast<std::uint32_t>(k));
    for (std::size_t i = 0; i < kNumThrusters; ++i) {
      const std::int16_t sent = le::loadI16(&frames[i / 2U].data[2U + 2U * (i % 2U)]);
      const std::int32_t v = kCases[k][i];
      const std::int32_t want = v < proto::kThrusterRawMin   ? proto::kThrusterRawMin
                                : v > proto::kThrusterRawMax ? proto::kThrusterRawMax
                                                             : v;
      if (sent != want) {
        line.end();
        line.str("auv-selftest: FAILED: command ").dec(static_cast<std::uint32_t>(i)).str(" of set ")
            .dec(static_cast<std::uint32_t>(k)).str(" sent as 0x").hex(static_cast<std::uint16_t>(sent), 4)
            .str(", clamped it is 0x").hex(static_cast<std::uint16_t>(want), 4).end();
        return false;
      }
      line.sp().hex(static_cast<std::uint16_t>(sent), 4);
    }
    line.end();
  }
  return true;
}

int run() {
  Line line;
  line.str("auv-selftest: scalar=").str(kScalarName).str(" board=").str(hal::boardName())
      .str(" samples=").dec(static_cast<std::uint32_t>(kRecordedNavCount)).end();
  line.str("info: sizeof TrackingController=")
      .dec(static_cast<std::uint32_t>(sizeof(TrackingController<Scalar>)))
      .str(" ControlTask=").dec(static_cast<std::uint32_t>(sizeof(app::ControlTask<Scalar>)))
      .str(" TaskStore=").dec(static_cast<std::uint32_t>(sizeof(app::TaskStore<Scalar>)))
      .str(" Replay=").dec(static_cast<std::uint32_t>(sizeof(Replay<Scalar>))).end();
  if (!pass(g_replay, "s", "digest:", line)) return 1;
  if (!pass(g_vehicle, "v", "digest-vehicle:", line)) return 1;
  if (!codecPass(line)) return 1;
  line.str("info: stack used ").dec(hal::boardStackUsedBytes()).str(" of ")
      .dec(hal::boardStackSizeBytes()).str(" bytes").end();
  line.str("auv-selftest: OK").end();
  return 0;
}

}  // namespace
}  // namespace auv::selftest

int main() {
  auv::hal::boardInit();
  return auv::selftest::run();
}
