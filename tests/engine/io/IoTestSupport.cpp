// SPDX-License-Identifier: Apache-2.0
#include "IoTestSupport.hpp"

#include <gtest/gtest.h>
#include <matio.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

namespace rimu::test {

using engine::Quat;
using engine::Vec3;

ScratchDir::ScratchDir() {
    static std::atomic<unsigned> counter{0};
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    m_path = std::filesystem::temp_directory_path() /
             ("rimu-io-test-" + std::to_string(stamp) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(m_path);
}

ScratchDir::~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(m_path, ec);
}

TestVar TestVar::matrix(std::string name, size_t rows, size_t cols, std::vector<double> columnMajor) {
    TestVar v;
    v.name = std::move(name);
    v.rows = rows;
    v.cols = cols;
    v.data = std::move(columnMajor);
    return v;
}

TestVar TestVar::scalar(std::string name, double value) { return matrix(std::move(name), 1, 1, {value}); }

TestVar TestVar::logical(std::string name, std::vector<double> values) {
    const size_t n = values.size();  // before the move below: argument evaluation order is unspecified
    TestVar v = matrix(std::move(name), n, 1, std::move(values));
    v.kind = Kind::Logical;
    return v;
}

TestVar TestVar::chars(std::string name, std::string text) {
    TestVar v;
    v.name = std::move(name);
    v.kind = Kind::Text;
    v.rows = 1;
    v.cols = text.size();
    v.text = text;
    return v;
}

void writeMat(const std::string& path, const std::vector<TestVar>& vars, bool v73) {
    mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, v73 ? MAT_FT_MAT73 : MAT_FT_MAT5);
    ASSERT_NE(mat, nullptr) << path;
    for (const TestVar& v : vars) {
        size_t dims[2] = {v.rows, v.cols};
        matvar_t* m = nullptr;
        std::vector<uint8_t> bytes;
        std::vector<float> singles;
        switch (v.kind) {
            case TestVar::Kind::Double:
                m = Mat_VarCreate(v.name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                  const_cast<double*>(v.data.data()), 0);
                break;
            case TestVar::Kind::Single:
                singles.assign(v.data.begin(), v.data.end());
                for (size_t i = 0; i < v.data.size(); ++i) {
                    singles[i] = static_cast<float>(v.data[i]);
                }
                m = Mat_VarCreate(v.name.c_str(), MAT_C_SINGLE, MAT_T_SINGLE, 2, dims, singles.data(), 0);
                break;
            case TestVar::Kind::Logical:
                for (double d : v.data) {
                    bytes.push_back(static_cast<uint8_t>(d));
                }
                m = Mat_VarCreate(v.name.c_str(), MAT_C_UINT8, MAT_T_UINT8, 2, dims, bytes.data(), MAT_F_LOGICAL);
                break;
            case TestVar::Kind::Text:
                bytes.assign(v.text.begin(), v.text.end());
                m = Mat_VarCreate(v.name.c_str(), MAT_C_CHAR, MAT_T_UINT8, 2, dims, bytes.data(), 0);
                break;
        }
        ASSERT_NE(m, nullptr) << v.name;
        EXPECT_EQ(Mat_VarWrite(mat, m, v73 ? MAT_COMPRESSION_NONE : MAT_COMPRESSION_ZLIB), 0) << v.name;
        Mat_VarFree(m);
    }
    Mat_Close(mat);
}

std::vector<double> columnMajor(const std::vector<Vec3>& rows) {
    const size_t n = rows.size();
    std::vector<double> out(3 * n);
    for (size_t k = 0; k < n; ++k) {
        out[k] = rows[k].x;
        out[n + k] = rows[k].y;
        out[2 * n + k] = rows[k].z;
    }
    return out;
}

std::vector<double> columnMajor(const std::vector<Quat>& rows) {
    const size_t n = rows.size();
    std::vector<double> out(4 * n);
    for (size_t k = 0; k < n; ++k) {
        out[k] = rows[k].w;
        out[n + k] = rows[k].x;
        out[2 * n + k] = rows[k].y;
        out[3 * n + k] = rows[k].z;
    }
    return out;
}

