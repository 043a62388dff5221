/* SPDX-License-Identifier: Apache-2.0 */
/* Section layout shared by the MPS2 boards; the including script defines MEMORY (CODE, RAM).
 * Symbols used by startup.c: __data_load__, __data_start__, __data_end__, __bss_start__,
 * __bss_end__, __stack_bottom__, __stack_top__, __preinit_array_*, __init_array_*.
 * There is deliberately no heap region and no `end` / `__end__` symbol: newlib's _sbrk cannot
 * even be linked. */
__stack_size__ = DEFINED(__stack_size__) ? __stack_size__ : 16K;

ENTRY(Reset_Handler)

SECTIONS
{
  .vectors ORIGIN(CODE) :
  {
    KEEP(*(.vectors))
  } > CODE

  .text :
  {
    *(.text .text.* .gnu.linkonce.t.*)
    *(.glue_7) *(.glue_7t) *(.vfp11_veneer) *(.v4_bx)
    *(.rodata .rodata.* .gnu.linkonce.r.*)
    . = ALIGN(4);
  } > CODE

  /* Unwind tables: with -fno-exceptions only libgcc's few entries remain. */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > CODE
  .ARM.exidx :
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > CODE

  .preinit_array :
  {
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
  } > CODE

  .init_array :
  {
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT_BY_INIT_PRIORITY(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > CODE

  /* Static destructors never run (boardExit does not return); keep nothing of them. */
  /DISCARD/ : { *(.fini_array*) *(.dtors*) }

  .data : ALIGN(4)
  {
    __data_start__ = .;
    *(.data .data.* .gnu.linkonce.d.*)
    . = ALIGN(4);
    __data_end__ = .;
  } > RAM AT > CODE
  __data_load__ = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4)
  {
    __bss_start__ = .;
    *(.bss .bss.* .gnu.linkonce.b.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end__ = .;
  } > RAM

  .stack (NOLOAD) : ALIGN(8)
  {
    __stack_bottom__ = .;
    . += __stack_size__;
    . = ALIGN(8);
    __stack_top__ = .;
  } > RAM

  /* Debug sections stay at address 0 and are not loaded. */
  .comment 0 : { *(.comment) }
  .ARM.attributes 0 : { KEEP(*(.ARM.attributes)) }
}
