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
//                            status or error frame is complete (a mission received, a start
//                            command, an ack, a parameter request or answer, a telemetry set).
//                            The mission receiver's statuses are Accepted (taken), Duplicate,
//                            Dropped; the telemetry receiver's Accepted and Rejected. A mission
//                            received is printed with its records and the controller's verdict
//                            (answerMission<double>: Verdict = MisAck Status, Rule, Segment).
//                            With --mark, a line "." ends the output of each input line (for a
//                            test that drives the receivers frame by frame).
//   auv-dbc-vectors catalogue  prints proto::kMessages, one message a line:
//                            <name> <id hex> <data id hex> <cycle ms> <ControlRate|Fixed>
//
// Every message of the DBC has a codec here: mission transfer (mission_transfer.hpp), parameters
// (param_protocol.hpp) and telemetry (telemetry.hpp) beside the navigation, thruster, status and
// supervisor messages (protocol.hpp, protocol_sup.hpp).
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "auv/core/config.hpp"
#include "auv/core/mission_transfer.hpp"
#include "auv/core/param_protocol.hpp"
#include "auv/core/protocol.hpp"
#include "auv/core/protocol_sup.hpp"
#include "auv/core/telemetry.hpp"

namespace auv {
void auvAssertFailed(const char* file, int line, const char* expr) noexcept {
  std::fprintf(stderr, "%s:%d: assertion failed: %s\n", file, line, expr);
  std::abort();
}
}  // namespace auv

namespace proto = auv::proto;
namespace mis = auv::mission;
namespace tlm = auv::proto::tlm;

// The codecs keep their own id constants; the catalogue (which dbc_check compares with the DBC)
// must name the same ones.
static_assert(proto::info(proto::Message::MisData).can_id == mis::kMisDataCanId, "MisData id");
static_assert(proto::info(proto::Message::MisData).data_id == mis::kMisDataE2eId, "MisData data id");
static_assert(proto::info(proto::Message::MisAck).can_id == mis::kMisAckCanId, "MisAck id");
static_assert(proto::info(proto::Message::MisAck).data_id == mis::kMisAckE2eId, "MisAck data id");
static_assert(proto::info(proto::Message::ParamReq).can_id == proto::kParamReqCanId, "ParamReq id");
static_assert(proto::info(proto::Message::ParamReq).data_id == proto::kParamReqDataId, "ParamReq data id");
static_assert(proto::info(proto::Message::ParamAck).can_id == proto::kParamAckCanId, "ParamAck id");
static_assert(proto::info(proto::Message::ParamAck).data_id == proto::kParamAckDataId, "ParamAck data id");
constexpr bool telemetryIdsMatch() {
  for (std::size_t c = 0; c < tlm::kChannels; ++c) {
    for (std::size_t p = 0; p < tlm::kPartsPerChannel; ++p) {
      const auto& m = proto::kMessages[static_cast<std::size_t>(proto::Message::TlmXA) + c * tlm::kPartsPerChannel + p];
      const std::uint32_t id = tlm::idOf(c, static_cast<tlm::Part>(p));
      if (m.can_id != id || m.data_id != tlm::dataIdOf(id)) return false;
    }
  }
  return true;
}
static_assert(telemetryIdsMatch(), "telemetry ids");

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

void encodeMission();
void encodeParams();
void encodeTelemetry();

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
  encodeMission();
  encodeParams();
  encodeTelemetry();
  return 0;
}

std::string u(const char* name, unsigned long long v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, " %s=%llu", name, v);
  return buf;
}

/// The 40-bit little-endian number of a data frame's five payload bytes (DBC DataPayload).
unsigned long long payloadOf(const auv::CanFrame& f) {
  unsigned long long v = 0;
  for (int i = 4; i >= 0; --i) v = (v << 8U) | f.data[3 + i];
  return v;
}

