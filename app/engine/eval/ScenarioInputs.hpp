// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file ScenarioInputs.hpp
/// Steps 1–4 of the pipeline (reference-method.md §5.1–§5.4), shared by the jig evaluation and the static analyses:
/// the LSM6DS33 gyro bias and gain, the sensor combination of a scenario, and the static references.

#include "engine/Calibration.hpp"
#include "engine/Recording.hpp"
#include "engine/eval/JigPipeline.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rimu::bench {
class OrientationFilter;
}

namespace rimu::engine::pipeline {

/// The LSM6DS33 gyro gain every dissertation script applies (reference-method.md §5.1, §7.1).
inline constexpr double kLsmGyroGain = 1.1692104;

/// @brief Sensors a scenario reads (1–8; 0, the inverse-variance combination, reads all).
struct ScenarioUse {
    bool lsmGyr = false, bnoGyr = false, lsmAcc = false, bnoAcc = false, lisMag = false, bnoMag = false;
};

/// @brief The sensors of scenario 0–8.
ScenarioUse scenarioUse(uint8_t scenario);

/// @brief Mean of v[w.first..w.last] as MATLAB's mean: the sum, then one division.
Vec3 windowMean(const std::vector<Vec3>& v, SampleWindow w);

/// @brief One stream a scenario reads.
struct ScenarioStream {
    const char* key;        ///< its name in Recording::streams
    const Stream3* stream;  ///< never null
};

/// @brief The streams a scenario reads; throws InputError naming the recording and the lab variable when one is
/// absent.
std::vector<ScenarioStream> scenarioStreams(const Recording& rec, uint8_t scenario);

/// @brief The combined inputs of the filters and their static references.
struct ScenarioInputs {
    std::vector<Vec3> gyrDps;   ///< combined gyro, °/s, LSM bias-corrected and scaled
    std::vector<Vec3> acc;      ///< combined accelerometer, in the recording's unit
    std::vector<Vec3> mag;      ///< combined magnetometer, LIS3MDL calibrated
    Vec3 bwDps{0.0, 0.0, 0.0};  ///< mean combined gyro over the window, °/s
    Vec3 fn{0.0, 0.0, 1.0};     ///< mean acc over the window (not normalised)
    Vec3 mn{1.0, 0.0, 0.0};     ///< mean mag over the window (not normalised)
    bool accInG = true;         ///< the accelerometer stream the scenario reads is in g
};

/// @brief Steps 1, 3 and 4 (and 2 with a calibration) for one scenario.
/// @param window the static window: LSM gyro bias, inverse-variance learning (valid samples only), references
/// @param lisCal the LIS3MDL calibration, required when the scenario reads the LIS3MDL (ignored otherwise)
/// @param literalAverage (a + b)/2 as the dissertation's scripts compute it, also over invalid samples; otherwise
///        core's combineScenario, which leaves out a missing sensor
ScenarioInputs combineScenarioSensors(const Recording& rec, uint8_t scenario, SampleWindow window,
                                      const std::vector<uint8_t>& valid, const MagCalibration* lisCal,
                                      bool literalAverage);

/// @brief How a filter run treats invalid samples.
struct FilterRunRules {
    double rateHz = 100.0;  ///< sample rate, Hz
    /// The dissertation's scripts: every sample fed as recorded, and the MATLAB wrappers' NaN (from the first zero
    /// acc or mag on) reproduced. Otherwise invalid samples reach the filters as NaN gyro rates (skipped).
    bool matlabQuirks = false;
    bool nanGyroStartsMatlabNan = false;  ///< with matlabQuirks: a non-finite gyro also starts the NaN rows
};

/// @brief The MEKF (Gyro_lib_quat) over the inputs, conjugated to the convention of the other filters.
/// @param params mekf.* parameters @param qInit its initial quaternion
std::vector<Quat> runMekf(const ScenarioInputs& in, const std::vector<uint8_t>& valid,
                          const std::map<std::string, double>& params, const Quat& qInit, const FilterRunRules& rules);

/// @brief A filter of the registry over the inputs (already parametrised and reset), gyro bias-compensated with
/// the static bias as the dissertation's wrappers do.
std::vector<Quat> runRegistryFilter(bench::OrientationFilter& filter, const std::string& name, const ScenarioInputs& in,
                                    const std::vector<uint8_t>& valid, const FilterRunRules& rules);

/// @brief Whether `name` is one of the dissertation's four filters (they take the acceleration in g).
bool isDissertationFilter(const std::string& name);

}  // namespace rimu::engine::pipeline
