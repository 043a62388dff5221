// SPDX-License-Identifier: Apache-2.0
// An in-memory CAN bus: kEndpoints ICanBus endpoints wired like one bus. A frame pushed on one
// endpoint is delivered to every other endpoint whose filters accept it (never back to the
// sender), into that endpoint's fixed-capacity receive ring; a full ring drops the frame and
// counts it in that endpoint's stats().rx_dropped (as a CAN controller's FIFO overrun would). No
// heap: all storage is inside the object, sized by the template parameters.
//
// Timing: with a clock, push() refuses frames whose deadline has passed and stamps delivered
// frames with nowUs(); without one (nullptr), deadlines are not checked and timestamps are 0.
// waitReadable()/waitWritable() never block: they report the state.
//
// Delivery: with kTxDepth == 0 (the default) push() delivers at once, so a frame pushed is
// ready to pop on return. With kTxDepth > 0 each endpoint has a transmit FIFO of that many
// frames, as a CAN controller has: push() only copies the frame into it (WouldBlock when it is
// full) and transfer() does the wire's work, delivering every queued frame endpoint by endpoint,
// each endpoint's in push order (no arbitration by id), stamped with the clock at transfer().
// The benchmark uses it so that the step it measures does what an MCU's step does: the MCU
// fills a mailbox, and the bus, not the MCU, carries the frame to the receivers.
//
// Fault injection for tests (not part of ICanBus): setTxBlocked() makes push() return
// WouldBlock; injectErrorFrame() queues an error frame on one endpoint.
#pragma once

#include <cstddef>
#include <cstdint>

#include "auv/core/can_frame.hpp"
#include "auv/hal/can.hpp"
#include "auv/hal/clock.hpp"

namespace auv::hal {

template <std::size_t kEndpoints, std::size_t kQueueDepth, std::size_t kTxDepth = 0>
class MemoryCanBus {
  static_assert(kEndpoints >= 2, "a bus needs at least two endpoints");
  static_assert(kQueueDepth >= 1, "receive rings need at least one slot");
  static_assert(kTxDepth <= 255, "a transmit FIFO holds at most 255 frames");

 public:
  class Endpoint final : public ICanBus {
   public:
    Endpoint() noexcept = default;
    ~Endpoint() = default;

    [[nodiscard]] PushResult push(std::uint64_t deadline_us, const CanFrame& frame) noexcept override {
      if (!canFrameValid(frame)) return PushResult::InvalidFrame;
      // One clock read serves both the deadline and, when delivery is immediate, the receive
      // timestamp (with a transmit FIFO, transfer() stamps the frames).
      const std::uint64_t now_us = bus_->clock_ != nullptr ? bus_->clock_->nowUs() : 0U;
      if (bus_->clock_ != nullptr && now_us > deadline_us) return PushResult::DeadlinePassed;
      if (tx_blocked_) {
        ++stats_.tx_would_block;
        return PushResult::WouldBlock;
      }
      if constexpr (kTxDepth == 0) {
        ++stats_.tx_frames;
        bus_->deliver(*this, frame, now_us);
      } else {
        if (tx_count_ == kTxDepth) {
          ++stats_.tx_would_block;
          return PushResult::WouldBlock;
        }
        tx_[tx_count_++] = frame;
        ++stats_.tx_frames;
      }
      return PushResult::Accepted;
    }

    [[nodiscard]] PopResult pop(CanFrame& out) noexcept override {
      if (count_ == 0U) return PopResult::Empty;
      out = ring_[head_];
      head_ = (head_ + 1U) % kQueueDepth;
      --count_;
      return PopResult::Received;
    }

    [[nodiscard]] FilterResult setFilters(const CanFilter* filters, std::size_t n) noexcept override {
      if (n > kMaxCanFilters) return FilterResult::TooMany;
      for (std::size_t i = 0; i < n; ++i) filters_[i] = filters[i];
      n_filters_ = n;
      accept_all_ = false;
      return FilterResult::Ok;
    }

    [[nodiscard]] bool waitReadable(std::uint64_t /*deadline_us*/) noexcept override { return count_ != 0U; }
    [[nodiscard]] bool waitWritable(std::uint64_t /*deadline_us*/) noexcept override {
      return !tx_blocked_ && (kTxDepth == 0 || tx_count_ < kTxDepth);
    }
    [[nodiscard]] CanBusStats stats() const noexcept override { return stats_; }

