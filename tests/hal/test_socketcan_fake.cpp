// SPDX-License-Identifier: Apache-2.0
// SocketCAN port against a fake kernel: the test executable is linked with
// -Wl,--wrap=socket,--wrap=ioctl,--wrap=setsockopt,--wrap=bind,--wrap=send (tests/hal/
// CMakeLists.txt), so the port's system calls land here. socket(PF_CAN) returns one end of an
// AF_UNIX datagram socketpair: what the port sends, the test reads from the other end as a
// struct can_frame; what the test writes there, the port receives (with a real kernel
// SCM_TIMESTAMPNS, which AF_UNIX datagram sockets deliver). Each system call can be made to fail
// with a chosen errno (as lely-core's tests do).
#include <cerrno>
#include <cstdarg>
#include <cstdint>
#include <cstring>
#include <ctime>

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include "auv/hal/posix_clock.hpp"
#include "auv/hal/socketcan.hpp"

#include <CppUTest/TestHarness.h>

namespace {

struct FakeKernel {
  int fail_socket = 0;
  int fail_ioctl = 0;
  int fail_setsockopt = 0;
  int fail_setsockopt_name = -1;  ///< which option fails (-1: any)
  int fail_bind = 0;
  int fail_send = 0;
  int fail_send_count = 0;  ///< how many sends fail (-1: all)
  int send_calls = 0;
  int port_fd = -1;
  int peer_fd = -1;
  int bound_ifindex = -1;
  can_err_mask_t err_mask = 0;
  can_filter filters[32] = {};
  int filter_optlen = -1;
};
FakeKernel g;

}  // namespace

extern "C" {
int __real_socket(int, int, int);
int __real_setsockopt(int, int, int, const void*, socklen_t);
ssize_t __real_send(int, const void*, size_t, int);

int __wrap_socket(int domain, int type, int protocol) {
  if (domain != PF_CAN) return __real_socket(domain, type, protocol);
  if (g.fail_socket != 0) {
    errno = g.fail_socket;
    return -1;
  }
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0, sv) != 0) return -1;
  g.port_fd = sv[0];
  g.peer_fd = sv[1];
  return sv[0];
}

int __wrap_ioctl(int fd, unsigned long request, ...) {
  va_list ap;
  va_start(ap, request);
  void* arg = va_arg(ap, void*);
  va_end(ap);
  if (fd != g.port_fd || request != SIOCGIFINDEX) {
    errno = ENOTTY;
    return -1;
  }
  if (g.fail_ioctl != 0) {
    errno = g.fail_ioctl;
    return -1;
  }
  static_cast<ifreq*>(arg)->ifr_ifindex = 7;
  return 0;
}

int __wrap_setsockopt(int fd, int level, int name, const void* value, socklen_t len) {
  if (fd != g.port_fd) return __real_setsockopt(fd, level, name, value, len);
  if (g.fail_setsockopt != 0 && (g.fail_setsockopt_name < 0 || g.fail_setsockopt_name == name)) {
    errno = g.fail_setsockopt;
    return -1;
  }
  if (level == SOL_CAN_RAW) {
    if (name == CAN_RAW_ERR_FILTER) std::memcpy(&g.err_mask, value, sizeof g.err_mask);
    if (name == CAN_RAW_FILTER) {
      g.filter_optlen = static_cast<int>(len);
      if (len > 0) std::memcpy(g.filters, value, len);
    }
    return 0;
  }
  return __real_setsockopt(fd, level, name, value, len);
}

int __wrap_bind(int fd, const sockaddr* addr, socklen_t len) {
  (void)len;
  if (fd != g.port_fd) {
    errno = EBADF;
    return -1;
  }
  if (g.fail_bind != 0) {
    errno = g.fail_bind;
    return -1;
  }
  g.bound_ifindex = reinterpret_cast<const sockaddr_can*>(addr)->can_ifindex;
  return 0;
}

ssize_t __wrap_send(int fd, const void* buf, size_t n, int flags) {
  if (fd == g.port_fd) {
    ++g.send_calls;
    if (g.fail_send != 0 && g.fail_send_count != 0) {
      if (g.fail_send_count > 0) --g.fail_send_count;
      errno = g.fail_send;
      return -1;
    }
  }
  return __real_send(fd, buf, n, flags);
}
}  // extern "C"

