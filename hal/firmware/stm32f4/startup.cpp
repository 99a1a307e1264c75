// Reset and interrupt vectors of the STM32F4 family (RM0390 table 38; the STM32F405 of
// QEMU's netduinoplus2 has the same first 82), the C/C++ run-time start (.data, .bss,
// constructors), and the last-resort handlers: every fault and abort() puts the drives in
// their safe state (firmwareSafeState(), the board's) and stops there.
#include <cstdint>

#include "registers.h"

extern "C" {
extern std::uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[], _estack[];
extern std::uint8_t __tdata_start[], __tdata_end[], __tls_block[], __tls_block_end[];
extern void (*__preinit_array_start[])();
extern void (*__preinit_array_end[])();
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
/// The board's main loop (not main(): ISO C++ forbids calling main).
void firmwareMain();

/// The board's safe state: both PWM outputs low, as fast as possible, from any context.
void firmwareSafeState();

[[noreturn]] void firmwareHalt() {
  cranelab::firmware::stm32f4::disableInterrupts();
  firmwareSafeState();
  for (;;) {
    asm volatile("wfi");
  }
}

void Default_Handler() {
  firmwareHalt();
}

// abort() (an optional without a value, a bad variant access, an allocation failure: none
// can happen in the device core, which checks before it accesses) ends in the safe state
// instead of newlib's raise() and its system calls.
[[noreturn]] void abort() {
  firmwareHalt();
}

[[noreturn]] void Reset_Handler() {
  using namespace cranelab::firmware::stm32f4;
  // The FPU first: compiled code may use its registers from the first function on.
  reg(scb::CPACR) = reg(scb::CPACR) | (0xFu << 20);
  asm volatile("dsb\n isb" ::: "memory");
  const std::uint32_t* src = _sidata;
  for (std::uint32_t* dst = _sdata; dst < _edata;) *dst++ = *src++;
  for (std::uint32_t* dst = _sbss; dst < _ebss;) *dst++ = 0;
  // The one thread's TLS block: its control block and .tbss zero, .tdata copied after it.
  for (std::uint8_t* dst = __tls_block; dst < __tls_block_end;) *dst++ = 0;
  std::uint8_t* tls = __tls_block + 8;
  for (const std::uint8_t* p = __tdata_start; p < __tdata_end;) *tls++ = *p++;
  for (auto* f = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (auto* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  firmwareMain();
  firmwareHalt();
}

// The thread pointer of the one thread (the ABI allows it to change r0 only).
__attribute__((naked)) void __aeabi_read_tp() {
  asm volatile("ldr r0, =__tls_block\n bx lr");
}

#define CRANELAB_WEAK_HANDLER(name) void name() __attribute__((weak, alias("Default_Handler")))
CRANELAB_WEAK_HANDLER(NMI_Handler);
CRANELAB_WEAK_HANDLER(HardFault_Handler);
CRANELAB_WEAK_HANDLER(MemManage_Handler);
CRANELAB_WEAK_HANDLER(BusFault_Handler);
CRANELAB_WEAK_HANDLER(UsageFault_Handler);
CRANELAB_WEAK_HANDLER(SVC_Handler);
CRANELAB_WEAK_HANDLER(DebugMon_Handler);
CRANELAB_WEAK_HANDLER(PendSV_Handler);
CRANELAB_WEAK_HANDLER(SysTick_Handler);
CRANELAB_WEAK_HANDLER(EXTI0_IRQHandler);
CRANELAB_WEAK_HANDLER(EXTI1_IRQHandler);
CRANELAB_WEAK_HANDLER(EXTI2_IRQHandler);
CRANELAB_WEAK_HANDLER(EXTI3_IRQHandler);
CRANELAB_WEAK_HANDLER(USART1_IRQHandler);
CRANELAB_WEAK_HANDLER(USART2_IRQHandler);
#undef CRANELAB_WEAK_HANDLER

using Vector = void (*)();
constexpr int kIrqs = 97;  // STM32F446: 97 peripheral interrupts

struct VectorTable {
  std::uint32_t* initial_sp;
  Vector system[15];
  Vector irq[kIrqs];
};

__attribute__((section(".isr_vector"), used)) constinit const VectorTable kVectorTable = [] {
  VectorTable t{};
  t.initial_sp = _estack;
  t.system[0] = Reset_Handler;
  t.system[1] = NMI_Handler;
  t.system[2] = HardFault_Handler;
  t.system[3] = MemManage_Handler;
  t.system[4] = BusFault_Handler;
  t.system[5] = UsageFault_Handler;
  t.system[10] = SVC_Handler;
  t.system[11] = DebugMon_Handler;
  t.system[13] = PendSV_Handler;
  t.system[14] = SysTick_Handler;
  for (Vector& v : t.irq) v = Default_Handler;
  t.irq[cranelab::firmware::stm32f4::kIrqExti0] = EXTI0_IRQHandler;
  t.irq[cranelab::firmware::stm32f4::kIrqExti1] = EXTI1_IRQHandler;
  t.irq[cranelab::firmware::stm32f4::kIrqExti2] = EXTI2_IRQHandler;
  t.irq[cranelab::firmware::stm32f4::kIrqExti3] = EXTI3_IRQHandler;
  t.irq[cranelab::firmware::stm32f4::kIrqUsart1] = USART1_IRQHandler;
  t.irq[cranelab::firmware::stm32f4::kIrqUsart2] = USART2_IRQHandler;
  return t;
}();
}
