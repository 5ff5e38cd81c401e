// Reset and fault handling of the image on a Cortex-M7: the FPU switched on before any
// floating-point instruction, .data copied from flash, .bss zeroed, the static
// constructors run, then the image (main.cpp); any fault ends the emulator with a failure.
#include <cstdint>

#include "semihosting.hpp"

extern "C" {
extern std::uint32_t __data_start[], __data_end[], __data_load[], __bss_start[], __bss_end[];
extern std::uint32_t __stack_top[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
void reset_handler();
}

// main.cpp: 0 when every tick was ok (a C++ program may not call main()).
int run_image();

namespace {

[[noreturn]] void fault_handler() {
  ergolift::baremetal::semihosting::write("fault: the image stopped on a processor exception\n");
  ergolift::baremetal::semihosting::exit(false);
}

using Handler = void (*)();

}  // namespace

// The initial stack pointer, then the exceptions up to SysTick: reset, NMI, HardFault,
// MemManage, BusFault, UsageFault, four reserved, SVCall, DebugMon, reserved, PendSV, SysTick.
// The image enables no interrupt. Constant-initialised: the processor reads it at reset.
struct VectorTable {
  std::uint32_t* initial_stack;
  Handler exceptions[15];
};
__attribute__((section(".vectors"), used)) constinit const VectorTable vector_table = {
    __stack_top,
    {reset_handler, fault_handler, fault_handler, fault_handler, fault_handler, fault_handler, nullptr,
     nullptr, nullptr, nullptr, fault_handler, fault_handler, nullptr, fault_handler, fault_handler}};

extern "C" void reset_handler() {
  // CPACR: full access to CP10 and CP11, the FPU. Until then its first instruction faults.
  volatile std::uint32_t& cpacr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  cpacr = cpacr | (0xFu << 20);
  asm volatile("dsb\n\tisb" ::: "memory");
  const std::uint32_t* from = __data_load;
  for (std::uint32_t* to = __data_start; to < __data_end;) *to++ = *from++;
  for (std::uint32_t* p = __bss_start; p < __bss_end;) *p++ = 0;
  for (auto* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  ergolift::baremetal::semihosting::exit(run_image() == 0);
}