std::string misDataValues(const auv::CanFrame& f) {
  const unsigned kind = f.data[1] >> 4U;
  std::string v = u("FrameKind", kind);
  switch (kind) {
    case 0:
      return v + u("HeaderMissionId", f.data[2]) + u("HeaderSegmentCount", f.data[3]) +
             u("HeaderPayloadCrc32", auv::le::loadU32(f.data + 4));
    case 1: return v + u("DataFrameIndex", f.data[2]) + u("DataPayload", payloadOf(f));
    default:
      return v + u("StartMissionId", f.data[2]) + u("StartStep", auv::le::loadU32(f.data + 3)) +
             u("StartReserved", f.data[7]);
  }
}

std::string ackValues(const mis::MissionAck& a) {
  return u("MissionId", a.mission_id) + u("Status", static_cast<unsigned>(a.status)) + u("Code", a.code) +
         u("Frame", a.frame);
}

/// Wire segments: the pose fields (hold point, line end), a line's speeds; a helix's fields
/// {cx, cy, radius, yaw0, z0, rate, descent, yaw_rate}.
mis::SegmentRaw poseSegment(std::uint8_t kind, std::int32_t x, std::int32_t y, std::int32_t z, std::int16_t theta,
                            std::int32_t psi) {
  mis::SegmentRaw s;
  s.kind = kind;
  s.x = x;
  s.y = y;
  s.z = z;
  s.theta = theta;
  s.psi = psi;
  return s;
}

mis::SegmentRaw lineSegment(mis::SegmentRaw s, std::uint16_t max_speed, std::uint16_t max_accel,
                            std::uint16_t start_speed, std::uint16_t end_speed) {
  s.max_speed = max_speed;
  s.max_accel = max_accel;
  s.start_speed = start_speed;
  s.end_speed = end_speed;
  return s;
}

mis::SegmentRaw helixSegment(const std::int32_t (&v)[8], std::int16_t pitch, std::uint32_t duration_ms) {
  mis::SegmentRaw s;
  s.kind = 2;
  s.cx = v[0];
  s.cy = v[1];
  s.radius = v[2];
  s.yaw0 = v[3];
  s.z0 = v[4];
  s.rate = v[5];
  s.descent = v[6];
  s.yaw_rate = v[7];
  s.pitch = pitch;
  s.duration_ms = duration_ms;
  return s;
}

/// The wire segments of a hold, a line and a helix, and of a mission that uses every field's
/// extremes (not valid to fly, but carried as it is).
mis::MissionRaw vectorMission(int which) {
  mis::MissionRaw m;
  if (which == 0) {
    m.count = 3;
    m.seg[0] = poseSegment(0, -100000, 150000, -16623, 300, 2006);
    m.seg[0].duration_ms = 5000;
    m.seg[1] = lineSegment(poseSegment(1, 50000, 150000, 50000, 300, 3000), 10000, 2000, 0, 3041);
    m.seg[2] = helixSegment({50000, 50000, 100000, 3000, 50000, 30000000, 50000000, 30000000}, 300, 60000);
  } else {
    m.count = 2;
    m.seg[0] = helixSegment({INT32_MIN, INT32_MAX, -1, INT32_MAX, INT32_MIN, -1, INT32_MAX, INT32_MIN}, INT16_MIN,
                            UINT32_MAX);
    m.seg[1] = lineSegment(poseSegment(1, INT32_MAX, INT32_MIN, -1, INT16_MAX, INT32_MIN), UINT16_MAX, 1, 0x8000,
                           UINT16_MAX);
  }
  return m;
}

void encodeMission() {
  mis::MissionSender tx;
  for (int which = 0; which < 2; ++which) {
    if (!tx.begin(static_cast<std::uint8_t>(which == 0 ? 7 : 255), vectorMission(which))) std::abort();
    auv::CanFrame f;
    while (tx.next(f)) printFrame(f, misDataValues(f));
    tx.encodeStart({static_cast<std::uint8_t>(which == 0 ? 7 : 255), which == 0 ? 40U : UINT32_MAX}, f);
    printFrame(f, misDataValues(f));
  }
  mis::MisAckEncoder ack;
  const mis::MissionAck acks[] = {{7, mis::AckStatus::Accepted, 0, 0},   {7, mis::AckStatus::Rejected, 15, 2},
                                  {9, mis::AckStatus::Resend, 0, 127},   {255, mis::AckStatus::Started, 0, 0},
                                  {0, mis::AckStatus::Rejected, 67, 0},  {1, mis::AckStatus::Rejected, 66, 65535}};
  for (const auto& a : acks) {
    auv::CanFrame f;
    ack.encode(a, f);
    printFrame(f, ackValues(a) + u("Reserved", 0));
  }
}

