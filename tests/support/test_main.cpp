// SPDX-License-Identifier: Apache-2.0
// Shared CppUTest entry point: memory-leak detection stays on (CppUTest's default) and the
// IEEE754 exceptions plugin turns any NaN, overflow or division by zero into a failing test.
#include <cstdio>

#include "auv/core/config.hpp"

#include <CppUTest/CommandLineTestRunner.h>
#include <CppUTest/TestRegistry.h>
#include <CppUTest/UtestMacros.h>
#include <CppUTestExt/IEEE754ExceptionsPlugin.h>

namespace auv {
void auvAssertFailed(const char* file, int line, const char* expr) noexcept {
  FAIL_TEST_LOCATION(expr, file, static_cast<size_t>(line));
}
}  // namespace auv

int main(int argc, char** argv) {
  IEEE754ExceptionsPlugin ieee754;
  TestRegistry::getCurrentRegistry()->installPlugin(&ieee754);
  return CommandLineTestRunner::RunAllTests(argc, argv);
}
