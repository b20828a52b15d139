// SPDX-License-Identifier: Apache-2.0
#include "devices/session/SessionWriter.hpp"

#include "engine/Errors.hpp"

#include <QCoreApplication>
#include <QDateTime>
#include <QString>

#include <sqlite3.h>

#include <filesystem>
#include <utility>

namespace rimu::devices {

namespace es = engine::session;

namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }

std::string utcNow() { return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toStdString(); }

/// Executes SQL without results; returns the error message or an empty string.
std::string exec(sqlite3* db, const std::string& sql) {
    char* message = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message) == SQLITE_OK) {
        return {};
    }
    std::string text = message != nullptr ? message : sqlite3_errmsg(db);
    sqlite3_free(message);
    return text;
}

std::string schemaSql() {
    std::string samples =
        "CREATE TABLE samples(id INTEGER PRIMARY KEY, device TEXT NOT NULL, rx_ns INTEGER NOT NULL, "
        "device_us INTEGER, seq INTEGER, present INTEGER NOT NULL, flags INTEGER NOT NULL DEFAULT 0";
    for (const char* column : es::kFieldColumns) {
        samples += std::string(", ") + column + " INTEGER";
    }
    samples += ");";
    return "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
           "CREATE TABLE raw(id INTEGER PRIMARY KEY, device TEXT NOT NULL, rx_ns INTEGER NOT NULL, bytes BLOB NOT "
           "NULL);" +
           samples +
           "CREATE TABLE jig(id INTEGER PRIMARY KEY, rx_ns INTEGER NOT NULL, kind TEXT NOT NULL, command_index "
           "INTEGER, "
           "text TEXT);"
           "CREATE TABLE events(id INTEGER PRIMARY KEY, rx_ns INTEGER NOT NULL, device TEXT NOT NULL, kind TEXT NOT "
           "NULL, "
           "message TEXT);"
           "CREATE TABLE notes(id INTEGER PRIMARY KEY, wall_utc TEXT NOT NULL, text TEXT NOT NULL);";
}

/// A prepared statement that finalizes itself.
class Statement {
public:
    Statement(sqlite3* db, const std::string& sql) {
        if (sqlite3_prepare_v2(db, sql.c_str(), -1, &m_stmt, nullptr) != SQLITE_OK) {
            m_stmt = nullptr;
        }
    }
    ~Statement() { sqlite3_finalize(m_stmt); }
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;
    sqlite3_stmt* get() const { return m_stmt; }

private:
    sqlite3_stmt* m_stmt = nullptr;
};

void bindText(sqlite3_stmt* s, int index, const std::string& text) {
    sqlite3_bind_text(s, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
}

}  // namespace

struct SessionWriter::Row {
    enum class Kind : uint8_t { Raw, Sample, Jig, Event, Meta, Note } kind = Kind::Raw;
    int64_t rxNs = 0;
    int32_t index = -1;
    std::string device;   // raw/sample/event device; jig kind; meta key
    std::string text;     // event kind; meta value; note; jig text
    std::string message;  // event message
    std::vector<uint8_t> bytes;
    SessionSample sample;
};

SessionWriter::SessionWriter(const std::string& path, SessionWriterOptions options)
    : m_path(path), m_options(std::move(options)) {
    std::error_code ec;
    if (m_options.failIfExists && std::filesystem::exists(path, ec)) {
        throw engine::InputError(tr("%1: the session file already exists; choose another name")
                                     .arg(QString::fromStdString(path))
                                     .toStdString());
    }
    if (sqlite3_open_v2(path.c_str(), &m_db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
        const std::string why = m_db != nullptr ? sqlite3_errmsg(m_db) : "out of memory";
        sqlite3_close(m_db);
        throw engine::InputError(tr("%1: cannot create the session file (%2)")
                                     .arg(QString::fromStdString(path), QString::fromStdString(why))
                                     .toStdString());
    }
    // WAL keeps the database valid at every instant and lets the GUI read a session while it is being written;
    // synchronous=FULL makes every commit durable, so a power cut loses at most one commit interval.
    std::string error = exec(m_db, "PRAGMA journal_mode=WAL; PRAGMA synchronous=FULL;");
    const bool fresh = error.empty() && exec(m_db, "SELECT 1 FROM meta LIMIT 1").size() > 0;
    if (error.empty() && fresh) {
        error = exec(m_db, "BEGIN;" + schemaSql() + "COMMIT;");
    }
    if (!error.empty()) {
        sqlite3_close(m_db);
        m_db = nullptr;
        throw engine::InputError(tr("%1: cannot write the session file (%2)")
                                     .arg(QString::fromStdString(path), QString::fromStdString(error))
                                     .toStdString());
    }
    if (fresh) {
        setMeta(es::metakey::kFormat, es::kFormatName);
        setMeta(es::metakey::kFormatVersion, std::to_string(es::kFormatVersion));
        setMeta(es::metakey::kSoftwareVersion, m_options.softwareVersion);
        setMeta(es::metakey::kCreatedUtc, utcNow());
    }
    m_thread = std::thread([this] { run(); });
}

SessionWriter::~SessionWriter() { close(); }

void SessionWriter::enqueue(Row&& row) {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (m_closed) {
            return;
        }
        m_queue.push_back(std::move(row));
        ++m_enqueued;
    }
}

