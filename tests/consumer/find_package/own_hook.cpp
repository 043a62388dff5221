// SPDX-License-Identifier: Apache-2.0
// This consumer brings its own contract-violation hook instead of auv::assert_abort.
#include <cstdio>
#include <cstdlib>

#include "auv/core/config.hpp"

void auv::auvAssertFailed(const char* file, int line, const char* expr) noexcept {
  std::fprintf(stderr, "consumer: %s:%d: %s\n", file, line, expr);
  std::abort();
}
