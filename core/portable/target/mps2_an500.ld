/* QEMU's mps2-an500 (Cortex-M7): code in ZBT SSRAM1 at 0, data and stack in SSRAM2/3. QEMU
   loads every section at its address, so nothing is copied at reset (.data's LMA = VMA). */
ENTRY(Reset_Handler)

MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

__stack_top = ORIGIN(RAM) + LENGTH(RAM);

SECTIONS
{
  .text :
  {
    LONG(__stack_top)          /* vector 0: the initial stack pointer */
    KEEP(*(.isr_vector))       /* vectors 1-15 (startup.cpp) */
    *(.text*)
    *(.rodata*)
  } > CODE

  .ARM.exidx :
  {
    __exidx_start = .;         /* libgcc's unwinder names these, even without exceptions */
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > CODE

  .init_array :
  {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > CODE

  .data : { *(.data*) } > RAM

  .bss (NOLOAD) :
  {
    __bss_start__ = .;
    *(.bss*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end__ = .;
  } > RAM

  end = .;                     /* the heap (newlib's _sbrk) grows from here to the stack */
}
