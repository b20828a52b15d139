// SPDX-License-Identifier: Apache-2.0
// Reset handler and vector table of the SAMC21E18A (Cortex-M0+: 16 system entries, 31 peripheral lines). The reset
// handler copies .data, clears .bss, runs the static constructors and calls firmwareMain().
#include <stdint.h>

extern "C" {
extern uint32_t _estack;
extern uint32_t _sidata;
extern uint32_t _sdata;
extern uint32_t _edata;
extern uint32_t _sbss;
extern uint32_t _ebss;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
/// The firmware's main loop (Board.cpp; not `main`, which C++ forbids calling).
void firmwareMain();

void Reset_Handler();
void Default_Handler();
void NMI_Handler() __attribute__((weak, alias("Default_Handler")));
void HardFault_Handler() __attribute__((weak, alias("Default_Handler")));
void SVC_Handler() __attribute__((weak, alias("Default_Handler")));
void PendSV_Handler() __attribute__((weak, alias("Default_Handler")));
void SysTick_Handler() __attribute__((weak, alias("Default_Handler")));
void SERCOM0_Handler() __attribute__((weak, alias("Default_Handler")));
void SERCOM1_Handler() __attribute__((weak, alias("Default_Handler")));
void TC2_Handler() __attribute__((weak, alias("Default_Handler")));
}

namespace {

using Handler = void (*)();

/// The table at address 0: initial stack pointer, then the handlers.
struct VectorTable {
    void* initialStack;
    Handler system[15];      // Reset, NMI, HardFault, 7 reserved, SVCall, 2 reserved, PendSV, SysTick
    Handler peripheral[31];  // IRQ 0 (SYSTEM) … 30 (PTC)
};

__attribute__((section(".vectors"), used)) const VectorTable kVectors = {
    &_estack,
    {&Reset_Handler, &NMI_Handler, &HardFault_Handler, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
     &SVC_Handler, nullptr, nullptr, &PendSV_Handler, &SysTick_Handler},
    {
        &Default_Handler,  // 0 SYSTEM (MCLK, OSCCTRL, OSC32KCTRL, PAC, PM, SUPC)
        &Default_Handler,  // 1 WDT
        &Default_Handler,  // 2 RTC
        &Default_Handler,  // 3 EIC
        &Default_Handler,  // 4 FREQM
        &Default_Handler,  // 5 TSENS
        &Default_Handler,  // 6 NVMCTRL
        &Default_Handler,  // 7 DMAC
        &Default_Handler,  // 8 EVSYS
        &SERCOM0_Handler,  // 9 SERCOM0
        &SERCOM1_Handler,  // 10 SERCOM1
        &Default_Handler,  // 11 SERCOM2
        &Default_Handler,  // 12 SERCOM3
        &Default_Handler,  // 13 SERCOM4
        &Default_Handler,  // 14 SERCOM5
        &Default_Handler,  // 15 CAN0
        &Default_Handler,  // 16 CAN1
        &Default_Handler,  // 17 TCC0
        &Default_Handler,  // 18 TCC1
        &Default_Handler,  // 19 TCC2
        &Default_Handler,  // 20 TC0
        &Default_Handler,  // 21 TC1
        &TC2_Handler,      // 22 TC2
        &Default_Handler,  // 23 TC3
        &Default_Handler,  // 24 TC4
        &Default_Handler,  // 25 ADC0
        &Default_Handler,  // 26 ADC1
        &Default_Handler,  // 27 AC
        &Default_Handler,  // 28 DAC
        &Default_Handler,  // 29 SDADC
        &Default_Handler,  // 30 PTC
    }};

}  // namespace

extern "C" void Reset_Handler() {
    uint32_t* src = &_sidata;
    for (uint32_t* dst = &_sdata; dst < &_edata; ++dst, ++src) {
        *dst = *src;
    }
    for (uint32_t* dst = &_sbss; dst < &_ebss; ++dst) {
        *dst = 0U;
    }
    for (void (**ctor)() = __init_array_start; ctor < __init_array_end; ++ctor) {
        (*ctor)();
    }
    firmwareMain();
    for (;;) {
    }
}

extern "C" void Default_Handler() {
    for (;;) {
    }
}
