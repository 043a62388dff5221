// SPDX-License-Identifier: Apache-2.0
// auv-can-selftest --can IFACE
//
// Checks the SocketCAN port on a live interface (vcan0 in the VM runner) against a second,
// plain CAN_RAW socket: transmit, receive with monotonic timestamps, extended ids, acceptance
// filters, the empty filter list, the deadline check, a protocol round trip between two ports,
// and a burst through pushUntil() with receive-overflow accounting.
//
// Exit: 0 all passed, 1 a check failed, 2 bad arguments, 77 the interface does not exist or the
// kernel has no CAN (the reason is printed).
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include "auv/core/config.hpp"
#include "auv/core/protocol.hpp"
#include "auv/hal/posix_clock.hpp"
#include "auv/hal/socketcan.hpp"

namespace auv {
void auvAssertFailed(const char* file, int line, const char* expr) noexcept {
  std::fprintf(stderr, "%s:%d: assertion failed: %s\n", file, line, expr);
  std::fflush(stderr);
  _exit(1);
}
}  // namespace auv

namespace {

using auv::CanFrame;
using auv::hal::SocketCanBus;
constexpr int kExitSkip = 77;

int g_passed = 0;
int g_failed = 0;

void report(bool ok, const char* name, const char* why = "") {
  if (ok) {
    ++g_passed;
    std::printf("ok - %s\n", name);
  } else {
    ++g_failed;
    std::printf("FAIL - %s: %s\n", name, why);
  }
}

std::uint64_t nowUs() { return auv::hal::posixMonotonicNowUs(); }

/// The reference: a plain CAN_RAW socket, not our port.
class RawSocket {
 public:
  bool open(const char* ifname) {
    fd_ = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK, CAN_RAW);
    if (fd_ < 0) return false;
    ifreq ifr{};
    std::snprintf(ifr.ifr_name, sizeof ifr.ifr_name, "%s", ifname);
    if (ioctl(fd_, SIOCGIFINDEX, &ifr) < 0) return false;
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    return bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  }
  ~RawSocket() {
    if (fd_ >= 0) close(fd_);
  }
  bool send(canid_t id, std::uint8_t len, std::uint8_t seed) {
    can_frame f{};
    f.can_id = id;
    f.len = len;
    for (std::uint8_t i = 0; i < len; ++i) f.data[i] = static_cast<std::uint8_t>(seed + i);
    return write(fd_, &f, sizeof f) == static_cast<ssize_t>(sizeof f);
  }
  bool recv(can_frame& f, int timeout_ms) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) <= 0) return false;
    return read(fd_, &f, sizeof f) == static_cast<ssize_t>(sizeof f);
  }

 private:
  int fd_ = -1;
};

/// Pops the next frame from the port within timeout_us; false if none.
bool popWithin(SocketCanBus& bus, CanFrame& out, std::uint64_t timeout_us) {
  const std::uint64_t deadline = nowUs() + timeout_us;
  while (bus.waitReadable(deadline)) {
    if (bus.pop(out) == auv::hal::PopResult::Received) return true;
  }
  return false;
}

void usage(FILE* to) {
  std::fprintf(to,
               "usage: auv-can-selftest --can IFACE\n"
               "  Checks the SocketCAN port on IFACE (e.g. vcan0) against a second raw socket.\n"
               "  Exit 0 pass, 1 fail, 2 bad arguments, 77 interface missing / CAN unsupported.\n");
}

}  // namespace

