// SPDX-License-Identifier: Apache-2.0
/* Register addresses of the MPS2 peripherals this port uses (AN385 / AN386 as modelled by QEMU)
 * and of the Cortex-M System Control Space. Shared by startup.c and the C++ drivers. */
#pragma once

#include <stdint.h>

/* CMSDK APB UART0: QEMU connects it to the first serial port (stdout with -nographic). */
#define AUV_UART0_BASE 0x40004000u
#define AUV_UART_DATA 0x000u
#define AUV_UART_STATE 0x004u      /* bit 0: TX buffer full */
#define AUV_UART_CTRL 0x008u       /* bit 0: TX enable */
#define AUV_UART_BAUDDIV 0x010u    /* >= 16; QEMU ignores the rate but checks the minimum */
#define AUV_UART_STATE_TXFULL 0x1u
#define AUV_UART_CTRL_TXEN 0x1u

/* Cortex-M System Control Space. */
#define AUV_SYST_CSR 0xE000E010u   /* SysTick control and status */
#define AUV_SYST_RVR 0xE000E014u   /* SysTick reload value (24 bits) */
#define AUV_SYST_CVR 0xE000E018u   /* SysTick current value (counts down) */
#define AUV_SCB_ICSR 0xE000ED04u
#define AUV_SCB_ICSR_PENDSTSET (1u << 26)
#define AUV_SCB_CFSR 0xE000ED28u
#define AUV_SCB_HFSR 0xE000ED2Cu
#define AUV_SCB_MMFAR 0xE000ED34u
#define AUV_SCB_BFAR 0xE000ED38u
#define AUV_SCB_CPACR 0xE000ED88u

/* Both FPGA images run the CPU (and so SysTick's processor clock) at 25 MHz. */
#define AUV_MPS2_SYSCLK_HZ 25000000u

#ifndef __cplusplus
#define AUV_REG(addr) (*(volatile uint32_t*)(addr))
#endif
