// Compiles the control task for every scalar under the firmware warning set.
#include "auv/app/control_task.hpp"

namespace auv::app {
template class ControlTask<double>;
template class ControlTask<float>;
}  // namespace auv::app
