// SPDX-License-Identifier: Apache-2.0
// The lab run against the simulated jig and RIMU on pseudo-terminals (real time, as with hardware): a short profile
// is recorded completely and evaluates; a pulled cable and an abort keep what was received; a bad start leaves no
// file behind.
#include "AcquireTestSupport.hpp"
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
#include <sqlite3.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace {

std::string tempSession(const std::string& name) { return rimu::test::tempSession("rimu-labrun", name); }
using rimu::test::shortProfile;

using namespace rimu;
using devices::LabRun;
using devices::LabRunConfig;
using devices::LabRunOutcome;

devices::sim::SimLabParams labParams(bool framedRimu) {
    devices::sim::SimLabParams p;
    p.rimu.framed = framedRimu;
    return p;
}

/// The simulated lab served on two pseudo-terminals in real time; the RIMU speaks the framed protocol (our firmware)
/// or only the legacy one (the lab's board).
struct ServedLab {
    devices::sim::SimLab lab;
    devices::sim::SimServer server;
    explicit ServedLab(bool framedRimu = true) : lab(labParams(framedRimu), 11) {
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

/// Rows of the session's `events` table of one kind.
std::vector<std::string> events(const std::string& session, const std::string& device, const std::string& kind) {
    std::vector<std::string> out;
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(session.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
        sqlite3_close(db);
        return out;
    }
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db, "SELECT message FROM events WHERE device = ?1 AND kind = ?2 ORDER BY id", -1, &s, nullptr);
    sqlite3_bind_text(s, 1, device.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(s, 2, kind.c_str(), -1, SQLITE_TRANSIENT);
    while (sqlite3_step(s) == SQLITE_ROW) {
        out.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(s, 0)));
    }
    sqlite3_finalize(s);
    sqlite3_close(db);
    return out;
}

/// The bytes the host sent to the RIMU, concatenated.
std::string sentToRimu(const std::string& session) {
    std::string out;
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(session.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
        sqlite3_close(db);
        return out;
    }
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db, "SELECT bytes FROM raw WHERE device = 'rimu/tx' ORDER BY id", -1, &s, nullptr);
    while (sqlite3_step(s) == SQLITE_ROW) {
        out.append(static_cast<const char*>(sqlite3_column_blob(s, 0)),
                   static_cast<size_t>(sqlite3_column_bytes(s, 0)));
    }
    sqlite3_finalize(s);
    sqlite3_close(db);
    return out;
}

uint64_t expectedSamples(const LabRunConfig& c) {
    return 100 * static_cast<uint64_t>(std::ceil(c.profileDurationS) + 2.0);
}

TEST(LabRunHandshake, AFramedBoardIsDetectedAndRecordedWithDeviceTime) {
    ServedLab served(true);
    const std::string session = tempSession("framed.rimu");
    const LabRunConfig config = configFor(served, session);
    LabRun run(config);
    const auto result = run.runBlocking();
    ASSERT_EQ(result.outcome, LabRunOutcome::Completed) << result.message.toStdString();
    EXPECT_EQ(result.protocol, devices::RimuProtocol::Framed);
    EXPECT_EQ(result.samples, expectedSamples(config));
    EXPECT_EQ(result.slips, 0u);
    EXPECT_EQ(result.lostFrames, 0u);
    EXPECT_TRUE(served.lab.rimu().framedMode());

    const engine::Recording rec = engine::loadRecording(session);
    EXPECT_EQ(rec.metadata.at("rimu_protocol"), "framed");
    EXPECT_EQ(rec.metadata.at("time_base"), "device timestamps");
    EXPECT_NE(rec.metadata.at("devices").find("\"firmware\":\"0.4.0\""), std::string::npos)
        << rec.metadata.at("devices");
    EXPECT_EQ(rec.size(), result.samples);
    // Device time: 100 Hz on a clock 2500 ppm slow is 10 ms of device time per sample, whatever the link did.
    ASSERT_GT(rec.size(), 100u);
    EXPECT_NEAR(rec.time[100] - rec.time[0], 1.0, 1e-5);
    // The host sent a Hello (sync B6 49, type 0x01), then a framed Start (type 0x02) and no legacy command.
    const std::string tx = sentToRimu(session);
    ASSERT_GE(tx.size(), 2 * 12u);
    EXPECT_EQ(static_cast<uint8_t>(tx[0]), 0xB6u);
    EXPECT_EQ(static_cast<uint8_t>(tx[1]), 0x49u);
    EXPECT_EQ(static_cast<uint8_t>(tx[3]), 0x01u);
    EXPECT_EQ(tx.find(std::string("\x53\xAC", 2)), std::string::npos);
    EXPECT_EQ(events(session, "rimu", "protocol").size(), 1u);
}

