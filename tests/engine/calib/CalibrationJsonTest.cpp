// SPDX-License-Identifier: Apache-2.0
// The stream choice that `rimu calibrate` and the calibration wizards share.
#include "engine/calib/CalibrationJson.hpp"

#include <gtest/gtest.h>

namespace {

using namespace rimu::engine;

TEST(CalibrationStream, AutomaticPrefersTheRimuSensorsThenASingleImuThenTheBno) {
    EXPECT_EQ(calibrationStreamCandidates(CalibrationKind::Mag, QString()),
              (std::vector<std::string>{streams::kLisMag, streams::kImuMag, streams::kBnoMag}));
    EXPECT_EQ(calibrationStreamCandidates(CalibrationKind::Gyro, QString()),
              (std::vector<std::string>{streams::kLsmGyr, streams::kImuGyr, streams::kBnoGyr}));
}

TEST(CalibrationStream, NamedSensorSelectsItsStreamOrNone) {
    EXPECT_EQ(calibrationStreamCandidates(CalibrationKind::Mag, QStringLiteral("lis3mdl")),
              std::vector<std::string>{streams::kLisMag});
    EXPECT_EQ(calibrationStreamCandidates(CalibrationKind::Gyro, QStringLiteral("lsm6ds33")),
              std::vector<std::string>{streams::kLsmGyr});
    EXPECT_EQ(calibrationStreamCandidates(CalibrationKind::Gyro, QStringLiteral("bno055")),
              std::vector<std::string>{streams::kBnoGyr});
    EXPECT_TRUE(calibrationStreamCandidates(CalibrationKind::Gyro, QStringLiteral("lis3mdl")).empty());
    EXPECT_TRUE(calibrationStreamCandidates(CalibrationKind::Mag, QStringLiteral("lsm6ds33")).empty());
    EXPECT_TRUE(calibrationStreamCandidates(CalibrationKind::Mag, QStringLiteral("nope")).empty());
}

TEST(CalibrationStream, FindsNothingInAnEmptyRecording) {
    const Recording empty;
    EXPECT_TRUE(findCalibrationStream(empty, CalibrationKind::Mag, QString()).empty());
    EXPECT_EQ(calibrationSensorOf(streams::kLisMag), QStringLiteral("lis3mdl"));
}

}  // namespace
