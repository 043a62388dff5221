// SPDX-License-Identifier: Apache-2.0
#include "auv/hal/socketcan.hpp"

#include <cerrno>
#include <cstring>
#include <ctime>

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include "auv/hal/posix_clock.hpp"

namespace auv::hal {
namespace {

std::uint64_t realtimeNowUs() {
  timespec ts{};
  (void)clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000U + static_cast<std::uint64_t>(ts.tv_nsec) / 1000U;
}

timespec toTimespec(std::uint64_t us) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(us / 1000000U);
  ts.tv_nsec = static_cast<long>((us % 1000000U) * 1000U);
  return ts;
}

/// Polls fd for events until deadline_us (CLOCK_MONOTONIC); retries on EINTR. Returns revents,
/// 0 on timeout, -1 on error.
int pollUntil(int fd, short events, std::uint64_t deadline_us) {
  for (;;) {
    const std::uint64_t now = posixMonotonicNowUs();
    const timespec timeout = toTimespec(deadline_us > now ? deadline_us - now : 0U);
    pollfd p{};
    p.fd = fd;
    p.events = events;
    const int r = ppoll(&p, 1, &timeout, nullptr);
    if (r > 0) return p.revents;
    if (r == 0) return 0;
    if (errno != EINTR) return -1;
  }
}

void sleepUntilMonotonicUs(std::uint64_t t_us) {
  const timespec ts = toTimespec(t_us);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

CanOpenStatus classify(int err) {
  switch (err) {
    case EAFNOSUPPORT:
    case EPROTONOSUPPORT:
    case ESOCKTNOSUPPORT:
      return CanOpenStatus::NotSupported;
    case ENODEV:
    case ENXIO:
      return CanOpenStatus::NoSuchInterface;
    case EPERM:
    case EACCES:
      return CanOpenStatus::PermissionDenied;
    default:
      return CanOpenStatus::SocketError;
  }
}

template <class T>
bool setOpt(int fd, int level, int name, const T& value) {
  return setsockopt(fd, level, name, &value, static_cast<socklen_t>(sizeof value)) == 0;
}

}  // namespace

const char* toString(CanOpenStatus status) noexcept {
  switch (status) {
    case CanOpenStatus::Ok: return "ok";
    case CanOpenStatus::AlreadyOpen: return "already open";
    case CanOpenStatus::InvalidName: return "invalid interface name";
    case CanOpenStatus::NotSupported: return "CAN not supported by this kernel";
    case CanOpenStatus::NoSuchInterface: return "no such CAN interface";
    case CanOpenStatus::PermissionDenied: return "permission denied";
    case CanOpenStatus::SocketError: return "socket error";
  }
  return "?";
}

SocketCanBus::~SocketCanBus() { close(); }

CanOpenResult SocketCanBus::open(const char* ifname) noexcept {
  if (fd_ >= 0) return {CanOpenStatus::AlreadyOpen, 0, "open"};
  if (ifname == nullptr || ifname[0] == '\0' || std::strlen(ifname) >= IFNAMSIZ) {
    return {CanOpenStatus::InvalidName, EINVAL, "name"};
  }
  const int fd = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    const int err = errno;
    return {classify(err), err, "socket"};
  }
  auto fail = [fd](const char* step) {
    const int err = errno;
    (void)::close(fd);
    // ENODEV from SIOCGIFINDEX, or EINVAL-ish errors from binding a non-CAN interface.
    return CanOpenResult{classify(err), err, step};
  };
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, ifname, std::strlen(ifname) + 1U);
  if (ioctl(fd, SIOCGIFINDEX, &ifr) < 0) return fail("SIOCGIFINDEX");
  const can_err_mask_t err_mask = CAN_ERR_MASK;
  if (!setOpt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, err_mask)) return fail("CAN_RAW_ERR_FILTER");
  const int one = 1;
  if (!setOpt(fd, SOL_SOCKET, SO_TIMESTAMPNS, one)) return fail("SO_TIMESTAMPNS");
  if (!setOpt(fd, SOL_SOCKET, SO_RXQ_OVFL, one)) return fail("SO_RXQ_OVFL");
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (bind(fd, reinterpret_cast<const sockaddr*>(&addr), static_cast<socklen_t>(sizeof addr)) < 0) {
    return fail("bind");
  }
  fd_ = fd;
  last_errno_ = 0;
  backoff_us_ = 0;
  backoff_until_us_ = 0;
  stats_ = CanBusStats{};
  return {CanOpenStatus::Ok, 0, ""};
}

void SocketCanBus::close() noexcept {
  if (fd_ >= 0) {
    (void)::close(fd_);
    fd_ = -1;
  }
}

PushResult SocketCanBus::push(std::uint64_t deadline_us, const CanFrame& frame) noexcept {
  if (fd_ < 0) return PushResult::NotOpen;
  if (!canFrameValid(frame)) return PushResult::InvalidFrame;
  const std::uint64_t now = posixMonotonicNowUs();
  if (now > deadline_us) return PushResult::DeadlinePassed;
  can_frame cf{};
  cf.can_id = frame.id;
  if ((frame.flags & kCanFlagExtended) != 0U) cf.can_id |= CAN_EFF_FLAG;
  if ((frame.flags & kCanFlagRemote) != 0U) cf.can_id |= CAN_RTR_FLAG;
  cf.len = frame.len;
  std::memcpy(cf.data, frame.data, frame.len);
  const ssize_t n = send(fd_, &cf, sizeof cf, MSG_DONTWAIT);
  if (n == static_cast<ssize_t>(sizeof cf)) {
    ++stats_.tx_frames;
    backoff_us_ = 0;
    backoff_until_us_ = 0;
    return PushResult::Accepted;
  }
  const int err = n < 0 ? errno : EIO;
  if (err == ENOBUFS || err == EAGAIN || err == EWOULDBLOCK || err == EINTR) {
    ++stats_.tx_would_block;
    backoff_us_ = backoff_us_ == 0U ? kBackoffMinUs : (backoff_us_ >= kBackoffMaxUs / 2U ? kBackoffMaxUs : 2U * backoff_us_);
    backoff_until_us_ = now + backoff_us_;
    return PushResult::WouldBlock;
  }
  last_errno_ = err;
  return PushResult::IoError;
}