TEST(LabRunHandshake, ASilentLegacyBoardFallsBackToTheFiveByteCommand) {
    ServedLab served(false);
    const std::string session = tempSession("legacy.rimu");
    LabRunConfig config = configFor(served, session);
    config.rimu.handshakeTimeoutMs = 200;
    config.rimu.handshakeAttempts = 2;
    LabRun run(config);
    const auto result = run.runBlocking();
    ASSERT_EQ(result.outcome, LabRunOutcome::Completed) << result.message.toStdString();
    EXPECT_EQ(result.protocol, devices::RimuProtocol::Legacy);
    EXPECT_EQ(result.samples, expectedSamples(config));
    EXPECT_EQ(result.slips, 0u);
    EXPECT_FALSE(served.lab.rimu().framedMode());

    const engine::Recording rec = engine::loadRecording(session);
    EXPECT_EQ(rec.metadata.at("rimu_protocol"), "legacy");
    EXPECT_EQ(rec.metadata.at("time_base"), "nominal k/fs");
    EXPECT_EQ(rec.size(), expectedSamples(config));
    // Two Hello frames (20 bytes each), then the legacy command for 0xA5.
    const std::string tx = sentToRimu(session);
    ASSERT_EQ(tx.size(), 2 * 20u + 5u);
    EXPECT_EQ(static_cast<uint8_t>(tx[20]), 0xB6u);
    EXPECT_EQ(static_cast<uint8_t>(tx[40 + 2]), 0xA5u) << "the 5-byte command follows the two Hellos";
    const auto why = events(session, "rimu", "protocol");
    ASSERT_EQ(why.size(), 1u);
    EXPECT_NE(why[0].find("legacy"), std::string::npos) << why[0];
}

TEST(LabRunHandshake, GarbageInsteadOfAReplyFallsBackToLegacy) {
    ServedLab served(false);
    // Noise on the line as soon as the host opens the RIMU: a false sync pair with a wrong CRC and random bytes.
    QObject::connect(&served.server, &devices::sim::SimServer::clientChanged, [&](const QString& name, bool on) {
        if (name == "rimu" && on) {
            served.server.injectToHost(
                "rimu", QByteArray::fromHex("b649140181000100010000000000112233445566778899aabbccddeeff0102030405"));
        }
    });
    const std::string session = tempSession("garbage-hello.rimu");
    const LabRunConfig config = configFor(served, session);
    LabRun run(config);
    const auto result = run.runBlocking();
    ASSERT_EQ(result.outcome, LabRunOutcome::Completed) << result.message.toStdString();
    EXPECT_EQ(result.protocol, devices::RimuProtocol::Legacy);
    EXPECT_EQ(result.samples, expectedSamples(config));
    EXPECT_EQ(result.slips, 0u);  // the noise came before the stream: it is recorded raw, not decoded as data
    EXPECT_EQ(engine::loadRecording(session).metadata.at("rimu_protocol"), "legacy");
}

TEST(LabRunHandshake, HandshakeOffSendsTheLegacyCommandToAFramedBoard) {
    ServedLab served(true);
    const std::string session = tempSession("no-handshake.rimu");
    LabRunConfig config = configFor(served, session);
    config.rimu.handshakeAttempts = 0;
    LabRun run(config);
    const auto result = run.runBlocking();
    ASSERT_EQ(result.outcome, LabRunOutcome::Completed) << result.message.toStdString();
    EXPECT_EQ(result.protocol, devices::RimuProtocol::Legacy);
    EXPECT_EQ(result.samples, expectedSamples(config));
    EXPECT_EQ(sentToRimu(session).size(), 5u);
}

