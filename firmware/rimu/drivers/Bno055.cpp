// SPDX-License-Identifier: Apache-2.0
#include "drivers/Bno055.hpp"

namespace rimu {
namespace firmware {

using namespace bno055;

Bno055::Bno055(const I2cBus& bus, const BoardClock& clock, uint8_t address)
    : m_bus(bus), m_clock(clock), m_address(address), m_post(0), m_present(false), m_errors(0), m_retries(0) {}

I2cStatus Bno055::setMode(uint8_t mode) {
    const I2cStatus s = writeRegister(m_bus, m_address, kOprMode, mode);
    m_clock.delayUs(m_clock.context, mode == kModeConfig ? kToConfigUs : kFromConfigUs + 13000UL);
    return s;
}

SensorStatus Bno055::init() {
    m_present = false;
    // After power-up the chip does not acknowledge its address until its boot (650 ms) is over.
    uint8_t id = 0;
    I2cStatus s = I2cStatus::AddressNack;
    for (uint8_t attempt = 0; attempt < 100U; ++attempt) {
        s = readRegister(m_bus, m_address, kChipId, id);
        if (s == I2cStatus::Ok && id == kChipIdValue) {
            break;
        }
        m_clock.delayUs(m_clock.context, 10000U);
    }
    if (s == I2cStatus::AddressNack) {
        return SensorStatus::NotFound;
    }
    if (s != I2cStatus::Ok) {
        return SensorStatus::BusError;
    }
    if (id != kChipIdValue) {
        return SensorStatus::WrongId;
    }
    if (writeRegister(m_bus, m_address, kPageId, 0U) != I2cStatus::Ok || setMode(kModeConfig) != I2cStatus::Ok ||
        readRegister(m_bus, m_address, kStResult, m_post) != I2cStatus::Ok ||
        writeRegister(m_bus, m_address, kPwrMode, kPowerNormal) != I2cStatus::Ok) {
        return SensorStatus::BusError;
    }
    m_clock.delayUs(m_clock.context, 10000U);
    if (writeRegister(m_bus, m_address, kUnitSel, kUnitSelValue) != I2cStatus::Ok ||
        writeRegister(m_bus, m_address, kSysTrigger, 0U) != I2cStatus::Ok || setMode(kModeNdof) != I2cStatus::Ok) {
        return SensorStatus::BusError;
    }
    uint8_t mode = 0;
    if (readRegister(m_bus, m_address, kOprMode, mode) != I2cStatus::Ok || (mode & 0x0FU) != kModeNdof) {
        return SensorStatus::BusError;
    }
    m_errors = 0;
    m_retries = 0;
    m_present = true;
    return SensorStatus::Ok;
}

I2cStatus Bno055::read(uint8_t blocks, Bno055Sample& out) {
    if (blocks == 0U) {
        return I2cStatus::Ok;
    }
    const uint8_t first =
        (blocks & kBnoRaw) != 0U ? kAccDataXLsb : ((blocks & kBnoQuat) != 0U ? kQuaDataWLsb : kLiaDataXLsb);
    const uint8_t end = (blocks & kBnoLinAcc) != 0U
                            ? uint8_t(kLiaDataXLsb + 6U)
                            : ((blocks & kBnoQuat) != 0U ? uint8_t(kQuaDataWLsb + 8U) : uint8_t(kGyrDataXLsb + 6U));
    const uint8_t length = static_cast<uint8_t>(end - first);
    uint8_t b[kLiaDataXLsb + 6U - kAccDataXLsb];
    I2cStatus s = readRegisters(m_bus, m_address, first, b, length);
    if (s != I2cStatus::Ok) {
        ++m_errors;
        s = readRegisters(m_bus, m_address, first, b, length);
        if (s != I2cStatus::Ok) {
            ++m_errors;
            return s;
        }
        ++m_retries;
    }
    if ((blocks & kBnoRaw) != 0U) {
        for (uint8_t i = 0; i < 3U; ++i) {
            out.acc[i] = readLe16(b + (kAccDataXLsb - first + 2 * i));
            out.mag[i] = readLe16(b + (kMagDataXLsb - first + 2 * i));
            out.gyro[i] = readLe16(b + (kGyrDataXLsb - first + 2 * i));
        }
    }
    if ((blocks & kBnoQuat) != 0U) {
        for (uint8_t i = 0; i < 4U; ++i) {
            out.quat[i] = readLe16(b + (kQuaDataWLsb - first + 2 * i));
        }
    }
    if ((blocks & kBnoLinAcc) != 0U) {
        for (uint8_t i = 0; i < 3U; ++i) {
            out.linAcc[i] = readLe16(b + (kLiaDataXLsb - first + 2 * i));
        }
    }
    return I2cStatus::Ok;
}

I2cStatus Bno055::readStatus(Bno055Status& out) {
    uint8_t b[kSysErr + 1U - kCalibStat];
    const I2cStatus s = readRegisters(m_bus, m_address, kCalibStat, b, sizeof b);
    if (s != I2cStatus::Ok) {
        ++m_errors;
        return s;
    }
    out.calibStat = b[0];
    out.selfTest = b[kStResult - kCalibStat];
    out.sysClkStatus = b[kSysClkStatus - kCalibStat];
    out.sysStatus = b[kSysStatus - kCalibStat];
    out.sysError = b[kSysErr - kCalibStat];
    return I2cStatus::Ok;
}

I2cStatus Bno055::runSelfTest() {
    I2cStatus s = setMode(kModeConfig);
    if (s == I2cStatus::Ok) {
        s = writeRegister(m_bus, m_address, kSysTrigger, kTriggerSelfTest);
    }
    // The test runs for a few hundred ms; SYS_STATUS reads 4 meanwhile.
    for (uint8_t i = 0; i < 40U && s == I2cStatus::Ok; ++i) {
        m_clock.delayUs(m_clock.context, 25000U);
        uint8_t status = 0;
        s = readRegister(m_bus, m_address, kSysStatus, status);
        if (s == I2cStatus::Ok && status != kSysStatusSelfTest) {
            break;
        }
    }
    const I2cStatus back = setMode(kModeNdof);
    if (s != I2cStatus::Ok || back != I2cStatus::Ok) {
        ++m_errors;
    }
    return s != I2cStatus::Ok ? s : back;
}

}  // namespace firmware
}  // namespace rimu
