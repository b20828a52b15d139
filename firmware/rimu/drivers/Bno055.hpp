// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file Bno055.hpp
/// Bosch BNO055 9-axis sensor with on-chip fusion over I²C, in NDOF mode with the default units that the lab's host
/// scripts assume (reference-hardware.md §2.3): acceleration 100 LSB per m/s² (±4 g), angular rate 16 LSB per °/s
/// (±2000 °/s), magnetic field 16 LSB per µT, quaternion 2^14 = 1.
///
/// Clock stretching: the BNO055 holds SCL low while its microcontroller prepares an answer (typically tens to
/// hundreds of µs, longer while the fusion runs). The board's I²C master must wait for SCL (the SAMC21 SERCOM does
/// this in hardware) and give up only after its timeout; a transfer that times out is retried once, and a sample
/// whose read failed keeps the previous values (the legacy stream must keep its length).
///
/// Burst reads: the data registers are contiguous, ACC (0x08) · MAG (0x0E) · GYR (0x14) · EUL · QUA (0x20) · LIA
/// (0x28), so each sample is one burst from the first to the last register needed.

#include "drivers/Bus.hpp"

namespace rimu {
namespace firmware {

/// BNO055 register map, page 0 (the registers used here).
namespace bno055 {
constexpr uint8_t kAddressLow = 0x28U;       ///< COM3 low (default)
constexpr uint8_t kAddressHigh = 0x29U;      ///< COM3 high
constexpr uint8_t kChipId = 0x00U;           ///< CHIP_ID
constexpr uint8_t kChipIdValue = 0xA0U;      ///< its fixed value
constexpr uint8_t kPageId = 0x07U;           ///< PAGE_ID
constexpr uint8_t kAccDataXLsb = 0x08U;      ///< ACC_DATA_X_LSB (then MAG 0x0E, GYR 0x14)
constexpr uint8_t kMagDataXLsb = 0x0EU;      ///< MAG_DATA_X_LSB
constexpr uint8_t kGyrDataXLsb = 0x14U;      ///< GYR_DATA_X_LSB
constexpr uint8_t kQuaDataWLsb = 0x20U;      ///< QUA_DATA_W_LSB (w, x, y, z)
constexpr uint8_t kLiaDataXLsb = 0x28U;      ///< LIA_DATA_X_LSB
constexpr uint8_t kTemp = 0x34U;             ///< TEMP
constexpr uint8_t kCalibStat = 0x35U;        ///< CALIB_STAT: sys 7:6, gyro 5:4, acc 3:2, mag 1:0
constexpr uint8_t kStResult = 0x36U;         ///< ST_RESULT: MCU 3, gyro 2, mag 1, acc 0
constexpr uint8_t kSysClkStatus = 0x38U;     ///< SYS_CLK_STATUS
constexpr uint8_t kSysStatus = 0x39U;        ///< SYS_STATUS
constexpr uint8_t kSysErr = 0x3AU;           ///< SYS_ERR
constexpr uint8_t kUnitSel = 0x3BU;          ///< UNIT_SEL
constexpr uint8_t kOprMode = 0x3DU;          ///< OPR_MODE
constexpr uint8_t kPwrMode = 0x3EU;          ///< PWR_MODE
constexpr uint8_t kSysTrigger = 0x3FU;       ///< SYS_TRIGGER: CLK_SEL 7, RST_INT 6, RST_SYS 5, Self_Test 0
constexpr uint8_t kModeConfig = 0x00U;       ///< OPR_MODE CONFIGMODE
constexpr uint8_t kModeNdof = 0x0CU;         ///< OPR_MODE NDOF (9-axis fusion, fast magnetometer calibration)
constexpr uint8_t kPowerNormal = 0x00U;      ///< PWR_MODE normal
constexpr uint8_t kUnitSelValue = 0x00U;     ///< m/s², °/s, degrees, °C, Windows orientation
constexpr uint8_t kTriggerSelfTest = 0x01U;  ///< SYS_TRIGGER Self_Test
constexpr uint8_t kTriggerResetSys = 0x20U;  ///< SYS_TRIGGER RST_SYS
constexpr uint32_t kBootTimeUs = 650000UL;   ///< power-on reset to first answer (datasheet: 650 ms)
constexpr uint32_t kToConfigUs = 19000UL;    ///< any mode → CONFIGMODE
constexpr uint32_t kFromConfigUs = 7000UL;   ///< CONFIGMODE → any mode
constexpr uint8_t kSysStatusSelfTest = 4U;   ///< SYS_STATUS while the self-test runs
}  // namespace bno055

/// Register blocks of a BNO055 data read (bits of Bno055::read()'s `blocks`).
enum Bno055Block : uint8_t {
    kBnoRaw = 1U,     ///< acceleration, magnetic field, angular rate (0x08–0x19)
    kBnoQuat = 2U,    ///< quaternion (0x20–0x27)
    kBnoLinAcc = 4U,  ///< linear acceleration (0x28–0x2D)
};

/// One BNO055 sample, raw counts.
struct Bno055Sample {
    int16_t acc[3] = {};     ///< x, y, z; 100 LSB per m/s²
    int16_t mag[3] = {};     ///< x, y, z; 16 LSB per µT
    int16_t gyro[3] = {};    ///< x, y, z; 16 LSB per °/s
    int16_t quat[4] = {};    ///< w, x, y, z; 2^14 = 1
    int16_t linAcc[3] = {};  ///< x, y, z; 100 LSB per m/s²
};

/// The BNO055 status registers.
struct Bno055Status {
    uint8_t calibStat = 0;     ///< CALIB_STAT
    uint8_t selfTest = 0;      ///< ST_RESULT
    uint8_t sysClkStatus = 0;  ///< SYS_CLK_STATUS
    uint8_t sysStatus = 0;     ///< SYS_STATUS
    uint8_t sysError = 0;      ///< SYS_ERR
};

/// @brief BNO055 driver.
class Bno055 {
public:
    /// @param bus I²C bus @param clock delays @param address 7-bit address (default COM3 low)
    Bno055(const I2cBus& bus, const BoardClock& clock, uint8_t address = bno055::kAddressLow);
    /// @brief Waits for the chip (up to 1 s after power-up), checks CHIP_ID, reads the power-on self-test, and
    /// configures normal power, the default units, the internal oscillator and NDOF fusion.
    SensorStatus init();
    /// @brief Reads the requested register blocks in one burst (retried once on a timeout or bus error).
    /// @param blocks Bno055Block bits
    /// @param out receives the blocks read (unchanged on failure)
    I2cStatus read(uint8_t blocks, Bno055Sample& out);
    /// @brief Reads CALIB_STAT … SYS_ERR in one burst.
    I2cStatus readStatus(Bno055Status& out);
    /// @brief Runs the built-in self-test (CONFIGMODE, Self_Test trigger, back to NDOF); the result lands in
    /// ST_RESULT. Takes about 0.5 s.
    I2cStatus runSelfTest();
    /// @brief ST_RESULT of the power-on self-test, read by init().
    uint8_t powerOnSelfTest() const { return m_post; }
    /// @brief True after a successful init().
    bool present() const { return m_present; }
    /// @brief Failed transfers since init() (each failed attempt).
    uint32_t errors() const { return m_errors; }
    /// @brief Reads that succeeded only on the retry.
    uint32_t retries() const { return m_retries; }

private:
    I2cStatus setMode(uint8_t mode);

    I2cBus m_bus;
    BoardClock m_clock;
    uint8_t m_address;
    uint8_t m_post;
    bool m_present;
    uint32_t m_errors;
    uint32_t m_retries;
};

}  // namespace firmware
}  // namespace rimu
