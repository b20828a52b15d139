// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file IoTestSupport.hpp
/// Helpers of the io tests: a scratch directory, a libmatio writer for hand-made MATLAB files, and a synthetic
/// BROAD-style trial whose sensors agree exactly with a known orientation.

#include "engine/Recording.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace rimu::test {

/// A fresh directory under the system temp folder, removed with everything in it on destruction.
class ScratchDir {
public:
    ScratchDir();
    ~ScratchDir();
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const std::filesystem::path& path() const { return m_path; }
    std::string file(const std::string& name) const { return (m_path / name).string(); }

private:
    std::filesystem::path m_path;
};

/// One variable of a hand-made MATLAB file.
struct TestVar {
    enum class Kind { Double, Logical, Text, Single };
    std::string name;
    Kind kind = Kind::Double;
    size_t rows = 0;
    size_t cols = 0;
    std::vector<double> data;  ///< column-major
    std::string text;          ///< for Kind::Text

    static TestVar matrix(std::string name, size_t rows, size_t cols, std::vector<double> columnMajor);
    static TestVar scalar(std::string name, double v);
    static TestVar logical(std::string name, std::vector<double> values);  ///< N×1
    static TestVar chars(std::string name, std::string text);
};

/// Writes `vars` with libmatio (v5 compressed, or v7.3 when `v73`); fails the test on error.
void writeMat(const std::string& path, const std::vector<TestVar>& vars, bool v73 = false);

/// Rows as an N×width column-major matrix.
std::vector<double> columnMajor(const std::vector<engine::Vec3>& rows);
std::vector<double> columnMajor(const std::vector<engine::Quat>& rows);

/// A synthetic BROAD-style trial: smooth rotation about all axes, exact gyro (body, rad/s), gravity reaction
/// (m/s², ENU up) and magnetic field (µT, north = ENU +y, 60° dip) in the body frame, truth orientation body → ENU.
struct SyntheticTrial {
    double rateHz = 285.71428571428572;
    std::vector<engine::Vec3> gyr, acc, mag;
    std::vector<engine::Quat> truth;
    std::vector<double> movement;  ///< 1 everywhere except the first and last second
};

/// `seconds` of data; `motionScale` scales the angular rates (1 ≈ up to 1.5 rad/s).
SyntheticTrial makeSyntheticTrial(double seconds, double motionScale = 1.0);

/// The BROAD variables of a trial, with `reference` as opt_quat.
std::vector<TestVar> broadVars(const SyntheticTrial& t, const std::vector<engine::Quat>& reference);

/// The trial as a Recording named `name`, with `reference` as the optical reference.
engine::Recording broadRecording(const SyntheticTrial& t, const std::vector<engine::Quat>& reference,
                                 const std::string& name);

/// Removes the variable `name` from `vars` (for missing-variable tests).
std::vector<TestVar> without(std::vector<TestVar> vars, const std::string& name);
/// Replaces the variable of the same name.
std::vector<TestVar> replaced(std::vector<TestVar> vars, const TestVar& v);

/// The workspace of `aquireIMU_BNO_4_temp.m` (RIMU action 0xAA, 40-byte packets with the LSM6DS33 temperature) as a
/// `save` after a run of `n` samples writes it: the raw counts giro_imu, acc_imu, mag_imu, acc_bno, giro_bno, Q and
/// `temperature` (1×n), `mag_bno` left at its preallocated zeros, the script's scaled variables (giro_imu_dps,
/// acc_imu_g, mag_imu_gaus ×4/32768, giro_bno_dps, acc_bno_g, temperature_C = temperature·0.0625 + 25), `t`, fs,
/// ACTION = 170 and the full-scale constants. Seeded counts; the last sample is all zero when `zeroLast`.
std::vector<TestVar> aquireTempWorkspace(size_t n, bool zeroLast, uint32_t seed = 1);
/// The variables `aquire_long_term.m` saves from that workspace (scaled values, temperature_C, t, Q, constants).
std::vector<TestVar> longTermVars(const std::vector<TestVar>& workspace);
/// The variable `name` of `vars`; fails the test (and returns an empty one) when absent.
TestVar findVar(const std::vector<TestVar>& vars, const std::string& name);

/// Writes bytes to a file.
void writeBytes(const std::string& path, const std::string& bytes);
/// Reads a whole file.
std::string readBytes(const std::string& path);

}  // namespace rimu::test
