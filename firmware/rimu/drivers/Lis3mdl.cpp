// SPDX-License-Identifier: Apache-2.0
#include "drivers/Lis3mdl.hpp"

namespace rimu {
namespace firmware {

using namespace lis3mdl;

Lis3mdl::Lis3mdl(const I2cBus& bus, const BoardClock& clock, uint8_t address)
    : m_bus(bus), m_clock(clock), m_address(address), m_mode(kModeMedium), m_present(false), m_errors(0) {}

SensorStatus Lis3mdl::init() {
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
    if (writeRegister(m_bus, m_address, kCtrlReg2, kSoftReset) != I2cStatus::Ok) {
        return SensorStatus::BusError;
    }
    m_clock.delayUs(m_clock.context, 1000U);
    m_mode = kModeMedium;
    if (writeRegister(m_bus, m_address, kCtrlReg1, ctrlReg1(m_mode)) != I2cStatus::Ok ||
        writeRegister(m_bus, m_address, kCtrlReg2, kFs4Gauss) != I2cStatus::Ok ||
        writeRegister(m_bus, m_address, kCtrlReg4, ctrlReg4(m_mode)) != I2cStatus::Ok ||
        writeRegister(m_bus, m_address, kCtrlReg5, kBdu) != I2cStatus::Ok ||
        writeRegister(m_bus, m_address, kCtrlReg3, kContinuous) != I2cStatus::Ok) {
        return SensorStatus::BusError;
    }
    uint8_t ctrl[5] = {};
    if (readRegisters(m_bus, m_address, static_cast<uint8_t>(kCtrlReg1 | kAutoIncrement), ctrl, 5U) != I2cStatus::Ok) {
        return SensorStatus::BusError;
    }
    if (ctrl[0] != ctrlReg1(m_mode) || (ctrl[1] & 0x60U) != kFs4Gauss || ctrl[2] != kContinuous ||
        ctrl[3] != ctrlReg4(m_mode) || ctrl[4] != kBdu) {
        return SensorStatus::BusError;
    }
    m_errors = 0;
    m_present = true;
    return SensorStatus::Ok;
}

I2cStatus Lis3mdl::configureRate(uint16_t readRateHz) {
    const uint8_t mode = readRateHz > 155U ? kModeMedium : kModeUltraHigh;
    if (mode == m_mode) {
        return I2cStatus::Ok;
    }
    I2cStatus s = writeRegister(m_bus, m_address, kCtrlReg1, ctrlReg1(mode));
    if (s == I2cStatus::Ok) {
        s = writeRegister(m_bus, m_address, kCtrlReg4, ctrlReg4(mode));
    }
    if (s == I2cStatus::Ok) {
        m_mode = mode;
    } else {
        ++m_errors;
    }
    return s;
}

I2cStatus Lis3mdl::read(Lis3mdlSample& out) {
    uint8_t b[6];
    const I2cStatus s = readRegisters(m_bus, m_address, static_cast<uint8_t>(kOutXL | kAutoIncrement), b, 6U);
    if (s != I2cStatus::Ok) {
        ++m_errors;
        return s;
    }
    for (uint8_t i = 0; i < 3U; ++i) {
        out.mag[i] = readLe16(b + 2U * i);
    }
    return I2cStatus::Ok;
}

}  // namespace firmware
}  // namespace rimu
