// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file Lsm6ds33.hpp
/// ST LSM6DS33 accelerometer + gyroscope (+ die temperature) over I²C, configured for what the lab's host scripts
/// assume (reference-hardware.md §2.3): gyroscope ±1000 °/s (35 m°/s per LSB), accelerometer ±8 g
/// (0.244 mg per LSB), both at 833 Hz so that the 500 Hz and 750 Hz actions always read a fresh sample.
/// One 14-byte burst from OUT_TEMP_L reads temperature, rate and acceleration (IF_INC auto-increment,
/// BDU so that the low and high bytes of a value belong to the same sample, little-endian).

#include "drivers/Bus.hpp"

namespace rimu {
namespace firmware {

/// LSM6DS33 register map (the registers used here).
namespace lsm6ds33 {
constexpr uint8_t kAddressLow = 0x6AU;   ///< SA0 low
constexpr uint8_t kAddressHigh = 0x6BU;  ///< SA0 high (the MinIMU-9 v5 layout, default)
constexpr uint8_t kWhoAmI = 0x0FU;       ///< WHO_AM_I
constexpr uint8_t kWhoAmIValue = 0x69U;  ///< its fixed value
constexpr uint8_t kCtrl1Xl = 0x10U;      ///< CTRL1_XL: ODR_XL 7:4, FS_XL 3:2, BW_XL 1:0
constexpr uint8_t kCtrl2G = 0x11U;       ///< CTRL2_G: ODR_G 7:4, FS_G 3:2, FS_125 bit 1
constexpr uint8_t kCtrl3C = 0x12U;       ///< CTRL3_C: BOOT 7, BDU 6, IF_INC 2, BLE 1, SW_RESET 0
constexpr uint8_t kStatusReg = 0x1EU;    ///< STATUS_REG: TDA 2, GDA 1, XLDA 0
constexpr uint8_t kOutTempL = 0x20U;     ///< OUT_TEMP_L; OUTX_L_G at 0x22, OUTX_L_XL at 0x28
constexpr uint8_t kOutxLG = 0x22U;       ///< OUTX_L_G
constexpr uint8_t kOutxLXl = 0x28U;      ///< OUTX_L_XL

constexpr uint8_t kCtrl3SwReset = 0x01U;  ///< CTRL3_C SW_RESET
constexpr uint8_t kCtrl3Ble = 0x02U;      ///< CTRL3_C BLE (big-endian data)
constexpr uint8_t kCtrl3IfInc = 0x04U;    ///< CTRL3_C IF_INC (address auto-increment; reset value)
constexpr uint8_t kCtrl3Bdu = 0x40U;      ///< CTRL3_C BDU (block data update)
constexpr uint8_t kOdr833Hz = 0x07U;      ///< ODR code of 833 Hz (both sensors)
constexpr uint8_t kFsXl8g = 0x03U;        ///< FS_XL code of ±8 g
constexpr uint8_t kFsG1000dps = 0x02U;    ///< FS_G code of ±1000 °/s

/// CTRL1_XL written by init(): 833 Hz, ±8 g.
constexpr uint8_t kCtrl1XlValue = static_cast<uint8_t>((kOdr833Hz << 4U) | (kFsXl8g << 2U));
/// CTRL2_G written by init(): 833 Hz, ±1000 °/s.
constexpr uint8_t kCtrl2GValue = static_cast<uint8_t>((kOdr833Hz << 4U) | (kFsG1000dps << 2U));
/// CTRL3_C written by init(): BDU, IF_INC, little-endian.
constexpr uint8_t kCtrl3CValue = static_cast<uint8_t>(kCtrl3Bdu | kCtrl3IfInc);
/// Bytes of the data burst from OUT_TEMP_L: temperature, gyro x/y/z, acc x/y/z.
constexpr uint8_t kBurstBytes = 14U;
}  // namespace lsm6ds33

/// One LSM6DS33 sample, raw counts.
struct Lsm6ds33Sample {
    int16_t temperature = 0;  ///< 16 LSB/°C, 0 at 25 °C
    int16_t gyro[3] = {};     ///< x, y, z; 35 m°/s per LSB at ±1000 °/s
    int16_t acc[3] = {};      ///< x, y, z; 0.244 mg per LSB at ±8 g
};

/// @brief LSM6DS33 driver: identity check, reset, configuration, one-burst reads.
class Lsm6ds33 {
public:
    /// @param bus I²C bus @param clock delays @param address 7-bit address (default SA0 high)
    Lsm6ds33(const I2cBus& bus, const BoardClock& clock, uint8_t address = lsm6ds33::kAddressHigh);
    /// @brief Checks WHO_AM_I, resets the chip and configures ±1000 °/s, ±8 g, 833 Hz, BDU, IF_INC.
    SensorStatus init();
    /// @brief Reads temperature, rate and acceleration in one 14-byte burst.
    /// @param out receives the counts (unchanged on failure)
    I2cStatus read(Lsm6ds33Sample& out);
    /// @brief True after a successful init().
    bool present() const { return m_present; }
    /// @brief Failed transfers since init().
    uint32_t errors() const { return m_errors; }

private:
    I2cBus m_bus;
    BoardClock m_clock;
    uint8_t m_address;
    bool m_present;
    uint32_t m_errors;
};

}  // namespace firmware
}  // namespace rimu
