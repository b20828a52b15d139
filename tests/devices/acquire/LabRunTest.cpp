// SPDX-License-Identifier: Apache-2.0
// The lab run against the simulated jig and RIMU on pseudo-terminals (real time, as with hardware): a short profile
// is recorded completely and evaluates; a pulled cable and an abort keep what was received; a bad start leaves no
// file behind.
#include "devices/acquire/LabRun.hpp"
#include "devices/profile/MotionProfile.hpp"
#include "devices/profile/ProfilePreview.hpp"
#include "devices/sim/SimLab.hpp"
#include "devices/sim/SimServer.hpp"
#include "engine/eval/JigEvaluation.hpp"
#include "engine/io/Import.hpp"

#include <QCoreApplication>
#include <QTimer>

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace rimu;
using devices::LabRun;
using devices::LabRunConfig;
using devices::LabRunOutcome;

std::string tempSession(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("rimu-labrun-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    const auto p = dir / name;
    std::filesystem::remove(p);
    return p.string();
}

/// A short profile: both motors move, a wait, the base returns (about 3.5 s).
std::vector<core::motion::JigCommand> shortProfile() {
    devices::MotionProfile p;
    p.commands.push_back(
        devices::ProfileCommand::move(devices::MotorPart::move(90.0, 60.0), devices::MotorPart::move(-45.0, 45.0)));
    p.commands.push_back(devices::ProfileCommand::wait(500.0));
    p.commands.push_back(
        devices::ProfileCommand::move(devices::MotorPart::move(-90.0, 60.0), devices::MotorPart::move(45.0, 45.0)));
    return devices::toJigCommands(p);
}

/// The simulated lab served on two pseudo-terminals in real time.
struct ServedLab {
    devices::sim::SimLab lab{devices::sim::SimLabParams(), 11};
    devices::sim::SimServer server;
    ServedLab() {
        EXPECT_TRUE(server.addDevice("jig", lab.jig())) << server.errorString().toStdString();
        EXPECT_TRUE(server.addDevice("rimu", lab.rimu())) << server.errorString().toStdString();
        server.start();
    }
};

LabRunConfig configFor(const ServedLab& served, const std::string& session) {
    LabRunConfig c;
    c.rimuPort = served.server.slavePath("rimu");
    c.jigPort = served.server.slavePath("jig");
    c.commands = shortProfile();
    c.profileDurationS = devices::previewCommands(c.commands).durationS;
    c.sessionPath = session;
    c.softwareVersion = "test";
    c.jigResetWait = false;
    c.connectTimeoutMs = 10000;
    return c;
}

TEST(LabRun, ShortProfileIsRecordedCompletelyAndEvaluates) {
    ServedLab served;
    const std::string session = tempSession("short.rimu");
    LabRunConfig config = configFor(served, session);
    const double duration = config.profileDurationS;
    ASSERT_GT(duration, 2.0);
    LabRun run(config);
    std::vector<int> progress;
    QObject::connect(&run, &LabRun::progress, [&](int command, int) { progress.push_back(command); });
    const auto result = run.runBlocking();
    ASSERT_EQ(result.outcome, LabRunOutcome::Completed) << result.message.toStdString();
    EXPECT_EQ(result.replies, config.commands.size() + 1);  // 'S', (n−1)×'N', 'E'
    EXPECT_EQ(progress, (std::vector<int>{0, 1, 2, 3}));
    const uint64_t expected = 100 * static_cast<uint64_t>(std::ceil(duration) + 2.0);
    EXPECT_EQ(result.expectedSamples, expected);
    EXPECT_EQ(result.samples, expected) << result.message.toStdString();
    EXPECT_EQ(result.slips, 0u);

    const engine::Recording rec = engine::loadRecording(session);  // detected by content
    EXPECT_EQ(rec.kind, engine::RecordingKind::JigRun);
    EXPECT_EQ(rec.size(), expected);
    ASSERT_TRUE(rec.jig.has_value());
    EXPECT_EQ(rec.jig->commands.size(), config.commands.size());
    ASSERT_EQ(rec.jig->replyTimes.size(), config.commands.size() + 1);
    // The reply times follow the firmware's schedule: 'E' − 'S' is the planned duration (pty latency is ms).
    EXPECT_NEAR(rec.jig->replyTimes.back() - rec.jig->replyTimes.front(), duration, 0.05);
    EXPECT_EQ(rec.metadata.at("end_reason"), "completed");
    EXPECT_EQ(rec.metadata.at("rimu_action"), "165");

    // The recording goes through the default evaluation like a lab file; the error is that of a working filter.
    engine::JigEvalOptions options;
    options.profile = engine::EvalProfile::Default;
    options.scenario = 1;  // BNO055 only: a simulated LIS3MDL has no calibration file yet
    const engine::JigEvaluation eval(rec, options);
    const engine::FilterEvaluation madgwick = eval.evaluate("madgwick");
    EXPECT_TRUE(std::isfinite(madgwick.metrics.meanKte));
    EXPECT_LT(madgwick.metrics.meanKte, 5.0);
}

TEST(LabRun, APulledCableEndsTheRunAndKeepsWhatWasReceived) {
    auto served = std::make_unique<ServedLab>();
    const std::string session = tempSession("pulled.rimu");
    LabRun run(configFor(*served, session));
    // Both cables out 1.5 s after the jig started.
    QObject::connect(&run, &LabRun::progress, [&](int command, int) {
        if (command == 0) {
            QTimer::singleShot(1500, [&] { served->server.stop(); });
        }
    });
    const auto result = run.runBlocking();
    EXPECT_EQ(result.outcome, LabRunOutcome::Failed);
    EXPECT_FALSE(result.message.isEmpty());
    EXPECT_GT(result.samples, 80u);  // about 1.5 s at 100 Hz was received
    const engine::Recording rec = engine::loadRecording(session);
    EXPECT_EQ(rec.size(), result.samples);
    EXPECT_EQ(rec.metadata.at("end_reason").rfind("failed: ", 0), 0u) << rec.metadata.at("end_reason");
}

TEST(LabRun, AbortStopsAndKeepsTheSession) {
    ServedLab served;
    const std::string session = tempSession("aborted.rimu");
    LabRun run(configFor(served, session));
    QObject::connect(&run, &LabRun::progress, [&](int command, int) {
        if (command == 0) {
            QTimer::singleShot(1200, &run, [&] { run.abort(); });
        }
    });
    const auto result = run.runBlocking();
    EXPECT_EQ(result.outcome, LabRunOutcome::Aborted);
    EXPECT_GT(result.samples, 50u);
    const engine::Recording rec = engine::loadRecording(session);
    EXPECT_EQ(rec.size(), result.samples);
    EXPECT_EQ(rec.metadata.at("end_reason").rfind("aborted", 0), 0u);
    EXPECT_EQ(rec.metadata.count("jig_incomplete"), 1u);
    EXPECT_TRUE(rec.jig.has_value() && rec.jig->replyTimes.empty());
}

TEST(LabRun, AMissingPortFailsNamingItAndLeavesNoFile) {
    const std::string session = tempSession("missing.rimu");
    LabRunConfig config;
    config.rimuPort = "/dev/rimu-test-no-such-port";
    config.jigPort = "/dev/jig-test-no-such-port";
    config.commands = shortProfile();
    config.profileDurationS = 3.0;
    config.sessionPath = session;
    config.jigResetWait = false;
    config.connectTimeoutMs = 5000;
    LabRun run(config);
    const auto result = run.runBlocking();
    EXPECT_EQ(result.outcome, LabRunOutcome::Failed);
    EXPECT_TRUE(result.message.contains("no-such-port")) << result.message.toStdString();
    EXPECT_FALSE(std::filesystem::exists(session));
}

TEST(LabRun, AnExistingSessionIsNotOverwritten) {
    const std::string session = tempSession("exists.rimu");
    { std::ofstream(session) << "precious"; }
    LabRunConfig config;
    config.rimuPort = "/dev/null";
    config.jigPort = "/dev/null";
    config.commands = shortProfile();
    config.sessionPath = session;
    LabRun run(config);
    const auto result = run.runBlocking();
    EXPECT_EQ(result.outcome, LabRunOutcome::Failed);
    EXPECT_TRUE(result.message.contains(QString::fromStdString(session))) << result.message.toStdString();
    std::ifstream in(session);
    std::string content;
    in >> content;
    EXPECT_EQ(content, "precious");
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
