// SPDX-License-Identifier: Apache-2.0
// The vehicle description: thruster layout and limits, as data in one place.
//
// Default: a fully actuated six-thruster layout for the paper's five degrees of freedom
// (x forward, y starboard, z down; metres from the centre of gravity):
//   0, 1  surge, stern, port/starboard (y = -+0.30 m), thrust +x     -> X and yaw N
//   2, 3  sway, bow/stern (x = +-0.60 m), thrust +y                   -> Y and yaw N
//   4, 5  heave, bow/stern (x = +-0.60 m), thrust +z                  -> Z and pitch M
// No thruster produces a roll moment (all sit at z = 0 and the heave pair on the centre line),
// so roll stays passive as the paper assumes.
//
// Limits: the default is "unlimited" (1e6 N, far beyond anything the paper's cases ask) so
// that the paper's figures are unchanged; kRealisticMaxForceN is a typical small-AUV
// thruster (about 100 N), used by the saturation scenario.
#pragma once

#include <cstddef>

#include "auv/core/allocation.hpp"

namespace auv {

inline constexpr std::size_t kNumThrusters = 6;

struct VehicleLimits {
  static constexpr double kUnlimitedMaxForceN = 1.0e6;
  static constexpr double kRealisticMaxForceN = 100.0;
};

/// The default layout with every limit max_force_n (N, > 0), in scalar T. The limit is a T so
/// that no double reaches a target image at run time.
template <class T>
constexpr void defaultThrusterLayout(ThrusterSpec<T> (&out)[kNumThrusters], T max_force_n) {
  const T f = max_force_n;
  const T z = T(0), one = T(1);
  out[0] = {z, sc<T>(-0.30), z, one, z, z, f};
  out[1] = {z, sc<T>(0.30), z, one, z, z, f};
  out[2] = {sc<T>(0.60), z, z, z, one, z, f};
  out[3] = {sc<T>(-0.60), z, z, z, one, z, f};
  out[4] = {sc<T>(0.60), z, z, z, z, one, f};
  out[5] = {sc<T>(-0.60), z, z, z, z, one, f};
}

}  // namespace auv
