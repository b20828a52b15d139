// SPDX-License-Identifier: Apache-2.0
// `rimu jig check|preview|template` as a user runs them: exit codes, messages on stderr naming the file, the
// command and the line, the one-line summary, the preview's JSON keys and CSV, templates written as JSON.
#include "ToolRun.hpp"
#include "devices/profile/MotionProfile.hpp"
#include "devices/profile/ProfileJson.hpp"
#include "devices/profile/ProfileTemplates.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cstdio>

namespace {

QString g_rimu;

struct CliRun {
    int rc = -1;
    QString out;
    QString err;
};

CliRun rimu(const QStringList& args) {
    const ::rimu::test::ToolRun r = ::rimu::test::runTool(g_rimu, QStringList{QStringLiteral("jig")} + args, 60000);
    EXPECT_NE(r.exitCode, -1) << "timeout or crash";
    return CliRun{r.exitCode, QString::fromUtf8(r.out), QString::fromUtf8(r.err)};
}

class JigCli : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(m_dir.isValid()); }

    QString write(const QString& name, const QByteArray& text) {
        const QString path = m_dir.filePath(name);
        QFile f(path);
        EXPECT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(text);
        return path;
    }

    QTemporaryDir m_dir;
};

const QByteArray kValid = R"({"version": 1, "name": "t", "commands": [
    {"wait_ms": 1000},
    {"base": [90, 100], "top": [0, 0]},
    {"base": [-90, 100], "top": [45, 60]}]})";

TEST_F(JigCli, CheckValidProfile) {
    const QString path = write(QStringLiteral("ok.json"), kValid);
    const CliRun r = rimu({QStringLiteral("check"), path});
    EXPECT_EQ(r.rc, 0) << r.err.toStdString();
    // one line: commands and duration (1 s + two moves of about 1.12 s)
    EXPECT_TRUE(QRegularExpression(
                    QStringLiteral("^%1: valid, 3 commands, 3\\.[0-9]{3} s\n$").arg(QRegularExpression::escape(path)))
                    .match(r.out)
                    .hasMatch())
        << r.out.toStdString();
    EXPECT_TRUE(r.err.isEmpty()) << r.err.toStdString();
}

TEST_F(JigCli, CheckWarningsKeepExitZero) {
    const QString path =
        write(QStringLiteral("warn.json"), R"({"version": 1, "commands": [{"base": [10, 60], "top": [0, 0]}]})");
    const CliRun r = rimu({QStringLiteral("check"), path});
    EXPECT_EQ(r.rc, 0);
    EXPECT_TRUE(r.out.contains(QStringLiteral(", 1 warnings"))) << r.out.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("command 0 (base): warning: 10° is 89 microsteps")))
        << r.err.toStdString();
}

TEST_F(JigCli, CheckInvalidProfileNamesEveryCommand) {
    const QString path = write(QStringLiteral("bad.json"), R"({"version": 1, "commands": [
        {"wait_ms": 1000},
        {"base": [90, 800], "top": [0, 0]},
        {"base": [0, 0], "top": [90, 5]}]})");
    const CliRun r = rimu({QStringLiteral("check"), path});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(r.out.isEmpty()) << r.out.toStdString();
    EXPECT_TRUE(r.err.contains(path + QStringLiteral(": command 1 (base): error: speed 800 °/s is above the jig's "
                                                     "maximum of 720 °/s")))
        << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("command 2 (top): error: speed 5 °/s is below"))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("invalid: 2 errors"))) << r.err.toStdString();
}

TEST_F(JigCli, CheckMalformedFiles) {
    const QString json =
        write(QStringLiteral("m.json"), R"({"version": 1, "commands": [{"base": [1], "top": [0, 0]}]})");
    CliRun r = rimu({QStringLiteral("check"), json});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(r.err.contains(json + QStringLiteral(": commands[0]: key \"base\": expected [ANGLE_DEG, SPEED_DPS]")))
        << r.err.toStdString();
    const QString script = write(QStringLiteral("s.js"), "wait(1000);\nprint('here');\nbase(10);\n");
    r = rimu({QStringLiteral("check"), script});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(r.err.contains(script + QStringLiteral(":3: error: base(angle, speed): expected 2 arguments")))
        << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(script + QStringLiteral(": print: here"))) << r.err.toStdString();
    const QString loop = write(QStringLiteral("loop.js"), "for (;;) {}\n");
    r = rimu({QStringLiteral("check"), loop, QStringLiteral("--time-limit"), QStringLiteral("0.2")});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("time limit of 0.2 s"))) << r.err.toStdString();
    r = rimu({QStringLiteral("check"), m_dir.filePath(QStringLiteral("absent.json"))});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("absent.json: cannot read"))) << r.err.toStdString();
}

