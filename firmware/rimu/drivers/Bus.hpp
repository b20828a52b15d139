// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file Bus.hpp
/// What the sensor drivers need from a board: an I²C master (two blocking transfers) and a clock (µs and a
/// blocking delay). Both are plain structs of function pointers with a context, so that the SAMC21 board, the host
/// board with simulated chips and the tests plug in without virtual functions.

#include <stddef.h>
#include <stdint.h>

namespace rimu {
namespace firmware {

/// Result of an I²C transfer.
enum class I2cStatus : uint8_t {
    Ok = 0,       ///< done
    AddressNack,  ///< no device acknowledged the address (absent, or busy booting)
    DataNack,     ///< the device refused a data byte
    Timeout,      ///< the transfer did not finish in time (e.g. SCL held low by clock stretching for too long)
    BusError,     ///< arbitration lost or an illegal bus condition
};

/// @brief An I²C master. Addresses are 7-bit. Both transfers block until done or failed and end with a STOP.
struct I2cBus {
    void* context;  ///< passed to every call
    /// Writes `length` bytes (the first is usually the register address).
    I2cStatus (*write)(void* context, uint8_t address, const uint8_t* data, uint16_t length);
    /// Writes `txLength` bytes, then a repeated START and reads `rxLength` bytes (the last one NACKed).
    I2cStatus (*writeRead)(void* context, uint8_t address, const uint8_t* tx, uint16_t txLength, uint8_t* rx,
                           uint16_t rxLength);
};

/// @brief A monotonic µs clock and a blocking delay.
struct BoardClock {
    void* context;                                    ///< passed to every call
    uint32_t (*micros)(void* context);                ///< µs since power-up (wraps after 71.6 min)
    void (*delayUs)(void* context, uint32_t micros);  ///< waits at least `micros` µs
};

/// @brief Writes one register: `reg`, `value`.
/// @param bus the bus
/// @param address 7-bit device address
/// @param reg register address
/// @param value value
I2cStatus writeRegister(const I2cBus& bus, uint8_t address, uint8_t reg, uint8_t value);

/// @brief Reads `length` consecutive registers from `reg` in one transfer (the device's auto-increment rules apply).
/// @param bus the bus
/// @param address 7-bit device address
/// @param reg first register address (as sent; some chips want a flag bit in it)
/// @param out destination, `length` bytes
/// @param length bytes to read
I2cStatus readRegisters(const I2cBus& bus, uint8_t address, uint8_t reg, uint8_t* out, uint16_t length);

/// @brief Reads one register.
I2cStatus readRegister(const I2cBus& bus, uint8_t address, uint8_t reg, uint8_t& value);

/// @brief Little-endian int16 from two bytes (low first).
inline int16_t readLe16(const uint8_t* p) { return static_cast<int16_t>(static_cast<uint16_t>(p[0] | (p[1] << 8U))); }

/// Result of a driver's initialisation.
enum class SensorStatus : uint8_t {
    Ok = 0,    ///< found and configured
    NotFound,  ///< no answer at the address (or not within the boot time)
    WrongId,   ///< a device answered with another identity
    BusError,  ///< a transfer failed during configuration
};

}  // namespace firmware
}  // namespace rimu
