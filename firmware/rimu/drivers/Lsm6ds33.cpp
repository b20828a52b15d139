// SPDX-License-Identifier: Apache-2.0
#include "drivers/Lsm6ds33.hpp"

namespace rimu {
namespace firmware {

using namespace lsm6ds33;

Lsm6ds33::Lsm6ds33(const I2cBus& bus, const BoardClock& clock, uint8_t address)
    : m_bus(bus), m_clock(clock), m_address(address), m_present(false), m_errors(0) {}

SensorStatus Lsm6ds33::init() {
    m_present = false;
    uint8_t id = 0;
    const I2cStatus s = readRegister(m_bus, m_address, kWhoAmI, id);
    if (s == I2cStatus::AddressNack) {
        return SensorStatus::NotFound;
    }
    if (s != I2cStatus::Ok) {
        return SensorStatus::BusError;
    }
    if (id != kWhoAmIValue) {
        return SensorStatus::WrongId;
    }
    // Software reset; the bit clears itself within ~50 µs (datasheet: poll it).
    if (writeRegister(m_bus, m_address, kCtrl3C, static_cast<uint8_t>(kCtrl3IfInc | kCtrl3SwReset)) != I2cStatus::Ok) {
        return SensorStatus::BusError;
    }
    uint8_t ctrl3 = kCtrl3SwReset;
    for (uint8_t i = 0; i < 10U && (ctrl3 & kCtrl3SwReset) != 0U; ++i) {
        m_clock.delayUs(m_clock.context, 100U);
        if (readRegister(m_bus, m_address, kCtrl3C, ctrl3) != I2cStatus::Ok) {
            return SensorStatus::BusError;
        }
    }
    if ((ctrl3 & kCtrl3SwReset) != 0U) {
        return SensorStatus::BusError;
    }
    if (writeRegister(m_bus, m_address, kCtrl3C, kCtrl3CValue) != I2cStatus::Ok ||
        writeRegister(m_bus, m_address, kCtrl1Xl, kCtrl1XlValue) != I2cStatus::Ok ||
        writeRegister(m_bus, m_address, kCtrl2G, kCtrl2GValue) != I2cStatus::Ok) {
        return SensorStatus::BusError;
    }
    // Read back the configuration: a chip that ignored a write would scale every sample wrongly.
    uint8_t ctrl[3] = {};
    if (readRegisters(m_bus, m_address, kCtrl1Xl, ctrl, 3U) != I2cStatus::Ok) {
        return SensorStatus::BusError;
    }
    if (ctrl[0] != kCtrl1XlValue || ctrl[1] != kCtrl2GValue || ctrl[2] != kCtrl3CValue) {
        return SensorStatus::BusError;
    }
    // The gyroscope needs a few samples to settle after power-down → active (datasheet turn-on time).
    m_clock.delayUs(m_clock.context, 20000U);
    m_errors = 0;
    m_present = true;
    return SensorStatus::Ok;
}

I2cStatus Lsm6ds33::read(Lsm6ds33Sample& out) {
    uint8_t b[kBurstBytes];
    const I2cStatus s = readRegisters(m_bus, m_address, kOutTempL, b, kBurstBytes);
    if (s != I2cStatus::Ok) {
        ++m_errors;
        return s;
    }
    out.temperature = readLe16(b);
    for (uint8_t i = 0; i < 3U; ++i) {
        out.gyro[i] = readLe16(b + 2U + 2U * i);
        out.acc[i] = readLe16(b + 8U + 2U * i);
    }
    return I2cStatus::Ok;
}

}  // namespace firmware
}  // namespace rimu