TEST_F(JigCli, CheckScriptValidationHasLines) {
    const QString script = write(QStringLiteral("v.js"), "wait(1000);\n\ntop(90, 900);\n");
    const CliRun r = rimu({QStringLiteral("check"), script});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(r.err.contains(script + QStringLiteral(":3: command 1 (top): error: speed 900 °/s")))
        << r.err.toStdString();
}

TEST_F(JigCli, UsageErrors) {
    EXPECT_EQ(rimu({}).rc, 2);
    EXPECT_EQ(rimu({QStringLiteral("nope")}).rc, 2);
    EXPECT_EQ(rimu({QStringLiteral("check")}).rc, 2);
    const QString path = write(QStringLiteral("ok.json"), kValid);
    EXPECT_EQ(rimu({QStringLiteral("preview"), path, QStringLiteral("--model"), QStringLiteral("x")}).rc, 2);
    EXPECT_EQ(rimu({QStringLiteral("preview"), path, QStringLiteral("--csv"), QStringLiteral("-"),
                    QStringLiteral("--json"), QStringLiteral("-")})
                  .rc,
              2);
    const CliRun rate = rimu({QStringLiteral("preview"), path, QStringLiteral("--rate"), QStringLiteral("0")});
    EXPECT_EQ(rate.rc, 1);
    EXPECT_TRUE(rate.err.contains(QStringLiteral("--rate: '0' is not a positive number"))) << rate.err.toStdString();
    EXPECT_EQ(rimu({QStringLiteral("check"), QStringLiteral("--help")}).rc, 0);
}

TEST_F(JigCli, PreviewTable) {
    const QString path = write(QStringLiteral("ok.json"), kValid);
    const CliRun r = rimu({QStringLiteral("preview"), path});
    EXPECT_EQ(r.rc, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("3 commands"))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("(firmware schedule)"))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("wait 1000 ms"))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("+100 °/s × 800"))) << r.out.toStdString();
}

TEST_F(JigCli, PreviewJsonKeys) {
    const QString path = write(QStringLiteral("ok.json"), kValid);
    const CliRun r = rimu({QStringLiteral("preview"), path, QStringLiteral("--rate"), QStringLiteral("20"),
                           QStringLiteral("--json"), QStringLiteral("-")});
    ASSERT_EQ(r.rc, 0) << r.err.toStdString();
    QJsonParseError error{};
    const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8(), &error).object();
    ASSERT_EQ(error.error, QJsonParseError::NoError) << r.out.toStdString();
    for (const char* key : {"profile", "name", "model", "rate_hz", "commands_count", "duration_s", "nominal_duration_s",
                            "reference_duration_s", "end_deg", "max_base_excursion_deg", "commands", "curve"}) {
        EXPECT_TRUE(j.contains(QLatin1String(key))) << key;
    }
    EXPECT_EQ(j.value(QStringLiteral("commands_count")).toInt(), 3);
    EXPECT_EQ(j.value(QStringLiteral("rate_hz")).toDouble(), 20.0);
    const double duration = j.value(QStringLiteral("duration_s")).toDouble();
    const QJsonArray t = j.value(QStringLiteral("curve")).toObject().value(QStringLiteral("t_s")).toArray();
    EXPECT_EQ(t.size(), qsizetype(std::floor(duration * 20.0 + 1e-9)) + 1);
    EXPECT_DOUBLE_EQ(j.value(QStringLiteral("end_deg")).toObject().value(QStringLiteral("top")).toDouble(), 45.0);
}

