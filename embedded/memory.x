/* QEMU mps2-an386 (Cortex-M4F): ZBT SSRAM1 at 0x0 (4 MiB, code),
   ZBT SSRAM2&3 at 0x20000000 (4 MiB, data). See qemu hw/arm/mps2.c. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   : ORIGIN = 0x20000000, LENGTH = 4M
}
