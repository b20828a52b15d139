// SPDX-License-Identifier: Apache-2.0
// `rimu export` as a user runs it on a RIMU action 0xAA recording (aquireIMU_BNO_4_temp.m layout) written here: the
// CSV directory has temperature.csv (°C, one row per sample) and no BNO055 magnetometer file, and the .mat export
// holds the temperature. The path of the `rimu` binary is the first argument.
#include "IoTestSupport.hpp"
#include "MatReader.hpp"
#include "ToolRun.hpp"

#include <QCoreApplication>
#include <QStringList>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>

namespace {

std::string g_rimu;  // path of the tool under test

int runRimu(const QStringList& args, QByteArray* err = nullptr) {
    const rimu::test::ToolRun r = rimu::test::runTool(QString::fromStdString(g_rimu), args, 120000);
    if (err != nullptr) {
        *err = r.err;
    }
    return r.exitCode;
}

QString qs(const std::string& s) { return QString::fromStdString(s); }

TEST(ExportCli, TemperatureOfAnActionAaRecording) {
    rimu::test::ScratchDir dir;
    constexpr size_t n = 300;
    const auto vars = rimu::test::aquireTempWorkspace(n, true, 11);
    const std::string file = dir.file("data_1.mat");
    rimu::test::writeMat(file, vars);
    const rimu::test::TestVar raw = rimu::test::findVar(vars, "temperature");

    const std::string csv = dir.file("csv");
    QByteArray err;
    ASSERT_EQ(runRimu({QStringLiteral("export"), qs(file), QStringLiteral("--csv"), qs(csv)}, &err), 0)
        << err.toStdString();
    std::istringstream lines(rimu::test::readBytes(csv + "/temperature.csv"));
    std::string line;
    ASSERT_TRUE(std::getline(lines, line));
    EXPECT_EQ(line, "t [s],temperature [degC]");
    size_t rows = 0;
    while (std::getline(lines, line)) {
        ASSERT_LT(rows, n);
        const size_t comma = line.find(',');
        ASSERT_NE(comma, std::string::npos) << line;
        EXPECT_EQ(std::stod(line.substr(0, comma)), static_cast<double>(rows) / 100.0) << line;
        EXPECT_EQ(std::stod(line.substr(comma + 1)), raw.data[rows] / 16.0 + 25.0) << line;
        ++rows;
    }
    EXPECT_EQ(rows, n);
    EXPECT_TRUE(std::filesystem::exists(csv + "/lsm6ds33.gyr.csv"));
    EXPECT_FALSE(std::filesystem::exists(csv + "/bno055.mag.csv"));

    const std::string mat = dir.file("out.mat");
    ASSERT_EQ(runRimu({QStringLiteral("export"), qs(file), QStringLiteral("--mat"), qs(mat)}, &err), 0)
        << err.toStdString();
    const rimu::test::MatReader reader(mat);
    ASSERT_TRUE(reader.isOpen());
    const auto t = reader.numeric("temperature");
    ASSERT_TRUE(t.has_value());
    ASSERT_EQ(t->size(), n);
    for (size_t k = 0; k < n; ++k) {
        EXPECT_EQ(t->data[k], raw.data[k] / 16.0 + 25.0) << "sample " << k;
    }
    EXPECT_TRUE(reader.structField("lsm6ds33_gyr", "values").has_value());
    EXPECT_FALSE(reader.structField("bno055_mag", "values").has_value());
}

TEST(ExportCli, AWrongLengthTemperatureIsRefusedWithoutOutput) {
    rimu::test::ScratchDir dir;
    auto vars = rimu::test::aquireTempWorkspace(200, true, 12);
    vars =
        rimu::test::replaced(vars, rimu::test::TestVar::matrix("temperature", 1, 150, std::vector<double>(150, 9.0)));
    const std::string file = dir.file("broken.mat");
    rimu::test::writeMat(file, vars);
    const std::string csv = dir.file("csv");
    QByteArray err;
    EXPECT_EQ(runRimu({QStringLiteral("export"), qs(file), QStringLiteral("--csv"), qs(csv)}, &err), 1);
    EXPECT_TRUE(err.contains("broken.mat")) << err.toStdString();
    EXPECT_TRUE(err.contains("'temperature'")) << err.toStdString();
    EXPECT_FALSE(std::filesystem::exists(csv + "/temperature.csv"));
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);  // QProcess wants one
    ::testing::InitGoogleTest(&argc, argv);
    if (argc < 2) {
        std::fprintf(stderr, "usage: ExportCliTest PATH_TO_RIMU\n");
        return 2;
    }
    g_rimu = argv[1];
    return RUN_ALL_TESTS();
}
