// SPDX-License-Identifier: Apache-2.0
// Board bring-up and shutdown. One implementation per port, chosen at link time
// (firmware/board/mps2 for QEMU's mps2-an385 / mps2-an386).
//
// The port's startup code has already copied .data, zeroed .bss, enabled the FPU (if any) and
// run the static constructors before main(). Returning from main(rc) is the same as
// boardExit(rc). A HardFault prints the faulting PC and fault status to the console and exits
// with kExitFault.
#pragma once

#include <cstdint>

namespace auv::hal {

/// Exit codes the port itself uses; applications use 0 for success and small positive codes.
inline constexpr int kExitFault = 4;    ///< HardFault (or any unexpected exception)
inline constexpr int kExitAssert = 3;   ///< auvAssertFailed() (contract violation)

/// Starts the console and the cycle counter. Call once, first thing in main(); calling it again
/// is harmless.
void boardInit() noexcept;

/// Name of the board the image was built for, e.g. "mps2-an386". Static storage, never null.
const char* boardName() noexcept;

/// Ends the program with `code` (0 = success; codes outside 0..255 become 1). On QEMU with
/// `-semihosting-config enable=on,target=native` the code becomes QEMU's exit status.
/// Without a semihosting host (no debugger attached) the port halts in a wait-for-interrupt loop.
[[noreturn]] void boardExit(int code) noexcept;

/// Deepest main-stack use so far in bytes, measured from the fill pattern the startup code paints
/// over the stack region. A result equal to boardStackSizeBytes() means the stack overflowed
/// (there is no guard region on this board).
std::uint32_t boardStackUsedBytes() noexcept;

/// Size of the main stack reserved by the linker script, in bytes.
std::uint32_t boardStackSizeBytes() noexcept;

}  // namespace auv::hal
