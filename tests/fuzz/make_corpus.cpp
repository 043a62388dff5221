// SPDX-License-Identifier: Apache-2.0
// auv-fuzz-corpus: writes the seed corpus of the fuzz targets (tests/fuzz/corpus/) from the
// project's own encoders (NavEncoder, ThrusterCommandEncoder, StatusEncoder) in the byte formats
// of fuzz_format.hpp, the regression inputs of past findings, and copies the shipped scenario
// files. Deterministic: the same sources
// give the same bytes. Regenerate with `cmake --build build/host --target fuzz_corpus`.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "auv/core/protocol.hpp"
#include "fuzz_format.hpp"

namespace {

using namespace auv;
using fuzz::Bytes;
using fuzz::TaskOp;

constexpr std::uint32_t kPeriodUs = 50000;  // app::AppDefaults::kPeriodUs, the task's default
constexpr int kRunPeriods = 40;             // 2 s of control: several status and error frames

const char* const kUsage =
    "usage: auv-fuzz-corpus OUT_DIR [SCENARIO.scn...]\n"
    "Writes the fuzz targets' seed corpus into OUT_DIR/corpus/{control_task,decoders}/ and the\n"
    "regression inputs into OUT_DIR/regressions/{control_task,decoders}/ from the project's encoders, and\n"
    "copies each SCENARIO file into OUT_DIR/corpus/scenario/.\n"
    "Exit status: 0 written, 1 a file could not be read or written, 2 bad arguments.\n";

bool writeFile(const std::string& path, const Bytes& b) {
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  return static_cast<bool>(f);
}

/// A navigation sample of a vehicle moving 1 cm per period north and turning slowly.
proto::NavSampleRaw navAt(std::uint16_t k) {
  proto::NavSampleRaw s;
  s.sample_index = k;
  s.x = 1000 + 100 * static_cast<std::int32_t>(k);
  s.y = -2000 + 30 * static_cast<std::int32_t>(k);
  s.z = 3000 + 5 * static_cast<std::int32_t>(k);
  s.theta = 100;
  s.psi = static_cast<std::int16_t>(-200 + 10 * static_cast<std::int32_t>(k));
  return s;
}

void op(Bytes& b, TaskOp o) { b.push_back(static_cast<std::uint8_t>(o)); }

/// Replays all four frames of the sample sent `back` samples before the last one.
void replay(Bytes& b, std::uint8_t back) {
  op(b, TaskOp::Replay);
  b.push_back(back);
  b.push_back(0U);
}

void tick(Bytes& b, std::uint32_t dt_us) {
  op(b, TaskOp::Tick);
  fuzz::put16(b, static_cast<std::uint16_t>(dt_us / fuzz::kTickUnitUs));
}

/// The four frames of a sample, encoded by the NAV node's NavEncoder, as Raw ops (skip: bit i
/// leaves frame i out).
void rawSample(Bytes& b, proto::NavEncoder& enc, const proto::NavSampleRaw& s, std::uint8_t skip = 0) {
  CanFrame fr[proto::kNavFrameCount];
  enc.encode(s, fr);
  for (std::size_t i = 0; i < proto::kNavFrameCount; ++i) {
    if ((skip & (1U << i)) != 0U) continue;
    op(b, TaskOp::Raw);
    fuzz::writeFrame(b, fr[i]);
  }
}

Bytes taskHeader(std::uint8_t scalar, bool ladrc) { return Bytes{scalar, static_cast<std::uint8_t>(ladrc ? 1U : 0U)}; }

struct Seed {
  std::string name;
  Bytes bytes;
};

/// ControlTask streams, for one scalar.
void taskSeeds(std::uint8_t scalar, std::vector<Seed>& out) {
  const std::string sc = scalar == 0 ? "double" : (scalar == 1 ? "float" : "q16");
  for (bool ladrc : {false, true}) {
    // A normal run: each period the sample's four frames, then the period's tick.
    Bytes b = taskHeader(scalar, ladrc);
    proto::NavEncoder enc;
    for (int k = 1; k <= kRunPeriods; ++k) {
      rawSample(b, enc, navAt(static_cast<std::uint16_t>(k)));
      tick(b, kPeriodUs);
    }
    out.push_back({sc + (ladrc ? "-ladrc" : "-ntsm") + "-frames", b});
  }
  {
    // Lost frames (one sample short of NavPosY, one of NavAtt), then a sensor timeout (four
    // periods of ticks without a sample) and the recovery.
    Bytes b = taskHeader(scalar, false);
    proto::NavEncoder enc;
    std::uint16_t k = 1;
    for (; k <= 10; ++k) {
      rawSample(b, enc, navAt(k), k == 5 ? 0x02U : (k == 8 ? 0x08U : 0U));
      tick(b, kPeriodUs);
    }
    for (int i = 0; i < 4; ++i, ++k) tick(b, kPeriodUs);
    for (; k <= 24; ++k) {
      rawSample(b, enc, navAt(k));
      tick(b, kPeriodUs);
    }
    out.push_back({sc + "-loss-timeout-recovery", b});
  }
  {
    // The op shortcuts: normal periods, a stale replay inside the window (dropped).
    Bytes b = taskHeader(scalar, false);
    for (int k = 0; k < 20; ++k) op(b, TaskOp::Period);
    replay(b, 2U);
    for (int k = 0; k < 5; ++k) op(b, TaskOp::Period);
    out.push_back({sc + "-ops-replay-stale", b});
  }
  {
    // Two samples lost, the next one on time (index +3 after three periods), with values at
    // the ends of their ranges.
    Bytes b = taskHeader(scalar, false);
    for (int k = 0; k < 5; ++k) op(b, TaskOp::Period);
    tick(b, kPeriodUs);
    tick(b, kPeriodUs);
    op(b, TaskOp::Sample);
    b.push_back(3U);                   // index step +3 (two samples lost)
    fuzz::put16(b, 0x7FFFU);           // dx
    fuzz::put16(b, 0x8000U);           // dy
    fuzz::put16(b, 0x7FFFU);           // dz
    b.push_back(0x7FU);                // dtheta
    b.push_back(0x80U);                // dpsi
    b.push_back(0U);                   // all four frames
    tick(b, kPeriodUs);
    for (int k = 0; k < 5; ++k) op(b, TaskOp::Period);
    out.push_back({sc + "-ops-sample-step", b});
  }
}

/// The findings of the reference-time oracle on the ControlTask of 2026-12-16 (docs/fuzzing.md),
/// kept as regression inputs: each must pass once ControlTask acts only on samples newer than the
/// last one and consistent with its clock.
void taskRegressions(std::uint8_t scalar, std::vector<Seed>& out) {
  const std::string sc = scalar == 0 ? "double" : (scalar == 1 ? "float" : "q16");
  {
    // An old sample replayed 13 periods later: its E2E counters are 2 ahead mod 15 (accepted)
    // and its index 13 behind (outside the stale window: taken as a restarted sender).
    Bytes b = taskHeader(scalar, false);
    for (int k = 0; k < 20; ++k) op(b, TaskOp::Period);
    replay(b, 13U);
    out.push_back({sc + "-replay-13", b});
  }
  {
    // The NAV node restarts from index 0 (new counters) after 25 samples.
    Bytes b = taskHeader(scalar, false);
    for (int k = 0; k < 25; ++k) op(b, TaskOp::Period);
    op(b, TaskOp::Restart);
    fuzz::put16(b, 0U);
    for (int k = 0; k < 5; ++k) op(b, TaskOp::Period);
    out.push_back({sc + "-restart", b});
  }
  {
    // The sample index wraps (65530 -> 4), the NAV link drops for four periods (failsafe),
    // then samples resume on time: the recovery restarts the reference from the raw index.
    Bytes b = taskHeader(scalar, false);
    op(b, TaskOp::Restart);
    fuzz::put16(b, 65530U);
    for (int k = 0; k < 10; ++k) op(b, TaskOp::Period);
    for (int k = 0; k < 4; ++k) {
      op(b, TaskOp::Sample);  // index +1, nothing sent
      b.push_back(1U);
      for (int i = 0; i < 8; ++i) b.push_back(0U);
      b.push_back(0x0FU);
      tick(b, kPeriodUs);
    }
    for (int k = 0; k < 3; ++k) op(b, TaskOp::Period);
    out.push_back({sc + "-failsafe-after-wrap", b});
  }
  {
    // A sample three indices ahead one period after the last: the index outruns the clock.
    Bytes b = taskHeader(scalar, false);
    for (int k = 0; k < 5; ++k) op(b, TaskOp::Period);
    op(b, TaskOp::Tick);
    fuzz::put16(b, static_cast<std::uint16_t>(kPeriodUs / fuzz::kTickUnitUs));
    op(b, TaskOp::Sample);
    b.push_back(3U);
    for (int i = 0; i < 9; ++i) b.push_back(0U);  // no field change, all four frames
    out.push_back({sc + "-index-ahead", b});
  }
}

/// Findings 5 and 6 of 2026-12-16, after the freshness rules (docs/fuzzing.md "Findings"): each
/// input failed until the code and its contract agreed (commit c8454a8) and now pins the fix.
void laterTaskRegressions(std::uint8_t scalar, std::vector<Seed>& out) {
  const std::string sc = scalar == 0 ? "double" : (scalar == 1 ? "float" : "q16");
  // Three periods, then 20 samples with index +1 each, all in the same instant: each one is one
  // period ahead of the clock step and moves the epoch one period back (freshness.hpp rule 3),
  // so the reference runs one period further per sample while the clock stands still.
  Bytes b = taskHeader(scalar, false);
  for (int k = 0; k < 3; ++k) op(b, TaskOp::Period);
  for (int k = 0; k < 20; ++k) {
    op(b, TaskOp::Sample);
    b.push_back(1U);           // index +1
    fuzz::put16(b, 5U);        // dx: not a stuck source
    for (int i = 0; i < 6; ++i) b.push_back(0U);
    b.push_back(0U);           // all four frames
  }
  out.push_back({sc + "-burst-ahead", b});
}

void decoderRegressions(std::vector<Seed>& out) {
  // StatusReceiver: CtrlStatus counter 0 (mode 0), counter 1 with mode 4 (OutOfRange), counter 1
  // with mode 0: the dropped frame must not move the sequence, so the third is Ok from 0.
  Bytes b{2U, proto::kDefaultMaxDeltaCounter, 0U};
  proto::StatusEncoder enc;
  CanFrame f;
  enc.encodeStatus(proto::ControllerStatus{}, f);
  b.push_back(0U);
  fuzz::writeFrame(b, f);
  CanFrame bad;
  enc.encodeStatus(proto::ControllerStatus{}, bad);
  CanFrame good = bad;
  bad.data[2] = 4U;  // mode nibble above kModeMax; the reader recomputes the CRC
  b.push_back(0U);
  fuzz::writeFrame(b, bad);
  b.push_back(0U);
  fuzz::writeFrame(b, good);
  out.push_back({"status-range-moves-sequence", b});
}

/// Decoder streams: [receiver][max delta][thruster count] then (op byte 0 + frame)...
void decoderSeeds(std::vector<Seed>& out) {
  auto frameOp = [](Bytes& b, const CanFrame& f) {
    b.push_back(0U);
    fuzz::writeFrame(b, f);
  };
  {
    Bytes b{0U, proto::kDefaultMaxDeltaCounter, 0U};
    proto::NavEncoder enc;
    for (std::uint16_t k = 1; k <= 20; ++k) {
      CanFrame fr[proto::kNavFrameCount];
      enc.encode(navAt(k), fr);
      for (std::size_t i = 0; i < proto::kNavFrameCount; ++i)
        if (!(k == 7 && i == 1)) frameOp(b, fr[i]);  // sample 7 incomplete
      if (k == 12) b.push_back(fuzz::kDecoderResetOp);
    }
    out.push_back({"sensor-samples", b});
  }
  {
    // The controller's use: a window after each sample, then a replay of the last sample (Stale
    // at the base index, counters fresh only when re-encoded), a sample too far ahead, a
    // sensor timeout (resetSequences, no window) and a sender restart.
    Bytes b{0U, proto::kDefaultMaxDeltaCounter, 0U};
    auto window = [&b](std::uint16_t base, std::uint16_t ahead) {
      b.push_back(fuzz::kDecoderSetWindowOp);
      fuzz::put16(b, base);
      fuzz::put16(b, ahead);
    };
    proto::NavEncoder enc;
    CanFrame fr[proto::kNavFrameCount];
    for (std::uint16_t k = 1; k <= 8; ++k) {
      enc.encode(navAt(k), fr);
      for (const CanFrame& f : fr) frameOp(b, f);
      window(k, 2U);
    }
    for (const CanFrame& f : fr) frameOp(b, f);  // the last sample again, bit for bit: Repeated
    enc.encode(navAt(8), fr);                    // index 8 again under fresh counters: Stale
    for (const CanFrame& f : fr) frameOp(b, f);
    enc.encode(navAt(40), fr);                   // far ahead: Stale
    for (const CanFrame& f : fr) frameOp(b, f);
    b.push_back(fuzz::kDecoderResetSequencesOp);
    b.push_back(fuzz::kDecoderClearWindowOp);
    proto::NavEncoder restarted;
    for (std::uint16_t k = 500; k <= 503; ++k) {
      restarted.encode(navAt(k), fr);
      for (const CanFrame& f : fr) frameOp(b, f);
    }
    out.push_back({"sensor-window", b});
  }
  for (std::uint8_t count : {std::uint8_t{6}, std::uint8_t{8}, std::uint8_t{1}}) {
    Bytes b{1U, proto::kDefaultMaxDeltaCounter, count};
    proto::ThrusterCommandEncoder enc;
    for (std::uint16_t k = 1; k <= 20; ++k) {
      proto::ThrusterCommandRaw cmd;
      cmd.sample_index = k;
      cmd.count = count;
      for (std::size_t t = 0; t < proto::kMaxThrusters; ++t)
        cmd.cmd[t] = static_cast<std::int16_t>((k * 397 + static_cast<int>(t) * 1021) % 16384 - 8192);
      CanFrame fr[proto::kThrusterFrameMax];
      const std::size_t n = enc.encode(cmd, fr);
      for (std::size_t i = 0; i < n; ++i) frameOp(b, fr[i]);
    }
    out.push_back({"thruster-commands-" + std::to_string(count), b});
  }
  {
    Bytes b{2U, proto::kDefaultMaxDeltaCounter, 0U};
    proto::StatusEncoder enc;
    for (std::uint16_t k = 0; k < 20; ++k) {
      proto::ControllerStatus st;
      st.mode = static_cast<proto::Mode>(k % 4U);
      st.faults = static_cast<std::uint16_t>(1U << (k % 12U));
      st.sample_index = static_cast<std::uint16_t>(100U + k);
      st.sample_age = static_cast<std::uint8_t>(k);
      CanFrame f;
      enc.encodeStatus(st, f);
      frameOp(b, f);
      if (k % 5U == 4U) {
        proto::ErrorCounters c{static_cast<std::uint8_t>(k), 1, 2, 3, 4, 255};
        enc.encodeErrors(c, f);
        frameOp(b, f);
      }
    }
    out.push_back({"status-frames", b});
  }
  {
    // e2e alone: every NAV frame of a few samples with its own data id, in sequence.
    Bytes b{3U, 0U, 0U};
    proto::NavEncoder enc;
    for (std::uint16_t k = 1; k <= 4; ++k) {
      CanFrame fr[proto::kNavFrameCount];
      enc.encode(navAt(k), fr);
      for (std::size_t i = 0; i < proto::kNavFrameCount; ++i) {
        fuzz::put16(b, proto::kMessages[i].data_id);
        b.push_back(proto::kDefaultMaxDeltaCounter);
        b.push_back(static_cast<std::uint8_t>((fr[i].data[1] + 14U) % 15U));  // the counter before
        b.push_back(1U);                                                        // synced
        b.push_back(0U);                                                        // no candidate
        b.push_back(static_cast<std::uint8_t>(k));                              // protect counter
        fuzz::writeFrame(b, fr[i]);
      }
    }
    out.push_back({"e2e-nav", b});
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (argc < 2 || argv[1][0] == '-') {
    std::fprintf(stderr, "auv-fuzz-corpus: %s\n", argc < 2 ? "missing OUT_DIR" : "unknown option");
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string dir = argv[1];
  std::vector<Seed> task, dec, regress;
  for (std::uint8_t s = 0; s < 3; ++s) {
    taskSeeds(s, task);
    taskRegressions(s, regress);
    laterTaskRegressions(s, regress);
  }
  decoderSeeds(dec);
  std::vector<Seed> dec_regress;
  decoderRegressions(dec_regress);
  const std::pair<const char*, const std::vector<Seed>*> sets[] = {{"corpus/control_task", &task},
                                                                   {"corpus/decoders", &dec},
                                                                   {"regressions/control_task", &regress},
                                                                   {"regressions/decoders", &dec_regress}};
  for (const auto& [sub, seeds] : sets) {
    std::error_code ec;
    std::filesystem::create_directories(dir + "/" + sub, ec);
    for (const Seed& s : *seeds) {
      const std::string path = dir + "/" + sub + "/" + s.name;
      if (!writeFile(path, s.bytes)) {
        std::fprintf(stderr, "auv-fuzz-corpus: cannot write %s\n", path.c_str());
        return 1;
      }
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(dir + "/corpus/scenario", ec);
  for (int i = 2; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    const std::string name = std::filesystem::path(argv[i]).filename().string();
    const std::string text = ss.str();
    if (!in || !writeFile(dir + "/corpus/scenario/" + name, Bytes(text.begin(), text.end()))) {
      std::fprintf(stderr, "auv-fuzz-corpus: cannot copy %s to %s/corpus/scenario/\n", argv[i], dir.c_str());
      return 1;
    }
  }
  std::printf("auv-fuzz-corpus: %zu control_task, %zu decoders, %d scenario seeds, %zu regression inputs in %s\n",
              task.size(), dec.size(), argc - 2, regress.size() + dec_regress.size(), dir.c_str());
  return 0;
}
