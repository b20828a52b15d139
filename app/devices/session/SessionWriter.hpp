// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file SessionWriter.hpp
/// Writes a session file (engine/io/SessionSchema.hpp) in the background while a run is going on. Producers (the link
/// workers, the acquisition) only append to an in-memory queue; a writer thread commits it to SQLite in WAL mode with
/// synchronous=FULL every `commitInterval`, so a kill -9 or a power cut loses at most that interval, and the file
/// is always a valid database. A failed commit (disk full, ...) keeps the rows queued and retries; nothing is dropped.

#include "engine/io/SessionSchema.hpp"

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

struct sqlite3;

namespace rimu::devices {

/// @brief One decoded RIMU sample in raw counts (the `samples` table).
struct SessionSample {
    int64_t rxNs = 0;       ///< receive time, ns since the session's t0
    int64_t deviceUs = -1;  ///< device timestamp, µs (framed protocol); −1 when the device sends none
    int64_t seq = -1;       ///< packet sequence number (framed) or packet index (legacy)
    uint16_t present = 0;   ///< `engine::session::groupBit` of each group the packet carried
    uint8_t flags = 0;      ///< core::protocol::RimuSampleFlag bits (implausible, first after a resync)
    std::array<int16_t, engine::session::kFieldCount> values{};  ///< raw counts, `engine::session::Field` order
};

/// @brief Options of a new session file.
struct SessionWriterOptions {
    /// How often the writer thread commits (and fsyncs) what is queued; the most a crash can lose. Default 250 ms.
    std::chrono::milliseconds commitInterval{250};
    /// Refuse to open an existing file (default) rather than appending to it.
    bool failIfExists = true;
    std::string softwareVersion;  ///< recorded in `meta.software_version`
};

/// @brief Counters of the writer (for the status bar and the tests).
struct SessionWriterStats {
    uint64_t rawChunks = 0;      ///< committed rows of `raw`
    uint64_t rawBytes = 0;       ///< committed bytes in `raw`
    uint64_t samples = 0;        ///< committed rows of `samples`
    uint64_t jigRows = 0;        ///< committed rows of `jig`
    uint64_t events = 0;         ///< committed rows of `events`
    uint64_t commits = 0;        ///< successful transactions
    uint64_t failedCommits = 0;  ///< transactions rolled back (rows kept and retried)
    size_t queued = 0;           ///< rows waiting for the next commit
};

/// @brief The background writer of one session file. All append functions are thread-safe and never block on I/O.
class SessionWriter {
public:
    /// @brief Creates the file and its schema (meta.format, format_version, software_version, created_utc).
    /// @throws engine::InputError naming the file when it exists (with failIfExists) or cannot be created.
    explicit SessionWriter(const std::string& path, SessionWriterOptions options = {});
    /// Closes (see `close`); errors are kept in `lastError`.
    ~SessionWriter();
    SessionWriter(const SessionWriter&) = delete;
    SessionWriter& operator=(const SessionWriter&) = delete;

    /// The file being written.
    const std::string& path() const { return m_path; }

    /// @brief Bytes as they crossed a link, before decoding. @param device "rimu" or "jig" (+ "/tx" for sent bytes)
    void appendRaw(const std::string& device, int64_t rxNs, const uint8_t* data, size_t size);
    /// @brief One decoded sample of `device`.
    void appendSample(const std::string& device, const SessionSample& sample);
    /// @brief Several decoded samples (one queue operation).
    void appendSamples(const std::string& device, const std::vector<SessionSample>& samples);
    /// @brief A jig row. @param kind one of `engine::session::jigkind`; @param commandIndex −1 when not applicable
    void appendJig(int64_t rxNs, const std::string& kind, int32_t commandIndex, const std::string& text);
    /// @brief A link/decoder event (state change, slip, resync, error).
    void appendEvent(int64_t rxNs, const std::string& device, const std::string& kind, const std::string& message);
    /// @brief Sets (replaces) a meta value; committed with the next transaction.
    void setMeta(const std::string& key, const std::string& value);
    /// @brief An operator note, stamped with the current UTC time.
    void addNote(const std::string& text);

    /// @brief Blocks until everything appended so far is committed, or `timeout` passed.
    /// @return true when the queue was fully committed
    bool flush(std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));
    /// @brief Commits the rest, records `meta.closed_utc`, checkpoints the WAL into the database and closes.
    /// Idempotent. @return false when rows could not be committed (see `lastError`; the WAL keeps what was written)
    bool close();

    /// Counters so far.
    SessionWriterStats stats() const;
    /// The last SQLite error message (empty when none); the writer keeps retrying after an error.
    std::string lastError() const;

private:
    struct Row;
    void run();
    bool commit(std::deque<Row>& batch);
    void enqueue(Row&& row);

    std::string m_path;
    SessionWriterOptions m_options;
    sqlite3* m_db = nullptr;

    mutable std::mutex m_mutex;
    std::condition_variable m_wake;     // writer thread: rows or stop
    std::condition_variable m_drained;  // flush(): queue committed
    std::deque<Row> m_queue;
    bool m_stop = false;
    bool m_closed = false;
    uint64_t m_enqueued = 0;   // rows ever appended
    uint64_t m_committed = 0;  // rows ever committed
    size_t m_inFlight = 0;     // rows taken from the queue by the commit in progress
    SessionWriterStats m_stats;
    std::string m_lastError;
    std::thread m_thread;
};

}  // namespace rimu::devices
