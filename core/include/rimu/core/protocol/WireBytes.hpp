// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file WireBytes.hpp
/// Little-endian field access for every wire format of the project. Explicit byte packing, never a struct cast, so
/// the result is the same on the AVR (16-bit int), the Cortex-M and the desktop.

#include <stdint.h>

namespace rimu {
namespace core {
namespace protocol {

/// @brief Writes `v` as 2 little-endian bytes at `p`.
inline void putU16(uint8_t* p, uint16_t v) {
    p[0] = uint8_t(v & 0xFFU);
    p[1] = uint8_t(v >> 8U);
}

/// @brief Writes `v` (two's complement) as 2 little-endian bytes at `p`.
inline void putI16(uint8_t* p, int16_t v) { putU16(p, uint16_t(v)); }

/// @brief Writes `v` as 4 little-endian bytes at `p`.
inline void putU32(uint8_t* p, uint32_t v) {
    p[0] = uint8_t(v & 0xFFUL);
    p[1] = uint8_t((v >> 8U) & 0xFFUL);
    p[2] = uint8_t((v >> 16U) & 0xFFUL);
    p[3] = uint8_t(v >> 24U);
}

/// @brief Writes `v` (two's complement) as 4 little-endian bytes at `p`.
inline void putI32(uint8_t* p, int32_t v) { putU32(p, uint32_t(v)); }

/// @brief Reads 2 little-endian bytes at `p`.
inline uint16_t getU16(const uint8_t* p) { return uint16_t(uint16_t(p[0]) | uint16_t(uint16_t(p[1]) << 8U)); }

/// @brief Converts the 16 bits of a two's-complement value to int16 without implementation-defined conversions.
constexpr int16_t toInt16(uint16_t u) { return u < 0x8000U ? int16_t(u) : int16_t(int32_t(u) - 65536L); }

/// @brief Reads a two's-complement int16 from 2 little-endian bytes at `p`.
inline int16_t getI16(const uint8_t* p) { return toInt16(getU16(p)); }

/// @brief Reads 4 little-endian bytes at `p`.
inline uint32_t getU32(const uint8_t* p) {
    return uint32_t(p[0]) | (uint32_t(p[1]) << 8U) | (uint32_t(p[2]) << 16U) | (uint32_t(p[3]) << 24U);
}

/// @brief Reads a two's-complement int32 from 4 little-endian bytes at `p`.
inline int32_t getI32(const uint8_t* p) {
    const uint32_t u = getU32(p);
    return u < 0x80000000UL ? int32_t(u) : int32_t(u - 0x80000000UL) - 2147483647L - 1L;
}

}  // namespace protocol
}  // namespace core
}  // namespace rimu
