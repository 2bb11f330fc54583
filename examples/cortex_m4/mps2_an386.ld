/* Memory layout of the QEMU board mps2-an386 (Cortex-M4F): code in the 4 MiB SSRAM at 0x0
   (the vector table first: the core reads the initial stack pointer and the reset vector at
   address 0), data, heap and stack in the 4 MiB SSRAM at 0x20000000. */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  DATA (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(Reset_Handler)

/* The stack grows down from the end of DATA; newlib's _sbrk grows the heap up from `end`
   towards the stack pointer. */
__stack_top = ORIGIN(DATA) + LENGTH(DATA);

SECTIONS
{
  .text :
  {
    KEEP(*(.isr_vector))
    *(.text .text.*)
    KEEP(*(.init))
    KEEP(*(.fini))
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > CODE

  /* Unwind tables of newlib's objects (our own code has none: -fno-exceptions). */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > CODE
  .ARM.exidx :
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > CODE

  /* Constructor tables run by __libc_init_array. */
  .preinit_array :
  {
    PROVIDE_HIDDEN(__preinit_array_start = .);
    KEEP(*(.preinit_array))
    PROVIDE_HIDDEN(__preinit_array_end = .);
  } > CODE
  .init_array :
  {
    PROVIDE_HIDDEN(__init_array_start = .);
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    PROVIDE_HIDDEN(__init_array_end = .);
  } > CODE
  .fini_array :
  {
    PROVIDE_HIDDEN(__fini_array_start = .);
    KEEP(*(SORT(.fini_array.*)))
    KEEP(*(.fini_array))
    PROVIDE_HIDDEN(__fini_array_end = .);
  } > CODE

  /* Initialised data: stored after the code (load address), copied to DATA at reset. */
  .data : ALIGN(4)
  {
    __data_start__ = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end__ = .;
  } > DATA AT > CODE
  __data_load__ = LOADADDR(.data);

  /* Zero-initialised data: cleared at reset. */
  .bss (NOLOAD) : ALIGN(4)
  {
    __bss_start__ = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end__ = .;
  } > DATA

  . = ALIGN(8);
  PROVIDE(end = .);
  PROVIDE(_end = .);
}
