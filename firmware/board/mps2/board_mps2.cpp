// SPDX-License-Identifier: Apache-2.0
// The MPS2 port of auv/hal: console on CMSDK UART0, cycle counter on SysTick, exit through
// Arm semihosting, fault reporting. Runs on QEMU's mps2-an385 (Cortex-M3) and mps2-an386
// (Cortex-M4F); the two FPGA images share this peripheral map.
#include <cstddef>
#include <cstdint>

#include "auv/hal/board.hpp"
#include "auv/hal/console.hpp"
#include "auv/hal/cycle_counter.hpp"
#include "mps2_regs.h"

extern "C" {
std::uint32_t auv_board_stack_used_bytes(void);
std::uint32_t auv_board_stack_size_bytes(void);
[[noreturn]] void auv_board_exit(int code);
[[noreturn]] void auv_board_fault(const std::uint32_t* frame, std::uint32_t exc_return,
                                  std::uint32_t ipsr);
void auv_board_systick(void);
}

namespace {

volatile std::uint32_t& reg(std::uint32_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(static_cast<std::uintptr_t>(address));
}

volatile std::uint32_t& uart(std::uint32_t offset) { return reg(AUV_UART0_BASE + offset); }

constexpr std::uint32_t kSysTickReload = 0x00FFFFFFu;  // full 24-bit period, 2^24 ticks
constexpr std::uint32_t kSysTickEnable = 1u << 0;
constexpr std::uint32_t kSysTickInterrupt = 1u << 1;
constexpr std::uint32_t kSysTickCpuClock = 1u << 2;

// Arm semihosting (Angel) operations and reason codes.
constexpr std::uint32_t kSysExit = 0x18u;
constexpr std::uint32_t kSysExitExtended = 0x20u;
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026u;
constexpr std::uint32_t kAdpStoppedRunTimeErrorUnknown = 0x20023u;

bool console_ready = false;
volatile std::uint32_t systick_wraps = 0;
volatile bool exiting = false;

void uartInit() {
  // QEMU only checks BAUDDIV >= 16 when TX is enabled; 25 MHz / 217 = 115200 Bd on hardware.
  uart(AUV_UART_BAUDDIV) = 217u;
  uart(AUV_UART_CTRL) = AUV_UART_CTRL_TXEN;
  console_ready = true;
}

void uartPut(char c) {
  while ((uart(AUV_UART_STATE) & AUV_UART_STATE_TXFULL) != 0u) {
  }
  uart(AUV_UART_DATA) = static_cast<std::uint8_t>(c);
}

// Returns only if the host does not implement the operation (or there is no host).
void semihostingCall(std::uint32_t op, const void* arg) {
  __asm volatile(
      "mov r0, %0\n\t"
      "mov r1, %1\n\t"
      "bkpt 0xAB\n\t"
      :
      : "r"(op), "r"(arg)
      : "r0", "r1", "memory");
}

[[noreturn]] void halt() {
  for (;;) {
    __asm volatile("wfi");
  }
}

}  // namespace

namespace auv::hal {

void consoleWrite(const char* data, std::size_t size) noexcept {
  if (!console_ready) return;
  for (std::size_t i = 0; i < size; ++i) {
    uartPut(data[i]);
  }
}

std::uint32_t cycleCounterNow() noexcept {
  // The wrap count and the down-counter are read as a consistent pair: retry if the SysTick
  // interrupt ran in between, and account for a wrap whose interrupt is still pending (caller
  // has interrupts masked).
  for (;;) {
    const std::uint32_t wraps_before = systick_wraps;
    std::uint32_t down = reg(AUV_SYST_CVR);
    std::uint32_t wraps = wraps_before;
    if ((reg(AUV_SCB_ICSR) & AUV_SCB_ICSR_PENDSTSET) != 0u) {
      down = reg(AUV_SYST_CVR);
      ++wraps;
    }
    if (wraps_before == systick_wraps) {
      return (wraps << 24) + (kSysTickReload - down);
    }
  }
}

std::uint32_t cycleCounterHz() noexcept { return AUV_MPS2_SYSCLK_HZ; }

const char* boardName() noexcept { return AUV_MPS2_BOARD_NAME; }

void boardInit() noexcept {
  uartInit();
  reg(AUV_SYST_CSR) = 0u;
  reg(AUV_SYST_RVR) = kSysTickReload;
  reg(AUV_SYST_CVR) = 0u;  // any write clears the counter; it reloads on the next tick
  reg(AUV_SYST_CSR) = kSysTickEnable | kSysTickInterrupt | kSysTickCpuClock;
}

[[noreturn]] void boardExit(int code) noexcept {
  exiting = true;
  // The host keeps only the low 8 bits: 256 must not turn into success.
  if (code < 0 || code > 255) code = 1;
  // SYS_EXIT_EXTENDED carries the exit code; plain A32/T32 SYS_EXIT can only say
  // "success" or "error" (QEMU then exits with 0 or 1).
  const std::uint32_t extended[2] = {kAdpStoppedApplicationExit, static_cast<std::uint32_t>(code)};
  semihostingCall(kSysExitExtended, extended);
  semihostingCall(kSysExit, reinterpret_cast<const void*>(static_cast<std::uintptr_t>(
                                code == 0 ? kAdpStoppedApplicationExit
                                          : kAdpStoppedRunTimeErrorUnknown)));
  halt();
}

std::uint32_t boardStackUsedBytes() noexcept { return auv_board_stack_used_bytes(); }

std::uint32_t boardStackSizeBytes() noexcept { return auv_board_stack_size_bytes(); }

}  // namespace auv::hal

extern "C" void auv_board_exit(int code) { auv::hal::boardExit(code); }

extern "C" void auv_board_systick(void) { systick_wraps = systick_wraps + 1u; }

// used: the fault handler reaches it only from inline asm (startup.c), which link-time
// optimisation does not see.
extern "C" [[gnu::used]] void auv_board_fault(const std::uint32_t* frame, std::uint32_t exc_return,
                                              std::uint32_t ipsr) {
  using namespace auv::hal;
  // A fault while exiting means there is no semihosting host (the bkpt itself faulted).
  if (exiting) halt();
  if (!console_ready) uartInit();
  consolePrint("\n*** FAULT exception=");
  consoleWriteDec(static_cast<std::int64_t>(ipsr & 0x1FFu));
  consolePrint(" pc=");
  consoleWriteHex(frame[6]);
  consolePrint(" lr=");
  consoleWriteHex(frame[5]);
  consolePrint(" xpsr=");
  consoleWriteHex(frame[7]);
  consolePrint(" exc_return=");
  consoleWriteHex(exc_return);
  consolePrint("\n*** cfsr=");
  consoleWriteHex(reg(AUV_SCB_CFSR));
  consolePrint(" hfsr=");
  consoleWriteHex(reg(AUV_SCB_HFSR));
  consolePrint(" mmfar=");
  consoleWriteHex(reg(AUV_SCB_MMFAR));
  consolePrint(" bfar=");
  consoleWriteHex(reg(AUV_SCB_BFAR));
  consolePrint("\n");
  boardExit(kExitFault);
}

// noipa: never inlined, cloned or folded into one another (identical bodies would otherwise be
// merged by -fipa-icf, and then "end" would branch into "begin").
extern "C" __attribute__((noipa)) void auv_bench_mark_begin() noexcept {
  __asm volatile("" ::: "memory");
}

extern "C" __attribute__((noipa)) void auv_bench_mark_end() noexcept {
  __asm volatile("" ::: "memory");
}
