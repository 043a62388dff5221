// SPDX-License-Identifier: Apache-2.0
// auv-check-heap-malloc: must NOT link (no heap on the target); built only by its CTest check.
#include <cstdlib>

#include "auv/hal/board.hpp"

int main() {
  auv::hal::boardInit();
  void* p = std::malloc(16);
  return p != nullptr ? 0 : 1;
}
