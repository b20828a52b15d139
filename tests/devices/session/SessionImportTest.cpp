// SPDX-License-Identifier: Apache-2.0
// A session written by SessionWriter reads back as the Recording the lab's scripts would have built from the same
// counts; bad sessions are errors naming the file and what is wrong.
#include "devices/session/SessionWriter.hpp"
#include "engine/Errors.hpp"
#include "engine/io/SessionImport.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace es = rimu::engine::session;
using rimu::devices::SessionSample;
using rimu::devices::SessionWriter;
using rimu::engine::importSession;
using rimu::engine::InputError;

std::string tempPath(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("rimu-session-import-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    const auto p = dir / name;
    std::filesystem::remove(p);
    return p.string();
}

constexpr uint16_t kA5 = es::groupBit(es::Group::LsmGyro) | es::groupBit(es::Group::LsmAcc) |
                         es::groupBit(es::Group::LisMag) | es::groupBit(es::Group::BnoAcc) |
                         es::groupBit(es::Group::BnoMag) | es::groupBit(es::Group::BnoGyro) |
                         es::groupBit(es::Group::BnoQuat);

SessionSample sampleAt(int k, uint16_t present) {
    SessionSample s;
    s.rxNs = 1'000'000 + int64_t{k} * 10'000'000;
    s.seq = k;
    s.present = present;
    for (size_t f = 0; f < s.values.size(); ++f) {
        s.values[f] = static_cast<int16_t>((k * 977 + static_cast<int>(f) * 1311) % 30000 - 15000);
    }
    return s;
}

void writeJigRun(const std::string& path, int n) {
    SessionWriter w(path);
    w.setMeta(es::metakey::kRimuRateHz, "100");
    w.setMeta(es::metakey::kRimuAction, "165");
    w.setMeta(es::metakey::kJigCommands, "[[60, 889, 0, 0], [0, 5000, 0, 5000], [-60, 889, 30, 100]]");
    for (int k = 0; k < n; ++k) {
        w.appendSample("rimu", sampleAt(k, kA5));
    }
    w.appendSample("jig-noise", sampleAt(0, kA5));  // another device's samples are not the RIMU's
    w.appendJig(500'000'000, es::jigkind::kStartSent, -1, "");
    w.appendJig(520'000'000, es::jigkind::kReplyS, 0, "S");
    w.appendJig(2'020'000'000, es::jigkind::kReplyN, 1, "N");
    w.appendJig(7'020'000'000, es::jigkind::kReplyN, 2, "N");
    w.appendJig(9'520'000'000, es::jigkind::kReplyE, 2, "E");
    ASSERT_TRUE(w.close());
}

TEST(SessionImport, CountsScaleExactlyAsTheLabScriptsDo) {
    const std::string path = tempPath("jigrun.rimu");
    writeJigRun(path, 250);
    ASSERT_TRUE(rimu::engine::looksLikeSqlite(path));
    const auto rec = importSession(path);
    ASSERT_EQ(rec.size(), 250u);
    EXPECT_EQ(rec.kind, rimu::engine::RecordingKind::JigRun);
    EXPECT_EQ(rec.name, "jigrun");
    EXPECT_DOUBLE_EQ(rec.rateHz, 100.0);
    EXPECT_DOUBLE_EQ(rec.time[37], 37.0 / 100.0);
    EXPECT_EQ(rec.metadata.at("time_base"), "nominal k/fs");

    const SessionSample s = sampleAt(123, kA5);
    auto raw = [&](es::Field f) { return static_cast<double>(s.values[static_cast<size_t>(f)]); };
    const auto& gyr = rec.streams.at("lsm6ds33.gyr");
    EXPECT_EQ(gyr.unit, "deg/s");
    EXPECT_EQ(gyr.raw[123].y, raw(es::Field::LsmGyrY));
    EXPECT_EQ(gyr.values[123].y, raw(es::Field::LsmGyrY) / 32768.0 * 1000.0);
    EXPECT_EQ(rec.streams.at("lsm6ds33.acc").values[123].z, raw(es::Field::LsmAccZ) / 32768.0 * 8.0);
    EXPECT_EQ(rec.streams.at("lis3mdl.mag").values[123].x, raw(es::Field::LisMagX) / 32768.0 * 40.0);
    EXPECT_EQ(rec.streams.at("bno055.acc").values[123].x, raw(es::Field::BnoAccX) / 8192.0 * 8.0);
    EXPECT_EQ(rec.streams.at("bno055.mag").values[123].z, raw(es::Field::BnoMagZ) / 16384.0 * 40.0);
    EXPECT_EQ(rec.streams.at("bno055.gyr").values[123].x, raw(es::Field::BnoGyrX) / 32768.0 * 2000.0);
    const double w = raw(es::Field::QuatW), x = raw(es::Field::QuatX), y = raw(es::Field::QuatY),
                 z = raw(es::Field::QuatZ);
    const double norm = std::sqrt(w * w + x * x + y * y + z * z);
    EXPECT_NEAR(rec.bnoQuat[123].w, w / norm, 1e-15);
    EXPECT_NEAR(rec.bnoQuat[123].z, z / norm, 1e-15);
    EXPECT_TRUE(rec.temperature.empty());

    ASSERT_TRUE(rec.jig.has_value());
    ASSERT_EQ(rec.jig->commands.size(), 3u);
    EXPECT_EQ(rec.jig->commands[2].base.speed, -60);
    EXPECT_EQ(rec.jig->commands[2].base.steps, 889);
    EXPECT_EQ(rec.jig->commands[2].top.speed, 30);
    ASSERT_EQ(rec.jig->replyTimes.size(), 4u);
    EXPECT_NEAR(rec.jig->replyTimes[0], 0.02, 1e-12);
    EXPECT_NEAR(rec.jig->replyTimes[3], 9.02, 1e-12);
}

TEST(SessionImport, DeviceTimestampsAndPartialGroupsAndTemperature) {
    const std::string path = tempPath("framed.rimu");
    {
        SessionWriter w(path);
        w.setMeta(es::metakey::kRimuRateHz, "1000");
        w.setMeta(es::metakey::kLabScaling, "aquire_bno4");
        for (int k = 0; k < 30; ++k) {
            // LSM every sample, LIS and temperature every 10th (as 0xA7 carries the LIS)
            uint16_t present = es::groupBit(es::Group::LsmGyro) | es::groupBit(es::Group::LsmAcc);
            if (k % 10 == 9) {
                present =
                    static_cast<uint16_t>(present | es::groupBit(es::Group::LisMag) | es::groupBit(es::Group::LsmTemp));
            }
            SessionSample s = sampleAt(k, present);
            s.deviceUs = 5'000'000 + int64_t{k} * 1001;  // a device clock 0.1 % slow
            w.appendSample("rimu", s);
        }
        ASSERT_TRUE(w.close());
    }
    const auto rec = importSession(path);
    ASSERT_EQ(rec.size(), 30u);
    EXPECT_EQ(rec.kind, rimu::engine::RecordingKind::Free);
    EXPECT_EQ(rec.metadata.at("time_base"), "device timestamps");
    EXPECT_NEAR(rec.time[10], 10 * 1001e-6, 1e-12);
    const auto& mag = rec.streams.at("lis3mdl.mag");
    EXPECT_EQ(mag.valid[8], 0);
    EXPECT_EQ(mag.valid[9], 1);
    EXPECT_EQ(mag.valid[10], 0);
    const double rawX19 = sampleAt(19, 0).values[static_cast<size_t>(es::Field::LisMagX)];
    EXPECT_EQ(mag.values[19].x, rawX19 / 32768.0 * 4.0);  // aquireIMU_BNO_4 scaling
    EXPECT_EQ(mag.values[21].x, mag.values[19].x);        // held between packets
    ASSERT_EQ(rec.temperature.size(), 30u);
    EXPECT_TRUE(std::isnan(rec.temperature[0]));
    const double rawT = sampleAt(9, 0).values[static_cast<size_t>(es::Field::LsmTemp)];
    EXPECT_EQ(rec.temperature[9], rawT * 0.0625 + 25.0);
    EXPECT_EQ(rec.stream("bno055.acc"), nullptr);
}

TEST(SessionImport, LostPacketsKeepTheTimeBaseAndImplausibleSamplesDoNotCount) {
    const std::string path = tempPath("gaps.rimu");
    {
        SessionWriter w(path);
        w.setMeta(es::metakey::kRimuRateHz, "100");
        for (int k = 0; k < 20; ++k) {
            SessionSample s = sampleAt(k < 10 ? k : k + 3, kA5);  // a resync found 3 packets lost after sample 9
            s.flags = k == 5 ? uint8_t{1} : uint8_t{0};           // kRimuSampleImplausible
            w.appendSample("rimu", s);
        }
        ASSERT_TRUE(w.close());
    }
    const auto rec = importSession(path);
    ASSERT_EQ(rec.size(), 20u);
    EXPECT_DOUBLE_EQ(rec.time[9], 0.09);
    EXPECT_DOUBLE_EQ(rec.time[10], 0.13);
    const auto& gyr = rec.streams.at("lsm6ds33.gyr");
    EXPECT_EQ(gyr.valid[4], 1);
    EXPECT_EQ(gyr.valid[5], 0);
    EXPECT_EQ(rec.streams.at("bno055.mag").valid[5], 0);
}

void expectError(const std::string& path, const std::string& fragment) {
    try {
        importSession(path);
        ADD_FAILURE() << "no error for " << path;
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path), std::string::npos) << what;
        EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
}

void execSql(const std::string& path, const std::string& sql) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    char* err = nullptr;
    EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
    sqlite3_free(err);
    sqlite3_close(db);
}

TEST(SessionImport, BadSessionsAreErrorsNamingFileAndCause) {
    const std::string other = tempPath("other.sqlite");
    execSql(other, "CREATE TABLE meta(key TEXT, value TEXT); INSERT INTO meta VALUES('format', 'photos');");
    expectError(other, "not a RIMU session");

    const std::string noTables = tempPath("notables.sqlite");
    execSql(noTables, "CREATE TABLE t(x);");
    expectError(noTables, "meta");

    const std::string newer = tempPath("newer.rimu");
    writeJigRun(newer, 5);
    execSql(newer, "UPDATE meta SET value='99' WHERE key='format_version'");
    expectError(newer, "newer");

    const std::string noRate = tempPath("norate.rimu");
    writeJigRun(noRate, 5);
    execSql(noRate, "DELETE FROM meta WHERE key='rimu_rate_hz'");
    expectError(noRate, "rimu_rate_hz");

    const std::string wide = tempPath("wide.rimu");
    writeJigRun(wide, 5);
    execSql(wide, "UPDATE samples SET bno_gyr_y = 40000 WHERE seq = 3");
    expectError(wide, "bno_gyr_y");

    const std::string badJig = tempPath("badjig.rimu");
    writeJigRun(badJig, 5);
    execSql(badJig, "UPDATE meta SET value='[[60, -3, 0, 0]]' WHERE key='jig_commands'");
    expectError(badJig, "jig command 0");

    const std::string text = tempPath("text.rimu");
    std::ofstream(text) << "SQLite format 3? no, a text file\n";
    EXPECT_FALSE(rimu::engine::looksLikeSqlite(text));
    expectError(text, "cannot");
}

}  // namespace