using namespace auv::hal;
using auv::CanFrame;

namespace {
bool fdIsOpen(int fd) { return fd >= 0 && fcntl(fd, F_GETFD) != -1; }
std::uint64_t now() { return posixMonotonicNowUs(); }
}  // namespace

TEST_GROUP(SocketCanFakeKernel) {
  SocketCanBus bus;
  void setup() override { g = FakeKernel{}; }
  void teardown() override {
    bus.close();
    if (g.peer_fd >= 0) close(g.peer_fd);
  }
  void openOk() {
    const CanOpenResult r = bus.open("vcan0");
    CHECK(CanOpenStatus::Ok == r.status);
  }
  can_frame readPeer() {
    can_frame cf{};
    LONGS_EQUAL(static_cast<long>(sizeof cf), static_cast<long>(read(g.peer_fd, &cf, sizeof cf)));
    return cf;
  }
  void writePeer(canid_t id, std::uint8_t len, std::uint8_t seed) {
    can_frame cf{};
    cf.can_id = id;
    cf.len = len;
    for (std::uint8_t i = 0; i < 8; ++i) cf.data[i] = static_cast<std::uint8_t>(seed + i);
    LONGS_EQUAL(static_cast<long>(sizeof cf), static_cast<long>(write(g.peer_fd, &cf, sizeof cf)));
  }
};

TEST(SocketCanFakeKernel, KernelWithoutCanIsNotSupported) {
  g.fail_socket = EAFNOSUPPORT;
  const CanOpenResult r = bus.open("vcan0");
  CHECK(CanOpenStatus::NotSupported == r.status);
  LONGS_EQUAL(EAFNOSUPPORT, r.error);
  STRCMP_EQUAL("socket", r.step);
}

TEST(SocketCanFakeKernel, SocketPermissionErrorIsPermissionDenied) {
  g.fail_socket = EPERM;
  CHECK(CanOpenStatus::PermissionDenied == bus.open("vcan0").status);
}

TEST(SocketCanFakeKernel, UnknownInterfaceIsNoSuchInterfaceAndTheSocketIsClosed) {
  g.fail_ioctl = ENODEV;
  const CanOpenResult r = bus.open("vcan9");
  CHECK(CanOpenStatus::NoSuchInterface == r.status);
  LONGS_EQUAL(ENODEV, r.error);
  STRCMP_EQUAL("SIOCGIFINDEX", r.step);
  CHECK_FALSE(fdIsOpen(g.port_fd));
  CHECK_FALSE(bus.isOpen());
}

TEST(SocketCanFakeKernel, EachFailingOptionNamesItsStepAndLeavesNothingOpen) {
  const struct {
    int name;
    const char* step;
  } cases[] = {{CAN_RAW_ERR_FILTER, "CAN_RAW_ERR_FILTER"}, {SO_TIMESTAMPNS, "SO_TIMESTAMPNS"}, {SO_RXQ_OVFL, "SO_RXQ_OVFL"}};
  for (const auto& c : cases) {
    g = FakeKernel{};
    g.fail_setsockopt = ENOPROTOOPT;
    g.fail_setsockopt_name = c.name;
    const CanOpenResult r = bus.open("vcan0");
    CHECK(CanOpenStatus::SocketError == r.status);
    LONGS_EQUAL(ENOPROTOOPT, r.error);
    STRCMP_EQUAL(c.step, r.step);
    CHECK_FALSE(fdIsOpen(g.port_fd));
    close(g.peer_fd);
  }
  g.peer_fd = -1;
}

TEST(SocketCanFakeKernel, BindFailureIsReported) {
  g.fail_bind = EADDRNOTAVAIL;
  const CanOpenResult r = bus.open("vcan0");
  CHECK(CanOpenStatus::SocketError == r.status);
  STRCMP_EQUAL("bind", r.step);
  CHECK_FALSE(fdIsOpen(g.port_fd));
}

