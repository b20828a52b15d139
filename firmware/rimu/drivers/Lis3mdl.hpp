// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file Lis3mdl.hpp
/// ST LIS3MDL magnetometer over I²C, configured for what the lab's host scripts assume (reference-hardware.md
/// §2.3): ±4 gauss, 6842 LSB per gauss, continuous conversion. The output rate follows the action: medium
/// performance with FAST_ODR (560 Hz) for the 500 Hz actions, ultra-high performance (155 Hz) for the 100 Hz ones.
/// Multi-byte reads need bit 7 of the register address set (the LIS3MDL's auto-increment flag).

#include "drivers/Bus.hpp"

namespace rimu {
namespace firmware {

/// LIS3MDL register map (the registers used here).
namespace lis3mdl {
constexpr uint8_t kAddressLow = 0x1CU;     ///< SA1 low
constexpr uint8_t kAddressHigh = 0x1EU;    ///< SA1 high (the MinIMU-9 v5 layout, default)
constexpr uint8_t kWhoAmI = 0x0FU;         ///< WHO_AM_I
constexpr uint8_t kWhoAmIValue = 0x3DU;    ///< its fixed value
constexpr uint8_t kCtrlReg1 = 0x20U;       ///< TEMP_EN 7, OM 6:5 (x/y mode), DO 4:2, FAST_ODR 1, ST 0
constexpr uint8_t kCtrlReg2 = 0x21U;       ///< FS 6:5, REBOOT 3, SOFT_RST 2
constexpr uint8_t kCtrlReg3 = 0x22U;       ///< MD 1:0 (00 continuous, 11 power-down: reset value)
constexpr uint8_t kCtrlReg4 = 0x23U;       ///< OMZ 3:2 (z mode), BLE 1
constexpr uint8_t kCtrlReg5 = 0x24U;       ///< FAST_READ 7, BDU 6
constexpr uint8_t kStatusReg = 0x27U;      ///< ZYXDA 3 …
constexpr uint8_t kOutXL = 0x28U;          ///< OUT_X_L … OUT_Z_H at 0x2D
constexpr uint8_t kAutoIncrement = 0x80U;  ///< flag in the register address: increment during a burst
constexpr uint8_t kSoftReset = 0x04U;      ///< CTRL_REG2 SOFT_RST
constexpr uint8_t kFs4Gauss = 0x00U;       ///< CTRL_REG2 FS = ±4 gauss
constexpr uint8_t kContinuous = 0x00U;     ///< CTRL_REG3 MD = continuous
constexpr uint8_t kBdu = 0x40U;            ///< CTRL_REG5 BDU
constexpr uint8_t kModeMedium = 0x01U;     ///< OM/OMZ medium performance
constexpr uint8_t kModeUltraHigh = 0x03U;  ///< OM/OMZ ultra-high performance
constexpr uint8_t kFastOdr = 0x02U;        ///< CTRL_REG1 FAST_ODR
/// @brief CTRL_REG1 of an x/y mode with FAST_ODR (1000/560/300/155 Hz for low/medium/high/ultra-high).
constexpr uint8_t ctrlReg1(uint8_t mode) { return static_cast<uint8_t>((mode << 5U) | kFastOdr); }
/// @brief CTRL_REG4 of a z mode.
constexpr uint8_t ctrlReg4(uint8_t mode) { return static_cast<uint8_t>(mode << 2U); }
}  // namespace lis3mdl

/// One LIS3MDL sample, raw counts (6842 LSB per gauss at ±4 G).
struct Lis3mdlSample {
    int16_t mag[3] = {};  ///< x, y, z
};

/// @brief LIS3MDL driver.
class Lis3mdl {
public:
    /// @param bus I²C bus @param clock delays @param address 7-bit address (default SA1 high)
    Lis3mdl(const I2cBus& bus, const BoardClock& clock, uint8_t address = lis3mdl::kAddressHigh);
    /// @brief Checks WHO_AM_I, resets the chip, configures ±4 G, BDU and continuous conversion at 560 Hz.
    SensorStatus init();
    /// @brief Sets the output rate for reads at `readRateHz`: 560 Hz (medium performance) above 155 Hz, otherwise
    /// 155 Hz (ultra-high performance, less noise).
    I2cStatus configureRate(uint16_t readRateHz);
    /// @brief Reads x, y, z in one 6-byte burst.
    /// @param out receives the counts (unchanged on failure)
    I2cStatus read(Lis3mdlSample& out);
    /// @brief True after a successful init().
    bool present() const { return m_present; }
    /// @brief Failed transfers since init().
    uint32_t errors() const { return m_errors; }

private:
    I2cBus m_bus;
    BoardClock m_clock;
    uint8_t m_address;
    uint8_t m_mode;
    bool m_present;
    uint32_t m_errors;
};

}  // namespace firmware
}  // namespace rimu
