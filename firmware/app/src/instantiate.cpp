// SPDX-License-Identifier: Apache-2.0
// Compiles the control task for every scalar under the firmware warning set.
#include "auv/app/control_task.hpp"
#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"

namespace auv::app {
template class ControlTask<double>;
template class ControlTask<float>;
template class ControlTask<Q16_16>;

static_assert(sizeof(void*) != 4 || (sizeof(ControlTask<float>) <= kControlTaskBudgetBytes &&
                                     sizeof(ControlTask<Q16_16>) <= kControlTaskBudgetBytes),
              "the task's hot state outgrew its RAM budget (kControlTaskBudgetBytes)");
}  // namespace auv::app
