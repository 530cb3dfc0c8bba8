"""The bare-metal parts of a target program: startup, linker script, semihosting output.

Everything a Cortex-M program needs before ``main`` and nothing of a vendor's BSP: the vector
table, a reset handler that copies ``.data``, zeroes ``.bss`` and enables the FPU, and output
through ARM semihosting (``bkpt 0xAB``: QEMU prints it and exits with the program's status).
The host build of a bench program links ``HOST_IO`` instead, so the same ``main`` runs on both.
The stack is painted before a measured call and scanned after it (``BENCH_PAINT`` /
``BENCH_STACK_USED``): the deepest word the call wrote, in bytes below ``main``'s frame.
"""

from __future__ import annotations

__all__ = ["BENCH_IO_H", "HOST_IO", "LINKER_SCRIPT", "STARTUP"]

BENCH_IO_H = """/* mixedctl target bench: output and stack measurement, on a board or on the host */
#ifndef MIXEDCTL_BENCH_IO_H
#define MIXEDCTL_BENCH_IO_H
#include <stdint.h>
void bench_put(const char* s);
#ifdef MIXEDCTL_BENCH_TARGET
extern uint32_t _stack_limit;
#define BENCH_PATTERN 0x5AA5C33Cu
/* inline in main: no frame of its own below main's stack pointer */
#define BENCH_PAINT() do { \\
    uint32_t sp_, *p_; \\
    __asm__ volatile("mov %0, sp" : "=r"(sp_)); \\
    bench_sp = sp_; \\
    for (p_ = &_stack_limit; p_ < (uint32_t*)sp_; ++p_) *(volatile uint32_t*)p_ = BENCH_PATTERN; \\
  } while (0)
#define BENCH_STACK_USED() bench_stack_used()
extern uint32_t bench_sp;
uint32_t bench_stack_used(void);
#else
#define BENCH_PAINT() ((void)0)
#define BENCH_STACK_USED() 0u
#endif
#endif
"""

STARTUP = """/* mixedctl target bench: vector table, reset handler, semihosting (ARM DUI 0471) */
#include <stdint.h>
#include "bench_io.h"
extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
int main(void);
uint32_t bench_sp;

static int semihost(int op, const void* arg) {
  register int r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void bench_put(const char* s) { semihost(0x04, s); } /* SYS_WRITE0 */

static void bench_exit(int status) { /* SYS_EXIT: ApplicationExit, or InternalError */
  semihost(0x18, (const void*)(uintptr_t)(status == 0 ? 0x20026u : 0x20024u));
  for (;;) {
  }
}

uint32_t bench_stack_used(void) {
  const uint32_t* p = &_stack_limit;
  while (p < (const uint32_t*)bench_sp && *p == BENCH_PATTERN) ++p;
  return bench_sp - (uint32_t)(uintptr_t)p;
}

void Reset_Handler(void) {
  uint32_t *src = &_sidata, *dst = &_sdata;
  while (dst < &_edata) *dst++ = *src++;
  for (dst = &_sbss; dst < &_ebss;) *dst++ = 0;
  *(volatile uint32_t*)0xE000ED88u |= 0xFu << 20; /* CPACR: CP10, CP11 full access */
  __asm__ volatile("dsb\\n\\tisb" ::: "memory");
  bench_exit(main());
}

static void Fault_Handler(void) {
  bench_put("fault\\n");
  bench_exit(1);
}

__attribute__((section(".isr_vector"), used)) void (*const bench_vectors[16])(void) = {
    (void (*)(void))(uintptr_t)&_estack, Reset_Handler, Fault_Handler, Fault_Handler,
    Fault_Handler, Fault_Handler, Fault_Handler, 0, 0, 0, 0, Fault_Handler, Fault_Handler, 0,
    Fault_Handler, Fault_Handler};
"""

# code and constants in the SSRAM at 0 (the boards' "flash"), data and a 64 KiB stack at the top
# of the SSRAM at 0x20000000
LINKER_SCRIPT = """MEMORY {
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
_estack = ORIGIN(RAM) + LENGTH(RAM);
_stack_limit = _estack - 0x10000;
SECTIONS {
  .text : { KEEP(*(.isr_vector)) *(.text*) *(.rodata*) . = ALIGN(4); } > FLASH
  .ARM.exidx : { *(.ARM.exidx*) } > FLASH
  _sidata = LOADADDR(.data);
  .data : { _sdata = .; *(.data*) . = ALIGN(4); _edata = .; } > RAM AT > FLASH
  .bss (NOLOAD) : { _sbss = .; *(.bss*) *(COMMON) . = ALIGN(4); _ebss = .; } > RAM
}
"""

HOST_IO = """#include <stdio.h>
#include "bench_io.h"
void bench_put(const char* s) { fputs(s, stdout); }
"""
