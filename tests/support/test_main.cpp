// SPDX-License-Identifier: Apache-2.0
// Shared CppUTest entry point: memory-leak detection stays on (CppUTest's default) and the
// IEEE754 exceptions plugin turns any NaN, overflow or division by zero into a failing test.
//
// Every suite is built with the firmware's own Eigen settings (fixed-size only, no I/O); this
// file refuses to compile without them. heap_probe.hpp's NoHeapScope fails the running test when
// code under test allocates.
#include <cstdio>

#include "auv/core/config.hpp"
#include "contract_probe.hpp"
#include "heap_probe.hpp"

#if !defined(EIGEN_NO_MALLOC) || !defined(EIGEN_NO_IO)
#error "The unit tests are built with the firmware's Eigen settings (toolchain/warnings.cmake)."
#endif

#include <CppUTest/CommandLineTestRunner.h>
#include <CppUTest/MemoryLeakDetector.h>
#include <CppUTest/MemoryLeakWarningPlugin.h>
#include <CppUTest/TestRegistry.h>
#include <CppUTest/UtestMacros.h>
#include <CppUTestExt/IEEE754ExceptionsPlugin.h>

namespace auv {
namespace test {
namespace {
bool g_expecting_violations = false;
unsigned g_violations = 0;
}  // namespace
}  // namespace test

void auvAssertFailed(const char* file, int line, const char* expr) noexcept {
  if (test::g_expecting_violations) {
    ++test::g_violations;
    return;
  }
  FAIL_TEST_LOCATION(expr, file, static_cast<size_t>(line));
}

namespace test {

ExpectContractViolations::ExpectContractViolations() {
  g_expecting_violations = true;
  g_violations = 0;
}
ExpectContractViolations::~ExpectContractViolations() { g_expecting_violations = false; }
unsigned ExpectContractViolations::count() const { return g_violations; }

unsigned heapAllocationCount() {
  // Every operator new / new[] and every malloc of CppUTest's leak detector takes a number.
  return MemoryLeakWarningPlugin::getGlobalDetector()->getCurrentAllocationNumber();
}

NoHeapScope::NoHeapScope(const char* file, int line)
    : file_(file), line_(line), start_(heapAllocationCount()) {}

NoHeapScope::~NoHeapScope() {
  const unsigned n = heapAllocationCount() - start_;
  if (n != 0) {
    char msg[96];
    std::snprintf(msg, sizeof msg, "%u heap allocation(s) in a scope that must not allocate", n);
    FAIL_TEST_LOCATION(msg, file_, static_cast<size_t>(line_));
  }
}

}  // namespace test
}  // namespace auv

int main(int argc, char** argv) {
  IEEE754ExceptionsPlugin ieee754;
  TestRegistry::getCurrentRegistry()->installPlugin(&ieee754);
  return CommandLineTestRunner::RunAllTests(argc, argv);
}
