// SPDX-License-Identifier: Apache-2.0
// auv-check-heap-new: must NOT link (no operator new on the target); built only by its CTest check.
#include "auv/hal/board.hpp"

// The pointer escapes through a volatile global: otherwise the compiler may elide the allocation.
int* volatile g_escape = nullptr;

int main() {
  auv::hal::boardInit();
  g_escape = new int(3);
  const int v = *g_escape;
  delete g_escape;
  return v - 3;
}
