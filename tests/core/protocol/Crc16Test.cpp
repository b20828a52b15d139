// SPDX-License-Identifier: Apache-2.0
// CRC-16/CCITT-FALSE: catalogue check value, more known answers, and agreement with a bit-serial reference.

#include "rimu/core/protocol/Crc16.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace {

using rimu::core::protocol::crc16;
using rimu::core::protocol::crc16Update;
using rimu::core::protocol::kCrc16Init;

// Straight from the definition: MSB-first long division by x^16 + x^12 + x^5 + 1, one bit at a time.
uint16_t referenceCrc(const std::vector<uint8_t>& data) {
    uint16_t crc = 0xFFFF;
    for (uint8_t byte : data) {
        for (int bit = 7; bit >= 0; --bit) {
            const bool in = ((byte >> bit) & 1U) != 0;
            const bool top = (crc & 0x8000U) != 0;
            crc = uint16_t(crc << 1U);
            if (in != top) {
                crc ^= 0x1021U;
            }
        }
    }
    return crc;
}

std::vector<uint8_t> bytesOf(const std::string& s) { return std::vector<uint8_t>(s.begin(), s.end()); }

TEST(Crc16, CatalogueCheckValue) {
    const auto v = bytesOf("123456789");
    EXPECT_EQ(crc16(v.data(), v.size()), 0x29B1);  // CRC-16/CCITT-FALSE (IBM-3740) "check" in the CRC catalogue
}

TEST(Crc16, MoreKnownAnswers) {
    EXPECT_EQ(crc16(nullptr, 0), 0xFFFF);  // no data: the initial value
    const auto a = bytesOf("A");
    EXPECT_EQ(crc16(a.data(), a.size()), 0xB915);
    const std::vector<uint8_t> zero(1, 0);
    EXPECT_EQ(crc16(zero.data(), zero.size()), 0xE1F0);
}

TEST(Crc16, IncrementalEqualsOneShot) {
    const auto v = bytesOf("The quick brown fox jumps over the lazy dog");
    for (size_t split = 0; split <= v.size(); ++split) {
        const uint16_t first = crc16(v.data(), split);
        EXPECT_EQ(crc16(v.data() + split, v.size() - split, first), crc16(v.data(), v.size())) << split;
    }
    uint16_t c = kCrc16Init;
    for (uint8_t b : v) {
        c = crc16Update(c, b);
    }
    EXPECT_EQ(c, crc16(v.data(), v.size()));
}

TEST(Crc16, AgreesWithBitSerialReference) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 500; ++trial) {
        std::vector<uint8_t> v(rng() % 100);
        for (auto& b : v) {
            b = uint8_t(rng());
        }
        ASSERT_EQ(crc16(v.data(), v.size()), referenceCrc(v)) << trial;
    }
}

TEST(Crc16, DetectsEverySingleBitError) {
    auto v = bytesOf("RIMU framed protocol");
    const uint16_t good = crc16(v.data(), v.size());
    for (size_t i = 0; i < v.size(); ++i) {
        for (int bit = 0; bit < 8; ++bit) {
            v[i] = uint8_t(v[i] ^ (1U << bit));
            EXPECT_NE(crc16(v.data(), v.size()), good);
            v[i] = uint8_t(v[i] ^ (1U << bit));
        }
    }
}

}  // namespace
