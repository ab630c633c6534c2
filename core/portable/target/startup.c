/* Reset and the vector table for the M-profile test images (mps2-an500 under QEMU): enable the
   FPU, zero .bss, open semihosting's standard handles, run the constructors and main, exit through
   semihosting with main's status. Any fault exits too (status 99) instead of hanging. (C: C++
   may not call main.) */
#include <stdint.h>
#include <stdlib.h>

extern uint32_t __bss_start__, __bss_end__;
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);
void initialise_monitor_handles(void);
int main(void);

__attribute__((noreturn)) void Reset_Handler(void) {
  /* CPACR: full access to CP10 and CP11 (the FPU) before the first floating-point instruction. */
  volatile uint32_t* const cpacr = (volatile uint32_t*)0xE000ED88u;
  *cpacr |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");
  for (uint32_t* p = &__bss_start__; p < &__bss_end__; ++p) *p = 0;
  initialise_monitor_handles();
  for (void (**f)(void) = __init_array_start; f < __init_array_end; ++f) (**f)();
  exit(main());
}

/* exit() runs the fini array and then _fini, which crti/crtn would supply (-nostartfiles). */
void _fini(void) {}

__attribute__((noreturn)) void Fault_Handler(void) {
  _Exit(99);
}

/* Vectors 1-15 (vector 0, the stack pointer, is the linker script's). */
__attribute__((section(".isr_vector"), used)) void (*const vsa_vectors[15])(void) = {Reset_Handler,
                                                                                     Fault_Handler,
                                                                                     Fault_Handler,
                                                                                     Fault_Handler,
                                                                                     Fault_Handler,
                                                                                     Fault_Handler,
                                                                                     0,
                                                                                     0,
                                                                                     0,
                                                                                     0,
                                                                                     Fault_Handler,
                                                                                     Fault_Handler,
                                                                                     0,
                                                                                     Fault_Handler,
                                                                                     Fault_Handler};