std::string paramValue(std::uint32_t bits) { return kv("Value", static_cast<double>(proto::wireFloat(bits))); }

void encodeParams() {
  const std::uint32_t values[] = {0U,          0x80000000U, 0x00000001U, 0x3A83126FU, 0x3F800000U, 0x447A0000U,
                                  0xBF800000U, 0x7F7FFFFFU, 0xFF7FFFFFU, 0x3F93B13BU, 0x467A0000U};
  const std::uint16_t keys[] = {0x0000U, 0x0100U, 0x0143U, 0xFFFFU};
  proto::ParamRequestEncoder req;
  proto::ParamAckEncoder ack;
  unsigned n = 0;
  for (unsigned op = 0; op <= 15U; ++op) {  // 5..15: no op, answered BadRequest, carried all the same
    const std::uint16_t key = keys[n % 4U];
    const std::uint32_t v = values[n++ % (sizeof values / sizeof values[0])];
    auv::CanFrame f;
    req.encode({static_cast<std::uint8_t>(op), key, v}, f);
    if (op > proto::kParamOpMax) continue;  // outside the DBC's range of Op: decode side only
    printFrame(f, u("Op", op) + u("Key", key) + paramValue(v));
  }
  for (unsigned r = 0; r <= proto::kParamReasonMax; ++r) {
    for (int k = 0; k < 2; ++k) {
      const std::uint16_t key = keys[n % 4U];
      const std::uint32_t v = values[n++ % (sizeof values / sizeof values[0])];
      auv::CanFrame f;
      ack.encode({static_cast<proto::ParamReason>(r), key, v}, f);
      printFrame(f, u("Reason", r) + u("Key", key) + paramValue(v));
    }
  }
}

const char* const kTlmChannels[tlm::kChannels] = {"X", "Y", "Z", "Theta", "Psi"};

void encodeTelemetry() {
  tlm::TelemetryEncoder enc;
  for (int s = 0; s < 17; ++s) {  // 17 sets: the shared counter wraps
    tlm::SetRaw set;
    set.sample_index = static_cast<std::uint16_t>(65530 + s);
    for (std::size_t c = 0; c < tlm::kChannels; ++c) {
      tlm::ChannelRaw& ch = set.ch[c];
      const std::int32_t k = static_cast<std::int32_t>(s * 5 + static_cast<int>(c));
      ch.ref = s == 1 ? tlm::kPositionRawMax : s == 2 ? -tlm::kPositionRawMax : k * 123457 - 1000000;
      ch.z1 = s == 1 ? -tlm::kPositionRawMax : ch.ref + k * 7 - 30;
      ch.z2 = static_cast<std::int16_t>(s == 1 ? tlm::kSmallRawMax : s == 2 ? -tlm::kSmallRawMax : k * 311 - 9000);
      ch.z3 = static_cast<std::int16_t>(s == 1 ? -tlm::kSmallRawMax : k * -217 + 5000);
      ch.sigma = static_cast<std::int16_t>(s % 3 == 0 ? tlm::kSigmaNone : k * 97 - 3000);
      ch.u = static_cast<std::int16_t>(s == 2 ? tlm::kSmallRawMax : k * 13 - 400);
    }
    auv::CanFrame f[tlm::kFrameCount];
    enc.encode(set, f);
    for (std::size_t c = 0; c < tlm::kChannels; ++c) {
      const tlm::ChannelRaw& ch = set.ch[c];
      printFrame(f[3 * c], kv("Ref", ch.ref * tlm::kPositionLsb) + kv("Z2", ch.z2 * tlm::kRateLsb));
      printFrame(f[3 * c + 1], kv("Z1", ch.z1 * tlm::kPositionLsb) + kv("Z3", ch.z3 * tlm::kAccelerationLsb));
      printFrame(f[3 * c + 2], kv("Sigma", ch.sigma * tlm::kSigmaLsb) + kv("U", ch.u * tlm::kAccelerationLsb) +
                                   kv("SampleIndex", set.sample_index));
    }
  }
}

