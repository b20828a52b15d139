// SPDX-License-Identifier: Apache-2.0
// loadRecording decides the format by content: each format under a misleading name, and the refusals.
#include "Datasets.hpp"
#include "IoTestSupport.hpp"
#include "engine/Errors.hpp"
#include "engine/io/Export.hpp"
#include "engine/io/Import.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace {

using namespace rimu::engine;
using rimu::test::ScratchDir;

std::string loadError(const std::string& path) {
    try {
        loadRecording(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Detection, BroadByContentWhateverTheName) {
    ScratchDir dir;
    const auto trial = rimu::test::makeSyntheticTrial(2.0);
    for (const bool v73 : {false, true}) {
        for (const char* name : {"trial.mat", "trial.csv", "trial"}) {
            const std::string path = dir.file(std::string(v73 ? "v73_" : "v5_") + name);
            rimu::test::writeMat(path, rimu::test::broadVars(trial, trial.truth), v73);
            const Recording r = loadRecording(path);
            EXPECT_EQ(r.kind, RecordingKind::Optical) << path;
            EXPECT_EQ(r.metadata.at("format"), "broad-mat") << path;
            EXPECT_EQ(r.size(), trial.gyr.size()) << path;
        }
    }
}

TEST(Detection, CsvByContentWhateverTheName) {
    ScratchDir dir;
    for (const char* name : {"imu.csv", "imu.mat", "imu.txt"}) {
        const std::string path = dir.file(name);
        rimu::test::writeBytes(path, "t,gyr_x,gyr_y,gyr_z\n0,1,2,3\n0.5,1,2,3\n");
        const Recording r = loadRecording(path);
        EXPECT_EQ(r.metadata.at("format"), "csv") << path;
        EXPECT_EQ(r.size(), 2u);
    }
}

TEST(Detection, OurExportsByContent) {
    ScratchDir dir;
    const auto trial = rimu::test::makeSyntheticTrial(1.0);
    const Recording original = rimu::test::broadRecording(trial, trial.truth, "synthetic");
    const std::string mat = dir.file("export.csv");  // a .mat under a .csv name
    exportMat(original, mat);
    const Recording fromMat = loadRecording(mat);
    EXPECT_EQ(fromMat.name, "synthetic");
    EXPECT_EQ(fromMat.size(), original.size());
    const std::string csvDir = dir.file("export_dir");
    exportCsv(original, csvDir);
    const Recording fromCsv = loadRecording(csvDir);
    EXPECT_EQ(fromCsv.name, "synthetic");
    EXPECT_EQ(fromCsv.reference.size(), original.size());
}

TEST(Detection, LabRecordingsGoToTheLabImporter) {
    RIMU_REQUIRE_DATASET(path, "rimu/slow_range_data.mat");
    ScratchDir dir;
    const std::string renamed = dir.file("slow_range.csv");
    std::filesystem::copy_file(path, renamed);
    for (const std::string& p : {path, renamed}) {
        const Recording r = loadRecording(p);
        EXPECT_EQ(r.kind, RecordingKind::JigRun) << p;
        ASSERT_TRUE(r.jig.has_value()) << p;
        // ../shared/datasets/README.md: the slow range is 75 s at 100 Hz with 56 jig commands.
        EXPECT_EQ(r.size(), 7500u) << p;
        EXPECT_EQ(r.jig->commands.size(), 56u) << p;
    }
}

TEST(Detection, LabVariablesAreRoutedToTheLabImporterWithoutSharedData) {
    // A file with only a lab variable: whatever the lab importer says about it, it must be the lab importer
    // speaking, not the BROAD importer or the "unknown MATLAB file" refusal.
    ScratchDir dir;
    const std::string path = dir.file("lab_fragment.csv");
    rimu::test::writeMat(path, {rimu::test::TestVar::matrix("giro_imu", 3, 4, std::vector<double>(12, 1.0))});
    const std::string e = loadError(path);
    EXPECT_NE(e.find("lab_fragment.csv"), std::string::npos) << e;
    EXPECT_EQ(e.find("neither a BROAD trial"), std::string::npos) << e;
    EXPECT_EQ(e.find("a BROAD trial needs"), std::string::npos) << e;
    std::printf("lab importer on a fragment: %s\n", e.c_str());
}

TEST(Detection, RefusesWhatIsNoRecording) {
    ScratchDir dir;
    const std::string garbage = dir.file("garbage.mat");
    std::string bytes;
    for (int i = 0; i < 2000; ++i) {
        bytes += static_cast<char>((i * 7919) % 251);
    }
    rimu::test::writeBytes(garbage, bytes);
    EXPECT_NE(loadError(garbage).find("garbage.mat: unknown format"), std::string::npos) << loadError(garbage);

    const std::string empty = dir.file("empty.csv");
    rimu::test::writeBytes(empty, "");
    EXPECT_NE(loadError(empty).find("empty"), std::string::npos) << loadError(empty);

    const std::string missing = dir.file("nothing_here.mat");
    EXPECT_NE(loadError(missing).find("nothing_here.mat: no such file"), std::string::npos) << loadError(missing);

    const std::string text = dir.file("notes.txt");
    rimu::test::writeBytes(text, "shopping list\neggs\nmilk\n");
    EXPECT_NE(loadError(text).find("explicit column map"), std::string::npos) << loadError(text);

    const std::string calib = dir.file("LIS_cal.mat");
    rimu::test::writeMat(calib, {rimu::test::TestVar::matrix("Ca_imu", 3, 3, std::vector<double>(9, 0.5)),
                                 rimu::test::TestVar::matrix("Cb_imu", 3, 1, {1, 2, 3})});
    EXPECT_NE(loadError(calib).find("magnetometer calibration"), std::string::npos) << loadError(calib);

    const std::string other = dir.file("other.mat");
    rimu::test::writeMat(other, {rimu::test::TestVar::scalar("answer", 42.0)});
    const std::string e = loadError(other);
    EXPECT_NE(e.find("neither a BROAD trial"), std::string::npos) << e;
    EXPECT_NE(e.find("answer"), std::string::npos) << e;  // lists what it found

    const std::string emptyDir = dir.file("folder");
    std::filesystem::create_directories(emptyDir);
    EXPECT_NE(loadError(emptyDir).find("without a RIMU CSV export"), std::string::npos) << loadError(emptyDir);
}

TEST(Detection, LabCalibrationFileFromTheSharedDataIsRefused) {
    RIMU_REQUIRE_DATASET(path, "rimu/LIS_cal_mat.mat");
    EXPECT_NE(loadError(path).find("magnetometer calibration"), std::string::npos) << loadError(path);
}

}  // namespace
