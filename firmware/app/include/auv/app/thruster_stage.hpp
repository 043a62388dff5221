// SPDX-License-Identifier: Apache-2.0
// The thruster stage of a control step: the allocator (tau to one force per thruster, scaled
// down along tau when a thruster saturates), each thruster's command curve, the bus's int16
// quantisation, and the thrust that the quantised commands really give (what the observers
// are told was applied).
//
// Contract:
//   * configure() builds everything from a configuration's thruster layout and thrust curve;
//     false for a bad layout or curve (allocation.hpp, thrust_curve.hpp), and then the stage
//     must not be used for a step: its caller stays Stopped. On success the stage is constant
//     until the next configure(), so it lives in the task's cold storage (task_store.hpp)
//     and a step reads it through a reference.
//   * quantise(): force_n in N per thruster (after allocation, so |force| <= its limit) to the
//     commands cmd.cmd[0..kNumThrusters) in [kThrusterRawMin, kThrusterRawMax] (the other
//     fields of cmd are the caller's), and applied(i), the
//     force the command gives (N). A non-finite force gives the command 0. The identity curve
//     (the paper's ideal thruster) is the exact linear map f 8192 / max_force, in T's own
//     arithmetic; any other curve goes through ThrustCurve::command() and thrust().
//
// No heap, no exceptions. quantise() is O(kNumThrusters); configure() is the allocator's
// start-up Gauss-Jordan elimination.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "auv/app/scalar_io.hpp"
#include "auv/core/allocation.hpp"
#include "auv/core/protocol.hpp"
#include "auv/core/scalar.hpp"
#include "auv/core/thrust_curve.hpp"
#include "auv/core/vehicle.hpp"

namespace auv::app {

template <class T>
class ThrusterStage {
 public:
  using Allocator = ThrustAllocator<T, kNumThrusters>;
  using Forces = typename Allocator::Forces;

  /// Builds the allocator, the curve and the per-thruster scales. See the file comment.
  bool configure(const ThrusterSpec<T> (&thrusters)[kNumThrusters], const ThrustCurveSpec<T>& curve) {
    if (alloc_.configure(thrusters) != AllocStatus::kOk) return false;
    if (curve_.configure(curve) != ThrustCurveError::kOk) return false;
    for (std::size_t i = 0; i < kNumThrusters; ++i) {
      const T f = thrusters[i].max_force_n;
      max_force_n_[i] = f;
      to_raw_[i] = T(8192) / f;
      from_raw_[i] = f / T(8192);
      inv_max_[i] = T(1) / f;
    }
    return true;
  }

  /// The allocator's forces for tau (ThrustAllocator::allocateForces).
  bool allocate(const Vec5<T>& tau, typename Allocator::Result& out) const {
    return alloc_.allocateForces(tau, out);
  }

  /// Commands and applied forces of force_n; true if the curve clamped a command. See the file
  /// comment. applied may be force_n itself: each thruster's force is read before its applied
  /// force is written.
  bool quantise(const Forces& force_n, proto::ThrusterCommandRaw& cmd, Forces& applied) const {
    using Io = ScalarIo<T>;
    // Rounded to the int32 range, then clamped by saturateCommand() (one SSAT on the targets);
    // its int32 result gives the applied force without an int16 round trip (a sign extension).
    constexpr std::int32_t kWideMin = std::numeric_limits<std::int32_t>::min();
    constexpr std::int32_t kWideMax = std::numeric_limits<std::int32_t>::max();
    if (curve_.identity()) {
      for (std::size_t i = 0; i < kNumThrusters; ++i) {
        const auto k = Eigen::Index(i);
        const std::int32_t raw =
            proto::saturateCommand(Io::roundClamp(force_n(k) * to_raw_[i], kWideMin, kWideMax));
        cmd.cmd[i] = static_cast<std::int16_t>(raw);
        applied(k) = Io::timesInt(raw, from_raw_[i]);
      }
      return false;
    }
    bool curve_clamped = false;
    for (std::size_t i = 0; i < kNumThrusters; ++i) {
      const auto k = Eigen::Index(i);
      bool clamped = false;
      const T u = curve_.command(force_n(k) * inv_max_[i], clamped);
      curve_clamped = curve_clamped || clamped;
      const std::int32_t raw =
          proto::saturateCommand(Io::roundClamp(u * sc<T>(1.0 / proto::kThrusterLsb), kWideMin, kWideMax));
      cmd.cmd[i] = static_cast<std::int16_t>(raw);
      // What that command really gives once quantised: the observers' applied thrust.
      applied(k) = curve_.thrust(Io::timesInt(raw, sc<T>(proto::kThrusterLsb))) * max_force_n_[i];
    }
    return curve_clamped;
  }

  /// The generalised force that forces f produce, written into out (ThrustAllocator::producedInto).
  void producedInto(const Forces& f, Vec5<T>& out) const { alloc_.producedInto(f, out); }

  const Allocator& allocator() const { return alloc_; }
  const ThrustCurve<T>& curve() const { return curve_; }

 private:
  Allocator alloc_;
  ThrustCurve<T> curve_;
  T to_raw_[kNumThrusters]{};       ///< 8192 / max_force_n: the identity curve's command scale
  T from_raw_[kNumThrusters]{};     ///< max_force_n / 8192: its inverse
  T inv_max_[kNumThrusters]{};      ///< 1 / max_force_n: the force as a fraction for the curve
  T max_force_n_[kNumThrusters]{};  ///< the curve's thrust back to N
};

}  // namespace auv::app
