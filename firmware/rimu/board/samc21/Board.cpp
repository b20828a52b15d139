// SPDX-License-Identifier: Apache-2.0
// The SAMC21E18A board of the RIMU: clocks, pins, the sensor I²C (SERCOM0), the host USART (SERCOM1, 230400 8N1,
// interrupt-driven rings), a 1 MHz 32-bit µs counter (TC0+TC1), the 3 kHz tick (TC2), and the main loop around
// RimuApp.
//
// Pins (the RIMU schematic is not available; this is the layout assumed): PA08 SDA / PA09 SCL (SERCOM0 PAD0/1,
// function C), PA16 TxD / PA17 RxD (SERCOM1 PAD0/1, function C) to the USB-UART or Bluetooth module, PA01 the external
// trigger input (pull-down).
//
// Clocks: OSC48M undivided (48 MHz) drives GCLK0 = CPU, SERCOMs and TC2; GCLK1 = OSC48M/48 = 1 MHz drives TC0/TC1.
#include "app/RimuApp.hpp"
#include "board/samc21/Registers.hpp"

#include <stdint.h>

namespace rimu {
namespace firmware {
namespace samc21 {
namespace {

constexpr uint32_t kCpuHz = 48000000UL;
constexpr uint32_t kUartBaud = 230400UL;
constexpr uint32_t kI2cHz = 400000UL;
constexpr uint32_t kI2cRiseNs = 100UL;
constexpr uint32_t kI2cTimeoutUs = 10000UL;  // longest SCL hold (BNO055 clock stretching) before giving up
constexpr uint8_t kPinTrigger = 1U;          // PA01
constexpr uint8_t kPinSda = 8U;              // PA08
constexpr uint8_t kPinScl = 9U;              // PA09
constexpr uint8_t kPinTx = 16U;              // PA16
constexpr uint8_t kPinRx = 17U;              // PA17

/// USART BAUD in arithmetic mode with 16× oversampling: 65536·(1 − 16·f_baud/f_ref).
constexpr uint16_t kUsartBaudValue =
    static_cast<uint16_t>(65536ULL - (65536ULL * 16ULL * kUartBaud + kCpuHz / 2U) / kCpuHz);
/// I²C BAUD: f_SCL = f_GCLK/(10 + 2·BAUD + f_GCLK·t_rise).
constexpr uint32_t kI2cBaudValue =
    (kCpuHz / kI2cHz - 10UL - static_cast<uint32_t>(uint64_t(kCpuHz) * kI2cRiseNs / 1000000000ULL) + 1U) / 2U;

inline void disableIrq() { __asm volatile("cpsid i" ::: "memory"); }
inline void enableIrq() { __asm volatile("cpsie i" ::: "memory"); }
inline void waitForInterrupt() { __asm volatile("wfi"); }

void nvicEnable(uint8_t irq, uint8_t priority) {
    volatile uint32_t& ipr = reg<uint32_t>(kNvicIpr + 4U * (irq / 4U));
    const uint32_t shift = 8U * (irq % 4U) + 6U;
    ipr = (ipr & ~(3UL << shift)) | (uint32_t(priority & 3U) << shift);
    reg<uint32_t>(kNvicIser) = 1UL << irq;
}

// ---------------------------------------------------------------------------------------------------------------
// Clocks and pins
// ---------------------------------------------------------------------------------------------------------------

void clocksInit() {
    // Two flash wait states are enough for 48 MHz over the whole supply range.
    volatile uint32_t& ctrlb = reg<uint32_t>(kNvmctrlCtrlb);
    ctrlb = (ctrlb & ~(0xFUL << kNvmctrlRwsPos)) | (2UL << kNvmctrlRwsPos);
    // OSC48M runs at reset with DIV = 11 (4 MHz): undivided from now on. GCLK0 already follows it.
    reg<uint8_t>(kOsc48mDiv) = 0U;
    while ((reg<uint32_t>(kOsc48mSyncbusy) & kOsc48mSyncDiv) != 0U) {
    }
    // GCLK1 = OSC48M/48 = 1 MHz for the µs counter.
    reg<uint32_t>(gclkGenctrl(1U)) = kGclkSrcOsc48m | kGclkGenen | (48UL << 16U);
    while ((reg<uint32_t>(kGclkSyncbusy) & (1UL << (2U + 1U))) != 0U) {
    }
    reg<uint32_t>(kMclkApbcmask) |= kApbcSercom0 | kApbcSercom1 | kApbcTc0 | kApbcTc1 | kApbcTc2;
    const uint8_t channels[4] = {kPchSercom0Core, kPchSercom1Core, kPchTc0Tc1, kPchTc2Tc3};
    const uint32_t generators[4] = {0U, 0U, 1U, 0U};
    for (uint8_t i = 0; i < 4U; ++i) {
        reg<uint32_t>(gclkPchctrl(channels[i])) = generators[i] | kGclkChen;
        while ((reg<uint32_t>(gclkPchctrl(channels[i])) & kGclkChen) == 0U) {
        }
    }
}

void pinMux(uint8_t pin, uint8_t function) {
    volatile uint8_t& pmux = reg<uint8_t>(portPmux(pin));
    pmux = (pin & 1U) != 0U ? static_cast<uint8_t>((pmux & 0x0FU) | (function << 4U))
                            : static_cast<uint8_t>((pmux & 0xF0U) | function);
    reg<uint8_t>(portPincfg(pin)) = kPincfgPmuxen;
}

void pinsInit() {
    pinMux(kPinSda, kPmuxC);
    pinMux(kPinScl, kPmuxC);
    pinMux(kPinTx, kPmuxC);
    pinMux(kPinRx, kPmuxC);
    reg<uint32_t>(kPortDirclr) = 1UL << kPinTrigger;
    reg<uint32_t>(kPortOutclr) = 1UL << kPinTrigger;  // with PULLEN: pull-down
    reg<uint8_t>(portPincfg(kPinTrigger)) = kPincfgInen | kPincfgPullen;
}

// ---------------------------------------------------------------------------------------------------------------
// µs counter (TC0 + TC1, 32 bit, 1 MHz) and tick (TC2, 3 kHz)
// ---------------------------------------------------------------------------------------------------------------

volatile uint32_t g_ticks = 0;

void tcReset(uint32_t tc) {
    reg<uint32_t>(tc + kTcCtrla) = kCtrlaSwrst;
    while ((reg<uint32_t>(tc + kTcSyncbusy) & kSyncSwrst) != 0U) {
    }
}

void microsInit() {
    tcReset(kTc0);
    reg<uint32_t>(kTc0 + kTcCtrla) = kTcModeCount32;  // prescaler 1 on the 1 MHz GCLK1
    reg<uint32_t>(kTc0 + kTcCtrla) = kTcModeCount32 | kCtrlaEnable;
    while ((reg<uint32_t>(kTc0 + kTcSyncbusy) & kSyncEnable) != 0U) {
    }
}

uint32_t micros() {
    reg<uint8_t>(kTc0 + kTcCtrlbset) = kTcCmdReadsync;
    while ((reg<uint32_t>(kTc0 + kTcSyncbusy) & (kTcSyncCtrlb | kTcSyncCount)) != 0U) {
    }
    while ((reg<uint8_t>(kTc0 + kTcCtrlbset) & 0xE0U) != 0U) {
    }
    return reg<uint32_t>(kTc0 + kTcCount);
}

void tickInit() {
    tcReset(kTc2);
    reg<uint32_t>(kTc2 + kTcCtrla) = kTcModeCount16;
    reg<uint8_t>(kTc2 + kTcWave) = kTcWaveMfrq;
    reg<uint16_t>(kTc2 + kTcCc0) = static_cast<uint16_t>(kCpuHz / kTickHz - 1U);
    while ((reg<uint32_t>(kTc2 + kTcSyncbusy) & kTcSyncCc0) != 0U) {
    }
    reg<uint8_t>(kTc2 + kTcIntenset) = kTcOvf;
    nvicEnable(kIrqTc2, 1U);
    reg<uint32_t>(kTc2 + kTcCtrla) = kTcModeCount16 | kCtrlaEnable;
    while ((reg<uint32_t>(kTc2 + kTcSyncbusy) & kSyncEnable) != 0U) {
    }
}

// ---------------------------------------------------------------------------------------------------------------
// I²C master (SERCOM0)
// ---------------------------------------------------------------------------------------------------------------

void i2cSync(uint32_t mask) {
    while ((reg<uint32_t>(kSercom0 + kSercomSyncbusy) & mask) != 0U) {
    }
}

void i2cInit() {
    reg<uint32_t>(kSercom0 + kSercomCtrla) = kCtrlaSwrst;
    i2cSync(kSyncSwrst);
    reg<uint32_t>(kSercom0 + kSercomCtrla) = kI2cmModeMaster | kI2cmSdahold450ns;
    reg<uint32_t>(kSercom0 + kSercomCtrlb) = kI2cmSmen;
    i2cSync(kSyncSysop);
    reg<uint32_t>(kSercom0 + kSercomBaud) = kI2cBaudValue;
    reg<uint32_t>(kSercom0 + kSercomCtrla) = kI2cmModeMaster | kI2cmSdahold450ns | kCtrlaEnable;
    i2cSync(kSyncEnable);
    reg<uint16_t>(kSercom0 + kSercomStatus) = kI2cmBusStateIdle;
    i2cSync(kSyncSysop);
}

void i2cStop() {
    reg<uint32_t>(kSercom0 + kSercomCtrlb) |= kI2cmCmdStop;
    i2cSync(kSyncSysop);
}

/// Waits for MB or SB. The master waits for SCL by itself while a slave stretches the clock; the deadline bounds it.
I2cStatus i2cWait() {
    const uint32_t start = micros();
    while ((reg<uint8_t>(kSercom0 + kSercomIntflag) & (kI2cmFlagMb | kI2cmFlagSb)) == 0U) {
        if (micros() - start > kI2cTimeoutUs) {
            // Give the bus back: a STOP, and the bus state forced to idle.
            i2cStop();
            reg<uint16_t>(kSercom0 + kSercomStatus) = kI2cmBusStateIdle;
            i2cSync(kSyncSysop);
            return I2cStatus::Timeout;
        }
    }
    const uint16_t status = reg<uint16_t>(kSercom0 + kSercomStatus);
    if ((status & (kI2cmBusErr | kI2cmArbLost)) != 0U) {
        return I2cStatus::BusError;
    }
    return I2cStatus::Ok;
}

I2cStatus i2cAddress(uint8_t address, bool read) {
    reg<uint32_t>(kSercom0 + kSercomAddr) = (uint32_t(address) << 1U) | (read ? 1U : 0U);
    i2cSync(kSyncSysop);
    const I2cStatus s = i2cWait();
    if (s != I2cStatus::Ok) {
        return s;
    }
    if ((reg<uint16_t>(kSercom0 + kSercomStatus) & kI2cmRxNack) != 0U) {
        i2cStop();
        return I2cStatus::AddressNack;
    }
    return I2cStatus::Ok;
}

I2cStatus i2cSend(const uint8_t* data, uint16_t length) {
    for (uint16_t i = 0; i < length; ++i) {
        reg<uint8_t>(kSercom0 + kSercomData) = data[i];
        i2cSync(kSyncSysop);
        const I2cStatus s = i2cWait();
        if (s != I2cStatus::Ok) {
            return s;
        }
        if ((reg<uint16_t>(kSercom0 + kSercomStatus) & kI2cmRxNack) != 0U) {
            i2cStop();
            return I2cStatus::DataNack;
        }
    }
    return I2cStatus::Ok;
}

I2cStatus i2cWrite(void*, uint8_t address, const uint8_t* data, uint16_t length) {
    I2cStatus s = i2cAddress(address, false);
    if (s == I2cStatus::Ok) {
        s = i2cSend(data, length);
        if (s == I2cStatus::Ok) {
            i2cStop();
        }
    }
    return s;
}

I2cStatus i2cWriteRead(void*, uint8_t address, const uint8_t* tx, uint16_t txLength, uint8_t* rx, uint16_t rxLength) {
    I2cStatus s = i2cAddress(address, false);
    if (s == I2cStatus::Ok) {
        s = i2cSend(tx, txLength);
    }
    if (s != I2cStatus::Ok) {
        return s;
    }
    if (rxLength == 0U) {
        i2cStop();
        return I2cStatus::Ok;
    }
    s = i2cAddress(address, true);  // repeated START
    if (s != I2cStatus::Ok) {
        return s;
    }
    reg<uint32_t>(kSercom0 + kSercomCtrlb) &= ~kI2cmAckact;
    for (uint16_t i = 0; i + 1U < rxLength; ++i) {
        i2cSync(kSyncSysop);
        rx[i] = reg<uint8_t>(kSercom0 + kSercomData);  // smart mode: acknowledges and clocks in the next byte
        s = i2cWait();
        if (s != I2cStatus::Ok) {
            return s;
        }
    }
    // Last byte: NACK, STOP, then take it.
    reg<uint32_t>(kSercom0 + kSercomCtrlb) |= kI2cmAckact;
    i2cStop();
    rx[rxLength - 1U] = reg<uint8_t>(kSercom0 + kSercomData);
    return I2cStatus::Ok;
}

// ---------------------------------------------------------------------------------------------------------------
// USART (SERCOM1), interrupt-driven rings
// ---------------------------------------------------------------------------------------------------------------

constexpr uint16_t kTxRing = 1024U;  // power of two
constexpr uint16_t kRxRing = 256U;   // power of two
uint8_t g_txBuf[kTxRing];
uint8_t g_rxBuf[kRxRing];
volatile uint16_t g_txHead = 0;  // written by the main loop
volatile uint16_t g_txTail = 0;  // written by the interrupt
volatile uint16_t g_rxHead = 0;  // written by the interrupt
volatile uint16_t g_rxTail = 0;  // written by the main loop
volatile uint32_t g_rxOverruns = 0;

void uartInit() {
    reg<uint32_t>(kSercom1 + kSercomCtrla) = kCtrlaSwrst;
    while ((reg<uint32_t>(kSercom1 + kSercomSyncbusy) & kSyncSwrst) != 0U) {
    }
    const uint32_t ctrla = kUsartModeInternal | kUsartTxpoPad0 | kUsartRxpoPad1 | kUsartDord;
    reg<uint32_t>(kSercom1 + kSercomCtrla) = ctrla;
    reg<uint32_t>(kSercom1 + kSercomCtrlb) = kUsartTxen | kUsartRxen;  // 8 data bits, 1 stop bit, no parity
    while ((reg<uint32_t>(kSercom1 + kSercomSyncbusy) & kSyncSysop) != 0U) {
    }
    reg<uint16_t>(kSercom1 + kSercomBaud) = kUsartBaudValue;
    reg<uint8_t>(kSercom1 + kSercomIntenset) = kUsartRxc;
    nvicEnable(kIrqSercom1, 0U);
    reg<uint32_t>(kSercom1 + kSercomCtrla) = ctrla | kCtrlaEnable;
    while ((reg<uint32_t>(kSercom1 + kSercomSyncbusy) & kSyncEnable) != 0U) {
    }
}

bool uartWrite(void*, const uint8_t* data, uint16_t length) {
    const uint16_t head = g_txHead;
    const uint16_t used = static_cast<uint16_t>((head - g_txTail) & (kTxRing - 1U));
    if (uint32_t(used) + length > kTxRing - 1U) {
        return false;
    }
    for (uint16_t i = 0; i < length; ++i) {
        g_txBuf[(head + i) & (kTxRing - 1U)] = data[i];
    }
    g_txHead = static_cast<uint16_t>((head + length) & (kTxRing - 1U));
    reg<uint8_t>(kSercom1 + kSercomIntenset) = kUsartDre;
    return true;
}

bool uartRead(uint8_t& byte) {
    const uint16_t tail = g_rxTail;
    if (tail == g_rxHead) {
        return false;
    }
    byte = g_rxBuf[tail];
    g_rxTail = static_cast<uint16_t>((tail + 1U) & (kRxRing - 1U));
    return true;
}

// ---------------------------------------------------------------------------------------------------------------
// BoardIo
// ---------------------------------------------------------------------------------------------------------------

uint32_t clockMicros(void*) { return micros(); }

void clockDelay(void*, uint32_t us) {
    const uint32_t start = micros();
    while (micros() - start < us) {
    }
}

bool triggerLevel(void*) { return (reg<uint32_t>(kPortIn) & (1UL << kPinTrigger)) != 0U; }

const BoardIo kBoardIo = {nullptr, I2cBus{nullptr, &i2cWrite, &i2cWriteRead},
                          BoardClock{nullptr, &clockMicros, &clockDelay}, &uartWrite, &triggerLevel};

RimuApp g_app(kBoardIo);

}  // namespace
}  // namespace samc21
}  // namespace firmware
}  // namespace rimu

