/* QEMU mps2-an386 (AN386, Cortex-M4): code in ZBT SSRAM1 at 0, data in SSRAM2/3 at 0x20000000
   (4 MB each on the board; 1 MB of data is plenty). */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   : ORIGIN = 0x20000000, LENGTH = 1M
}
