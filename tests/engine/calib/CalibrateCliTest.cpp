// SPDX-License-Identifier: Apache-2.0
// `rimu calibrate` as a user runs it, on recordings this test generates (a magnetometer on a known ellipsoid, a
// simulated jig speed-step run), written with the engine's .mat export and read back by the tool: the JSON must
// carry the product's keys and recover the truth. The path of the `rimu` binary is the first argument.
#include "GyroSim.hpp"
#include "ToolRun.hpp"
#include "engine/io/Export.hpp"

#include <QByteArray>
#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStringList>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace {

std::string g_rimu;  // path of the tool under test

using rimu::test::ToolRun;

ToolRun runRimu(const QStringList& args) { return rimu::test::runTool(QString::fromStdString(g_rimu), args); }

QJsonObject parse(const QByteArray& bytes) { return rimu::test::parseJsonObject(bytes); }

using rimu::engine::Recording;
using rimu::engine::Stream3;
using rimu::engine::Vec3;

/// A magnetometer on the ellipsoid m = S·u + c with S = diag(0.2, 0.25, 0.3) rotated about z by 30°.
Recording magRecording(double& s00, double& s01, Vec3& c) {
    const double a = 30.0 * 3.14159265358979323846 / 180.0;
    const double ca = std::cos(a), sa = std::sin(a);
    // S = R·diag(0.2, 0.25, 0.3)·Rᵀ (symmetric).
    const double d0 = 0.2, d1 = 0.25, d2 = 0.3;
    const double s[3][3] = {{ca * ca * d0 + sa * sa * d1, ca * sa * (d0 - d1), 0.0},
                            {ca * sa * (d0 - d1), sa * sa * d0 + ca * ca * d1, 0.0},
                            {0.0, 0.0, d2}};
    s00 = s[0][0];
    s01 = s[0][1];
    c = Vec3{1.5, -0.7, 0.4};
    std::mt19937 rng(77);
    std::normal_distribution<double> g(0.0, 1.0);
    Recording r;
    r.name = "mag-synthetic";
    r.path = "mag-synthetic";
    r.rateHz = 100.0;
    Stream3 st;
    st.unit = "gauss";
    st.rateHz = 100.0;
    for (int k = 0; k < 3000; ++k) {
        Vec3 u{g(rng), g(rng), g(rng)};
        u = u / u.norm();
        const Vec3 m{s[0][0] * u.x + s[0][1] * u.y + c.x, s[1][0] * u.x + s[1][1] * u.y + c.y, s[2][2] * u.z + c.z};
        st.values.push_back(m);
        r.time.push_back(k / 100.0);
    }
    r.streams[rimu::engine::streams::kLisMag] = st;
    return r;
}

