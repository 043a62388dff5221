// SPDX-License-Identifier: Apache-2.0
// Fixed-size vector types of the core and the channel order used everywhere.
#pragma once

#include <cstddef>

#include <Eigen/Core>

namespace auv {

/// The five decoupled channels, in the order of eta = [x y z theta psi] (docs/design.md section 1).
enum Channel : std::size_t { kChX = 0, kChY = 1, kChZ = 2, kChTheta = 3, kChPsi = 4 };
inline constexpr std::size_t kNumChannels = 5;

template <class T>
using Vec5 = Eigen::Matrix<T, 5, 1>;
template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

}  // namespace auv
