/* Start-up of the RISC-V virt board (RV32, machine mode, one hart): QEMU's reset stub jumps
 * to 0x80000000, where the linker script puts .vectors. Set the stack and the trap vector,
 * copy .data from its load image, zero .bss, call main(); a trap (any exception: there are
 * no interrupts) reports mcause through fxr_board_fault(), which ends the run. gp stays
 * unused: the script defines no __global_pointer$, so the linker relaxes nothing to it. */
  .section .vectors, "ax"
  .globl Reset_Handler
Reset_Handler:
  la sp, __stack_top
  la t0, trap_entry
  .option push
  .option arch, +zicsr
  csrw mtvec, t0
  .option pop
  la t0, __data_load
  la t1, __data_start
  la t2, __data_end
1:
  bgeu t1, t2, 2f
  lw t3, 0(t0)
  sw t3, 0(t1)
  addi t0, t0, 4
  addi t1, t1, 4
  j 1b
2:
  la t1, __bss_start
  la t2, __bss_end
3:
  bgeu t1, t2, 4f
  sw zero, 0(t1)
  addi t1, t1, 4
  j 3b
4:
  call main
5:
  wfi
  j 5b

  .balign 4
trap_entry:
  la sp, __stack_top
  .option push
  .option arch, +zicsr
  csrr a0, mcause
  .option pop
  call fxr_board_fault
6:
  wfi
  j 6b