using namespace rimu::firmware::samc21;

extern "C" void TC2_Handler() {
    reg<uint8_t>(kTc2 + kTcIntflag) = kTcOvf;
    g_ticks = g_ticks + 1U;
}

extern "C" void SERCOM1_Handler() {
    const uint8_t flags = reg<uint8_t>(kSercom1 + kSercomIntflag);
    if ((flags & kUsartRxc) != 0U) {
        const auto byte = static_cast<uint8_t>(reg<uint16_t>(kSercom1 + kSercomData));
        const uint16_t head = g_rxHead;
        const auto next = static_cast<uint16_t>((head + 1U) & (kRxRing - 1U));
        if (next != g_rxTail) {
            g_rxBuf[head] = byte;
            g_rxHead = next;
        } else {
            g_rxOverruns = g_rxOverruns + 1U;
        }
    }
    if ((flags & kUsartError) != 0U) {
        reg<uint8_t>(kSercom1 + kSercomIntflag) = kUsartError;
    }
    if ((flags & kUsartDre) != 0U && (reg<uint8_t>(kSercom1 + kSercomIntenset) & kUsartDre) != 0U) {
        const uint16_t tail = g_txTail;
        if (tail == g_txHead) {
            reg<uint8_t>(kSercom1 + kSercomIntenclr) = kUsartDre;
        } else {
            reg<uint16_t>(kSercom1 + kSercomData) = g_txBuf[tail];
            g_txTail = static_cast<uint16_t>((tail + 1U) & (kTxRing - 1U));
        }
    }
}

extern "C" void firmwareMain() {
    clocksInit();
    pinsInit();
    microsInit();
    i2cInit();
    uartInit();
    enableIrq();
    g_app.init();
    tickInit();  // the tick starts after the (blocking) sensor initialisation
    uint32_t done = g_ticks;
    for (;;) {
        uint8_t byte = 0;
        while (uartRead(byte)) {
            g_app.receive(byte);
        }
        if (done != g_ticks) {
            ++done;
            g_app.tick();
            continue;
        }
        waitForInterrupt();
    }
}
