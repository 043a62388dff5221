// SPDX-License-Identifier: Apache-2.0
// Compiles the parameter server for every scalar under the firmware warning set.
#include "auv/app/param_server.hpp"
#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"

namespace auv::app {
template class ParamServer<double>;
template class ParamServer<float>;
template class ParamServer<Q16_16>;
}  // namespace auv::app