TEST(CalibrateCli, MagOnASyntheticEllipsoid) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    double s00 = 0.0, s01 = 0.0;
    Vec3 c;
    const QString input = dir.filePath(QStringLiteral("mag.mat"));
    rimu::engine::exportMat(magRecording(s00, s01, c), input.toStdString());
    const QString json = dir.filePath(QStringLiteral("cal.json"));

    const ToolRun run =
        runRimu({QStringLiteral("calibrate"), QStringLiteral("mag"), input, QStringLiteral("--json"), json});
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    EXPECT_TRUE(run.out.contains("Residual")) << run.out.toStdString();
    EXPECT_TRUE(run.out.contains("Sphere coverage")) << run.out.toStdString();

    QFile f(json);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QJsonObject o = parse(f.readAll());
    for (const char* key : {"Ca", "Cb", "residual", "coverage", "samples", "largest_gap_deg", "coverage_regions"}) {
        EXPECT_TRUE(o.contains(QLatin1String(key))) << key;
    }
    // Ca = S⁻¹: for the 2×2 block [[s00, s01], [s01, s11]] and the z entry 1/0.3.
    const QJsonArray ca = o[QStringLiteral("Ca")].toArray();
    ASSERT_EQ(ca.size(), 3);
    const double s11 = 0.2 + 0.25 - s00;  // trace of the rotated block
    const double det = s00 * s11 - s01 * s01;
    EXPECT_NEAR(ca[0].toArray()[0].toDouble(), s11 / det, 1e-8);
    EXPECT_NEAR(ca[0].toArray()[1].toDouble(), -s01 / det, 1e-8);
    EXPECT_NEAR(ca[1].toArray()[1].toDouble(), s00 / det, 1e-8);
    EXPECT_NEAR(ca[2].toArray()[2].toDouble(), 1.0 / 0.3, 1e-8);
    EXPECT_NEAR(ca[0].toArray()[2].toDouble(), 0.0, 1e-8);
    // Cb = −Ca·c.
    const QJsonArray cb = o[QStringLiteral("Cb")].toArray();
    EXPECT_NEAR(cb[2].toDouble(), -c.z / 0.3, 1e-8);
    EXPECT_NEAR(cb[0].toDouble(), -(s11 * c.x - s01 * c.y) / det, 1e-8);
    EXPECT_LT(o[QStringLiteral("residual")].toDouble(), 1e-9);
    EXPECT_DOUBLE_EQ(o[QStringLiteral("coverage")].toDouble(), 1.0);
    EXPECT_EQ(o[QStringLiteral("samples")].toInt(), 3000);
    EXPECT_EQ(o[QStringLiteral("sensor")].toString(), QStringLiteral("lis3mdl"));

    // --json - prints only the JSON.
    const ToolRun toStdout = runRimu(
        {QStringLiteral("calibrate"), QStringLiteral("mag"), input, QStringLiteral("--json"), QStringLiteral("-")});
    ASSERT_EQ(toStdout.exitCode, 0);
    EXPECT_EQ(parse(toStdout.out)[QStringLiteral("Cb")].toArray().size(), 3);

    // A sensor without magnetometer, and one that is not in the file: non-zero exit, message, no output file.
    const QString none = dir.filePath(QStringLiteral("none.json"));
    const ToolRun lsm = runRimu({QStringLiteral("calibrate"), QStringLiteral("mag"), input, QStringLiteral("--sensor"),
                                 QStringLiteral("lsm6ds33"), QStringLiteral("--json"), none});
    EXPECT_NE(lsm.exitCode, 0);
    EXPECT_TRUE(lsm.err.contains("magnetometer")) << lsm.err.toStdString();
    const ToolRun bno = runRimu({QStringLiteral("calibrate"), QStringLiteral("mag"), input, QStringLiteral("--sensor"),
                                 QStringLiteral("bno055"), QStringLiteral("--json"), none});
    EXPECT_EQ(bno.exitCode, 1);
    EXPECT_TRUE(bno.err.contains("bno055.mag")) << bno.err.toStdString();
    EXPECT_FALSE(QFile::exists(none));
}

TEST(CalibrateCli, GyroOnASimulatedSpeedStepRun) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    rimu::engine::test::SpeedStepSpec spec;
    Recording r = rimu::engine::test::simulateSpeedSteps(spec);
    r.name = "speed-steps";
    const QString input = dir.filePath(QStringLiteral("steps.mat"));
    rimu::engine::exportMat(r, input.toStdString());

    const ToolRun run = runRimu(
        {QStringLiteral("calibrate"), QStringLiteral("gyro"), input, QStringLiteral("--json"), QStringLiteral("-")});
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    const QJsonObject o = parse(run.out);
    const QJsonArray gain = o[QStringLiteral("gain")].toArray();
    const QJsonArray gainCi = o[QStringLiteral("gain_ci95")].toArray();
    const QJsonArray bias = o[QStringLiteral("bias")].toArray();
    const QJsonArray biasCi = o[QStringLiteral("bias_ci95")].toArray();
    ASSERT_EQ(gain.size(), 3);
    ASSERT_EQ(bias.size(), 3);
    EXPECT_EQ(o[QStringLiteral("axis")].toString(), QStringLiteral("y"));
    EXPECT_EQ(o[QStringLiteral("axis_sign")].toInt(), -1);
    EXPECT_EQ(o[QStringLiteral("motor")].toString(), QStringLiteral("top"));
    EXPECT_EQ(o[QStringLiteral("bias_source")].toString(), QStringLiteral("rest"));
    EXPECT_NEAR(gain[1].toDouble(), 1.0 / 0.85, 2.0 * gainCi[1].toDouble());
    EXPECT_DOUBLE_EQ(gain[0].toDouble(), 1.0);
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(bias[a].toDouble(), spec.bias[static_cast<uint8_t>(a)], 2.0 * biasCi[a].toDouble()) << a;
    }
    EXPECT_EQ(o[QStringLiteral("windows")].toArray().size(), static_cast<int>(spec.speeds.size() + 1));
    EXPECT_EQ(o[QStringLiteral("fits")].toArray().size(), 3);
    EXPECT_NEAR(o[QStringLiteral("ramp_acceleration_dps2")].toDouble(), 360.0, 2.0);
    EXPECT_NEAR(o[QStringLiteral("clock_ratio")].toDouble(), spec.clockRatio, 2e-4);

    // The human summary names the gain and the bias; a magnetometer-only sensor is refused.
    const ToolRun summary = runRimu({QStringLiteral("calibrate"), QStringLiteral("gyro"), input});
    ASSERT_EQ(summary.exitCode, 0);
    EXPECT_TRUE(summary.out.contains("Gain")) << summary.out.toStdString();
    EXPECT_TRUE(summary.out.contains("Bias")) << summary.out.toStdString();
    const ToolRun lis = runRimu({QStringLiteral("calibrate"), QStringLiteral("gyro"), input, QStringLiteral("--sensor"),
                                 QStringLiteral("lis3mdl")});
    EXPECT_NE(lis.exitCode, 0);
}