SyntheticTrial makeSyntheticTrial(double seconds, double motionScale) {
    SyntheticTrial t;
    const double dt = 1.0 / t.rateHz;
    const auto n = static_cast<size_t>(seconds * t.rateHz);
    const Vec3 upEnu{0.0, 0.0, 9.81};
    const double dip = 60.0 * 3.14159265358979323846 / 180.0;
    const Vec3 fieldEnu{0.0, 45.0 * std::cos(dip), -45.0 * std::sin(dip)};
    // Start tilted and turned, so that no axis is special.
    Quat q = Quat::fromAxisAngle(Vec3{0.3, -0.5, 0.8}.normalized(), 0.9);
    for (size_t k = 0; k < n; ++k) {
        const double s = static_cast<double>(k) * dt;
        const Vec3 w =
            Vec3{0.9 * std::sin(0.7 * s), 0.6 * std::sin(1.1 * s + 1.0), 1.2 * std::cos(0.5 * s)} * motionScale;
        // The gyro sample k is the rate over the step that ends at sample k, as a filter integrates it:
        // q_k = q_{k-1} ⊗ exp(ω_k dt), exactly for a rate held constant over the step.
        if (k > 0) {
            q = (q * Quat::fromRotationVector(w * dt)).normalized();
        }
        t.truth.push_back(q);
        t.gyr.push_back(w);
        t.acc.push_back(q.rotateInverse(upEnu));
        t.mag.push_back(q.rotateInverse(fieldEnu));
        t.movement.push_back(s >= 1.0 && s <= seconds - 1.0 ? 1.0 : 0.0);
    }
    return t;
}

std::vector<TestVar> broadVars(const SyntheticTrial& t, const std::vector<Quat>& reference) {
    const size_t n = t.gyr.size();
    return {TestVar::matrix("imu_gyr", n, 3, columnMajor(t.gyr)),
            TestVar::matrix("imu_acc", n, 3, columnMajor(t.acc)),
            TestVar::matrix("imu_mag", n, 3, columnMajor(t.mag)),
            TestVar::matrix("opt_quat", n, 4, columnMajor(reference)),
            TestVar::matrix("opt_pos", n, 3, std::vector<double>(3 * n, 0.25)),
            TestVar::scalar("sampling_rate", t.rateHz),
            TestVar::logical("movement", t.movement),
            TestVar::chars("info", "Synthetic BROAD-format trial written by the RIMU io tests")};
}

engine::Recording broadRecording(const SyntheticTrial& t, const std::vector<Quat>& reference, const std::string& name) {
    engine::Recording r;
    r.name = name;
    r.path = name + ".mat";
    r.kind = engine::RecordingKind::Optical;
    r.rateHz = t.rateHz;
    for (size_t k = 0; k < t.gyr.size(); ++k) {
        r.time.push_back(static_cast<double>(k) / t.rateHz);
        r.movement.push_back(t.movement[k] == 1.0 ? 1 : 0);
    }
    r.streams[engine::streams::kImuGyr] = engine::Stream3{"rad/s", t.rateHz, t.gyr, {}, {}};
    r.streams[engine::streams::kImuAcc] = engine::Stream3{"m/s^2", t.rateHz, t.acc, {}, {}};
    r.streams[engine::streams::kImuMag] = engine::Stream3{"uT", t.rateHz, t.mag, {}, {}};
    r.reference = reference;
    return r;
}

std::vector<TestVar> without(std::vector<TestVar> vars, const std::string& name) {
    std::vector<TestVar> out;
    for (auto& v : vars) {
        if (v.name != name) {
            out.push_back(std::move(v));
        }
    }
    return out;
}

std::vector<TestVar> replaced(std::vector<TestVar> vars, const TestVar& v) {
    for (auto& x : vars) {
        if (x.name == v.name) {
            x = v;
        }
    }
    return vars;
}