// Faults on the lines (SimServer's hooks), in both streams, for both RIMU protocols.
class LabRunFaults : public ::testing::TestWithParam<bool> {};

TEST_P(LabRunFaults, GarbageAndDroppedBytesAreReportedAndTheRunCompletes) {
    const bool framed = GetParam();
    ServedLab served(framed);
    const std::string session = tempSession(framed ? "faults-framed.rimu" : "faults-legacy.rimu");
    const LabRunConfig config = configFor(served, session);
    LabRun run(config);
    QObject::connect(&run, &LabRun::progress, [&](int command, int) {
        if (command != 0) {
            return;
        }
        // No 'S', 'N', 'E' (0x53, 0x4E, 0x45) in the jig's noise: a reply byte would be a reply.
        QTimer::singleShot(600, [&] {
            served.server.injectToHost("rimu", QByteArray::fromHex("00ff13b6497f0155aa"));
            served.server.injectToHost("jig", QByteArray::fromHex("00ff137f01"));
        });
        QTimer::singleShot(1400, [&] { served.server.dropToHost("rimu", 3); });
    });
    const auto result = run.runBlocking();
    ASSERT_EQ(result.outcome, LabRunOutcome::Completed) << result.message.toStdString();
    EXPECT_EQ(result.replies, config.commands.size() + 1) << "every jig reply is still parsed";
    EXPECT_GE(result.slips, 2u) << "the noise and the loss are both reported";
    const uint64_t expected = expectedSamples(config);
    if (framed) {
        // A frame cut by the loss fails its CRC: its sample comes without that sensor's fields.
        EXPECT_LE(result.samples, expected);
    } else {
        EXPECT_LT(result.samples, expected) << "the dropped bytes cost at least one sample";
    }
    EXPECT_GE(result.samples + 6, expected) << "and not more than a few";

    const engine::Recording rec = engine::loadRecording(session);
    EXPECT_EQ(rec.size(), result.samples);
    EXPECT_EQ(rec.metadata.at("end_reason"), "completed");
    ASSERT_TRUE(rec.jig.has_value());
    EXPECT_EQ(rec.jig->replyTimes.size(), config.commands.size() + 1);
    EXPECT_FALSE(events(session, "jig", "unrecognised").empty());
    const size_t reported = framed
                                ? events(session, "rimu", "resync").size() + events(session, "rimu", "gap").size()
                                : events(session, "rimu", "slip").size() + events(session, "rimu", "lost_sync").size();
    EXPECT_GE(reported, 2u);
    if (framed) {
        EXPECT_GE(result.lostFrames, 1u);
    }
}

INSTANTIATE_TEST_SUITE_P(BothProtocols, LabRunFaults, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) { return p.param ? "framed" : "legacy"; });

class LabRunVanishing : public ::testing::TestWithParam<const char*> {};

TEST_P(LabRunVanishing, ADeviceDisappearingMidRunFailsNamingItAndKeepsEverything) {
    const std::string device = GetParam();
    ServedLab served(false);
    const std::string session = tempSession("vanish-" + device + ".rimu");
    const LabRunConfig config = configFor(served, session);
    LabRun run(config);
    QObject::connect(&run, &LabRun::progress, [&](int command, int) {
        if (command == 0) {
            QTimer::singleShot(1500, [&] { served.server.disconnectDevice(QString::fromStdString(device)); });
        }
    });
    const auto result = run.runBlocking();
    EXPECT_EQ(result.outcome, LabRunOutcome::Failed);
    const QString port = device == "jig" ? config.jigPort : config.rimuPort;
    EXPECT_TRUE(result.message.contains(port)) << result.message.toStdString();
    EXPECT_GT(result.samples, 80u);
    const engine::Recording rec = engine::loadRecording(session);
    EXPECT_EQ(rec.size(), result.samples);
    EXPECT_EQ(rec.metadata.at("end_reason").rfind("failed: ", 0), 0u) << rec.metadata.at("end_reason");
    EXPECT_FALSE(events(session, device, "link").empty());
}

INSTANTIATE_TEST_SUITE_P(JigOrRimu, LabRunVanishing, ::testing::Values("jig", "rimu"));

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
