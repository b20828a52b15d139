// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file Serial.hpp
/// USART0 of the ATmega2560 (the Arduino Mega's USB-serial port), register level: 57600 baud 8N1 as the 2018
/// firmware's `Serial.begin(57600)` set it (UBRR 16 without double speed, the Arduino core's choice for 57600 at
/// 16 MHz), interrupt-driven receive and transmit rings.

#include <stdint.h>

namespace rimu {
namespace firmware {
namespace jig {
namespace serial {

/// @brief Configures USART0 and enables its receive interrupt.
void init();

/// @brief True when a received byte is waiting (safe with interrupts off).
bool available();

/// @brief Takes the oldest received byte.
/// @param byte receives it
/// @return false when nothing was received
bool read(uint8_t& byte);

/// @brief Queues `length` bytes for sending, all or none.
/// @param bytes data
/// @param length number of bytes (at most the ring size, 64)
/// @return false when the ring has no room for all of them
bool tryWrite(const uint8_t* bytes, uint8_t length);

/// @brief Queues `length` bytes, waiting for room.
/// @param bytes data
/// @param length number of bytes
void write(const uint8_t* bytes, uint8_t length);

/// @brief Bytes lost because the receive ring was full.
uint16_t rxOverflows();

}  // namespace serial
}  // namespace jig
}  // namespace firmware
}  // namespace rimu
