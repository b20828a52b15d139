// SPDX-License-Identifier: Apache-2.0
// RIMU action 0xAA recordings (aquireIMU_BNO_4_temp.m, aquire_long_term.m; reference-hardware.md §2.2, §2.3):
// MATLAB files written here in the scripts' layouts import by content with the LSM6DS33 temperature, no BNO055
// magnetometer stream, the all-zero last sample flagged, and every kind of bad temperature variable refused with the
// file and the variable named. The CSV export carries the temperature.
#include "IoTestSupport.hpp"
#include "engine/Errors.hpp"
#include "engine/io/Export.hpp"
#include "engine/io/Import.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace rimu::engine;
using rimu::test::findVar;
using rimu::test::ScratchDir;
using rimu::test::TestVar;

constexpr size_t kN = 500;

std::string importError(const std::string& path) {
    try {
        loadRecording(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(LabTemperature, AquireTempWorkspaceImportsByContent) {
    ScratchDir dir;
    const std::vector<TestVar> vars = rimu::test::aquireTempWorkspace(kN, true);
    const std::string path = dir.file("data_3.csv");  // a MATLAB file under a misleading name
    rimu::test::writeMat(path, vars);
    const Recording r = loadRecording(path);

    EXPECT_EQ(r.kind, RecordingKind::Free);
    EXPECT_EQ(r.labScaling, LabScaling::AquireBno4);
    EXPECT_EQ(r.metadata.at("action"), "0xAA");
    ASSERT_EQ(r.size(), kN);
    EXPECT_DOUBLE_EQ(r.rateHz, 100.0);

    // T = raw/16 + 25 °C, to the last bit (raw/16 is exact in binary floating point)
    const TestVar raw = findVar(vars, "temperature");
    ASSERT_EQ(r.temperature.size(), kN);
    size_t belowZeroCounts = 0;
    for (size_t k = 0; k < kN; ++k) {
        EXPECT_EQ(r.temperature[k], raw.data[k] / 16.0 + 25.0) << "sample " << k;
        belowZeroCounts += raw.data[k] < 0.0 ? 1u : 0u;
    }
    EXPECT_GT(belowZeroCounts, 0u) << "the test data should reach below 25 °C";
    // two known answers: 160 counts = 35 °C, 0 counts (the unfilled last sample) = 25 °C
    EXPECT_EQ(r.temperature[kN - 1], 25.0);
    {
        std::vector<TestVar> known = vars;
        TestVar t = findVar(vars, "temperature");
        TestVar tc = findVar(vars, "temperature_C");
        t.data[0] = 160.0;
        tc.data[0] = 35.0;
        t.data[1] = -80.0;
        tc.data[1] = 20.0;
        known = rimu::test::replaced(rimu::test::replaced(known, t), tc);
        const std::string p2 = dir.file("known.mat");
        rimu::test::writeMat(p2, known);
        const Recording k = loadRecording(p2);
        EXPECT_EQ(k.temperature[0], 35.0);
        EXPECT_EQ(k.temperature[1], 20.0);
    }

    // 40-byte packets: no BNO055 magnetometer, although the workspace holds mag_bno's preallocated zeros
    EXPECT_EQ(r.stream(streams::kBnoMag), nullptr);
    EXPECT_NE(r.metadata.at("bno055.mag").find("not recorded"), std::string::npos);
    for (const char* key : {streams::kLsmGyr, streams::kLsmAcc, streams::kLisMag, streams::kBnoAcc, streams::kBnoGyr}) {
        const Stream3* s = r.stream(key);
        ASSERT_NE(s, nullptr) << key;
        ASSERT_EQ(s->valid.size(), kN) << key;
        EXPECT_EQ(s->valid[kN - 1], 0) << key << ": the all-zero last sample is flagged";
        EXPECT_EQ(s->valid[kN - 2], 1) << key;
    }
    EXPECT_EQ(r.bnoQuat.size(), kN);
    EXPECT_NE(r.metadata.at("invalid_samples").find("last sample"), std::string::npos);
    // the LIS3MDL of these runs is scaled ×4/32768
    EXPECT_EQ(r.stream(streams::kLisMag)->values[0].x, findVar(vars, "mag_imu").data[0] / 32768.0 * 4.0);
}

TEST(LabTemperature, LongTermFilesImportWithTheStoredTemperature) {
    ScratchDir dir;
    const std::vector<TestVar> workspace = rimu::test::aquireTempWorkspace(kN, false, 5);
    const std::vector<TestVar> vars = rimu::test::longTermVars(workspace);
    const std::string path = dir.file("data_12.mat");
    rimu::test::writeMat(path, vars);
    const Recording r = loadRecording(path);
    ASSERT_EQ(r.size(), kN);
    EXPECT_EQ(r.labScaling, LabScaling::AquireBno4);
    const TestVar tc = findVar(vars, "temperature_C");
    ASSERT_EQ(r.temperature.size(), kN);
    for (size_t k = 0; k < kN; ++k) {
        EXPECT_EQ(r.temperature[k], tc.data[k]) << "sample " << k;
    }
    EXPECT_EQ(r.stream(streams::kBnoMag), nullptr);
    EXPECT_NE(r.stream(streams::kBnoGyr), nullptr);
    EXPECT_NEAR(r.rateHz, 100.0, 1e-9);  // from `t`: the long-term files keep no fs
    // a complete last sample: nothing flagged
    EXPECT_TRUE(r.stream(streams::kLsmGyr)->valid.empty());
    EXPECT_EQ(r.metadata.count("invalid_samples"), 0u);
}

TEST(LabTemperature, TheEarlierRevisionsBnoMagnetometerIsKept) {
    // aquireIMU_BNO_4_temp.m first read 46-byte packets with the BNO055 magnetometer; such data is not dropped.
    ScratchDir dir;
    std::vector<TestVar> vars = rimu::test::aquireTempWorkspace(kN, false, 9);
    std::vector<double> mag(3 * kN);
    for (size_t i = 0; i < mag.size(); ++i) {
        mag[i] = static_cast<double>(i % 97) - 48.0;
    }
    vars = rimu::test::replaced(vars, TestVar::matrix("mag_bno", 3, kN, mag));
    const std::string path = dir.file("old_revision.mat");
    rimu::test::writeMat(path, vars);
    const Recording r = loadRecording(path);
    const Stream3* m = r.stream(streams::kBnoMag);
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m->raw[1].x, mag[3]);
    EXPECT_EQ(r.metadata.count("bno055.mag"), 0u);
}

TEST(LabTemperature, ALastSampleWithATemperatureReadingIsNotFlagged) {
    // Every field of a sample that was never received is zero, the temperature counts included.
    ScratchDir dir;
    std::vector<TestVar> vars = rimu::test::aquireTempWorkspace(kN, true, 4);
    TestVar t = findVar(vars, "temperature");
    TestVar tc = findVar(vars, "temperature_C");
    t.data[kN - 1] = 3.0;
    tc.data[kN - 1] = 25.1875;
    vars = rimu::test::replaced(rimu::test::replaced(vars, t), tc);
    const std::string path = dir.file("received_last.mat");
    rimu::test::writeMat(path, vars);
    const Recording r = loadRecording(path);
    EXPECT_TRUE(r.stream(streams::kLsmGyr)->valid.empty());
    EXPECT_EQ(r.temperature[kN - 1], 25.1875);
}

TEST(LabTemperature, BadTemperatureVariablesNameTheFileAndTheVariable) {
    ScratchDir dir;
    const std::vector<TestVar> workspace = rimu::test::aquireTempWorkspace(kN, true);
    struct Case {
        const char* file;
        std::vector<TestVar> vars;
        std::vector<std::string> expect;
    };
    std::vector<double> shortRaw(kN - 3, 80.0);
    std::vector<double> wrongC = findVar(workspace, "temperature_C").data;
    wrongC[17] += 0.0625;
    std::vector<double> nanRaw = findVar(workspace, "temperature").data;
    nanRaw[4] = std::numeric_limits<double>::quiet_NaN();
    const std::vector<Case> cases = {
        {"short_temperature.mat",
         rimu::test::replaced(workspace, TestVar::matrix("temperature", 1, kN - 3, shortRaw)),
         {"short_temperature.mat", "'temperature'", "497", "500", "mismatched lengths"}},
        {"long_temperature_c.mat",
         rimu::test::longTermVars(rimu::test::replaced(
             workspace, TestVar::matrix("temperature_C", 1, kN + 1, std::vector<double>(kN + 1, 30.0)))),
         {"long_temperature_c.mat", "'temperature_C'", "501", "mismatched lengths"}},
        {"matrix_temperature.mat",
         rimu::test::replaced(workspace, TestVar::matrix("temperature", 3, kN, std::vector<double>(3 * kN, 1.0))),
         {"matrix_temperature.mat", "'temperature'", "vector"}},
        {"inconsistent_temperature_c.mat",
         rimu::test::replaced(workspace, TestVar::matrix("temperature_C", 1, kN, wrongC)),
         {"inconsistent_temperature_c.mat", "'temperature_C'", "sample 18"}},
        {"nan_temperature.mat",
         rimu::test::replaced(workspace, TestVar::matrix("temperature", 1, kN, nanRaw)),
         {"nan_temperature.mat", "'temperature'", "non-finite", "element 5"}},
        {"text_temperature.mat",
         rimu::test::replaced(workspace, TestVar::chars("temperature", "warm")),
         {"text_temperature.mat", "'temperature'"}},
    };
    for (const Case& c : cases) {
        const std::string path = dir.file(c.file);
        rimu::test::writeMat(path, c.vars);
        const std::string message = importError(path);
        ASSERT_FALSE(message.empty()) << c.file << " was accepted";
        for (const std::string& part : c.expect) {
            EXPECT_NE(message.find(part), std::string::npos) << c.file << ": '" << part << "' not in: " << message;
        }
    }
}

TEST(LabTemperature, CsvExportWritesTheTemperature) {
    ScratchDir dir;
    const std::vector<TestVar> vars = rimu::test::aquireTempWorkspace(40, true, 2);
    const std::string path = dir.file("temp_run.mat");
    rimu::test::writeMat(path, vars);
    const Recording r = loadRecording(path);
    const std::string out = dir.file("csv");
    exportCsv(r, out);
    std::istringstream lines(rimu::test::readBytes(out + "/temperature.csv"));
    std::string line;
    ASSERT_TRUE(std::getline(lines, line));
    EXPECT_EQ(line, "t [s],temperature [degC]");
    const TestVar raw = findVar(vars, "temperature");
    size_t k = 0;
    while (std::getline(lines, line)) {
        ASSERT_LT(k, 40u);
        const size_t comma = line.find(',');
        ASSERT_NE(comma, std::string::npos) << line;
        EXPECT_EQ(std::stod(line.substr(comma + 1)), raw.data[k] / 16.0 + 25.0) << line;
        ++k;
    }
    EXPECT_EQ(k, 40u);
    EXPECT_FALSE(std::filesystem::exists(out + "/bno055.mag.csv"));
    // and the export reads back with the same temperature, to the last bit
    const Recording back = loadRecording(out);
    EXPECT_EQ(back.temperature, r.temperature);
}

}  // namespace