void SessionWriter::appendRaw(const std::string& device, int64_t rxNs, const uint8_t* data, size_t size) {
    Row row;
    row.kind = Row::Kind::Raw;
    row.device = device;
    row.rxNs = rxNs;
    row.bytes.assign(data, data + size);
    enqueue(std::move(row));
}

void SessionWriter::appendSample(const std::string& device, const SessionSample& sample) {
    Row row;
    row.kind = Row::Kind::Sample;
    row.device = device;
    row.rxNs = sample.rxNs;
    row.sample = sample;
    enqueue(std::move(row));
}

void SessionWriter::appendSamples(const std::string& device, const std::vector<SessionSample>& samples) {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_closed) {
        return;
    }
    for (const SessionSample& s : samples) {
        Row row;
        row.kind = Row::Kind::Sample;
        row.device = device;
        row.rxNs = s.rxNs;
        row.sample = s;
        m_queue.push_back(std::move(row));
        ++m_enqueued;
    }
}

void SessionWriter::appendJig(int64_t rxNs, const std::string& kind, int32_t commandIndex, const std::string& text) {
    Row row;
    row.kind = Row::Kind::Jig;
    row.rxNs = rxNs;
    row.device = kind;
    row.index = commandIndex;
    row.text = text;
    enqueue(std::move(row));
}

void SessionWriter::appendEvent(int64_t rxNs, const std::string& device, const std::string& kind,
                                const std::string& message) {
    Row row;
    row.kind = Row::Kind::Event;
    row.rxNs = rxNs;
    row.device = device;
    row.text = kind;
    row.message = message;
    enqueue(std::move(row));
}

void SessionWriter::setMeta(const std::string& key, const std::string& value) {
    Row row;
    row.kind = Row::Kind::Meta;
    row.device = key;
    row.text = value;
    enqueue(std::move(row));
}

void SessionWriter::addNote(const std::string& text) {
    Row row;
    row.kind = Row::Kind::Note;
    row.device = utcNow();
    row.text = text;
    enqueue(std::move(row));
}

bool SessionWriter::commit(std::deque<Row>& batch) {
    constexpr int kFirstField = 7;  // bind index of the first field column
    std::string insertSample = "INSERT INTO samples(device, rx_ns, device_us, seq, present, flags";
    std::string placeholders = "?,?,?,?,?,?";
    for (const char* column : es::kFieldColumns) {
        insertSample += std::string(",") + column;
        placeholders += ",?";
    }
    insertSample += ") VALUES(" + placeholders + ")";

    std::string error = exec(m_db, "BEGIN IMMEDIATE");
    if (error.empty()) {
        Statement raw(m_db, "INSERT INTO raw(device, rx_ns, bytes) VALUES(?,?,?)");
        Statement sample(m_db, insertSample);
        Statement jig(m_db, "INSERT INTO jig(rx_ns, kind, command_index, text) VALUES(?,?,?,?)");
        Statement event(m_db, "INSERT INTO events(rx_ns, device, kind, message) VALUES(?,?,?,?)");
        Statement meta(m_db, "INSERT OR REPLACE INTO meta(key, value) VALUES(?,?)");
        Statement note(m_db, "INSERT INTO notes(wall_utc, text) VALUES(?,?)");
        for (const Row& row : batch) {
            sqlite3_stmt* s = nullptr;
            switch (row.kind) {
                case Row::Kind::Raw:
                    s = raw.get();
                    if (s == nullptr)
                        break;
                    bindText(s, 1, row.device);
                    sqlite3_bind_int64(s, 2, row.rxNs);
                    sqlite3_bind_blob(s, 3, row.bytes.data(), static_cast<int>(row.bytes.size()), SQLITE_STATIC);
                    break;
                case Row::Kind::Sample: {
                    s = sample.get();
                    if (s == nullptr)
                        break;
                    bindText(s, 1, row.device);
                    sqlite3_bind_int64(s, 2, row.rxNs);
                    if (row.sample.deviceUs >= 0) {
                        sqlite3_bind_int64(s, 3, row.sample.deviceUs);
                    } else {
                        sqlite3_bind_null(s, 3);
                    }
                    sqlite3_bind_int64(s, 4, row.sample.seq);
                    sqlite3_bind_int(s, 5, row.sample.present);
                    sqlite3_bind_int(s, 6, row.sample.flags);
                    for (int f = 0; f < es::kFieldCount; ++f) {
                        sqlite3_bind_null(s, kFirstField + f);
                    }
                    for (int g = 0; g < es::kGroupCount; ++g) {
                        if ((row.sample.present & es::groupBit(static_cast<es::Group>(g))) == 0) {
                            continue;
                        }
                        const es::GroupSpan span = es::kGroupFields[g];
                        for (int k = 0; k < span.count; ++k) {
                            const int f = static_cast<int>(span.first) + k;
                            sqlite3_bind_int(s, kFirstField + f, row.sample.values[static_cast<size_t>(f)]);
                        }
                    }
                    break;
                }
                case Row::Kind::Jig:
                    s = jig.get();
                    if (s == nullptr)
                        break;
                    sqlite3_bind_int64(s, 1, row.rxNs);
                    bindText(s, 2, row.device);
                    if (row.index >= 0) {
                        sqlite3_bind_int(s, 3, row.index);
                    } else {
                        sqlite3_bind_null(s, 3);
                    }
                    bindText(s, 4, row.text);
                    break;
                case Row::Kind::Event:
                    s = event.get();
                    if (s == nullptr)
                        break;
                    sqlite3_bind_int64(s, 1, row.rxNs);
                    bindText(s, 2, row.device);
                    bindText(s, 3, row.text);
                    bindText(s, 4, row.message);
                    break;
                case Row::Kind::Meta:
                    s = meta.get();
                    if (s == nullptr)
                        break;
                    bindText(s, 1, row.device);
                    bindText(s, 2, row.text);
                    break;
                case Row::Kind::Note:
                    s = note.get();
                    if (s == nullptr)
                        break;
                    bindText(s, 1, row.device);
                    bindText(s, 2, row.text);
                    break;
            }
            if (s == nullptr || sqlite3_step(s) != SQLITE_DONE) {
                error = sqlite3_errmsg(m_db);
                break;
            }
            sqlite3_reset(s);
            sqlite3_clear_bindings(s);
        }
    }
    if (error.empty()) {
        error = exec(m_db, "COMMIT");
    }
    if (!error.empty()) {
        exec(m_db, "ROLLBACK");
        std::lock_guard<std::mutex> lock(m_mutex);
        m_lastError = error;
        ++m_stats.failedCommits;
        return false;
    }
    std::lock_guard<std::mutex> lock(m_mutex);
    for (const Row& row : batch) {
        switch (row.kind) {
            case Row::Kind::Raw:
                ++m_stats.rawChunks;
                m_stats.rawBytes += row.bytes.size();
                break;
            case Row::Kind::Sample:
                ++m_stats.samples;
                break;
            case Row::Kind::Jig:
                ++m_stats.jigRows;
                break;
            case Row::Kind::Event:
                ++m_stats.events;
                break;
            case Row::Kind::Meta:
            case Row::Kind::Note:
                break;
        }
    }
    ++m_stats.commits;
    m_committed += batch.size();
    m_inFlight = 0;
    return true;
}

