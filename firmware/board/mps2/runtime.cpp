// SPDX-License-Identifier: Apache-2.0
// The few C and C++ runtime hooks a heap-less, exception-less image still needs. Each one
// replaces a newlib / libsupc++ default that would pull in stdio, the heap or syscalls.
#include <cstdint>

#include "auv/core/config.hpp"
#include "auv/hal/board.hpp"
#include "auv/hal/console.hpp"

namespace {

[[noreturn]] void reportAndExit(const char* what, const char* file, int line, const char* expr,
                                int code) {
  using namespace auv::hal;
  consolePrint("\n*** ");
  consolePrint(what);
  consolePrint(" ");
  consolePrint(file);
  consolePrint(":");
  consoleWriteDec(line);
  if (expr != nullptr) {
    consolePrint(": ");
    consolePrint(expr);
  }
  consolePrint("\n");
  boardExit(code);
}

}  // namespace

namespace auv {

// Default contract-violation hook of the target images: report and stop with kExitAssert.
// Weak, so that a flight image can link its own fail-safe instead.
__attribute__((weak)) void auvAssertFailed(const char* file, int line,
                                           const char* expr) noexcept {
  reportAndExit("AUV_ASSERT failed", file, line, expr, hal::kExitAssert);
}

}  // namespace auv

extern "C" {

// assert() (also eigen_assert in builds without NDEBUG): newlib's version formats with fiprintf.
[[noreturn]] void __assert_func(const char* file, int line, const char* /*func*/,
                                const char* expr) {
  reportAndExit("assert failed", file, line, expr, auv::hal::kExitAssert);
}

// newlib's abort() raises SIGABRT through the _kill syscall, which this image does not have.
[[noreturn]] void abort() { reportAndExit("abort()", "?", 0, nullptr, auv::hal::kExitFault); }

// A pure virtual called during construction or destruction.
[[noreturn]] void __cxa_pure_virtual() {
  reportAndExit("pure virtual call", "?", 0, nullptr, auv::hal::kExitFault);
}

// Static destructors never run (boardExit does not return), so registering them is a no-op.
// This replaces newlib's __register_exitproc, which may allocate.
void* __dso_handle = nullptr;
int __cxa_atexit(void (*)(void*), void*, void*) { return 0; }
int __aeabi_atexit(void*, void (*)(void*), void*) { return 0; }

}  // extern "C"
