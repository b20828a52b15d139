// SPDX-License-Identifier: Apache-2.0
// `rimu align` as a user runs it: bad command lines and bad files fail with a message and leave no output; on the
// shared alignment runs (skipped when absent) the JSON carries the polynomials in the loader's shape, and
// `rimu bench --alignment` accepts it. `rimu align --offset` on a synthetic jig run written here (a known mounting
// misalignment) recovers it, and `rimu bench --alignment` removes it. The path of the `rimu` binary is the first
// argument.
#include "Datasets.hpp"
#include "OffsetSim.hpp"
#include "ToolRun.hpp"
#include "engine/io/Export.hpp"
#include "engine/io/Import.hpp"

#include <QByteArray>
#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStringList>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace {

std::string g_rimu;

using rimu::test::ToolRun;

ToolRun runRimu(const QStringList& args) { return rimu::test::runTool(QString::fromStdString(g_rimu), args); }

TEST(AlignCli, BadCommandLinesAreUsageErrors) {
    EXPECT_EQ(runRimu({QStringLiteral("align")}).exitCode, 2);
    EXPECT_EQ(runRimu({QStringLiteral("align"), QStringLiteral("only_one.mat")}).exitCode, 2);
    const ToolRun r = runRimu({QStringLiteral("align"), QStringLiteral("a.mat"), QStringLiteral("b.mat"),
                               QStringLiteral("--profile"), QStringLiteral("bogus")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains("--profile")) << r.err.toStdString();
    EXPECT_EQ(runRimu({QStringLiteral("align"), QStringLiteral("a.mat"), QStringLiteral("b.mat"),
                       QStringLiteral("--scenario"), QStringLiteral("9")})
                  .exitCode,
              2);
    EXPECT_EQ(runRimu({QStringLiteral("align"), QStringLiteral("--bogus")}).exitCode, 2);
}

TEST(AlignCli, MissingFilesAreInputErrorsAndLeaveNoOutput) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString out = dir.filePath(QStringLiteral("out.json"));
    const QString missing = dir.filePath(QStringLiteral("missing_yaw.mat"));
    const ToolRun r = runRimu(
        {QStringLiteral("align"), missing, dir.filePath(QStringLiteral("p.mat")), QStringLiteral("--json"), out});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("missing_yaw.mat")) << r.err.toStdString();
    EXPECT_FALSE(QFile::exists(out));
    const ToolRun s = runRimu({QStringLiteral("align"), QStringLiteral("--sync"), missing});
    EXPECT_EQ(s.exitCode, 1);
    EXPECT_TRUE(s.err.contains("missing_yaw.mat")) << s.err.toStdString();
}

TEST(AlignCli, SharedRunsGiveLoadablePolynomials) {
    RIMU_REQUIRE_DATASET(yaw, "rimu/yaw_comp_data.mat");
    RIMU_REQUIRE_DATASET(pitch, "rimu/pitch_comp_data.mat");
    RIMU_REQUIRE_DATASET(slow, "rimu/slow_range_data.mat");
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString out = dir.filePath(QStringLiteral("align.json"));
    const ToolRun r = runRimu({QStringLiteral("align"), QString::fromStdString(yaw), QString::fromStdString(pitch),
                               QStringLiteral("--json"), out, QStringLiteral("--sync"), QString::fromStdString(slow)});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    std::printf("%s", r.out.constData());
    EXPECT_TRUE(r.out.contains("pol_yaw")) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains("Time sync")) << r.out.toStdString();
    QFile f(out);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
    for (const char* key : {"pol_yaw", "pol_roll", "pol_pitch", "pitch_pol_yaw", "pitch_pol_roll", "pitch_pol_pitch",
                            "yaw_run", "pitch_run", "sync", "interval"}) {
        EXPECT_TRUE(o.contains(QLatin1String(key))) << key;
    }
    EXPECT_EQ(o.value(QStringLiteral("pitch_run")).toObject().value(QStringLiteral("profile")).toString(),
              QStringLiteral("default"));
    const QJsonObject sync = o.value(QStringLiteral("sync")).toObject();
    for (const char* key : {"ratio2", "rate", "residual_std_s", "lag_s", "commands", "measured_total_s"}) {
        EXPECT_TRUE(sync.contains(QLatin1String(key))) << key;
    }
    const rimu::engine::AlignmentPolynomials loaded = rimu::engine::loadAlignmentPolynomials(out.toStdString());
    const QJsonArray c =
        o.value(QStringLiteral("pitch_pol_roll")).toObject().value(QStringLiteral("coefficients")).toArray();
    ASSERT_EQ(c.size(), 5);
    for (qsizetype k = 0; k < 5; ++k) {
        EXPECT_EQ(loaded.pitchSetRoll.p[static_cast<size_t>(k)], c[k].toDouble());
    }
    // ... and the bench uses it
    const ToolRun b = runRimu({QStringLiteral("bench"), QString::fromStdString(slow), QStringLiteral("--filters"),
                               QStringLiteral("madgwick"), QStringLiteral("--alignment"), out});
    EXPECT_EQ(b.exitCode, 0) << b.err.toStdString();
    EXPECT_TRUE(b.out.contains("align.json")) << b.out.toStdString();
    std::printf("%s", b.out.constData());
}

