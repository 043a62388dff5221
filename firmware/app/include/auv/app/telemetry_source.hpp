// SPDX-License-Identifier: Apache-2.0
// What the control task puts into a telemetry set (auv/core/telemetry.hpp) after a step: per
// channel the reference, the observer's z1, z2, z3, the NTSM sliding variable and the applied
// virtual control, converted to the bus's LSBs in the controller's own scalar (double, float or
// Fixed; a Fixed value is scaled in 64-bit integers, so no intermediate overflows).
//
// Contract: call after TrackingController::update()/resume() (and setAppliedThrust(), so U is
// what the thrusters were asked for); ref is the reference that step used. A value outside its
// field is clamped to the field (Z2, Z3, Sigma, U saturate at +-32.767 in their units); a
// non-finite value is sent as 0. Under LADRC the sliding variable is kSigmaNone. No heap.
#pragma once

#include <cstdint>

#include "auv/app/scalar_io.hpp"
#include "auv/core/telemetry.hpp"
#include "auv/core/tracking_controller.hpp"
#include "auv/core/trajectory.hpp"

namespace auv::app {

/// Scale factors: 1 / LSB of telemetry.hpp, as integers (exact in every scalar).
inline constexpr std::int32_t kTlmPositionScale = 10000;  ///< 1 / proto::tlm::kPositionLsb
inline constexpr std::int32_t kTlmSmallScale = 1000;      ///< 1 / kRateLsb, kAccelerationLsb, kSigmaLsb
static_assert(proto::tlm::kPositionLsb * kTlmPositionScale == 1.0, "position scale");
static_assert(proto::tlm::kRateLsb * kTlmSmallScale == 1.0 && proto::tlm::kAccelerationLsb * kTlmSmallScale == 1.0 &&
                  proto::tlm::kSigmaLsb * kTlmSmallScale == 1.0,
              "small-field scale");

template <class T>
proto::tlm::SetRaw telemetrySet(const TrackingController<T>& c, const ReferenceSample<T>& ref,
                                std::uint16_t sample_index) {
  using Io = ScalarIo<T>;
  using proto::tlm::kPositionRawMax;
  using proto::tlm::kSmallRawMax;
  const auto wide = [](T x) { return Io::scaledRound(x, kTlmPositionScale, -kPositionRawMax, kPositionRawMax); };
  const auto small = [](T x) {
    return static_cast<std::int16_t>(Io::scaledRound(x, kTlmSmallScale, -kSmallRawMax, kSmallRawMax));
  };
  proto::tlm::SetRaw s;
  s.sample_index = sample_index;
  for (std::size_t i = 0; i < proto::tlm::kChannels; ++i) {
    const auto k = Eigen::Index(i);
    const LesoState<T>& o = c.observer(i);
    proto::tlm::ChannelRaw& ch = s.ch[i];
    ch.ref = wide(ref.r(k));
    ch.z1 = wide(o.z1());
    ch.z2 = small(o.z2());
    ch.z3 = small(o.z3());
    ch.sigma = c.hasSlidingVariable() ? small(c.slidingVariables()(k)) : proto::tlm::kSigmaNone;
    ch.u = small(c.appliedVirtualControl()(k));
  }
  return s;
}

}  // namespace auv::app
