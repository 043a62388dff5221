// SPDX-License-Identifier: Apache-2.0
// Explicit instantiation of the core for every scalar the project ships, so that each one is
// compiled under the firmware warning set on every build.
#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/core/paper_params.hpp"
#include "auv/core/vehicle.hpp"

namespace auv {

template class Leso<double>;
template class Leso<float>;
template class NtsmLaw<double>;
template class NtsmLaw<float>;
template class LadrcLaw<double>;
template class LadrcLaw<float>;
template class HeadingUnwrapper<double>;
template class HeadingUnwrapper<float>;
template class HelixTrajectory<double>;
template class HelixTrajectory<float>;
template class TrackingController<double>;
template class TrackingController<float>;
template class ThrustAllocator<double, kNumThrusters>;
template class ThrustAllocator<float, kNumThrusters>;

template class Leso<Q16_16>;
template class NtsmLaw<Q16_16>;
template class LadrcLaw<Q16_16>;
template class HeadingUnwrapper<Q16_16>;
template class HelixTrajectory<Q16_16>;
template class TrackingController<Q16_16>;
template class ThrustAllocator<Q16_16, kNumThrusters>;

}  // namespace auv
