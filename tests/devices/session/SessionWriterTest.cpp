// SPDX-License-Identifier: Apache-2.0
// The session writer: what is appended is what a reader finds, the file is valid after a kill -9 and loses at most
// the commit interval, and bad paths are reported by name.
#include "devices/session/SessionWriter.hpp"
#include "engine/Errors.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace {

namespace es = rimu::engine::session;
using rimu::devices::SessionSample;
using rimu::devices::SessionWriter;
using rimu::devices::SessionWriterOptions;

std::filesystem::path tempPath(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("rimu-session-test-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    const auto p = dir / name;
    std::filesystem::remove(p);
    std::filesystem::remove(p.string() + "-wal");
    std::filesystem::remove(p.string() + "-shm");
    return p;
}

/// A read-only connection with a one-value query helper.
class Db {
public:
    explicit Db(const std::string& path) {
        EXPECT_EQ(sqlite3_open_v2(path.c_str(), &m_db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK) << path;
    }
    ~Db() { sqlite3_close(m_db); }
    Db(const Db&) = delete;
    Db& operator=(const Db&) = delete;

    /// Rows of a query as strings ("NULL" for NULL).
    std::vector<std::vector<std::string>> rows(const std::string& sql) const {
        sqlite3_stmt* s = nullptr;
        std::vector<std::vector<std::string>> out;
        if (sqlite3_prepare_v2(m_db, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
            ADD_FAILURE() << sql << ": " << sqlite3_errmsg(m_db);
            return out;
        }
        while (sqlite3_step(s) == SQLITE_ROW) {
            std::vector<std::string> row;
            for (int c = 0; c < sqlite3_column_count(s); ++c) {
                const unsigned char* text = sqlite3_column_text(s, c);
                row.emplace_back(text != nullptr ? reinterpret_cast<const char*>(text) : "NULL");
            }
            out.push_back(std::move(row));
        }
        sqlite3_finalize(s);
        return out;
    }
    std::string value(const std::string& sql) const {
        const auto r = rows(sql);
        return r.empty() || r[0].empty() ? std::string("<none>") : r[0][0];
    }

private:
    sqlite3* m_db = nullptr;
};

SessionSample makeSample(int64_t k, uint16_t present) {
    SessionSample s;
    s.rxNs = k * 10'000'000;
    s.seq = k;
    s.present = present;
    for (size_t f = 0; f < s.values.size(); ++f) {
        s.values[f] = static_cast<int16_t>(k * 31 + static_cast<int64_t>(f) - 400);
    }
    return s;
}

TEST(SessionWriter, EveryKindOfRowReadsBackAsWritten) {
    const auto path = tempPath("roundtrip.rimu");
    SessionWriterOptions options;
    options.softwareVersion = "9.8.7";
    {
        SessionWriter w(path.string(), options);
        const uint8_t bytes[] = {0x53, 0xAC, 0xA5, 0x00, 0x4B, 0x00, 0xFF};
        w.appendRaw("rimu/tx", 5, bytes, sizeof bytes);
        const uint16_t a5 = es::groupBit(es::Group::LsmGyro) | es::groupBit(es::Group::LsmAcc) |
                            es::groupBit(es::Group::LisMag) | es::groupBit(es::Group::BnoAcc) |
                            es::groupBit(es::Group::BnoMag) | es::groupBit(es::Group::BnoGyro) |
                            es::groupBit(es::Group::BnoQuat);
        std::vector<SessionSample> batch;
        for (int64_t k = 0; k < 100; ++k) {
            batch.push_back(makeSample(k, a5));
        }
        batch[7].deviceUs = 123456789012;
        w.appendSamples("rimu", batch);
        w.appendSample("rimu", makeSample(100, es::groupBit(es::Group::LsmTemp)));
        w.appendJig(1000, es::jigkind::kStartSent, -1, "");
        w.appendJig(2000, es::jigkind::kReplyN, 3, "N");
        w.appendEvent(3000, "rimu", "slip", "byte slip at offset 4400");
        w.setMeta(es::metakey::kRimuAction, "165");
        w.setMeta(es::metakey::kRimuAction, "170");  // replaces
        w.addNote("operator: cable checked");
        ASSERT_TRUE(w.flush());
        const auto st = w.stats();
        EXPECT_EQ(st.samples, 101u);
        EXPECT_EQ(st.rawChunks, 1u);
        EXPECT_EQ(st.rawBytes, sizeof bytes);
        EXPECT_EQ(st.jigRows, 2u);
        EXPECT_EQ(st.events, 1u);
        EXPECT_EQ(st.queued, 0u);
        EXPECT_TRUE(w.close());
        EXPECT_TRUE(w.lastError().empty()) << w.lastError();
    }
    // Closed: the WAL is checkpointed into the one file.
    EXPECT_FALSE(std::filesystem::exists(path.string() + "-wal") &&
                 std::filesystem::file_size(path.string() + "-wal") > 0);

    Db db(path.string());
    EXPECT_EQ(db.value("SELECT value FROM meta WHERE key='format'"), es::kFormatName);
    EXPECT_EQ(db.value("SELECT value FROM meta WHERE key='format_version'"), std::to_string(es::kFormatVersion));
    EXPECT_EQ(db.value("SELECT value FROM meta WHERE key='software_version'"), "9.8.7");
    EXPECT_EQ(db.value("SELECT value FROM meta WHERE key='rimu_action'"), "170");
    EXPECT_NE(db.value("SELECT value FROM meta WHERE key='closed_utc'"), "<none>");
    EXPECT_EQ(db.value("SELECT hex(bytes) FROM raw"), "53ACA5004B00FF");
    EXPECT_EQ(db.value("SELECT device FROM raw"), "rimu/tx");
    EXPECT_EQ(db.value("SELECT count(*) FROM samples"), "101");
    // Sample 42, field by field, in Field order.
    const auto r = db.rows(
        "SELECT seq, rx_ns, device_us, lsm_gyr_x, lis_mag_z, quat_w, quat_z, lsm_temp, bno_lin_x "
        "FROM samples WHERE seq=42");
    ASSERT_EQ(r.size(), 1u);
    const int64_t k = 42;
    EXPECT_EQ(r[0][0], "42");
    EXPECT_EQ(r[0][1], std::to_string(k * 10'000'000));
    EXPECT_EQ(r[0][2], "NULL");
    EXPECT_EQ(r[0][3], std::to_string(k * 31 + static_cast<int>(es::Field::LsmGyrX) - 400));
    EXPECT_EQ(r[0][4], std::to_string(k * 31 + static_cast<int>(es::Field::LisMagZ) - 400));
    EXPECT_EQ(r[0][5], std::to_string(k * 31 + static_cast<int>(es::Field::QuatW) - 400));
    EXPECT_EQ(r[0][6], std::to_string(k * 31 + static_cast<int>(es::Field::QuatZ) - 400));
    EXPECT_EQ(r[0][7], "NULL");  // not present in an 0xA5 packet
    EXPECT_EQ(r[0][8], "NULL");
    EXPECT_EQ(db.value("SELECT device_us FROM samples WHERE seq=7"), "123456789012");
    const auto t = db.rows("SELECT lsm_temp, lsm_gyr_x FROM samples WHERE seq=100");
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t[0][0], std::to_string(100 * 31 + static_cast<int>(es::Field::LsmTemp) - 400));
    EXPECT_EQ(t[0][1], "NULL");
    EXPECT_EQ(db.value("SELECT group_concat(kind || ':' || ifnull(command_index,'-'), ',') FROM jig"), "start:-,N:3");
    EXPECT_EQ(db.value("SELECT message FROM events WHERE kind='slip'"), "byte slip at offset 4400");
    EXPECT_EQ(db.value("SELECT text FROM notes"), "operator: cable checked");
}

TEST(SessionWriter, RefusesAnExistingFileAndNamesIt) {
    const auto path = tempPath("exists.rimu");
    { SessionWriter w(path.string()); }
    try {
        SessionWriter again(path.string());
        FAIL() << "an existing session was overwritten";
    } catch (const rimu::engine::InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
}

TEST(SessionWriter, UnwritablePlaceIsAnErrorNamingThePath) {
    const std::string path = "/proc/definitely/not/here.rimu";
    try {
        SessionWriter w(path);
        FAIL() << "no error for " << path;
    } catch (const rimu::engine::InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
}

TEST(SessionWriter, AReaderSeesCommittedRowsWhileTheRunGoesOn) {
    const auto path = tempPath("live.rimu");
    SessionWriter w(path.string());
    for (int64_t k = 0; k < 500; ++k) {
        w.appendSample("rimu", makeSample(k, es::groupBit(es::Group::LsmGyro)));
    }
    ASSERT_TRUE(w.flush());
    Db db(path.string());
    EXPECT_EQ(db.value("SELECT count(*) FROM samples"), "500");
    EXPECT_EQ(db.value("SELECT value FROM meta WHERE key='closed_utc'"), "<none>");  // still open
    for (int64_t k = 500; k < 700; ++k) {
        w.appendSample("rimu", makeSample(k, es::groupBit(es::Group::LsmGyro)));
    }
    ASSERT_TRUE(w.flush());
    EXPECT_EQ(db.value("SELECT count(*) FROM samples"), "700");
}

// A child process records at 1 kHz and is killed with SIGKILL: the file is intact and holds every sample appended
// more than one commit interval (plus scheduling slack) before the kill, without gaps.
TEST(SessionWriter, KillMinusNineLosesAtMostTheLastCommitInterval) {
    const auto path = tempPath("killed.rimu");
    int pipeFd[2];
    ASSERT_EQ(pipe(pipeFd), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        close(pipeFd[0]);
        SessionWriterOptions options;
        options.commitInterval = std::chrono::milliseconds(100);
        SessionWriter w(path.string(), options);
        for (int64_t k = 0;; k += 10) {
            std::vector<SessionSample> batch;
            for (int64_t j = k; j < k + 10; ++j) {
                batch.push_back(makeSample(j, es::groupBit(es::Group::LsmGyro) | es::groupBit(es::Group::BnoQuat)));
            }
            w.appendSamples("rimu", batch);
            const int64_t last = k + 9;
            if (write(pipeFd[1], &last, sizeof last) != static_cast<ssize_t>(sizeof last)) {
                _exit(1);
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }
    close(pipeFd[1]);
    using Clock = std::chrono::steady_clock;
    std::vector<std::pair<Clock::time_point, int64_t>> progress;
    const auto start = Clock::now();
    while (Clock::now() - start < std::chrono::milliseconds(1500)) {
        int64_t last = 0;
        if (read(pipeFd[0], &last, sizeof last) == static_cast<ssize_t>(sizeof last)) {
            progress.emplace_back(Clock::now(), last);
        }
    }
    const auto killedAt = Clock::now();
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    close(pipeFd[0]);
    ASSERT_TRUE(WIFSIGNALED(status));
    ASSERT_FALSE(progress.empty());

    // Appended at least 1 s before the kill (commit interval 0.1 s, so this leaves ample slack for a loaded CI).
    int64_t mustHave = -1;
    for (const auto& p : progress) {
        if (killedAt - p.first >= std::chrono::seconds(1)) {
            mustHave = p.second;
        }
    }
    ASSERT_GE(mustHave, 0);

    // Opening with write access lets SQLite recover from the WAL as any later reader would.
    sqlite3* rw = nullptr;
    ASSERT_EQ(sqlite3_open_v2(path.c_str(), &rw, SQLITE_OPEN_READWRITE, nullptr), SQLITE_OK);
    sqlite3_close(rw);
    Db db(path.string());
    EXPECT_EQ(db.value("PRAGMA integrity_check"), "ok");
    const int64_t count = std::stoll(db.value("SELECT count(*) FROM samples"));
    const int64_t maxSeq = std::stoll(db.value("SELECT max(seq) FROM samples"));
    EXPECT_EQ(count, maxSeq + 1) << "gaps in the committed samples";
    EXPECT_GE(maxSeq, mustHave) << "lost more than the last second";
    EXPECT_EQ(db.value("SELECT value FROM meta WHERE key='closed_utc'"), "<none>");
    EXPECT_EQ(db.value("SELECT value FROM meta WHERE key='format'"), es::kFormatName);
}

// A full disk (here: the file-size limit, which fails writes the same way) is reported, and the rows stay queued:
// nothing appended is dropped while the writer keeps retrying.
TEST(SessionWriter, AFullDiskIsReportedAndKeepsTheRowsQueued) {
    const auto path = tempPath("full.rimu");
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        signal(SIGXFSZ, SIG_IGN);  // writes beyond the limit fail with EFBIG instead of killing the process
        SessionWriterOptions options;
        options.commitInterval = std::chrono::milliseconds(20);
        SessionWriter w(path.string(), options);
        if (!w.flush()) {
            _exit(10);
        }
        const rlimit limit{200 * 1024, 200 * 1024};
        setrlimit(RLIMIT_FSIZE, &limit);
        std::vector<uint8_t> chunk(4096, 0xA5);
        for (int64_t k = 0; k < 200; ++k) {  // 800 kB: far beyond the limit
            w.appendRaw("rimu", k, chunk.data(), chunk.size());
        }
        const bool flushed = w.flush(std::chrono::milliseconds(1500));
        const auto st = w.stats();
        // Expected: not flushed, an error message, failed commits, and every row not committed still queued.
        const bool ok = !flushed && !w.lastError().empty() && st.failedCommits > 0 && st.rawChunks + st.queued == 200;
        _exit(ok ? 0 : 11);
    }
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
