// SPDX-License-Identifier: Apache-2.0
// Compiles the control task for every scalar under the firmware warning set.
#include "auv/app/control_task.hpp"
#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"

namespace auv::app {
template class ControlTask<double>;
template class ControlTask<float>;
template class ControlTask<Q16_16>;
}  // namespace auv::app