const char* missionStatus(mis::MissionReceiver::Result r) {
  switch (r) {
    case mis::MissionReceiver::Result::Taken: return "Accepted";
    case mis::MissionReceiver::Result::Duplicate: return "Duplicate";
    case mis::MissionReceiver::Result::Dropped: return "Dropped";
    case mis::MissionReceiver::Result::NotHandled: break;
  }
  return nullptr;
}

const char* ackStatus(mis::MisAckReceiver::Result r) {
  switch (r) {
    case mis::MisAckReceiver::Result::Taken: return "Accepted";
    case mis::MisAckReceiver::Result::Dropped: return "Dropped";
    case mis::MisAckReceiver::Result::NotHandled: break;
  }
  return nullptr;
}

/// The mission received: id, count, the payload re-packed (hex), and every record's fields.
std::string missionValues(std::uint8_t id, const mis::MissionRaw& m) {
  std::string v = u("MissionId", id) + u("SegmentCount", m.count) + " Payload=";
  for (std::uint8_t i = 0; i < m.count; ++i) {
    std::uint8_t rec[mis::kRecordBytes];
    mis::packRecord(m.seg[i], rec);
    for (std::uint8_t b : rec) {
      char h[3];
      std::snprintf(h, sizeof h, "%02X", b);
      v += h;
    }
  }
  for (std::uint8_t i = 0; i < m.count; ++i) {
    const mis::SegmentRaw& s = m.seg[i];
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  " S%u=kind:%u,x:%" PRId32 ",y:%" PRId32 ",z:%" PRId32 ",theta:%d,psi:%" PRId32
                  ",duration_ms:%" PRIu32 ",max_speed:%u,max_accel:%u,start_speed:%u,end_speed:%u,cx:%" PRId32
                  ",cy:%" PRId32 ",radius:%" PRId32 ",z0:%" PRId32 ",yaw0:%" PRId32 ",pitch:%d,rate:%" PRId32
                  ",descent:%" PRId32 ",yaw_rate:%" PRId32,
                  static_cast<unsigned>(i), static_cast<unsigned>(s.kind), s.x, s.y, s.z, s.theta, s.psi,
                  s.duration_ms, s.max_speed, s.max_accel, s.start_speed, s.end_speed, s.cx, s.cy, s.radius, s.z0,
                  s.yaw0, s.pitch, s.rate, s.descent, s.yaw_rate);
    v += buf;
  }
  return v;
}

std::string telemetryValues(const tlm::SetRaw& set) {
  std::string v;
  for (std::size_t c = 0; c < tlm::kChannels; ++c) {
    const tlm::ChannelRaw& ch = set.ch[c];
    const std::string p = std::string("Tlm") + kTlmChannels[c];
    v += kv((p + "A.Ref").c_str(), ch.ref * tlm::kPositionLsb) + kv((p + "A.Z2").c_str(), ch.z2 * tlm::kRateLsb) +
         kv((p + "B.Z1").c_str(), ch.z1 * tlm::kPositionLsb) + kv((p + "B.Z3").c_str(), ch.z3 * tlm::kAccelerationLsb) +
         kv((p + "C.Sigma").c_str(), ch.sigma * tlm::kSigmaLsb) + kv((p + "C.U").c_str(), ch.u * tlm::kAccelerationLsb) +
         kv((p + "C.SampleIndex").c_str(), set.sample_index);
  }
  return v;
}

