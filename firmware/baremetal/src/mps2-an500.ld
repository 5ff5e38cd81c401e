/* The image on QEMU's mps2-an500 (Arm's MPS2 board with the AN500 FPGA image: a Cortex-M7
   with the double-precision FPU): ZBT SSRAM1 at 0 stands for the flash (code, constants, the
   initial values of .data), SSRAM2/3 at 0x20000000 for the RAM. 4 MB each, as the board has;
   the figures the build prints are what a real part would need of both. */
ENTRY(reset_handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* The main stack; the image paints it and reports how much of it the ticks used. */
STACK_SIZE = 64K;

SECTIONS
{
  .vectors : { KEEP(*(.vectors)) } > FLASH

  .text : {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(8);
  } > FLASH

  /* Unwind tables of the prebuilt newlib and libgcc objects (the image's own code has none). */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  .init_array : {
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  .data : {
    . = ALIGN(8);
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(8);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : {
    . = ALIGN(8);
    __bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > RAM

  .stack (NOLOAD) : {
    . = ALIGN(8);
    __stack_limit = .;
    . += STACK_SIZE;
    __stack_top = .;
  } > RAM
}

/* No heap: the image's malloc stops it (newlib_stubs.cpp); newlib's allocator and operator new
   must never be linked. */
ASSERT(!DEFINED(_malloc_r), "newlib's malloc is linked into the image: something allocates")
ASSERT(!DEFINED(_Znwj) && !DEFINED(_Znaj), "operator new is linked into the image: something allocates")
