// SPDX-License-Identifier: Apache-2.0
// Test vectors for tools/dbc_check.py, which compares our codec with firmware/protocol/auv.dbc.
//
//   auv-dbc-vectors encode   prints frames our encoders produce, one per line:
//                              <Message> <id hex> <8 data bytes hex> <Signal>=<physical> ...
//                            where the values are the inputs given to the encoder (the DBC
//                            decode must give them back within half an LSB).
//   auv-dbc-vectors decode   reads "<id hex> <8 data bytes hex>" lines from stdin, feeds each
//                            to our receivers and prints "status <FrameStatus>" per line, then
//                            "<Group> <Signal>=<physical> ..." when a sample, command set,
//                            status or error frame is complete.
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "auv/core/config.hpp"
#include "auv/core/protocol.hpp"
#include "auv/core/protocol_sup.hpp"

namespace auv {
void auvAssertFailed(const char* file, int line, const char* expr) noexcept {
  std::fprintf(stderr, "%s:%d: assertion failed: %s\n", file, line, expr);
  std::abort();
}
}  // namespace auv

namespace proto = auv::proto;

namespace {

const char* statusName(proto::FrameStatus s) {
  switch (s) {
    case proto::FrameStatus::Accepted: return "Accepted";
    case proto::FrameStatus::NotHandled: return "NotHandled";
    case proto::FrameStatus::WrongLength: return "WrongLength";
    case proto::FrameStatus::BadCrc: return "BadCrc";
    case proto::FrameStatus::BadCounter: return "BadCounter";
    case proto::FrameStatus::Repeated: return "Repeated";
    case proto::FrameStatus::Skipped: return "Skipped";
    case proto::FrameStatus::OutOfRange: return "OutOfRange";
    case proto::FrameStatus::Mismatch: return "Mismatch";
    case proto::FrameStatus::Stale: return "Stale";
  }
  return "?";
}

std::string hexBytes(const auv::CanFrame& f) {
  char buf[3 * 8 + 1] = {};
  for (int i = 0; i < 8; ++i) std::snprintf(buf + 2 * i, 3, "%02X", f.data[i]);
  return buf;
}

void printFrame(const auv::CanFrame& f, const std::string& values) {
  proto::Message m{};
  const char* name = proto::messageForId(f.id, m) ? proto::info(m).name : "?";
  std::printf("%s %03" PRIX32 " %s Crc=%u AliveCounter=%u%s\n", name, f.id, hexBytes(f).c_str(),
              f.data[0], f.data[1] & 0x0FU, values.c_str());
}

std::string kv(const char* name, double v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, " %s=%.17g", name, v);
  return buf;
}

const char* const kFaultNames[14] = {"SensorTimeout", "CrcErrorSeen", "CounterErrorSeen",
                                     "LengthErrorSeen", "RangeErrorSeen", "MismatchSeen",
                                     "DecouplingGuard", "OutputSaturated", "NonFiniteOutput",
                                     "CycleOverrun", "BusError", "TxOverflow",
                                     "StaleSampleSeen", "LateSampleSeen"};

std::string statusValues(const proto::ControllerStatus& s) {
  std::string v = kv("Mode", static_cast<double>(static_cast<unsigned>(s.mode)));
  for (unsigned b = 0; b < 14; ++b) v += kv(kFaultNames[b], (s.faults >> b) & 1U);
  v += kv("SampleIndex", s.sample_index);
  v += kv("SampleAge", s.sample_age);
  return v;
}

std::string errorValues(const proto::ErrorCounters& c) {
  return kv("CrcErrors", c.crc) + kv("CounterErrors", c.counter) + kv("LengthErrors", c.length) +
         kv("RangeErrors", c.range) + kv("MismatchErrors", c.mismatch) +
         kv("IncompleteSamples", c.incomplete);
}

std::string supValues(const proto::SupervisorCommand& c) {
  return kv("Command", static_cast<unsigned>(c.command)) + kv("CommandSeq", c.sequence);
}

std::string armValues(const proto::ArmReport& r) {
  return kv("ArmState", static_cast<unsigned>(r.state)) + kv("AnsweredCommand", static_cast<unsigned>(r.answered)) +
         kv("Refusal", static_cast<unsigned>(r.refusal)) + kv("AnsweredSeq", r.sequence) +
         kv("HeartbeatAge", r.heartbeat_age) + kv("HeartbeatLost", (r.flags >> 0U) & 1U) +
         kv("NavFresh", (r.flags >> 1U) & 1U) + kv("ConfigValid", (r.flags >> 2U) & 1U) +
         kv("MissionValid", (r.flags >> 3U) & 1U);
}