TEST(SocketCanFakeKernel, OpenBindsTheInterfaceIndexAndEnablesEveryErrorClass) {
  openOk();
  LONGS_EQUAL(7, g.bound_ifindex);
  UNSIGNED_LONGS_EQUAL(CAN_ERR_MASK, g.err_mask);
  CHECK(CanOpenStatus::AlreadyOpen == bus.open("vcan0").status);
}

TEST(SocketCanFakeKernel, PushWritesTheKernelFrameWithIdKindFlags) {
  openOk();
  CanFrame f;
  f.id = 0x123;
  f.len = 3;
  f.data[0] = 0xAB;
  CHECK(PushResult::Accepted == bus.push(now() + 100000, f));
  can_frame cf = readPeer();
  UNSIGNED_LONGS_EQUAL(0x123, cf.can_id);
  BYTES_EQUAL(3, cf.len);
  BYTES_EQUAL(0xAB, cf.data[0]);
  f.id = 0x1ABCDEF;
  f.flags = auv::kCanFlagExtended | auv::kCanFlagRemote;
  CHECK(PushResult::Accepted == bus.push(now() + 100000, f));
  cf = readPeer();
  UNSIGNED_LONGS_EQUAL(0x1ABCDEFU | CAN_EFF_FLAG | CAN_RTR_FLAG, cf.can_id);
  UNSIGNED_LONGS_EQUAL(2, bus.stats().tx_frames);
}

TEST(SocketCanFakeKernel, PushRefusesLateAndInvalidFramesWithoutASystemCall) {
  openOk();
  CanFrame f;
  f.id = 0x100;
  f.len = 8;
  CHECK(PushResult::DeadlinePassed == bus.push(now() - 1, f));
  f.len = 9;
  CHECK(PushResult::InvalidFrame == bus.push(now() + 100000, f));
  LONGS_EQUAL(0, g.send_calls);
}

TEST(SocketCanFakeKernel, FullTransmitQueueIsWouldBlockAndTheBackOffDoubles) {
  openOk();
  g.fail_send = ENOBUFS;
  g.fail_send_count = -1;
  CanFrame f;
  f.id = 0x100;
  f.len = 8;
  const std::uint64_t far = now() + 1000000;
  CHECK(PushResult::WouldBlock == bus.push(far, f));
  std::uint64_t t0 = now();
  CHECK(bus.waitWritable(far));
  CHECK(now() - t0 >= SocketCanBus::kBackoffMinUs);
  CHECK(PushResult::WouldBlock == bus.push(far, f));
  t0 = now();
  CHECK(bus.waitWritable(far));
  CHECK(now() - t0 >= 2 * SocketCanBus::kBackoffMinUs);
  UNSIGNED_LONGS_EQUAL(2, bus.stats().tx_would_block);
}

TEST(SocketCanFakeKernel, PushUntilRetriesThroughTheBackOffAndSucceeds) {
  openOk();
  g.fail_send = ENOBUFS;
  g.fail_send_count = 3;
  CanFrame f;
  f.id = 0x100;
  f.len = 8;
  CHECK(PushResult::Accepted == pushUntil(bus, now() + 1000000, f));
  LONGS_EQUAL(4, g.send_calls);
  (void)readPeer();
}

TEST(SocketCanFakeKernel, PushUntilGivesUpAtTheDeadlineWithoutSpinning) {
  openOk();
  g.fail_send = ENOBUFS;
  g.fail_send_count = -1;
  CanFrame f;
  f.id = 0x100;
  f.len = 8;
  const std::uint64_t t0 = now();
  CHECK(PushResult::WouldBlock == pushUntil(bus, t0 + 20000, f));
  CHECK(now() >= t0 + 20000);
  // Back-off 100, 200, 400, ... us: a 20 ms deadline allows only a handful of attempts.
  CHECK(g.send_calls <= 10);
}

TEST(SocketCanFakeKernel, OtherSendErrorsAreIoErrorsWithErrno) {
  openOk();
  g.fail_send = ENETDOWN;
  g.fail_send_count = 1;
  CanFrame f;
  f.id = 0x100;
  f.len = 8;
  CHECK(PushResult::IoError == bus.push(now() + 100000, f));
  LONGS_EQUAL(ENETDOWN, bus.lastErrno());
}

