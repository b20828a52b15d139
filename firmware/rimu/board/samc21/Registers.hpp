// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file Registers.hpp
/// The few SAMC21E18A registers this board layer touches, written from the SAM C20/C21 datasheet (DS60001479):
/// base addresses (memory map), register offsets and bit positions of NVMCTRL, OSCCTRL, GCLK, MCLK, PORT, SERCOM
/// (I²C master and USART), TC, and the Cortex-M0+ NVIC. No vendor header is used.

#include <stdint.h>

namespace rimu {
namespace firmware {
namespace samc21 {

/// @brief A memory-mapped register of width T at `address`.
template <typename T>
inline volatile T& reg(uint32_t address) {
    return *reinterpret_cast<volatile T*>(address);
}

// Base addresses (datasheet §"Product Memory Mapping Overview").
constexpr uint32_t kMclk = 0x40000800UL;      ///< MCLK
constexpr uint32_t kOscctrl = 0x40001000UL;   ///< OSCCTRL
constexpr uint32_t kGclk = 0x40001C00UL;      ///< GCLK
constexpr uint32_t kPort = 0x41000000UL;      ///< PORT (group 0 = PA)
constexpr uint32_t kNvmctrl = 0x41004000UL;   ///< NVMCTRL
constexpr uint32_t kSercom0 = 0x42000400UL;   ///< SERCOM0 (the sensor I²C)
constexpr uint32_t kSercom1 = 0x42000800UL;   ///< SERCOM1 (the host USART)
constexpr uint32_t kTc0 = 0x42003000UL;       ///< TC0 (with TC1: the 32-bit µs counter)
constexpr uint32_t kTc2 = 0x42003800UL;       ///< TC2 (the tick)
constexpr uint32_t kNvicIser = 0xE000E100UL;  ///< NVIC interrupt set-enable
constexpr uint32_t kNvicIpr = 0xE000E400UL;   ///< NVIC interrupt priorities (4 per word, 2 bits each at 7:6)

// Interrupt numbers (NVIC lines).
constexpr uint8_t kIrqSercom0 = 9U;   ///< SERCOM0
constexpr uint8_t kIrqSercom1 = 10U;  ///< SERCOM1
constexpr uint8_t kIrqTc2 = 22U;      ///< TC2

// NVMCTRL
constexpr uint32_t kNvmctrlCtrlb = kNvmctrl + 0x04U;  ///< CTRLB: RWS 4:1 (flash wait states)
constexpr uint32_t kNvmctrlRwsPos = 1U;               ///< RWS position

// OSCCTRL
constexpr uint32_t kOsc48mDiv = kOscctrl + 0x15U;       ///< OSC48MDIV (8 bit): DIV 3:0, f = 48 MHz/(DIV+1)
constexpr uint32_t kOsc48mSyncbusy = kOscctrl + 0x18U;  ///< OSC48MSYNCBUSY: OSC48MDIV bit 2
constexpr uint32_t kOsc48mSyncDiv = 1UL << 2U;          ///< OSC48MSYNCBUSY.OSC48MDIV

// GCLK
constexpr uint32_t kGclkSyncbusy = kGclk + 0x04U;  ///< SYNCBUSY: GENCTRLn at bit 2+n
/// @brief GENCTRLn: SRC 4:0, GENEN 8, DIVSEL 12, DIV 31:16.
constexpr uint32_t gclkGenctrl(uint8_t n) { return kGclk + 0x20U + 4U * n; }
/// @brief PCHCTRLm: GEN 3:0, CHEN 6.
constexpr uint32_t gclkPchctrl(uint8_t m) { return kGclk + 0x80U + 4U * m; }
constexpr uint32_t kGclkSrcOsc48m = 6U;     ///< GENCTRL.SRC = OSC48M
constexpr uint32_t kGclkGenen = 1UL << 8U;  ///< GENCTRL.GENEN
constexpr uint32_t kGclkChen = 1UL << 6U;   ///< PCHCTRL.CHEN
constexpr uint8_t kPchSercom0Core = 19U;    ///< peripheral channel of SERCOM0 core
constexpr uint8_t kPchSercom1Core = 20U;    ///< peripheral channel of SERCOM1 core
constexpr uint8_t kPchTc0Tc1 = 30U;         ///< peripheral channel of TC0/TC1
constexpr uint8_t kPchTc2Tc3 = 31U;         ///< peripheral channel of TC2/TC3

// MCLK
constexpr uint32_t kMclkApbcmask = kMclk + 0x1CU;  ///< APBCMASK
constexpr uint32_t kApbcSercom0 = 1UL << 1U;       ///< APBCMASK.SERCOM0
constexpr uint32_t kApbcSercom1 = 1UL << 2U;       ///< APBCMASK.SERCOM1
constexpr uint32_t kApbcTc0 = 1UL << 12U;          ///< APBCMASK.TC0
constexpr uint32_t kApbcTc1 = 1UL << 13U;          ///< APBCMASK.TC1
constexpr uint32_t kApbcTc2 = 1UL << 14U;          ///< APBCMASK.TC2

// PORT (group 0)
constexpr uint32_t kPortDirclr = kPort + 0x04U;  ///< DIRCLR
constexpr uint32_t kPortOutclr = kPort + 0x14U;  ///< OUTCLR
constexpr uint32_t kPortIn = kPort + 0x20U;      ///< IN
/// @brief PMUXn (8 bit): even pin 3:0, odd pin 7:4.
constexpr uint32_t portPmux(uint8_t pin) { return kPort + 0x30U + pin / 2U; }
/// @brief PINCFGn (8 bit): PMUXEN 0, INEN 1, PULLEN 2.
constexpr uint32_t portPincfg(uint8_t pin) { return kPort + 0x40U + pin; }
constexpr uint8_t kPincfgPmuxen = 0x01U;  ///< PINCFG.PMUXEN
constexpr uint8_t kPincfgInen = 0x02U;    ///< PINCFG.INEN
constexpr uint8_t kPincfgPullen = 0x04U;  ///< PINCFG.PULLEN
constexpr uint8_t kPmuxC = 2U;            ///< peripheral function C (SERCOM)

// SERCOM, common offsets
constexpr uint32_t kSercomCtrla = 0x00U;      ///< CTRLA (32)
constexpr uint32_t kSercomCtrlb = 0x04U;      ///< CTRLB (32)
constexpr uint32_t kSercomBaud = 0x0CU;       ///< BAUD (I²C: 32, USART: 16)
constexpr uint32_t kSercomIntenclr = 0x14U;   ///< INTENCLR (8)
constexpr uint32_t kSercomIntenset = 0x16U;   ///< INTENSET (8)
constexpr uint32_t kSercomIntflag = 0x18U;    ///< INTFLAG (8)
constexpr uint32_t kSercomStatus = 0x1AU;     ///< STATUS (16)
constexpr uint32_t kSercomSyncbusy = 0x1CU;   ///< SYNCBUSY (32): SWRST 0, ENABLE 1, SYSOP/CTRLB 2
constexpr uint32_t kSercomAddr = 0x24U;       ///< I²C ADDR (32)
constexpr uint32_t kSercomData = 0x28U;       ///< DATA (I²C: 8, USART: 16)
constexpr uint32_t kCtrlaSwrst = 1UL << 0U;   ///< CTRLA.SWRST
constexpr uint32_t kCtrlaEnable = 1UL << 1U;  ///< CTRLA.ENABLE
constexpr uint32_t kSyncSwrst = 1UL << 0U;    ///< SYNCBUSY.SWRST
constexpr uint32_t kSyncEnable = 1UL << 1U;   ///< SYNCBUSY.ENABLE
constexpr uint32_t kSyncSysop = 1UL << 2U;    ///< SYNCBUSY.SYSOP (I²C) / CTRLB (USART)

// SERCOM I²C master
constexpr uint32_t kI2cmModeMaster = 5UL << 2U;     ///< CTRLA.MODE = I2C master
constexpr uint32_t kI2cmSdahold450ns = 2UL << 20U;  ///< CTRLA.SDAHOLD = 300–600 ns
constexpr uint32_t kI2cmSmen = 1UL << 8U;           ///< CTRLB.SMEN (smart mode: reading DATA acknowledges)
constexpr uint32_t kI2cmCmdStop = 3UL << 16U;       ///< CTRLB.CMD = acknowledge action, then STOP
constexpr uint32_t kI2cmAckact = 1UL << 18U;        ///< CTRLB.ACKACT (1 = NACK)
constexpr uint8_t kI2cmFlagMb = 0x01U;              ///< INTFLAG.MB (master on bus: a write is done)
constexpr uint8_t kI2cmFlagSb = 0x02U;              ///< INTFLAG.SB (slave on bus: a byte was read)
constexpr uint16_t kI2cmBusErr = 0x0001U;           ///< STATUS.BUSERR
constexpr uint16_t kI2cmArbLost = 0x0002U;          ///< STATUS.ARBLOST
constexpr uint16_t kI2cmRxNack = 0x0004U;           ///< STATUS.RXNACK
constexpr uint16_t kI2cmBusStateIdle = 0x0010U;     ///< STATUS.BUSSTATE = IDLE (written to force it)

// SERCOM USART
constexpr uint32_t kUsartModeInternal = 1UL << 2U;  ///< CTRLA.MODE = USART, internal clock
constexpr uint32_t kUsartTxpoPad0 = 0UL << 16U;     ///< CTRLA.TXPO: TxD on PAD[0]
constexpr uint32_t kUsartRxpoPad1 = 1UL << 20U;     ///< CTRLA.RXPO: RxD on PAD[1]
constexpr uint32_t kUsartDord = 1UL << 30U;         ///< CTRLA.DORD: LSB first
constexpr uint32_t kUsartTxen = 1UL << 16U;         ///< CTRLB.TXEN
constexpr uint32_t kUsartRxen = 1UL << 17U;         ///< CTRLB.RXEN
constexpr uint8_t kUsartDre = 0x01U;                ///< INTFLAG.DRE (data register empty)
constexpr uint8_t kUsartRxc = 0x04U;                ///< INTFLAG.RXC (receive complete)
constexpr uint8_t kUsartError = 0x80U;              ///< INTFLAG.ERROR

// TC
constexpr uint32_t kTcCtrla = 0x00U;            ///< CTRLA (32): SWRST 0, ENABLE 1, MODE 3:2, PRESCALER 10:8
constexpr uint32_t kTcCtrlbset = 0x05U;         ///< CTRLBSET (8): CMD 7:5
constexpr uint32_t kTcIntenset = 0x09U;         ///< INTENSET (8): OVF 0
constexpr uint32_t kTcIntflag = 0x0AU;          ///< INTFLAG (8): OVF 0
constexpr uint32_t kTcWave = 0x0CU;             ///< WAVE (8): WAVEGEN 1:0
constexpr uint32_t kTcSyncbusy = 0x10U;         ///< SYNCBUSY (32): SWRST 0, ENABLE 1, CTRLB 2, COUNT 4, CC0 6
constexpr uint32_t kTcCount = 0x14U;            ///< COUNT (16 or 32)
constexpr uint32_t kTcCc0 = 0x1CU;              ///< CC0 (16 or 32)
constexpr uint32_t kTcModeCount16 = 0UL << 2U;  ///< CTRLA.MODE = COUNT16
constexpr uint32_t kTcModeCount32 = 2UL << 2U;  ///< CTRLA.MODE = COUNT32 (TCn with TCn+1)
constexpr uint8_t kTcWaveMfrq = 1U;             ///< WAVE.WAVEGEN = MFRQ (top = CC0)
constexpr uint8_t kTcCmdReadsync = 4U << 5U;    ///< CTRLBSET.CMD = READSYNC
constexpr uint8_t kTcOvf = 0x01U;               ///< INTFLAG/INTEN.OVF
constexpr uint32_t kTcSyncCtrlb = 1UL << 2U;    ///< SYNCBUSY.CTRLB
constexpr uint32_t kTcSyncCount = 1UL << 4U;    ///< SYNCBUSY.COUNT
constexpr uint32_t kTcSyncCc0 = 1UL << 6U;      ///< SYNCBUSY.CC0

}  // namespace samc21
}  // namespace firmware
}  // namespace rimu
