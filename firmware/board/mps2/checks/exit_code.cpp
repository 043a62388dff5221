// SPDX-License-Identifier: Apache-2.0
// auv-check-exit42: returns 42 from main, to prove the exit code reaches QEMU's exit status.
#include "auv/hal/board.hpp"
#include "auv/hal/console.hpp"

int main() {
  auv::hal::boardInit();
  auv::hal::consolePrint("auv-check-exit42: returning 42\n");
  return 42;
}