QJsonObject readJson(const QString& path) {
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
    return QJsonDocument::fromJson(f.readAll()).object();
}

double benchMeanRmse(const QJsonObject& bench, const char* filter) {
    return bench.value(QStringLiteral("filters"))
        .toObject()
        .value(QLatin1String(filter))
        .toObject()
        .value(QStringLiteral("rmse_deg"))
        .toObject()
        .value(QStringLiteral("mean"))
        .toDouble(-1.0);
}

TEST(AlignCli, OffsetOfASyntheticRunIsRecoveredAndRemovedByTheBench) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    rimu::test::OffsetRunSpec spec;
    spec.mounting = rimu::test::zxyDeg(-2.5, 1.75, 4.0);
    const QString run = dir.filePath(QStringLiteral("offset_run.mat"));
    rimu::engine::exportMat(rimu::test::offsetJigRun(spec, run.toStdString()), run.toStdString());

    const QString out = dir.filePath(QStringLiteral("offset.json"));
    const ToolRun r = runRimu({QStringLiteral("align"), QStringLiteral("--offset"), run, QStringLiteral("--scenario"),
                               QStringLiteral("1"), QStringLiteral("--json"), out});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    std::printf("%s", r.out.constData());
    EXPECT_TRUE(r.out.contains("Constant offset of")) << r.out.toStdString();
    const QJsonObject o = readJson(out).value(QStringLiteral("offset")).toObject();
    for (const char* key : {"quaternion", "euler_zxy_deg", "angle_deg", "spread_deg", "residual_before_deg",
                            "residual_after_deg", "windows", "filter", "profile", "lag", "converged", "convention"}) {
        EXPECT_TRUE(o.contains(QLatin1String(key))) << key;
    }
    EXPECT_EQ(o.value(QStringLiteral("filter")).toString(), QStringLiteral("bno"));
    EXPECT_EQ(o.value(QStringLiteral("profile")).toString(), QStringLiteral("default"));
    const QJsonArray qa = o.value(QStringLiteral("quaternion")).toArray();
    ASSERT_EQ(qa.size(), 4);
    const rimu::engine::Quat q{qa[0].toDouble(), qa[1].toDouble(), qa[2].toDouble(), qa[3].toDouble()};
    EXPECT_LT(rimu::test::angleBetweenDeg(q, spec.mounting), 0.05);
    const QJsonObject e = o.value(QStringLiteral("euler_zxy_deg")).toObject();
    EXPECT_NEAR(e.value(QStringLiteral("yaw")).toDouble(), -2.5, 0.05);
    EXPECT_NEAR(e.value(QStringLiteral("roll")).toDouble(), 1.75, 0.05);
    EXPECT_NEAR(e.value(QStringLiteral("pitch")).toDouble(), 4.0, 0.05);

    // to stdout, another estimator
    const ToolRun j = runRimu({QStringLiteral("align"), QStringLiteral("--offset"), run, QStringLiteral("--scenario"),
                               QStringLiteral("1"), QStringLiteral("--filter"), QStringLiteral("madgwick"),
                               QStringLiteral("--json"), QStringLiteral("-")});
    ASSERT_EQ(j.exitCode, 0) << j.err.toStdString();
    const QJsonObject oj = QJsonDocument::fromJson(j.out).object().value(QStringLiteral("offset")).toObject();
    EXPECT_EQ(oj.value(QStringLiteral("filter")).toString(), QStringLiteral("madgwick"));

    // the bench applies it: with the offset removed the BNO055 (the truth here) nearly matches the jig
    const QString plain = dir.filePath(QStringLiteral("plain.json"));
    const QString aligned = dir.filePath(QStringLiteral("aligned.json"));
    const QStringList bench{QStringLiteral("bench"),      run,
                            QStringLiteral("--filters"),  QStringLiteral("bno"),
                            QStringLiteral("--scenario"), QStringLiteral("1"),
                            QStringLiteral("--profile"),  QStringLiteral("default")};
    ASSERT_EQ(runRimu(bench + QStringList{QStringLiteral("--json"), plain}).exitCode, 0);
    const ToolRun b =
        runRimu(bench + QStringList{QStringLiteral("--alignment"), out, QStringLiteral("--json"), aligned});
    ASSERT_EQ(b.exitCode, 0) << b.err.toStdString();
    const double before = benchMeanRmse(readJson(plain), "bno");
    const double after = benchMeanRmse(readJson(aligned), "bno");
    std::printf("bno mean RMSE: %.4f° without, %.4f° with the offset removed\n", before, after);
    EXPECT_GT(before, 1.0);
    EXPECT_GE(after, 0.0);
    EXPECT_LT(after, 0.1);
}

