// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file LegacyScaling.hpp
/// The RIMU's raw counts to the physical values the lab's scripts computed (reference-hardware.md §2.3), written as
/// they compute them (double(raw)/2^k·FS) so that imported values equal the stored scaled variables bit for bit.
/// Used by the lab importer and by the session importer.

#include "engine/Recording.hpp"

#include <cstddef>
#include <cstdint>

namespace rimu::engine::legacy {

/// A three-axis sensor stream of the RIMU.
enum class Sensor : uint8_t { LsmGyr, LsmAcc, LisMag, BnoAcc, BnoMag, BnoGyr };

/// @brief Physical value of one raw count. @param axis 0..2 (the BNO mag of aquireIMU_BNO_4 runs is anisotropic)
inline double scaleRaw(Sensor s, LabScaling family, size_t axis, double raw) {
    switch (s) {
        case Sensor::LsmGyr:
            return raw / 32768.0 * 1000.0;  // DPS_MAX_IMU
        case Sensor::LsmAcc:
            return raw / 32768.0 * 8.0;  // G_MAX_IMU
        case Sensor::LisMag:
            // MICRO_TESLA_MAX = 40 in com_jig_rimu.m, GAUSS_MAX_IMU = 4 in aquireIMU_BNO_4.m
            return family == LabScaling::AquireBno4 ? raw / 32768.0 * 4.0 : raw / 32768.0 * 40.0;
        case Sensor::BnoAcc:
            return raw / 8192.0 * 8.0;  // G_MAX_BNO over 2^13
        case Sensor::BnoGyr:
            return raw / 32768.0 * 2000.0;  // DPS_MAX_BNO
        case Sensor::BnoMag:
            if (family == LabScaling::AquireBno4) {
                // BNO055 full ranges 1300 µT (x, y) and 2500 µT (z), /100 to gauss
                return axis < 2 ? raw / 8192.0 * 1300.0 / 100.0 : raw / 32768.0 * 2500.0 / 100.0;
            }
            return raw / 16384.0 * 40.0;
    }
    return raw;
}

/// @brief Unit text of a sensor's physical values under a scaling family.
inline const char* unitOf(Sensor s, LabScaling family) {
    switch (s) {
        case Sensor::LsmGyr:
        case Sensor::BnoGyr:
            return "deg/s";
        case Sensor::LsmAcc:
        case Sensor::BnoAcc:
            return "g";
        case Sensor::LisMag:
            return family == LabScaling::AquireBno4 ? "gauss" : "gauss x10 (raw*40/32768)";
        case Sensor::BnoMag:
            return family == LabScaling::AquireBno4 ? "gauss (x,y raw*13/8192, z raw*25/32768)" : "raw/409.6";
    }
    return "";
}

/// @brief LSM6DS33 temperature, °C: 16 LSB/°C, 0 at 25 °C.
inline double lsmTemperature(double raw) { return raw * 0.0625 + 25.0; }

/// @brief BNO055 quaternion scale: 2^14 LSB = 1.
inline constexpr double kQuatLsb = 16384.0;

}  // namespace rimu::engine::legacy
