// SPDX-License-Identifier: Apache-2.0
// auv-check-double: links, but tools/check-image.sh must reject it (soft-double helpers);
// built only by its CTest check.
#include "auv/hal/board.hpp"

volatile double g_x = 1.5;

int main() {
  auv::hal::boardInit();
  const double y = g_x * 3.0;
  return y > 4.0 ? 0 : 1;
}