TEST(AlignCli, OffsetCommandLineErrors) {
    QTemporaryDir dir;
    const QString run = dir.filePath(QStringLiteral("r.mat"));
    // --offset takes no positional runs, no --alignment; --filter needs --offset and a known name
    EXPECT_EQ(runRimu({QStringLiteral("align"), QStringLiteral("--offset"), run, QStringLiteral("a.mat"),
                       QStringLiteral("b.mat")})
                  .exitCode,
              2);
    EXPECT_EQ(runRimu({QStringLiteral("align"), QStringLiteral("--offset"), run, QStringLiteral("--alignment"),
                       QStringLiteral("x.json")})
                  .exitCode,
              2);
    EXPECT_EQ(runRimu({QStringLiteral("align"), QStringLiteral("a.mat"), QStringLiteral("b.mat"),
                       QStringLiteral("--filter"), QStringLiteral("bno")})
                  .exitCode,
              2);
    const ToolRun f = runRimu({QStringLiteral("align"), QStringLiteral("--offset"), run, QStringLiteral("--filter"),
                               QStringLiteral("kalman9000")});
    EXPECT_EQ(f.exitCode, 2);
    EXPECT_TRUE(f.err.contains("kalman9000")) << f.err.toStdString();
    // a missing run is bad input, named, and leaves no output
    const QString out = dir.filePath(QStringLiteral("o.json"));
    const ToolRun m =
        runRimu({QStringLiteral("align"), QStringLiteral("--offset"), run, QStringLiteral("--json"), out});
    EXPECT_EQ(m.exitCode, 1);
    EXPECT_TRUE(m.err.contains("r.mat")) << m.err.toStdString();
    EXPECT_FALSE(QFile::exists(out));
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);  // QProcess wants one
    ::testing::InitGoogleTest(&argc, argv);
    if (argc < 2) {
        std::fprintf(stderr, "usage: AlignCliTest PATH_TO_RIMU\n");
        return 2;
    }
    g_rimu = argv[1];
    return RUN_ALL_TESTS();
}
