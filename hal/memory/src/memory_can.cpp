// SPDX-License-Identifier: Apache-2.0
// Compiles the in-memory bus under the firmware warning set for the configurations the project
// uses (controller + plant simulator, a three-node bus with a monitor, and the benchmark's bus
// with transmit FIFOs).
#include "auv/hal/manual_clock.hpp"
#include "auv/hal/memory_can.hpp"

namespace auv::hal {
template class MemoryCanBus<2, 32>;
template class MemoryCanBus<3, 32>;
template class MemoryCanBus<2, 8, 32>;
}  // namespace auv::hal