int main(int argc, char** argv) {
  const char* ifname = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      usage(stdout);
      return 0;
    }
    if (std::strcmp(argv[i], "--can") == 0 && i + 1 < argc) {
      ifname = argv[++i];
    } else {
      std::fprintf(stderr, "auv-can-selftest: unexpected argument '%s'\n", argv[i]);
      usage(stderr);
      return 2;
    }
  }
  if (ifname == nullptr) {
    usage(stderr);
    return 2;
  }

  SocketCanBus a;
  const auto r = a.open(ifname);
  if (r.status != auv::hal::CanOpenStatus::Ok) {
    std::printf("auv-can-selftest: cannot open %s: %s (%s: %s)\n", ifname, auv::hal::toString(r.status), r.step,
                std::strerror(r.error));
    const bool skip = r.status == auv::hal::CanOpenStatus::NotSupported ||
                      r.status == auv::hal::CanOpenStatus::NoSuchInterface;
    if (skip) std::printf("SKIP: no usable CAN interface %s on this machine\n", ifname);
    return skip ? kExitSkip : 1;
  }
  RawSocket raw;
  if (!raw.open(ifname)) {
    std::printf("auv-can-selftest: reference socket on %s failed: %s\n", ifname, std::strerror(errno));
    return 1;
  }

  {  // port -> reference
    CanFrame f;
    f.id = 0x123;
    f.len = 8;
    for (std::uint8_t i = 0; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(0xA0 + i);
    const bool pushed = a.push(nowUs() + 100000U, f) == auv::hal::PushResult::Accepted;
    can_frame got{};
    const bool ok = pushed && raw.recv(got, 1000) && got.can_id == 0x123 && got.len == 8 &&
                    std::memcmp(got.data, f.data, 8) == 0;
    report(ok, "port transmits a standard frame the reference socket receives", "frame missing or altered");
  }
  {  // reference -> port, timestamp
    const std::uint64_t t0 = nowUs();
    CanFrame got;
    const bool ok = raw.send(0x124, 5, 0x10) && popWithin(a, got, 1000000U) && got.id == 0x124 && got.len == 5 &&
                    got.flags == 0 && got.data[0] == 0x10 && got.data[4] == 0x14;
    const std::uint64_t t1 = nowUs();
    report(ok, "port receives a standard frame from the reference socket", "frame missing or altered");
    const bool stamp_ok = ok && got.timestamp_us + 2000U >= t0 && got.timestamp_us <= t1 + 2000U;
    char why[128];
    std::snprintf(why, sizeof why, "stamp %llu outside [%llu, %llu] (CLOCK_MONOTONIC us)",
                  static_cast<unsigned long long>(got.timestamp_us), static_cast<unsigned long long>(t0),
                  static_cast<unsigned long long>(t1));
    report(stamp_ok, "receive timestamp is on CLOCK_MONOTONIC between send and pop", why);
  }
  {  // extended id
    CanFrame got;
    const bool ok = raw.send(0x1ABCDE0 | CAN_EFF_FLAG, 8, 1) && popWithin(a, got, 1000000U) &&
                    got.id == 0x1ABCDE0 && got.flags == auv::kCanFlagExtended;
    report(ok, "extended id arrives with kCanFlagExtended", "frame missing or flags wrong");
  }
  {  // filters
    const auv::hal::CanFilter filt{0x100, 0x7F0, false};
    const bool set = a.setFilters(&filt, 1) == auv::hal::FilterResult::Ok;
    (void)raw.send(0x200, 8, 0);
    (void)raw.send(0x105 | CAN_EFF_FLAG, 8, 0);
    (void)raw.send(0x105, 8, 0);
    CanFrame got;
    bool ok = set && popWithin(a, got, 1000000U) && got.id == 0x105 && got.flags == 0;
    ok = ok && !popWithin(a, got, 100000U);
    report(ok, "filter 0x100/0x7F0 passes 0x105 only (not 0x200, not extended 0x105)", "wrong frames passed");
    const bool none = a.setFilters(nullptr, 0) == auv::hal::FilterResult::Ok;
    (void)raw.send(0x105, 8, 0);
    report(none && !popWithin(a, got, 100000U), "empty filter list passes no data frame", "a frame passed");
    const auv::hal::CanFilter all{0, 0, false};
    (void)a.setFilters(&all, 1);
  }
  {  // deadline
    CanFrame f;
    f.id = 0x125;
    f.len = 1;
    const std::uint64_t now = nowUs();
    report(a.push(now - 1000U, f) == auv::hal::PushResult::DeadlinePassed, "push after its deadline is refused",
           "not DeadlinePassed");
    CanFrame bad = f;
    bad.len = 9;
    report(a.push(now + 100000U, bad) == auv::hal::PushResult::InvalidFrame, "push of a 9-byte frame is refused",
           "not InvalidFrame");
  }
  {  // protocol round trip between two ports
    SocketCanBus b;
    const auto rb = b.open(ifname);
    const auv::hal::CanFilter nav{0x100, 0x7FC, false};  // 0x100..0x103
    bool ok = rb.status == auv::hal::CanOpenStatus::Ok && b.setFilters(&nav, 1) == auv::hal::FilterResult::Ok;
    auv::proto::NavEncoder enc;
    auv::proto::SensorSampleAssembler asmb;
    auv::proto::NavSampleRaw in;
    in.sample_index = 4321;
    in.x = -1234567;
    in.y = 7654321;
    in.z = 500000;
    in.theta = 300;
    in.psi = -31000;
    CanFrame frames[auv::proto::kNavFrameCount];
    enc.encode(in, frames);
    for (const auto& f : frames) {
      ok = ok && auv::hal::pushUntil(a, nowUs() + 100000U, f) == auv::hal::PushResult::Accepted;
    }
    auv::proto::NavSampleRaw out;
    bool complete = false;
    CanFrame got;
    while (ok && !complete && popWithin(b, got, 1000000U)) {
      ok = asmb.push(got) == auv::proto::FrameStatus::Accepted;
      complete = asmb.popSample(out);
    }
    ok = ok && complete && out.sample_index == 4321 && out.x == in.x && out.y == in.y && out.z == in.z &&
         out.theta == in.theta && out.psi == in.psi;
    report(ok, "navigation sample crosses the bus between two ports and assembles", "sample missing or altered");

    // Burst: every frame is either received or counted as dropped (SO_RXQ_OVFL).
    const auv::hal::CanFilter burst{0x300, 0x7FF, false};
    ok = b.setFilters(&burst, 1) == auv::hal::FilterResult::Ok;
    while (b.pop(got) == auv::hal::PopResult::Received) {
    }
    constexpr std::uint32_t kBurst = 2000;
    const std::uint32_t dropped0 = b.stats().rx_dropped;
    CanFrame f;
    f.id = 0x300;
    f.len = 8;
    std::uint32_t sent = 0;
    std::uint32_t received = 0;
    // Drain every 16 frames: SO_RXQ_OVFL reports drops as of the last frame queued, so drops
    // after the final received frame would go unseen if the receiver fell behind at the end.
    for (std::uint32_t i = 0; i < kBurst; ++i) {
      f.data[0] = static_cast<std::uint8_t>(i);
      if (auv::hal::pushUntil(a, nowUs() + 1000000U, f) == auv::hal::PushResult::Accepted) ++sent;
      if (i % 16U == 15U) {
        while (b.pop(got) == auv::hal::PopResult::Received) ++received;
      }
    }
    while (popWithin(b, got, 200000U)) ++received;
    const std::uint32_t dropped = b.stats().rx_dropped - dropped0;
    char why[160];
    std::snprintf(why, sizeof why, "sent %u of %u, received %u + dropped %u (would-block %u)", sent, kBurst, received,
                  dropped, a.stats().tx_would_block);
    std::printf("# burst: %s\n", why);
    report(ok && sent == kBurst && received + dropped == kBurst, "burst of 2000 frames: received + dropped = sent",
           why);
  }
  std::printf("%d passed, %d failed\n", g_passed, g_failed);
  return g_failed == 0 ? 0 : 1;
}