TEST(CalibrateCli, BadInputFailsWithAMessageAndNoOutput) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString junk = dir.filePath(QStringLiteral("junk.mat"));
    {
        QFile f(junk);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QByteArray("MATLAB 5.0 MAT-file, but then nothing useful\0\1\2\3", 48));
    }
    const QString json = dir.filePath(QStringLiteral("out.json"));
    const ToolRun bad =
        runRimu({QStringLiteral("calibrate"), QStringLiteral("mag"), junk, QStringLiteral("--json"), json});
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_TRUE(bad.err.contains("junk.mat")) << bad.err.toStdString();
    EXPECT_FALSE(QFile::exists(json));

    const ToolRun missing =
        runRimu({QStringLiteral("calibrate"), QStringLiteral("gyro"), dir.filePath(QStringLiteral("no.mat"))});
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(missing.err.contains("no.mat")) << missing.err.toStdString();

    // A recording without a jig cannot give a gyro calibration.
    double s00 = 0.0, s01 = 0.0;
    Vec3 c;
    Recording mag = magRecording(s00, s01, c);
    Stream3 gyr;
    gyr.unit = "deg/s";
    gyr.values.assign(mag.size(), Vec3{0.0, 0.0, 0.0});
    mag.streams[rimu::engine::streams::kLsmGyr] = gyr;
    const QString noJig = dir.filePath(QStringLiteral("nojig.mat"));
    rimu::engine::exportMat(mag, noJig.toStdString());
    const ToolRun gyro =
        runRimu({QStringLiteral("calibrate"), QStringLiteral("gyro"), noJig, QStringLiteral("--json"), json});
    EXPECT_EQ(gyro.exitCode, 1);
    EXPECT_TRUE(gyro.err.contains("jig")) << gyro.err.toStdString();
    EXPECT_FALSE(QFile::exists(json));

    // Command-line errors exit 2.
    EXPECT_EQ(runRimu({QStringLiteral("calibrate")}).exitCode, 2);
    EXPECT_EQ(runRimu({QStringLiteral("calibrate"), QStringLiteral("accel"), junk}).exitCode, 2);
    EXPECT_EQ(runRimu({QStringLiteral("calibrate"), QStringLiteral("mag"), junk, QStringLiteral("--sensor"),
                       QStringLiteral("mpu9250")})
                  .exitCode,
              2);
    EXPECT_EQ(runRimu({QStringLiteral("calibrate"), QStringLiteral("mag"), junk, QStringLiteral("--regions"),
                       QStringLiteral("zero")})
                  .exitCode,
              2);
    EXPECT_EQ(runRimu({QStringLiteral("calibrate"), QStringLiteral("gyro"), junk, QStringLiteral("--axis"),
                       QStringLiteral("w")})
                  .exitCode,
              2);
    const ToolRun help = runRimu({QStringLiteral("calibrate"), QStringLiteral("--help")});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(help.out.contains("--sensor"));
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);  // QProcess wants one
    ::testing::InitGoogleTest(&argc, argv);
    if (argc < 2) {
        std::fprintf(stderr, "usage: CalibrateCliTest PATH_TO_RIMU\n");
        return 2;
    }
    g_rimu = argv[1];
    return RUN_ALL_TESTS();
}
