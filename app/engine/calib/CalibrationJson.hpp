// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file CalibrationJson.hpp
/// What `rimu calibrate` and the calibration wizards share: the choice of the stream a magnetometer or gyro
/// calibration reads, and the JSON of the mag and gyro results (the keys of product.md's `rimu calibrate --json`).

#include "engine/Recording.hpp"
#include "engine/calib/GyroFit.hpp"
#include "engine/calib/MagFit.hpp"

#include <QJsonObject>
#include <QString>

#include <string>
#include <vector>

namespace rimu::engine {

/// @brief The kind of sensor calibration: magnetometer ellipsoid or gyro bias/gain.
enum class CalibrationKind { Mag, Gyro };

/// @brief The streams a calibration of `kind` may read for `sensor`, in order of preference.
/// @param sensor "" (automatic: the RIMU's own sensor first, then a single-IMU file such as BROAD or CSV, then the
///        BNO055), "lis3mdl" (mag only), "lsm6ds33" (gyro only) or "bno055"
/// @return one stream key for a named sensor, three for automatic; empty when `sensor` is unknown or has no such
///         stream (the LIS3MDL has no gyroscope, the LSM6DS33 no magnetometer)
std::vector<std::string> calibrationStreamCandidates(CalibrationKind kind, const QString& sensor);

/// @brief The first of `calibrationStreamCandidates(kind, sensor)` that `recording` has.
/// @return the stream key; empty when the recording has none of them
std::string findCalibrationStream(const Recording& recording, CalibrationKind kind, const QString& sensor);

/// @brief The sensor part of a stream key ("lis3mdl.mag" → "lis3mdl").
QString calibrationSensorOf(const std::string& stream);

/// @brief The JSON of a magnetometer calibration (kind, file, sensor, stream, unit, Ca, Cb, residual, coverage, …,
/// warnings), as `rimu calibrate mag --json` writes it.
/// @param r the fit
/// @param file the recording it was fitted to, as given by the user
/// @param stream the stream key fitted
/// @param unit the unit of that stream
QJsonObject magCalibrationJson(const MagFitResult& r, const QString& file, const std::string& stream,
                               const std::string& unit);

/// @brief The JSON of a gyro calibration (kind, file, sensor, stream, unit, bias, gain, fits, windows, ramps, timing,
/// warnings), as `rimu calibrate gyro --json` writes it. Non-finite numbers of the fits, windows and ramps are null.
/// @param r the fit
/// @param file the recording it was fitted to, as given by the user
QJsonObject gyroCalibrationJson(const GyroFitResult& r, const QString& file);

}  // namespace rimu::engine
