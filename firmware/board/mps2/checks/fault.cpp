// SPDX-License-Identifier: Apache-2.0
// auv-check-fault: executes a permanently undefined instruction; the HardFault handler must
// report it and exit with kExitFault.
#include "auv/hal/board.hpp"
#include "auv/hal/console.hpp"

int main() {
  auv::hal::boardInit();
  auv::hal::consolePrint("auv-check-fault: executing udf\n");
  __asm volatile("udf #0");
  auv::hal::consolePrint("auv-check-fault: still running\n");
  return 0;
}
