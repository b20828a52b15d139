// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file Crc16.hpp
/// CRC-16/CCITT-FALSE (also called CRC-16/IBM-3740): polynomial 0x1021, initial value 0xFFFF, no reflection, no
/// final XOR. Check value: the ASCII bytes "123456789" give 0x29B1. Computed without a lookup table so that it
/// costs no RAM on the ATmega2560 (a 512-byte table would live in SRAM there).

#include <stddef.h>
#include <stdint.h>

namespace rimu {
namespace core {
namespace protocol {

/// Initial value of CRC-16/CCITT-FALSE.
constexpr uint16_t kCrc16Init = 0xFFFFU;

/// @brief Advances a CRC-16/CCITT-FALSE by one byte (MSB first).
/// @param crc running CRC (start with kCrc16Init)
/// @param byte next message byte
/// @return updated CRC
uint16_t crc16Update(uint16_t crc, uint8_t byte);

/// @brief CRC-16/CCITT-FALSE of `length` bytes, continuing from `crc`.
/// @param data bytes (may be null when `length` is 0)
/// @param length number of bytes
/// @param crc running CRC; kCrc16Init for a fresh computation
/// @return CRC after the last byte
uint16_t crc16(const uint8_t* data, size_t length, uint16_t crc = kCrc16Init);

}  // namespace protocol
}  // namespace core
}  // namespace rimu
