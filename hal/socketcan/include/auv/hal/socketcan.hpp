// SPDX-License-Identifier: Apache-2.0
// ICanBus on Linux SocketCAN (CAN_RAW), for the host builds: the controller process and the
// plant simulator exchange the bus frames over vcan, or over a real adapter.
//
// The socket is non-blocking, bound to one interface, with:
//   - acceptance filters through CAN_RAW_FILTER (data frames only; see CanFilter),
//   - every error class enabled (CAN_RAW_ERR_FILTER = CAN_ERR_MASK): pop() returns them with
//     kCanFlagError and id = the error class bits (linux/can/error.h),
//   - kernel receive timestamps (SO_TIMESTAMPNS), converted to CLOCK_MONOTONIC microseconds, the
//     time base of PosixMonotonicClock; deadlines use the same base,
//   - the receive-overflow counter (SO_RXQ_OVFL) reported as stats().rx_dropped,
//   - local loopback on (the default): other sockets on this host see our frames, ours not.
// A full transmit queue (ENOBUFS, EAGAIN) makes push() return WouldBlock and starts a back-off
// (100 us doubling to 6.4 ms, reset by a successful send) that waitWritable() sleeps through
// before polling for POLLOUT: a push/waitWritable loop never spins.
#pragma once

#include <cstddef>
#include <cstdint>

#include "auv/hal/can.hpp"

namespace auv::hal {

enum class CanOpenStatus : std::uint8_t {
  Ok,
  AlreadyOpen,
  InvalidName,       ///< null, empty, or not shorter than IFNAMSIZ (16)
  NotSupported,      ///< the kernel has no CAN (socket(PF_CAN): EAFNOSUPPORT, EPROTONOSUPPORT)
  NoSuchInterface,   ///< no interface of that name (ENODEV), or it is not a CAN interface
  PermissionDenied,  ///< EPERM / EACCES
  SocketError,       ///< any other failure; see CanOpenResult::error and ::step
};

struct CanOpenResult {
  CanOpenStatus status = CanOpenStatus::Ok;
  int error = 0;             ///< errno of the failing call, 0 on success
  const char* step = "";     ///< the failing call, e.g. "socket", "SIOCGIFINDEX", "bind"
};

[[nodiscard]] const char* toString(CanOpenStatus status) noexcept;

class SocketCanBus final : public ICanBus {
 public:
  static constexpr std::uint32_t kBackoffMinUs = 100;
  static constexpr std::uint32_t kBackoffMaxUs = 6400;

  SocketCanBus() noexcept = default;
  ~SocketCanBus();

  /// Opens and binds a CAN_RAW socket on ifname (e.g. "vcan0"). On failure nothing stays open.
  [[nodiscard]] CanOpenResult open(const char* ifname) noexcept;
  /// Closes the socket (no-op when closed). Every call then returns NotOpen.
  void close() noexcept;
  [[nodiscard]] bool isOpen() const noexcept { return fd_ >= 0; }
  /// The socket, for callers that poll several sources; -1 when closed. Do not read from it.
  [[nodiscard]] int fd() const noexcept { return fd_; }
  /// errno of the last IoError result (0 if none).
  [[nodiscard]] int lastErrno() const noexcept { return last_errno_; }

  [[nodiscard]] PushResult push(std::uint64_t deadline_us, const CanFrame& frame) noexcept override;
  [[nodiscard]] PopResult pop(CanFrame& out) noexcept override;
  [[nodiscard]] FilterResult setFilters(const CanFilter* filters, std::size_t n) noexcept override;
  [[nodiscard]] bool waitReadable(std::uint64_t deadline_us) noexcept override;
  [[nodiscard]] bool waitWritable(std::uint64_t deadline_us) noexcept override;
  [[nodiscard]] CanBusStats stats() const noexcept override { return stats_; }

 private:
  int fd_ = -1;
  int last_errno_ = 0;
  std::uint32_t backoff_us_ = 0;
  std::uint64_t backoff_until_us_ = 0;
  CanBusStats stats_{};
};

}  // namespace auv::hal
