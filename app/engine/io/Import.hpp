// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file Import.hpp
/// Reading recordings and calibration files. Every function throws `InputError` naming the file and the variable
/// for bad input (missing variables, wrong types, mismatched lengths, truncated files), never crashes, and returns
/// a recording that passes `checkConsistency`.

#include "engine/Calibration.hpp"
#include "engine/Recording.hpp"

#include <string>

namespace rimu::engine {

/// @brief Reads any supported recording, detecting the format by content (not by file name): the lab's MATLAB
/// workspace files (jig runs and aquireIMU_BNO_4 runs), BROAD trials, CSV (with `columnMap` when given).
Recording loadRecording(const std::string& path);

/// @brief The lab's MATLAB v5 workspace files (reference-hardware.md §3), both scaling families; the all-zero last
/// sample is flagged invalid in every stream.
Recording importLabMat(const std::string& path);

/// @brief A BROAD trial (reference-method.md §10): imu_gyr rad/s, imu_acc m/s², imu_mag µT, opt_quat, movement.
Recording importBroadMat(const std::string& path);

/// @brief LIS3MDL calibration: a MATLAB file with `Ca` (3×3) and `Cb` (3×1), e.g. LIS_cal_mat.mat, or the CSV form
/// (cal_LIS_cal_mat.csv).
MagCalibration loadMagCalibration(const std::string& path);

/// @brief The alignment polynomials (alignment_polynomials.csv as in the shared datasets, or our JSON export) and/or
/// the constant offset of `rimu align --offset` (JSON {"offset": {"quaternion": [w, x, y, z]}}; with the offset
/// alone the polynomials are zero).
AlignmentPolynomials loadAlignmentPolynomials(const std::string& path);

}  // namespace rimu::engine
