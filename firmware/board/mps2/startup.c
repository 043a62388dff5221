// SPDX-License-Identifier: Apache-2.0
/* Reset and exception entry for the MPS2 boards (Cortex-M3 / Cortex-M4F under QEMU).
 * In C, not C++: the reset handler calls main(), which C++ forbids.
 *
 * Reset_Handler: enable the FPU (M4F), copy .data, zero .bss, paint the stack, run the
 * constructors, main(), then auv_board_exit(main's result). Every exception without a handler
 * of its own is treated as a fault: it prints and exits non-zero (see board_mps2.cpp). */
#include <stdint.h>

#include "mps2_regs.h"

extern uint32_t __data_load__[], __data_start__[], __data_end__[];
extern uint32_t __bss_start__[], __bss_end__[];
extern uint32_t __stack_bottom__[], __stack_top__[];
typedef void (*auv_init_fn)(void);
extern auv_init_fn __preinit_array_start[], __preinit_array_end[];
extern auv_init_fn __init_array_start[], __init_array_end[];

int main(void);
void auv_board_exit(int code) __attribute__((noreturn));
void auv_board_fault(const uint32_t* frame, uint32_t exc_return, uint32_t ipsr)
    __attribute__((noreturn));
void auv_board_systick(void);

void Reset_Handler(void) __attribute__((noreturn, used));
void HardFault_Handler(void) __attribute__((naked, used));
void SysTick_Handler(void) __attribute__((used));

/* The pattern boardStackUsedBytes() looks for. */
#define AUV_STACK_PAINT 0x5AC3A55Cu

void Reset_Handler(void) {
#if defined(__ARM_FP)
  /* CP10/CP11 full access before any floating-point instruction. Nothing above touches the FPU:
   * the compiler may not hoist FP code across the barriers. */
  AUV_REG(AUV_SCB_CPACR) |= (0xFu << 20);
  __asm volatile("dsb\n\tisb" ::: "memory");
#endif
  for (uint32_t *src = __data_load__, *dst = __data_start__; dst < __data_end__;) {
    *dst++ = *src++;
  }
  for (uint32_t* dst = __bss_start__; dst < __bss_end__;) {
    *dst++ = 0u;
  }
  /* Paint the stack below the current frame (leave 64 bytes for this function's own frame). */
  uint32_t* sp;
  __asm volatile("mov %0, sp" : "=r"(sp));
  for (uint32_t* p = __stack_bottom__; p < sp - 16; ++p) {
    *p = AUV_STACK_PAINT;
  }
  for (auv_init_fn* f = __preinit_array_start; f < __preinit_array_end; ++f) {
    (*f)();
  }
  for (auv_init_fn* f = __init_array_start; f < __init_array_end; ++f) {
    (*f)();
  }
  auv_board_exit(main());
}

/* Hands the exception frame of whichever stack was active to auv_board_fault(). */
void HardFault_Handler(void) {
  __asm volatile(
      "tst   lr, #4\n\t"
      "ite   eq\n\t"
      "mrseq r0, msp\n\t"
      "mrsne r0, psp\n\t"
      "mov   r1, lr\n\t"
      "mrs   r2, ipsr\n\t"
      "b     auv_board_fault\n\t");
}

void SysTick_Handler(void) { auv_board_systick(); }

/* Core exceptions 1..15, then the 32 external interrupts of the MPS2 FPGA images. Only the
 * entries we use are filled; the rest point at the fault handler. */
#define AUV_VECTOR_COUNT (16 + 32)
__attribute__((section(".vectors"), used)) void (*const auv_vector_table[AUV_VECTOR_COUNT])(void) = {
    [0] = (void (*)(void))__stack_top__,
    [1] = Reset_Handler,
    [2] = HardFault_Handler,  /* NMI */
    [3] = HardFault_Handler,
    [4] = HardFault_Handler,  /* MemManage (escalates to HardFault unless enabled) */
    [5] = HardFault_Handler,  /* BusFault */
    [6] = HardFault_Handler,  /* UsageFault */
    [11] = HardFault_Handler, /* SVCall */
    [12] = HardFault_Handler, /* DebugMonitor */
    [14] = HardFault_Handler, /* PendSV */
    [15] = SysTick_Handler,
    [16 ... AUV_VECTOR_COUNT - 1] = HardFault_Handler,
};

uint32_t auv_board_stack_used_bytes(void) {
  const uint32_t* p = __stack_bottom__;
  while (p < __stack_top__ && *p == AUV_STACK_PAINT) {
    ++p;
  }
  return (uint32_t)((uintptr_t)__stack_top__ - (uintptr_t)p);
}

uint32_t auv_board_stack_size_bytes(void) {
  return (uint32_t)((uintptr_t)__stack_top__ - (uintptr_t)__stack_bottom__);
}
