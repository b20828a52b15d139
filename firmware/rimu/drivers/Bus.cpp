// SPDX-License-Identifier: Apache-2.0
#include "drivers/Bus.hpp"

namespace rimu {
namespace firmware {

I2cStatus writeRegister(const I2cBus& bus, uint8_t address, uint8_t reg, uint8_t value) {
    const uint8_t bytes[2] = {reg, value};
    return bus.write(bus.context, address, bytes, 2U);
}

I2cStatus readRegisters(const I2cBus& bus, uint8_t address, uint8_t reg, uint8_t* out, uint16_t length) {
    return bus.writeRead(bus.context, address, &reg, 1U, out, length);
}

I2cStatus readRegister(const I2cBus& bus, uint8_t address, uint8_t reg, uint8_t& value) {
    return readRegisters(bus, address, reg, &value, 1U);
}

}  // namespace firmware
}  // namespace rimu
