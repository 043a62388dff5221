// SPDX-License-Identifier: Apache-2.0
// Explicit instantiation of the mission model and its reference generator for every scalar the
// project ships, so that each one is compiled under the firmware warning set on every build
// (the M4F and M3 presets included).
#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/core/mission.hpp"
#include "auv/core/mission_transfer.hpp"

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
template Verdict fromRaw<double>(const MissionRaw&, Mission<double>&) noexcept;
template Verdict fromRaw<float>(const MissionRaw&, Mission<float>&) noexcept;
template Verdict fromRaw<Q16_16>(const MissionRaw&, Mission<Q16_16>&) noexcept;
template MissionAck answerMission<double>(const MissionRaw&, std::uint8_t, MissionTrajectory<double>&,
                                             Mission<double>&) noexcept;
template MissionAck answerMission<float>(const MissionRaw&, std::uint8_t, MissionTrajectory<float>&,
                                             Mission<float>&) noexcept;
template MissionAck answerMission<Q16_16>(const MissionRaw&, std::uint8_t, MissionTrajectory<Q16_16>&,
                                             Mission<Q16_16>&) noexcept;
template bool toRaw<double>(const Mission<double>&, MissionRaw&) noexcept;
template bool toRaw<float>(const Mission<float>&, MissionRaw&) noexcept;

}  // namespace auv::mission
