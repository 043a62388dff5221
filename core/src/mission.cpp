// SPDX-License-Identifier: Apache-2.0
// Explicit instantiation of the mission model and its reference generator for every scalar the
// project ships, so that each one is compiled under the firmware warning set on every build
// (the M4F and M3 presets included).
#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/core/mission.hpp"

namespace auv::mission {

template class Mission<double>;
template class Mission<float>;
template class Mission<Q16_16>;
template class MissionTrajectory<double>;
template class MissionTrajectory<float>;
template class MissionTrajectory<Q16_16>;
template Verdict validate<double>(const Mission<double>&) noexcept;
template Verdict validate<float>(const Mission<float>&) noexcept;
template Verdict validate<Q16_16>(const Mission<Q16_16>&) noexcept;

}  // namespace auv::mission
