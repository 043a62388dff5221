// SPDX-License-Identifier: Apache-2.0
// The hal board interface for host builds of the target images' sources (the self-test's host
// reference): console on stdout, no cycle counter, exit through std::exit, contract violations
// abort. Only what auv/hal/board.hpp, console.hpp and cycle_counter.hpp declare.
#include <cstdio>
#include <cstdlib>

#include "auv/core/config.hpp"
#include "auv/hal/board.hpp"
#include "auv/hal/console.hpp"
#include "auv/hal/cycle_counter.hpp"

namespace auv {
void auvAssertFailed(const char* file, int line, const char* expr) noexcept {
  std::fprintf(stderr, "*** AUV_ASSERT failed %s:%d: %s\n", file, line, expr);
  std::exit(hal::kExitAssert);
}
}  // namespace auv

namespace auv::hal {

void consoleWrite(const char* data, std::size_t size) noexcept {
  if (size != 0) std::fwrite(data, 1, size, stdout);
}
void consolePrint(const char* text) noexcept {
  if (text != nullptr) std::fputs(text, stdout);
}
void consoleWriteDec(std::int64_t value) noexcept { std::printf("%lld", static_cast<long long>(value)); }
void consoleWriteHex(std::uint32_t value) noexcept { std::printf("0x%08x", value); }

std::uint32_t cycleCounterNow() noexcept { return 0; }
std::uint32_t cycleCounterHz() noexcept { return 1; }

void boardInit() noexcept {}
const char* boardName() noexcept { return "host"; }
void boardExit(int code) noexcept {
  std::fflush(stdout);
  std::exit(code);
}
std::uint32_t boardStackUsedBytes() noexcept { return 0; }
std::uint32_t boardStackSizeBytes() noexcept { return 0; }

}  // namespace auv::hal

extern "C" void auv_bench_mark_begin() noexcept {}
extern "C" void auv_bench_mark_end() noexcept {}