TEST(SocketCanFakeKernel, PopMapsIdKindsAndErrorFramesAndStampsOnTheMonotonicClock) {
  openOk();
  CanFrame got;
  CHECK(PopResult::Empty == bus.pop(got));
  CHECK_FALSE(bus.waitReadable(now() + 2000));
  const std::uint64_t t0 = now();
  writePeer(0x321, 8, 1);
  writePeer(0x1234567 | CAN_EFF_FLAG, 2, 2);
  writePeer(0x7FF | CAN_RTR_FLAG, 0, 0);
  writePeer(CAN_ERR_FLAG | CAN_ERR_BUSOFF, 8, 0);
  CHECK(bus.waitReadable(now() + 100000));
  CHECK(PopResult::Received == bus.pop(got));
  const std::uint64_t t1 = now();
  UNSIGNED_LONGS_EQUAL(0x321, got.id);
  BYTES_EQUAL(0, got.flags);
  BYTES_EQUAL(1, got.data[0]);
  CHECK(got.timestamp_us + 1000 >= t0);
  CHECK(got.timestamp_us <= t1 + 1000);
  CHECK(PopResult::Received == bus.pop(got));
  UNSIGNED_LONGS_EQUAL(0x1234567, got.id);
  BYTES_EQUAL(auv::kCanFlagExtended, got.flags);
  BYTES_EQUAL(2, got.len);
  CHECK(PopResult::Received == bus.pop(got));
  BYTES_EQUAL(auv::kCanFlagRemote, got.flags);
  CHECK(PopResult::Received == bus.pop(got));
  BYTES_EQUAL(auv::kCanFlagError, got.flags);
  UNSIGNED_LONGS_EQUAL(CAN_ERR_BUSOFF, got.id);
  UNSIGNED_LONGS_EQUAL(1, bus.stats().error_frames);
  UNSIGNED_LONGS_EQUAL(4, bus.stats().rx_frames);
  CHECK(PopResult::Empty == bus.pop(got));
}

TEST(SocketCanFakeKernel, ShortReadIsAnIoError) {
  openOk();
  const std::uint8_t junk[5] = {};
  LONGS_EQUAL(5, static_cast<long>(write(g.peer_fd, junk, sizeof junk)));
  CanFrame got;
  CHECK(PopResult::IoError == bus.pop(got));
  LONGS_EQUAL(EMSGSIZE, bus.lastErrno());
}

TEST(SocketCanFakeKernel, FiltersBecomeKernelFiltersMatchingDataFramesOfTheirIdKind) {
  openOk();
  const CanFilter f[] = {{0x100, 0x7F0, false}, {0x18FF0000, 0x1FFF0000, true}};
  CHECK(FilterResult::Ok == bus.setFilters(f, 2));
  LONGS_EQUAL(static_cast<long>(2 * sizeof(can_filter)), g.filter_optlen);
  UNSIGNED_LONGS_EQUAL(0x100, g.filters[0].can_id);
  UNSIGNED_LONGS_EQUAL(0x7F0U | CAN_EFF_FLAG | CAN_RTR_FLAG, g.filters[0].can_mask);
  UNSIGNED_LONGS_EQUAL(0x18FF0000U | CAN_EFF_FLAG, g.filters[1].can_id);
  UNSIGNED_LONGS_EQUAL(0x1FFF0000U | CAN_EFF_FLAG | CAN_RTR_FLAG, g.filters[1].can_mask);
  CHECK(FilterResult::Ok == bus.setFilters(nullptr, 0));
  LONGS_EQUAL(0, g.filter_optlen);
  CanFilter many[kMaxCanFilters + 1] = {};
  CHECK(FilterResult::TooMany == bus.setFilters(many, kMaxCanFilters + 1));
  g.fail_setsockopt = EINVAL;
  CHECK(FilterResult::IoError == bus.setFilters(f, 1));
  LONGS_EQUAL(EINVAL, bus.lastErrno());
}

TEST(SocketCanFakeKernel, CloseReleasesTheSocket) {
  openOk();
  const int fd = bus.fd();
  bus.close();
  CHECK_FALSE(fdIsOpen(fd));
  CHECK_FALSE(bus.isOpen());
}
