// SPDX-License-Identifier: Apache-2.0
// An ICanBus that forwards every call to another port; a host-side wrapper derives from it and
// overrides only what it changes (a tap on push, deadlines moved onto another clock, ...).
#pragma once

#include "auv/hal/can.hpp"

namespace auv::sim {

class ForwardingCanBus : public hal::ICanBus {
 public:
  explicit ForwardingCanBus(hal::ICanBus& inner) : inner_(inner) {}

  hal::PushResult push(std::uint64_t deadline_us, const CanFrame& f) noexcept override {
    return inner_.push(deadline_us, f);
  }
  hal::PopResult pop(CanFrame& out) noexcept override { return inner_.pop(out); }
  hal::FilterResult setFilters(const hal::CanFilter* f, std::size_t n) noexcept override {
    return inner_.setFilters(f, n);
  }
  bool waitReadable(std::uint64_t d) noexcept override { return inner_.waitReadable(d); }
  bool waitWritable(std::uint64_t d) noexcept override { return inner_.waitWritable(d); }
  hal::CanBusStats stats() const noexcept override { return inner_.stats(); }

 protected:
  ~ForwardingCanBus() = default;
  hal::ICanBus& inner() { return inner_; }

 private:
  hal::ICanBus& inner_;
};

}  // namespace auv::sim