int encodeAll() {
  struct NavIn {
    double x, y, z, theta, psi;
  };
  const NavIn navs[] = {
      {0.0, 0.0, 0.0, 0.0, 0.0},
      {5.0, 15.0, 0.05, 0.03, 0.03},
      {14.99983, -4.12345, 12.3456, -0.4321, 3.14159},
      {214748.3647, -214748.3647, 11000.0, 1.5708, -3.14159},
      {-123456.7891, 98765.4321, -100.0, -1.5708, 3.14159},
      {1.0, 2.0, 3.0, 0.1, 3.14159265358979},
      {0.00004, -0.00006, 0.00015, 0.00005, -0.00015},
      {1677.7216, -1677.7215, 5999.9999, 1.0e-4, -1.0e-4},
  };
  proto::NavEncoder nav;
  std::uint16_t index = 65533;  // crosses the 16-bit wrap
  for (const NavIn& n : navs) {
    proto::NavSample<double> in;
    in.sample_index = index++;
    in.x_m = n.x;
    in.y_m = n.y;
    in.z_m = n.z;
    in.theta_rad = n.theta;
    in.psi_rad = n.psi;
    proto::NavSampleRaw raw;
    if (proto::toRaw(in, raw) != proto::ValueStatus::Ok) {
      std::fprintf(stderr, "vector out of range: x=%g\n", n.x);
      return 1;
    }
    auv::CanFrame f[proto::kNavFrameCount];
    nav.encode(raw, f);
    const std::string si = kv("SampleIndex", in.sample_index);
    printFrame(f[0], kv("X", n.x) + si);
    printFrame(f[1], kv("Y", n.y) + si);
    printFrame(f[2], kv("Z", n.z) + si);
    printFrame(f[3], kv("Theta", n.theta) + kv("Psi", n.psi) + si);
  }

  const double thr_sets[][8] = {
      {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
      {-1.0, 0.9998779296875, 0.5, -0.5, 0.25, -0.25, 0.0001220703125, -0.0001220703125},
      {0.123, -0.456, 0.789, -0.999, 0.3333, -0.6666, 0.9, -0.9},
  };
  proto::ThrusterCommandEncoder thr;
  index = 100;
  for (const auto& set : thr_sets) {
    proto::ThrusterCommandRaw cmd;
    cmd.count = 8;
    cmd.sample_index = index++;
    for (int i = 0; i < 8; ++i) {
      if (proto::thrusterToRaw(set[i], cmd.cmd[i]) != proto::ValueStatus::Ok) return 1;
    }
    auv::CanFrame f[proto::kThrusterFrameMax];
    const std::size_t n = thr.encode(cmd, f);
    for (std::size_t k = 0; k < n; ++k) {
      char a[24], b[24];
      std::snprintf(a, sizeof a, "Thr%zu", 2 * k);
      std::snprintf(b, sizeof b, "Thr%zu", 2 * k + 1);
      // The DBC states thruster commands in % of the limit.
      printFrame(f[k], kv(a, 100.0 * set[2 * k]) + kv(b, 100.0 * set[2 * k + 1]) +
                           kv("SampleIndex", cmd.sample_index));
    }
  }

  proto::StatusEncoder st;
  for (unsigned mode = 0; mode <= proto::kModeMax; ++mode) {
    proto::ControllerStatus s;
    s.mode = static_cast<proto::Mode>(mode);
    s.faults = static_cast<std::uint16_t>((0x0A5BU << mode) & proto::fault::kDefinedMask);
    s.sample_index = static_cast<std::uint16_t>(60000U + mode);
    s.sample_age = static_cast<std::uint8_t>(mode * 85U);
    auv::CanFrame f;
    st.encodeStatus(s, f);
    printFrame(f, statusValues(s));
  }
  const proto::ErrorCounters errs[] = {{0, 0, 0, 0, 0, 0}, {1, 2, 3, 4, 5, 6}, {255, 128, 64, 32, 16, 255}};
  for (const auto& c : errs) {
    auv::CanFrame f;
    st.encodeErrors(c, f);
    printFrame(f, errorValues(c));
  }

  proto::SupCmdEncoder sup;
  for (unsigned c = 0; c <= proto::kSupCommandMax; ++c) {
    const proto::SupervisorCommand cmd{static_cast<proto::SupCommand>(c), static_cast<std::uint8_t>(250U + c)};
    auv::CanFrame f;
    sup.encode(cmd, f);
    printFrame(f, supValues(cmd));
  }
  proto::CtrlArmEncoder arm;
  for (unsigned k = 0; k <= proto::kArmRefusalMax; ++k) {
    proto::ArmReport r;
    r.state = static_cast<proto::ArmState>(k % (proto::kArmStateMax + 1U));
    r.answered = static_cast<proto::SupCommand>((k + 1U) % (proto::kSupCommandMax + 1U));
    r.refusal = static_cast<proto::ArmRefusal>(k);
    r.sequence = static_cast<std::uint8_t>(37U * k + 200U);
    r.heartbeat_age = static_cast<std::uint8_t>(k == 0 ? 255U : 42U * k);
    r.flags = static_cast<std::uint8_t>((0x9U << k) & proto::armflag::kDefinedMask);
    auv::CanFrame f;
    arm.encode(r, f);
    printFrame(f, armValues(r));
  }
  return 0;
}

bool parseLine(const char* line, auv::CanFrame& f) {
  unsigned id = 0;
  char hex[64] = {};
  if (std::sscanf(line, "%x %63s", &id, hex) != 2) return false;
  const std::size_t n = std::strlen(hex);
  if (n % 2 != 0 || n > 16) return false;
  f = auv::CanFrame{};
  f.id = id;
  f.len = static_cast<std::uint8_t>(n / 2);
  for (std::size_t i = 0; i < f.len; ++i) {
    unsigned b = 0;
    if (std::sscanf(hex + 2 * i, "%2x", &b) != 1) return false;
    f.data[i] = static_cast<std::uint8_t>(b);
  }
  return true;
}

int decodeAll() {
  proto::SensorSampleAssembler nav;
  proto::ThrusterCommandAssembler thr(8);
  proto::StatusReceiver status;
  proto::SupCmdReceiver sup;
  proto::CtrlArmReceiver arm;
  char line[256];
  while (std::fgets(line, sizeof line, stdin) != nullptr) {
    auv::CanFrame f;
    if (!parseLine(line, f)) {
      std::fprintf(stderr, "bad input line: %s", line);
      return 2;
    }
    proto::FrameStatus s = nav.push(f);
    if (s == proto::FrameStatus::NotHandled) s = thr.push(f);
    if (s == proto::FrameStatus::NotHandled) s = status.push(f);
    if (s == proto::FrameStatus::NotHandled) s = sup.push(f);
    if (s == proto::FrameStatus::NotHandled) s = arm.push(f);
    std::printf("status %s\n", statusName(s));
    proto::NavSampleRaw raw;
    if (nav.popSample(raw)) {
      const auto p = proto::toPhysical<double>(raw);
      std::printf("NavSample%s%s%s%s%s%s\n", kv("SampleIndex", p.sample_index).c_str(), kv("X", p.x_m).c_str(),
                  kv("Y", p.y_m).c_str(), kv("Z", p.z_m).c_str(), kv("Theta", p.theta_rad).c_str(),
                  kv("Psi", p.psi_rad).c_str());
    }
    proto::ThrusterCommandRaw cmd;
    if (thr.popCommand(cmd)) {
      std::string v = kv("SampleIndex", cmd.sample_index);
      for (int i = 0; i < 8; ++i) {
        char n[24];
        std::snprintf(n, sizeof n, "Thr%d", i);
        v += kv(n, 100.0 * proto::thrusterToPhysical<double>(cmd.cmd[i]));  // in %, as the DBC
      }
      std::printf("ThrCmd%s\n", v.c_str());
    }
    proto::ControllerStatus cs;
    if (status.popStatus(cs)) std::printf("CtrlStatus%s\n", statusValues(cs).c_str());
    proto::ErrorCounters ec;
    if (status.popErrors(ec)) std::printf("CtrlErrors%s\n", errorValues(ec).c_str());
    proto::SupervisorCommand sc;
    if (sup.pop(sc)) std::printf("SupCmd%s\n", supValues(sc).c_str());
    proto::ArmReport ar;
    if (arm.pop(ar)) std::printf("CtrlArm%s\n", armValues(ar).c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "encode") == 0) return encodeAll();
  if (argc == 2 && std::strcmp(argv[1], "decode") == 0) return decodeAll();
  std::fprintf(stderr, "usage: %s encode|decode\n", argv[0]);
  return 2;
}