PopResult SocketCanBus::pop(CanFrame& out) noexcept {
  if (fd_ < 0) return PopResult::NotOpen;
  can_frame cf{};
  iovec iov{};
  iov.iov_base = &cf;
  iov.iov_len = sizeof cf;
  alignas(cmsghdr) unsigned char control[CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t))] = {};
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = recvmsg(fd_, &msg, MSG_DONTWAIT);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return PopResult::Empty;
    last_errno_ = errno;
    return PopResult::IoError;
  }
  if (n != static_cast<ssize_t>(sizeof cf)) {
    last_errno_ = EMSGSIZE;  // a CAN FD frame or a truncated read: not ours
    return PopResult::IoError;
  }
  std::uint64_t stamp_rt_us = 0;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SO_TIMESTAMPNS) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      stamp_rt_us = static_cast<std::uint64_t>(ts.tv_sec) * 1000000U + static_cast<std::uint64_t>(ts.tv_nsec) / 1000U;
    } else if (c->cmsg_type == SO_RXQ_OVFL) {
      std::uint32_t dropped = 0;
      std::memcpy(&dropped, CMSG_DATA(c), sizeof dropped);
      stats_.rx_dropped = dropped;  // the kernel's cumulative count for this socket
    }
  }
  const std::uint64_t mono_now = posixMonotonicNowUs();
  // The kernel stamps with CLOCK_REALTIME; shift by the current offset to CLOCK_MONOTONIC. A
  // step of the wall clock between reception and pop() shifts the stamp: clamp to now.
  std::uint64_t stamp = mono_now;
  if (stamp_rt_us != 0U) {
    const std::uint64_t rt_now = realtimeNowUs();
    const std::uint64_t age = rt_now > stamp_rt_us ? rt_now - stamp_rt_us : 0U;
    stamp = age < mono_now ? mono_now - age : 0U;
  }
  out = CanFrame{};
  out.timestamp_us = stamp;
  out.len = cf.len <= kCanMaxLen ? cf.len : static_cast<std::uint8_t>(kCanMaxLen);
  std::memcpy(out.data, cf.data, out.len);
  if ((cf.can_id & CAN_ERR_FLAG) != 0U) {
    out.flags = kCanFlagError;
    out.id = cf.can_id & CAN_ERR_MASK;
    ++stats_.error_frames;
  } else if ((cf.can_id & CAN_EFF_FLAG) != 0U) {
    out.flags = kCanFlagExtended;
    out.id = cf.can_id & CAN_EFF_MASK;
  } else {
    out.id = cf.can_id & CAN_SFF_MASK;
  }
  if ((cf.can_id & CAN_RTR_FLAG) != 0U) out.flags = static_cast<std::uint8_t>(out.flags | kCanFlagRemote);
  ++stats_.rx_frames;
  return PopResult::Received;
}

FilterResult SocketCanBus::setFilters(const CanFilter* filters, std::size_t n) noexcept {
  if (fd_ < 0) return FilterResult::NotOpen;
  if (n > kMaxCanFilters) return FilterResult::TooMany;
  can_filter kf[kMaxCanFilters] = {};
  for (std::size_t i = 0; i < n; ++i) {
    // EFF and RTR bits in the mask: a filter matches only data frames of its id kind.
    if (filters[i].extended) {
      kf[i].can_id = (filters[i].id & CAN_EFF_MASK) | CAN_EFF_FLAG;
      kf[i].can_mask = (filters[i].mask & CAN_EFF_MASK) | CAN_EFF_FLAG | CAN_RTR_FLAG;
    } else {
      kf[i].can_id = filters[i].id & CAN_SFF_MASK;
      kf[i].can_mask = (filters[i].mask & CAN_SFF_MASK) | CAN_EFF_FLAG | CAN_RTR_FLAG;
    }
  }
  const int r = setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, n == 0U ? nullptr : kf,
                           static_cast<socklen_t>(n * sizeof(can_filter)));
  if (r < 0) {
    last_errno_ = errno;
    return FilterResult::IoError;
  }
  return FilterResult::Ok;
}

bool SocketCanBus::waitReadable(std::uint64_t deadline_us) noexcept {
  if (fd_ < 0) return false;
  const int ev = pollUntil(fd_, POLLIN, deadline_us);
  if (ev < 0) {
    last_errno_ = errno;
    return false;
  }
  return (ev & (POLLIN | POLLERR)) != 0;
}

bool SocketCanBus::waitWritable(std::uint64_t deadline_us) noexcept {
  if (fd_ < 0) return false;
  // POLLOUT reports socket buffer space, not room in the interface queue that ENOBUFS is about:
  // sleep the back-off first so that a retry loop cannot spin.
  if (backoff_until_us_ > posixMonotonicNowUs()) {
    if (backoff_until_us_ > deadline_us) {
      sleepUntilMonotonicUs(deadline_us);
      return false;
    }
    sleepUntilMonotonicUs(backoff_until_us_);
  }
  const int ev = pollUntil(fd_, POLLOUT, deadline_us);
  if (ev < 0) {
    last_errno_ = errno;
    return false;
  }
  return (ev & POLLOUT) != 0;
}

}  // namespace auv::hal