int printCatalogue() {
  for (const proto::MessageInfo& m : proto::kMessages)
    std::printf("%s %03" PRIX32 " %04X %u %s\n", m.name, m.can_id, static_cast<unsigned>(m.data_id),
                static_cast<unsigned>(m.cycle_ms), m.control_rate ? "ControlRate" : "Fixed");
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

int decodeAll(bool mark) {
  proto::SensorSampleAssembler nav;
  proto::ThrusterCommandAssembler thr(8);
  proto::StatusReceiver status;
  proto::SupCmdReceiver sup;
  proto::CtrlArmReceiver arm;
  mis::MissionReceiver mission;
  mis::MisAckReceiver mis_ack;
  proto::ParamRequestDecoder param_req;
  proto::ParamAckDecoder param_ack;
  tlm::TelemetryReceiver telemetry;
  std::uint64_t now_us = 1000000U;  // each line 1 ms after the one before: no receiver timeout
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
    now_us += 1000U;
    proto::ParamRequest preq;
    proto::ParamAck pack;
    bool preq_new = false, pack_new = false;
    if (s == proto::FrameStatus::NotHandled) {
      s = param_req.push(f, preq);
      preq_new = s == proto::FrameStatus::Accepted;
    }
    if (s == proto::FrameStatus::NotHandled) {
      s = param_ack.push(f, pack);
      pack_new = s == proto::FrameStatus::Accepted;
    }
    const char* other = nullptr;  // the status of a receiver without FrameStatus
    if (s == proto::FrameStatus::NotHandled) other = missionStatus(mission.push(f, now_us));
    if (other == nullptr) other = ackStatus(mis_ack.push(f));
    tlm::TelemetryReceiver::Result tr = tlm::TelemetryReceiver::Result::NotTelemetry;
    if (other == nullptr) {
      tr = telemetry.onFrame(f);
      if (tr == tlm::TelemetryReceiver::Result::Rejected) other = "Rejected";
      if (tr == tlm::TelemetryReceiver::Result::Added || tr == tlm::TelemetryReceiver::Result::Completed)
        other = "Accepted";
    }
    std::printf("status %s\n", other != nullptr ? other : statusName(s));
    mis::MissionRaw mr;
    std::uint8_t mid = 0;
    if (mission.popMission(mr, mid)) {
      // What the controller's answer would be (converted, validated: answerMission<double>).
      static mis::MissionTrajectory<double> traj;
      static mis::Mission<double> scratch;
      const mis::MissionAck verdict = mis::answerMission(mr, mid, traj, scratch);
      std::printf("Mission%s%s%s%s\n", missionValues(mid, mr).c_str(),
                  u("Verdict", static_cast<unsigned>(verdict.status)).c_str(), u("Rule", verdict.code).c_str(),
                  u("Segment", verdict.frame).c_str());
    }
    mis::StartCommand sc_start;
    if (mission.popStart(sc_start))
      std::printf("MisStart%s%s\n", u("StartMissionId", sc_start.mission_id).c_str(),
                  u("StartStep", sc_start.start_step).c_str());
    mis::MissionAck ma;
    if (mission.popAck(ma)) std::printf("MisAnswer%s\n", ackValues(ma).c_str());
    if (mis_ack.popAck(ma)) std::printf("MisAck%s\n", ackValues(ma).c_str());
    if (preq_new)
      std::printf("ParamReq%s%s%s\n", u("Op", preq.op).c_str(), u("Key", preq.key).c_str(),
                  paramValue(preq.value_bits).c_str());
    if (pack_new)
      std::printf("ParamAck%s%s%s\n", u("Reason", static_cast<unsigned>(pack.reason)).c_str(),
                  u("Key", pack.key).c_str(), paramValue(pack.value_bits).c_str());
    if (tr == tlm::TelemetryReceiver::Result::Completed) std::printf("TlmSet%s\n", telemetryValues(telemetry.set()).c_str());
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
    if (mark) std::printf(".\n");
    std::fflush(stdout);  // line by line: a test may drive it as a controller, frame by frame
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "encode") == 0) return encodeAll();
  if (argc == 2 && std::strcmp(argv[1], "decode") == 0) return decodeAll(false);
  if (argc == 3 && std::strcmp(argv[1], "decode") == 0 && std::strcmp(argv[2], "--mark") == 0) return decodeAll(true);
  if (argc == 2 && std::strcmp(argv[1], "catalogue") == 0) return printCatalogue();
  if (argc == 2 && std::strcmp(argv[1], "--help") == 0) {
    std::printf("usage: %s encode|decode [--mark]|catalogue\nTest vectors for tools/dbc_check.py (see the source's head comment).\n", argv[0]);
    return 0;
  }
  std::fprintf(stderr, "usage: %s encode|decode|catalogue\n", argv[0]);
  return 2;
}
