// SPDX-License-Identifier: Apache-2.0
// One CAN controller (or socket), in the shape of libcyphal's transport::can::IMedia: non-blocking
// push and pop of the project's one frame type, acceptance filters, and waits bounded by
// absolute deadlines on the port's monotonic clock (IMonotonicClock::nowUs()).
//
// Contract for every port:
//   - push() and pop() never block. WouldBlock / Empty mean "try again later"; they are not
//     errors, and nothing was queued or taken.
//   - waitReadable() / waitWritable() block at most until their deadline (ports without a way
//     to wait, such as the in-memory bus, return at once).
//   - Error frames (bus errors, controller state changes) are delivered by pop() with
//     kCanFlagError set, whatever the filters; the id then carries the port's error class bits.
//   - Frames are copied; the interface keeps no reference to the caller's storage.
// Ports are not thread-safe: one owner calls them.
#pragma once

#include <cstddef>
#include <cstdint>

#include "auv/core/can_frame.hpp"

namespace auv::hal {

/// Acceptance filter. A data frame passes when its id kind (standard / extended) equals
/// `extended` and (frame.id & mask) == (id & mask). Remote frames never pass a filter list.
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
  bool extended = false;
};

inline constexpr std::size_t kMaxCanFilters = 16;

enum class PushResult : std::uint8_t {
  Accepted,        ///< queued for transmission
  WouldBlock,      ///< transmit queue full: try again later (after waitWritable())
  DeadlinePassed,  ///< nowUs() was already past the deadline: not queued
  InvalidFrame,    ///< len > 8, id out of range for its kind, or the error flag set
  NotOpen,         ///< the port is not open
  IoError,         ///< the port failed (see the port's lastErrno() where it has one)
};

enum class PopResult : std::uint8_t {
  Received,  ///< out holds a frame
  Empty,     ///< nothing received: out untouched
  NotOpen,
  IoError,
};

enum class FilterResult : std::uint8_t {
  Ok,
  TooMany,  ///< more than kMaxCanFilters: the previous filters stay
  NotOpen,
  IoError,
};

/// Counters since the port was opened; they wrap at 2^32.
struct CanBusStats {
  std::uint32_t tx_frames = 0;
  std::uint32_t rx_frames = 0;
  std::uint32_t rx_dropped = 0;     ///< receive overflows (frames lost before pop())
  std::uint32_t tx_would_block = 0;
  std::uint32_t error_frames = 0;
};

class ICanBus {
 public:
  ICanBus(const ICanBus&) = delete;
  ICanBus& operator=(const ICanBus&) = delete;
  ICanBus(ICanBus&&) = delete;
  ICanBus& operator=(ICanBus&&) = delete;

  /// Queues one frame for transmission unless the deadline has passed. Never blocks.
  /// Ports cannot recall a frame once queued: the deadline is checked on entry only.
  [[nodiscard]] virtual PushResult push(std::uint64_t deadline_us, const CanFrame& frame) noexcept = 0;

  /// Takes the oldest received frame that passed the filters (timestamp_us set where the port
  /// can, else 0). Never blocks.
  [[nodiscard]] virtual PopResult pop(CanFrame& out) noexcept = 0;

  /// Replaces the acceptance filters. n == 0: no data frame passes (error frames still do).
  /// A port starts accepting every frame. filters may be null when n == 0.
  [[nodiscard]] virtual FilterResult setFilters(const CanFilter* filters, std::size_t n) noexcept = 0;

  /// Blocks until a frame can be popped or deadline_us passes. True if pop() will find a frame
  /// (or an error to report).
  [[nodiscard]] virtual bool waitReadable(std::uint64_t deadline_us) noexcept = 0;

  /// Blocks until push() is worth retrying or deadline_us passes. True if it is. After a
  /// WouldBlock this waits at least the port's back-off, so a retry loop cannot spin.
  [[nodiscard]] virtual bool waitWritable(std::uint64_t deadline_us) noexcept = 0;

  [[nodiscard]] virtual CanBusStats stats() const noexcept = 0;

 protected:
  ICanBus() = default;
  ~ICanBus() = default;
};

/// True if a frame passes one of the filters under the rules above (helper for ports that
/// filter in software). Error frames always pass.
[[nodiscard]] constexpr bool canFilterAccepts(const CanFilter* filters, std::size_t n, const CanFrame& f) {
  if ((f.flags & kCanFlagError) != 0U) return true;
  if ((f.flags & kCanFlagRemote) != 0U) return false;
  const bool ext = (f.flags & kCanFlagExtended) != 0U;
  for (std::size_t i = 0; i < n; ++i) {
    if (filters[i].extended == ext && ((f.id ^ filters[i].id) & filters[i].mask) == 0U) return true;
  }
  return false;
}

/// True if a frame may be sent: len <= 8, id within its kind, no error flag.
[[nodiscard]] constexpr bool canFrameValid(const CanFrame& f) {
  if (f.len > kCanMaxLen || (f.flags & kCanFlagError) != 0U) return false;
  return (f.flags & kCanFlagExtended) != 0U ? f.id <= kCanExtIdMask : f.id <= kCanStdIdMask;
}

/// Pushes, waiting for the port between attempts, until accepted or the deadline passes.
/// Returns the last result; a queue that stayed full until the deadline is WouldBlock, whether
/// the deadline passed in the wait or just before the next attempt (DeadlinePassed is returned
/// only when the deadline had passed before the first attempt). Blocks at most until
/// deadline_us.
[[nodiscard]] inline PushResult pushUntil(ICanBus& bus, std::uint64_t deadline_us, const CanFrame& frame) noexcept {
  bool blocked = false;
  for (;;) {
    const PushResult r = bus.push(deadline_us, frame);
    if (r == PushResult::DeadlinePassed && blocked) return PushResult::WouldBlock;
    if (r != PushResult::WouldBlock) return r;
    blocked = true;
    if (!bus.waitWritable(deadline_us)) return r;
  }
}

}  // namespace auv::hal