std::vector<TestVar> aquireTempWorkspace(size_t n, bool zeroLast, uint32_t seed) {
    std::mt19937 rng(seed);
    // Counts of a board lying still: small gyro readings, gravity on z, the LIS3MDL's large hard-iron offset.
    auto counts = [&](size_t rows, std::array<double, 4> centre, int spread) {
        std::uniform_int_distribution<int> d(-spread, spread);
        std::vector<double> v(rows * n);
        for (size_t c = 0; c < n; ++c) {
            for (size_t r = 0; r < rows; ++r) {
                v[c * rows + r] = zeroLast && c + 1 == n ? 0.0 : centre[r] + d(rng);
            }
        }
        return v;
    };
    auto scaled = [](std::vector<double> raw, double divisor, double fullScale) {
        for (double& x : raw) {
            x = x / divisor * fullScale;  // double(raw)/(2^k)*FULL_SCALE, as the script writes it
        }
        return raw;
    };
    const std::vector<double> giroImu = counts(3, {12, -40, 7, 0}, 30);
    const std::vector<double> accImu = counts(3, {-120, 60, 4090, 0}, 40);
    const std::vector<double> magImu = counts(3, {15680, 8680, 2760, 0}, 400);
    const std::vector<double> accBno = counts(3, {-15, 8, 1004, 0}, 10);
    const std::vector<double> giroBno = counts(3, {0, 1, -1, 0}, 3);
    const std::vector<double> q = counts(4, {-12900, 400, -290, 9800}, 20);
    // LSM6DS33 temperature around 31 °C, with a few readings below 25 °C (negative counts)
    std::vector<double> temperature = counts(1, {96, 0, 0, 0}, 150);
    std::vector<double> temperatureC(n);
    for (size_t k = 0; k < n; ++k) {
        temperatureC[k] = temperature[k] * 0.0625 + 25.0;
    }
    std::vector<double> t(n);
    for (size_t k = 0; k < n; ++k) {
        t[k] = static_cast<double>(k) / 100.0;
    }
    return {
        TestVar::matrix("giro_imu", 3, n, giroImu),
        TestVar::matrix("acc_imu", 3, n, accImu),
        TestVar::matrix("mag_imu", 3, n, magImu),
        TestVar::matrix("acc_bno", 3, n, accBno),
        TestVar::matrix("mag_bno", 3, n, std::vector<double>(3 * n, 0.0)),
        TestVar::matrix("giro_bno", 3, n, giroBno),
        TestVar::matrix("Q", 4, n, q),
        TestVar::matrix("temperature", 1, n, temperature),
        TestVar::matrix("giro_imu_dps", 3, n, scaled(giroImu, 32768.0, 1000.0)),
        TestVar::matrix("acc_imu_g", 3, n, scaled(accImu, 32768.0, 8.0)),
        TestVar::matrix("mag_imu_gaus", 3, n, scaled(magImu, 32768.0, 4.0)),
        TestVar::matrix("giro_bno_dps", 3, n, scaled(giroBno, 32768.0, 2000.0)),
        TestVar::matrix("acc_bno_g", 3, n, scaled(accBno, 8192.0, 8.0)),
        TestVar::matrix("temperature_C", 1, n, temperatureC),
        TestVar::matrix("t", 1, n, t),
        TestVar::scalar("fs", 100.0),
        TestVar::scalar("time_sample", static_cast<double>(n) / 100.0),
        TestVar::scalar("n_amostras", static_cast<double>(n)),
        TestVar::scalar("ACTION", 170.0),
        TestVar::scalar("BLUETOOTH", 0.0),
        TestVar::scalar("COM_imu_baud", 460800.0),
        TestVar::matrix("msg", 1, 5, {83, 172, 170, 0, 0}),
        TestVar::scalar("G_MAX_IMU", 8.0),
        TestVar::scalar("G_MAX_BNO", 8.0),
        TestVar::scalar("DPS_MAX_IMU", 1000.0),
        TestVar::scalar("DPS_MAX_BNO", 2000.0),
        TestVar::scalar("GAUSS_MAX_IMU", 4.0),
        TestVar::scalar("MICRO_TESLA_XY_MAX", 1300.0),
        TestVar::scalar("MICRO_TESLA_Z_MAX", 2500.0),
    };
}

std::vector<TestVar> longTermVars(const std::vector<TestVar>& workspace) {
    // save(name, 'acc_bno_g', 'acc_imu_g', 'giro_bno_dps', 'giro_imu_dps', 'i', 'mag_imu_gaus', 'MICRO_TESLA_XY_MAX',
    //      'MICRO_TESLA_Z_MAX', 'time_sample', 'temperature_C', 'G_MAX_BNO', 'G_MAX_IMU', 'GAUSS_MAX_IMU',
    //      'DPS_MAX_BNO', 't', 'Q')
    std::vector<TestVar> out;
    for (const char* name : {"acc_bno_g", "acc_imu_g", "giro_bno_dps", "giro_imu_dps", "mag_imu_gaus",
                             "MICRO_TESLA_XY_MAX", "MICRO_TESLA_Z_MAX", "time_sample", "temperature_C", "G_MAX_BNO",
                             "G_MAX_IMU", "GAUSS_MAX_IMU", "DPS_MAX_BNO", "t", "Q"}) {
        out.push_back(findVar(workspace, name));
    }
    out.push_back(TestVar::scalar("i", 7.0));
    return out;
}

TestVar findVar(const std::vector<TestVar>& vars, const std::string& name) {
    for (const TestVar& v : vars) {
        if (v.name == name) {
            return v;
        }
    }
    ADD_FAILURE() << "no variable " << name;
    return TestVar{};
}

void writeBytes(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    ASSERT_TRUE(out.good()) << path;
}

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace rimu::test
