// SPDX-License-Identifier: Apache-2.0
// A free-running tick counter for measuring short intervals on the target. One implementation
// per port, chosen at link time.
//
// firmware/board/mps2 (QEMU mps2-an385/an386): SysTick clocked from the 25 MHz CPU clock,
// extended to 32 bits by its wrap interrupt. QEMU does not model cycles; under
// `-icount shift=0` its virtual clock advances 1 ns per guest instruction, so one tick is
// 40 instructions and readings are deterministic. For exact instruction counts use the
// TCG plugin (tools/qemu-insn-plugin) with auv_bench_mark_begin()/auv_bench_mark_end().
#pragma once

#include <cstdint>

namespace auv::hal {

/// Current tick count, wrapping modulo 2^32. The difference `b - a` (unsigned) of two readings is
/// the elapsed ticks for intervals shorter than 2^32 ticks. Requires boardInit(); readings are
/// only monotonic across the 24-bit SysTick wrap (every 2^24 ticks) while interrupts are enabled.
std::uint32_t cycleCounterNow() noexcept;

/// Tick rate of cycleCounterNow() in Hz (nominal CPU clock of the board).
std::uint32_t cycleCounterHz() noexcept;

}  // namespace auv::hal

extern "C" {
/// Interval markers for the instruction-counting QEMU plugin: each is an empty, never-inlined
/// function at a fixed address. tools/run-qemu.sh --insn-count passes their addresses to the
/// plugin, which reports the instructions executed from each begin to the next end. Calling them
/// costs a few instructions and has no other effect, so they may stay in release images.
void auv_bench_mark_begin() noexcept;
void auv_bench_mark_end() noexcept;
}
