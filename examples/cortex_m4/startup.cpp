// @file startup.cpp: reset and fault handlers and the vector table of the Cortex-M4F firmware
// (QEMU mps2-an386), and the exit through semihosting that ends QEMU with main's status.
#include <cstdint>

extern "C" {
// Symbols of mps2_an386.ld.
extern std::uint32_t __data_load__[], __data_start__[], __data_end__[];
extern std::uint32_t __bss_start__[], __bss_end__[];
extern std::uint32_t __stack_top[];

void __libc_init_array();           // newlib: runs the constructor tables
void initialise_monitor_handles();  // librdimon: opens the semihosting stdin/stdout/stderr
int main();

void Reset_Handler();
void Fault_Handler();
void _init();
void _fini();
}

namespace {

// ARM semihosting operations and reasons (ARM "Semihosting for AArch32 and AArch64", v2).
constexpr std::uint32_t kSysExit = 0x18;
constexpr std::uint32_t kSysExitExtended = 0x20;
constexpr std::uint32_t kApplicationExit = 0x20026;  // ADP_Stopped_ApplicationExit
constexpr std::uint32_t kRunTimeError = 0x20023;     // ADP_Stopped_RunTimeErrorUnknown

// Coprocessor access control register: bits 20-23 give CP10 and CP11 (the FPU) full access.
volatile std::uint32_t& cpacr() { return *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88); }

// a semihosting call: the debugger (here QEMU) traps BKPT 0xAB with the operation in r0 and
// its argument in r1
std::uint32_t semihosting(std::uint32_t operation, std::uintptr_t argument) {
  register std::uint32_t r0 __asm__("r0") = operation;
  register std::uintptr_t r1 __asm__("r1") = argument;
  __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

// ends the program with `status`: SYS_EXIT_EXTENDED passes the status to QEMU's exit code
// (plain SYS_EXIT on AArch32 can only say success or failure, the fallback)
[[noreturn]] void semihosting_exit(int status) {
  const std::uint32_t block[2] = {kApplicationExit, static_cast<std::uint32_t>(status)};
  semihosting(kSysExitExtended, reinterpret_cast<std::uintptr_t>(block));
  semihosting(kSysExit, status == 0 ? kApplicationExit : kRunTimeError);
  for (;;) {
  }
}

}  // namespace

// newlib's __libc_init_array calls _init and _fini of crti.o, which -nostartfiles leaves out
void _init() {}
void _fini() {}

// what the core runs out of reset: set up memory, enable the FPU, run main, exit with its status
void Reset_Handler() {
  for (std::uint32_t *src = __data_load__, *dst = __data_start__; dst < __data_end__;)
    *dst++ = *src++;
  for (std::uint32_t* dst = __bss_start__; dst < __bss_end__;) *dst++ = 0;
  // Until CP10/CP11 are enabled any float instruction faults (NOCP UsageFault); dsb makes the
  // write complete and isb refetches the instructions after it with the FPU on.
  cpacr() = cpacr() | (0xFu << 20);
  __asm__ volatile("dsb\n\tisb" ::: "memory");
  initialise_monitor_handles();
  __libc_init_array();
  semihosting_exit(main());
}

// every fault and unexpected exception: stop QEMU at once with a status main never returns,
// instead of hanging until the test's timeout
void Fault_Handler() { semihosting_exit(128); }

namespace {

using Handler = void (*)();

// The Cortex-M vector table (mps2_an386.ld places .isr_vector at address 0): the initial stack
// pointer, then the reset vector and the system exceptions; no external interrupts are enabled.
__attribute__((section(".isr_vector"), used)) const Handler vector_table[16] = {
    reinterpret_cast<Handler>(__stack_top),  // initial stack pointer
    Reset_Handler,                           // reset
    Fault_Handler,                           // NMI
    Fault_Handler,                           // HardFault
    Fault_Handler,                           // MemManage
    Fault_Handler,                           // BusFault
    Fault_Handler,                           // UsageFault
    nullptr,                                 // reserved
    nullptr,                                 // reserved
    nullptr,                                 // reserved
    nullptr,                                 // reserved
    Fault_Handler,                           // SVCall
    Fault_Handler,                           // DebugMonitor
    nullptr,                                 // reserved
    Fault_Handler,                           // PendSV
    Fault_Handler,                           // SysTick
};

}  // namespace