    /// Frames waiting in the receive ring.
    [[nodiscard]] std::size_t pending() const noexcept { return count_; }
    /// Frames pushed and not yet carried by transfer() (always 0 when kTxDepth == 0).
    [[nodiscard]] std::size_t pendingTx() const noexcept { return tx_count_; }
    void setTxBlocked(bool blocked) noexcept { tx_blocked_ = blocked; }
    /// Queues an error frame (kCanFlagError, id = error_class) on this endpoint.
    void injectErrorFrame(std::uint32_t error_class) noexcept {
      CanFrame f;
      f.id = error_class;
      f.flags = kCanFlagError;
      f.len = 8;
      ++stats_.error_frames;
      enqueue(f, 0U);
    }

   private:
    friend class MemoryCanBus;

    bool accepts(const CanFrame& f) const noexcept {
      return accept_all_ || canFilterAccepts(filters_, n_filters_, f);
    }
    /// Writes f straight into its slot with the given timestamp (no copy on the way).
    void enqueue(const CanFrame& f, std::uint64_t timestamp_us) noexcept {
      if (count_ == kQueueDepth) {
        ++stats_.rx_dropped;
        return;
      }
      CanFrame& slot = ring_[(head_ + count_) % kQueueDepth];
      slot = f;
      slot.timestamp_us = timestamp_us;
      ++count_;
      ++stats_.rx_frames;
    }

    MemoryCanBus* bus_ = nullptr;
    CanFrame ring_[kQueueDepth]{};
    std::size_t head_ = 0;
    std::size_t count_ = 0;
    CanFilter filters_[kMaxCanFilters]{};
    std::size_t n_filters_ = 0;
    bool accept_all_ = true;
    bool tx_blocked_ = false;
    std::uint8_t tx_count_ = 0;
    CanBusStats stats_{};
    CanFrame tx_[kTxDepth == 0 ? 1 : kTxDepth]{};  // one unused slot when delivery is immediate
  };

  /// clock: for deadlines and receive timestamps; may be null. Must outlive the bus.
  explicit MemoryCanBus(const IMonotonicClock* clock = nullptr) noexcept : clock_(clock) {
    for (Endpoint& e : endpoints_) e.bus_ = this;
  }
  ~MemoryCanBus() = default;
  MemoryCanBus(const MemoryCanBus&) = delete;
  MemoryCanBus& operator=(const MemoryCanBus&) = delete;
  MemoryCanBus(MemoryCanBus&&) = delete;
  MemoryCanBus& operator=(MemoryCanBus&&) = delete;

  /// Endpoint i, 0 <= i < kEndpoints (an index out of range gives the last endpoint).
  [[nodiscard]] Endpoint& endpoint(std::size_t i) noexcept {
    return endpoints_[i < kEndpoints ? i : kEndpoints - 1U];
  }
  static constexpr std::size_t endpointCount() { return kEndpoints; }
  static constexpr std::size_t queueDepth() { return kQueueDepth; }
  static constexpr std::size_t txDepth() { return kTxDepth; }

  /// The wire: delivers every frame queued by push() (kTxDepth > 0) to the other endpoints'
  /// receive rings, endpoint 0's first, and empties the transmit FIFOs. A no-op when delivery
  /// is immediate.
  void transfer() noexcept {
    if constexpr (kTxDepth != 0) {
      const std::uint64_t now_us = clock_ != nullptr ? clock_->nowUs() : 0U;
      for (Endpoint& from : endpoints_) {
        for (std::size_t i = 0; i < from.tx_count_; ++i) deliver(from, from.tx_[i], now_us);
        from.tx_count_ = 0;
      }
    }
  }

 private:
  void deliver(const Endpoint& from, const CanFrame& f, std::uint64_t now_us) noexcept {
    for (Endpoint& e : endpoints_) {
      if (&e != &from && e.accepts(f)) e.enqueue(f, now_us);
    }
  }

  const IMonotonicClock* clock_;
  Endpoint endpoints_[kEndpoints];
};

}  // namespace auv::hal
