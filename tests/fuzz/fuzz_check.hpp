// SPDX-License-Identifier: Apache-2.0
// How a fuzz target reports a broken oracle: one line "FINDING <oracle>: <details>" on stderr,
// then abort(), which libFuzzer turns into a saved reproducer (crash-<sha1>) and a non-zero
// exit. The contract hook auvAssertFailed (sim_host/src/assert_abort.cpp) aborts the same way.
//
// For a campaign that looks past a finding already known, AUV_FUZZ_IGNORE names oracles
// (comma-separated, e.g. AUV_FUZZ_IGNORE=reference-ahead,reference-monotonic) that are then
// reported but do not abort. CTest never sets it.
#pragma once

#include <cstdarg>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace auv::fuzz {

/// True if AUV_FUZZ_IGNORE lists oracle.
inline bool ignored(const char* oracle) {
  const char* list = std::getenv("AUV_FUZZ_IGNORE");
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(oracle);
  for (const char* p = std::strstr(list, oracle); p != nullptr; p = std::strstr(p + 1, oracle)) {
    if ((p == list || p[-1] == ',') && (p[n] == '\0' || p[n] == ',')) return true;
  }
  return false;
}

inline void finding(const char* oracle, const char* fmt, ...) __attribute__((format(printf, 2, 3)));

/// Reports a broken oracle; aborts unless AUV_FUZZ_IGNORE lists it.
inline void finding(const char* oracle, const char* fmt, ...) {
  std::fprintf(stderr, "FINDING %s: ", oracle);
  va_list ap;
  va_start(ap, fmt);
  std::vfprintf(stderr, fmt, ap);
  va_end(ap);
  std::fputc('\n', stderr);
  std::fflush(stderr);
  if (!ignored(oracle)) std::abort();
}

}  // namespace auv::fuzz

/// Checks one oracle; on failure reports it (printf-style details) and aborts.
#define AUV_FUZZ_CHECK(cond, oracle, ...)                 \
  do {                                                    \
    if (!(cond)) ::auv::fuzz::finding(oracle, __VA_ARGS__); \
  } while (0)
