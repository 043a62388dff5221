// SPDX-License-Identifier: Apache-2.0
// Project-wide compile-time configuration of the firmware core and its contract-violation hook.
//
// Contract violations (a caller breaking a documented precondition) go to one overridable hook,
// auvAssertFailed(). The core itself never calls it on data from the outside world: bad sensor
// values are handled by the algorithms (clamping, status flags), not by asserts.
#pragma once

#if defined(__FAST_MATH__)
#error "The AUV core relies on IEEE-754 semantics (isfinite checks on every actuator output); do not build it with -ffast-math."
#endif

#if defined(__cpp_exceptions) && !defined(AUV_HOST_ALLOW_EXCEPTIONS)
#if defined(AUV_TARGET)
#error "The firmware core is built without exceptions (-fno-exceptions)."
#endif
#endif

namespace auv {

/// Called when a documented precondition is violated. Provided once per link: the firmware
/// ports halt into the fail-safe; the host test harness fails the running test. Never returns
/// on the target; on the host it may return, and the caller then continues with a safe value.
void auvAssertFailed(const char* file, int line, const char* expr) noexcept;

}  // namespace auv

#define AUV_ASSERT(expr) \
  ((expr) ? static_cast<void>(0) : ::auv::auvAssertFailed(__FILE__, __LINE__, #expr))
