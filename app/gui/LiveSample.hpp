// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file LiveSample.hpp
/// One RIMU sample as the live views receive it (from a connected link or from the session of a running lab run),
/// and its physical values with the lab's legacy scaling (engine/io/LegacyScaling.hpp, as the session importer
/// scales them).

#include "engine/Recording.hpp"

#include "rimu/core/protocol/RimuLegacy.hpp"

#include <cstdint>
#include <vector>

namespace rimu::gui {

/// @brief A decoded RIMU sample with its times.
struct LiveSample {
    double t = 0.0;                  ///< device time, s: the sample index over the action's rate (counts lost packets)
    double rxS = 0.0;                ///< host receive time, s (steady clock; only differences are meaningful)
    core::protocol::RimuSample raw;  ///< raw counts and the fields present
};

/// @brief The physical values of a sample (what the plots and the live filters use).
struct PhysicalSample {
    double t = 0.0;                    ///< device time, s
    bool hasLsm = false;               ///< LSM6DS33 gyro and acc present
    bool hasLis = false;               ///< LIS3MDL field present
    bool hasBno = false;               ///< BNO055 raw acc, mag and gyro present
    bool hasQuat = false;              ///< BNO055 quaternion present
    bool hasTemp = false;              ///< LSM6DS33 temperature present
    bool implausible = false;          ///< the decoder flagged the packet
    engine::Vec3 lsmGyrDps{};          ///< LSM6DS33 rate, °/s
    engine::Vec3 lsmAccG{};            ///< LSM6DS33 acceleration, g
    engine::Vec3 lisMag{};             ///< LIS3MDL field, raw·40/32768 (the lab's "gauss ×10")
    engine::Vec3 bnoAccG{};            ///< BNO055 acceleration, g
    engine::Vec3 bnoMag{};             ///< BNO055 field, raw/409.6 (the lab's scaling)
    engine::Vec3 bnoGyrDps{};          ///< BNO055 rate, °/s
    engine::Quat bnoQuat{1, 0, 0, 0};  ///< BNO055 quaternion w x y z (normalised)
    double temperatureC = 0.0;         ///< LSM6DS33 temperature, °C
};

/// @brief Scales a sample as the session importer does (LabScaling::JigRun).
PhysicalSample toPhysical(const LiveSample& sample);

}  // namespace rimu::gui
