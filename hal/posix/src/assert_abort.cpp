// SPDX-License-Identifier: Apache-2.0
// The contract-violation hook for host programs: report and stop. (Tests have their own, which
// fails the running test; firmware images have theirs, which goes fail-safe.)
#include <cstdio>
#include <cstdlib>

#include "auv/core/config.hpp"

namespace auv {
void auvAssertFailed(const char* file, int line, const char* expr) noexcept {
  std::fprintf(stderr, "%s:%d: contract violated: %s\n", file, line, expr);
  std::abort();
}
}  // namespace auv