void SessionWriter::run() {
    for (;;) {
        std::deque<Row> batch;
        bool stopping = false;
        {
            std::unique_lock<std::mutex> lock(m_mutex);
            m_wake.wait_for(lock, m_options.commitInterval, [this] { return m_stop; });
            stopping = m_stop;
            batch.swap(m_queue);
            m_inFlight = batch.size();
        }
        if (!batch.empty() && !commit(batch)) {
            // Keep the rows, in order, ahead of anything appended meanwhile; retry next interval.
            std::lock_guard<std::mutex> lock(m_mutex);
            for (auto it = batch.rbegin(); it != batch.rend(); ++it) {
                m_queue.push_front(std::move(*it));
            }
            m_inFlight = 0;
            if (stopping) {
                m_drained.notify_all();
                return;
            }
            continue;
        }
        m_drained.notify_all();
        if (stopping) {
            return;
        }
    }
}

bool SessionWriter::flush(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(m_mutex);
    if (!m_thread.joinable()) {
        return m_committed == m_enqueued;
    }
    const uint64_t target = m_enqueued;
    m_wake.notify_all();
    return m_drained.wait_for(lock, timeout, [&] { return m_committed >= target; });
}

bool SessionWriter::close() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (m_closed) {
            return m_committed == m_enqueued;
        }
    }
    setMeta(es::metakey::kClosedUtc, utcNow());
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_closed = true;
        m_stop = true;
    }
    m_wake.notify_all();
    if (m_thread.joinable()) {
        m_thread.join();
    }
    bool complete = false;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        complete = m_queue.empty();
    }
    if (!complete) {
        // One last attempt on this thread (the writer thread has stopped).
        std::deque<Row> batch;
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            batch.swap(m_queue);
        }
        complete = commit(batch);
        if (!complete) {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_queue.swap(batch);
        }
    }
    if (m_db != nullptr) {
        if (complete) {
            // Move the WAL into the main file so that the session is one self-contained file again.
            exec(m_db, "PRAGMA wal_checkpoint(TRUNCATE)");
        }
        sqlite3_close(m_db);
        m_db = nullptr;
    }
    return complete;
}

SessionWriterStats SessionWriter::stats() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    SessionWriterStats s = m_stats;
    s.queued = m_queue.size() + m_inFlight;
    return s;
}

std::string SessionWriter::lastError() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_lastError;
}

}  // namespace rimu::devices