TEST_F(JigCli, PreviewCsvFileAndReferenceModel) {
    const QString path = write(QStringLiteral("ok.json"), kValid);
    const QString csv = m_dir.filePath(QStringLiteral("curve.csv"));
    const QString json = m_dir.filePath(QStringLiteral("p.json"));
    const CliRun r = rimu({QStringLiteral("preview"), path, QStringLiteral("--model"), QStringLiteral("reference"),
                           QStringLiteral("--csv"), csv, QStringLiteral("--json"), json});
    ASSERT_EQ(r.rc, 0) << r.err.toStdString();
    QFile f(csv);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().split('\n');
    EXPECT_EQ(lines.front().toStdString(), "t [s],base [deg],top [deg],base speed [deg/s],top speed [deg/s]");
    EXPECT_GT(lines.size(), 300);  // 3.3 s at 100 Hz
    QFile jf(json);
    ASSERT_TRUE(jf.open(QIODevice::ReadOnly));
    EXPECT_EQ(QJsonDocument::fromJson(jf.readAll()).object().value(QStringLiteral("model")).toString(),
              QStringLiteral("reference"));
}

TEST_F(JigCli, PreviewOfAnInvalidProfileFails) {
    const QString path =
        write(QStringLiteral("bad.json"), R"({"version": 1, "commands": [{"base": [800, 200], "top": [0, 0]}]})");
    const CliRun r = rimu({QStringLiteral("preview"), path, QStringLiteral("--json"), QStringLiteral("-")});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(r.out.isEmpty());
    EXPECT_TRUE(r.err.contains(QStringLiteral("command 0 (base): error: the base would end at 799.9875°")))
        << r.err.toStdString();
}

TEST_F(JigCli, Templates) {
    CliRun r = rimu({QStringLiteral("template"), QStringLiteral("--list")});
    EXPECT_EQ(r.rc, 0);
    for (const QString& name : rimu::devices::templateNames()) {
        EXPECT_TRUE(r.out.contains(name)) << name.toStdString();
    }
    r = rimu({QStringLiteral("template"), QStringLiteral("fast"), QStringLiteral("--seed"), QStringLiteral("4")});
    ASSERT_EQ(r.rc, 0) << r.err.toStdString();
    rimu::devices::TemplateParams params;
    params.seed = 4;
    const rimu::devices::MotionProfile expected = rimu::devices::makeTemplate(QStringLiteral("fast"), params);
    EXPECT_EQ(rimu::devices::parseProfileJson(r.out.toUtf8(), QStringLiteral("stdout")), expected);
    const QString out = m_dir.filePath(QStringLiteral("yaw.json"));
    r = rimu({QStringLiteral("template"), QStringLiteral("yaw-steps"), QStringLiteral("--out"), out});
    ASSERT_EQ(r.rc, 0) << r.err.toStdString();
    EXPECT_EQ(rimu::devices::loadProfileJson(out).commands.size(), 73U);
    r = rimu({QStringLiteral("check"), out});
    EXPECT_EQ(r.rc, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("valid, 73 commands"))) << r.out.toStdString();
    r = rimu({QStringLiteral("template"), QStringLiteral("nope")});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("unknown template 'nope'"))) << r.err.toStdString();
    r = rimu({QStringLiteral("template"), QStringLiteral("slow"), QStringLiteral("--count"), QStringLiteral("500")});
    EXPECT_EQ(r.rc, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("count = 500"))) << r.err.toStdString();
    r = rimu(
        {QStringLiteral("template"), QStringLiteral("static"), QStringLiteral("--duration"), QStringLiteral("90")});
    EXPECT_EQ(r.rc, 0);
    EXPECT_EQ(rimu::devices::parseProfileJson(r.out.toUtf8(), QStringLiteral("stdout")).commands.size(), 2U);
}

TEST_F(JigCli, ShippedProfilesCheck) {
    const QDir dir(QStringLiteral(RIMU_PROFILES_DIR));
    const QStringList files = dir.entryList({QStringLiteral("*.json"), QStringLiteral("*.js")});
    ASSERT_FALSE(files.isEmpty());
    for (const QString& f : files) {
        const CliRun r = rimu({QStringLiteral("check"), dir.filePath(f)});
        EXPECT_EQ(r.rc, 0) << f.toStdString() << ": " << r.err.toStdString();
    }
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);  // QProcess wants one
    ::testing::InitGoogleTest(&argc, argv);
    if (argc < 2) {
        std::fprintf(stderr, "usage: JigCliTest PATH_TO_RIMU\n");
        return 2;
    }
    g_rimu = QString::fromLocal8Bit(argv[1]);
    return RUN_ALL_TESTS();
}
