/* SPDX-License-Identifier: Apache-2.0 */
/* ARM MPS2 with the AN385 FPGA image (Cortex-M3), as QEMU's mps2-an385 models it:
 *   0x00000000  4 MiB ZBT SSRAM1    code, read-only data, vectors (-kernel loads the ELF here)
 *   0x20000000  4 MiB ZBT SSRAM2&3  .data, .bss, main stack
 * (QEMU also maps a 16 MiB PSRAM at 0x21000000 and 16 KiB block RAM at 0x01000000; unused.) */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
INCLUDE mps2-sections.ld
