// SPDX-License-Identifier: Apache-2.0
// BROAD trials: a synthetic BROAD-format file written here with libmatio (v5 and v7.3), and every kind of bad file.
#include "IoTestSupport.hpp"
#include "engine/Errors.hpp"
#include "engine/io/Import.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace {

using namespace rimu::engine;
using rimu::test::broadVars;
using rimu::test::makeSyntheticTrial;
using rimu::test::ScratchDir;
using rimu::test::TestVar;
using rimu::test::writeMat;

std::string importError(const std::string& path) {
    try {
        importBroadMat(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

class BroadImport : public ::testing::Test {
protected:
    void SetUp() override {
        trial = makeSyntheticTrial(3.0);
        reference = trial.truth;
        reference[5] = Quat{NAN, NAN, NAN, NAN};  // markers lost
        reference[6] = Quat{NAN, NAN, NAN, NAN};
    }
    rimu::test::SyntheticTrial trial;
    std::vector<Quat> reference;
    ScratchDir dir;
};

TEST_F(BroadImport, ReadsEveryVariable) {
    for (const bool v73 : {false, true}) {
        const std::string path = dir.file(v73 ? "07_synthetic_v73.mat" : "07_synthetic.mat");
        writeMat(path, broadVars(trial, reference), v73);
        const Recording r = importBroadMat(path);
        const size_t n = trial.gyr.size();
        ASSERT_EQ(r.size(), n);
        EXPECT_EQ(r.name, v73 ? "07_synthetic_v73" : "07_synthetic");
        EXPECT_EQ(r.path, path);
        EXPECT_EQ(r.kind, RecordingKind::Optical);
        EXPECT_EQ(r.rateHz, trial.rateHz);
        EXPECT_EQ(r.time[3], 3.0 / trial.rateHz);
        const Stream3& g = *r.stream(streams::kImuGyr);
        const Stream3& a = *r.stream(streams::kImuAcc);
        const Stream3& m = *r.stream(streams::kImuMag);
        EXPECT_EQ(g.unit, "rad/s");
        EXPECT_EQ(a.unit, "m/s^2");
        EXPECT_EQ(m.unit, "uT");
        EXPECT_EQ(g.rateHz, trial.rateHz);
        for (size_t k = 0; k < n; k += 97) {
            EXPECT_EQ(g.values[k], trial.gyr[k]) << k;  // bit-exact: stored as double
            EXPECT_EQ(a.values[k], trial.acc[k]) << k;
            EXPECT_EQ(m.values[k], trial.mag[k]) << k;
        }
        EXPECT_TRUE(std::isnan(r.reference[5].w) && std::isnan(r.reference[6].z));  // NaN kept, not dropped
        EXPECT_EQ(r.reference[7], trial.truth[7]);
        ASSERT_EQ(r.movement.size(), n);
        EXPECT_EQ(r.movement[0], 0);
        EXPECT_EQ(r.movement[n / 2], 1);
        const Stream3* pos = r.stream("optical.pos");
        ASSERT_NE(pos, nullptr);
        EXPECT_EQ(pos->unit, "m");
        EXPECT_EQ(pos->values[1], (Vec3{0.25, 0.25, 0.25}));
        EXPECT_NE(r.metadata.at("info").find("Synthetic BROAD-format trial"), std::string::npos);
        EXPECT_FALSE(checkConsistency(r).has_value());
    }
}

TEST_F(BroadImport, AcceptsTransposedAndSinglePrecisionVariables) {
    const size_t n = trial.gyr.size();
    // 3×N instead of N×3 (column per sample), and single precision.
    std::vector<double> rowMajor(3 * n);
    for (size_t k = 0; k < n; ++k) {
        rowMajor[3 * k] = trial.gyr[k].x;
        rowMajor[3 * k + 1] = trial.gyr[k].y;
        rowMajor[3 * k + 2] = trial.gyr[k].z;
    }
    TestVar acc = TestVar::matrix("imu_acc", n, 3, rimu::test::columnMajor(trial.acc));
    acc.kind = TestVar::Kind::Single;
    const std::string path = dir.file("t.mat");
    writeMat(path,
             rimu::test::replaced(
                 rimu::test::replaced(broadVars(trial, reference), TestVar::matrix("imu_gyr", 3, n, rowMajor)), acc));
    const Recording r = importBroadMat(path);
    EXPECT_EQ(r.stream(streams::kImuGyr)->values[10], trial.gyr[10]);
    EXPECT_EQ(r.stream(streams::kImuAcc)->values[10].x, static_cast<double>(static_cast<float>(trial.acc[10].x)));
}

TEST_F(BroadImport, MissingVariablesAreNamed) {
    for (const char* var : {"imu_gyr", "imu_acc", "imu_mag", "opt_quat", "movement", "sampling_rate"}) {
        const std::string path = dir.file(std::string("no_") + var + ".mat");
        writeMat(path, rimu::test::without(broadVars(trial, reference), var));
        const std::string e = importError(path);
        EXPECT_NE(e.find(path), std::string::npos) << e;
        EXPECT_NE(e.find(std::string("variable ") + var + " is missing"), std::string::npos) << e;
    }
    // opt_pos and info are optional.
    const std::string path = dir.file("minimal.mat");
    writeMat(path, rimu::test::without(rimu::test::without(broadVars(trial, reference), "opt_pos"), "info"));
    const Recording r = importBroadMat(path);
    EXPECT_EQ(r.stream("optical.pos"), nullptr);
    EXPECT_EQ(r.metadata.count("info"), 0u);
}

TEST_F(BroadImport, WrongShapesLengthsAndValuesAreNamed) {
    const size_t n = trial.gyr.size();
    struct Case {
        TestVar var;
        std::string expect;
    };
    std::vector<double> acc2(2 * n, 1.0);
    std::vector<double> magShort = rimu::test::columnMajor(std::vector<Vec3>(trial.mag.begin(), trial.mag.end() - 1));
    std::vector<double> gyrNan = rimu::test::columnMajor(trial.gyr);
    gyrNan[n + 17] = NAN;
    std::vector<double> move = trial.movement;
    move[3] = 2.0;
    const Case cases[] = {
        {TestVar::matrix("imu_acc", n, 2, acc2), "variable imu_acc must be N×3, it is " + std::to_string(n) + "×2"},
        {TestVar::matrix("imu_mag", n - 1, 3, magShort),
         "variable imu_mag has " + std::to_string(n - 1) + " samples, imu_gyr has " + std::to_string(n)},
        {TestVar::matrix("imu_gyr", n, 3, gyrNan), "variable imu_gyr has a non-finite value in sample 18"},
        {TestVar::matrix("opt_quat", n, 3, std::vector<double>(3 * n, 0.0)), "variable opt_quat must be N×4"},
        {TestVar::logical("movement", move), "variable movement must hold 0 or 1, sample 4 is 2"},
        {TestVar::matrix("movement", n, 2, std::vector<double>(2 * n, 1.0)), "variable movement must be N×1"},
        {TestVar::scalar("sampling_rate", 0.0), "variable sampling_rate must be a positive rate"},
        // found by MatImportFuzz: a denormal rate made every time k/rate but the first infinite
        {TestVar::scalar("sampling_rate", 2.1219957909652723e-314), "variable sampling_rate must be a positive rate"},
        {TestVar::scalar("sampling_rate", 1e9), "variable sampling_rate must be a positive rate"},
        {TestVar::matrix("sampling_rate", 1, 2, {100.0, 200.0}), "variable sampling_rate must be a scalar"},
        {TestVar::chars("sampling_rate", "285"), "variable sampling_rate must be numeric"},
        {TestVar::chars("imu_gyr", "abc"), "variable imu_gyr must be numeric"},
    };
    int i = 0;
    for (const Case& c : cases) {
        const std::string path = dir.file("bad" + std::to_string(i++) + ".mat");
        writeMat(path, rimu::test::replaced(broadVars(trial, reference), c.var));
        const std::string e = importError(path);
        EXPECT_NE(e.find(path), std::string::npos) << e;
        EXPECT_NE(e.find(c.expect), std::string::npos) << "got: " << e << "\nwanted: " << c.expect;
    }
}

TEST_F(BroadImport, TruncatedAndDamagedFilesGiveErrorsNotCrashes) {
    const std::string good = dir.file("good.mat");
    writeMat(good, broadVars(trial, reference));
    const std::string bytes = rimu::test::readBytes(good);
    ASSERT_GT(bytes.size(), 1000u);
    size_t cuts = 0;
    for (size_t len : {size_t(0), size_t(10), size_t(127), size_t(128), size_t(140), size_t(200), bytes.size() / 4,
                       bytes.size() / 2, bytes.size() - 100, bytes.size() - 1}) {
        const std::string path = dir.file("cut" + std::to_string(len) + ".mat");
        rimu::test::writeBytes(path, bytes.substr(0, len));
        const std::string e = importError(path);
        EXPECT_NE(e.find(path), std::string::npos) << "length " << len << ": " << e;
        std::printf("cut at %zu bytes: %s\n", len, e.substr(e.find("cut")).c_str());
        ++cuts;
    }
    EXPECT_EQ(cuts, 10u);
    // Flipped bytes in the middle of the compressed data.
    std::string damaged = bytes;
    for (size_t k = bytes.size() / 3; k < bytes.size() / 3 + 64; ++k) {
        damaged[k] = static_cast<char>(damaged[k] ^ 0x5A);
    }
    const std::string path = dir.file("damaged.mat");
    rimu::test::writeBytes(path, damaged);
    const std::string e = importError(path);
    EXPECT_NE(e.find(path), std::string::npos) << e;
    EXPECT_NE(e.find("damaged"), std::string::npos) << e;
    std::printf("flipped bytes: %s\n", e.substr(e.find("damaged.mat")).c_str());
}

TEST_F(BroadImport, RandomlyDamagedFilesGiveAnErrorOrAConsistentRecording) {
    for (const bool compressed : {true, false}) {
#if defined(__SANITIZE_ADDRESS__)
        // Known third-party defect: libhdf5 1.10 (Debian 12) reads out of bounds on some damaged v7.3 files
        // (H5O attribute messages); our v5 files are checked structurally before libmatio sees them.
        if (!compressed) {
            std::printf("v7.3: skipped under AddressSanitizer (libhdf5 reads damaged files out of bounds)\n");
            continue;
        }
#endif
        const std::string good = dir.file(compressed ? "good_z.mat" : "good_v73_plain.mat");
        const auto short3 = makeSyntheticTrial(0.5);
        writeMat(good, broadVars(short3, short3.truth), !compressed);
        const std::string bytes = rimu::test::readBytes(good);
        std::mt19937 rng(compressed ? 11u : 12u);
        size_t errors = 0;
        for (int i = 0; i < 150; ++i) {
            std::string damaged = bytes;
            const int flips = std::uniform_int_distribution<int>(1, 4)(rng);
            for (int f = 0; f < flips; ++f) {
                const size_t at = std::uniform_int_distribution<size_t>(0, damaged.size() - 1)(rng);
                damaged[at] = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
            }
            const std::string path = dir.file("flip.mat");
            rimu::test::writeBytes(path, damaged);
            try {
                const Recording r = importBroadMat(path);
                EXPECT_FALSE(checkConsistency(r).has_value());
            } catch (const InputError& e) {
                EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
                ++errors;
            }
        }
        std::printf(
            "%s: %zu of 150 damaged files refused; the others read consistently (values in data without a checksum may "
            "be damaged)\n",
            compressed ? "v5 compressed" : "v7.3", errors);
    }
}

}  // namespace
