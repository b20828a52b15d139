// SPDX-License-Identifier: Apache-2.0
#include "rimu/core/protocol/Crc16.hpp"

namespace rimu {
namespace core {
namespace protocol {

uint16_t crc16Update(uint16_t crc, uint8_t byte) {
    // Byte-wise form of the 0x1021 polynomial division (no table): x collects the 8 feedback bits, whose
    // contributions are x·2^12, x·2^5 and x.
    uint16_t x = uint16_t(uint16_t(crc >> 8U) ^ byte);
    x = uint16_t(x ^ uint16_t(x >> 4U));
    return uint16_t(uint16_t(crc << 8U) ^ uint16_t(x << 12U) ^ uint16_t(x << 5U) ^ x);
}

uint16_t crc16(const uint8_t* data, size_t length, uint16_t crc) {
    for (size_t i = 0; i < length; ++i) {
        crc = crc16Update(crc, data[i]);
    }
    return crc;
}

}  // namespace protocol
}  // namespace core
}  // namespace rimu
