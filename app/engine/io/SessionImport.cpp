// SPDX-License-Identifier: Apache-2.0
#include "engine/io/SessionImport.hpp"

#include "engine/Errors.hpp"
#include "engine/io/LegacyScaling.hpp"
#include "engine/io/SessionSchema.hpp"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QString>

#include <sqlite3.h>

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>

namespace rimu::engine {

namespace es = session;

namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }
QString q(const std::string& s) { return QString::fromStdString(s); }

[[noreturn]] void fail(const QString& message) { throw InputError(message.toStdString()); }

/// The read-only connection and its queries, each failure naming the file.
class SessionDb {
public:
    explicit SessionDb(const std::string& path) : m_path(path) {
        // Read-write open (never create): SQLite replays a crashed writer's WAL only with write access. The file
        // itself is not modified by the queries below.
        int rc = sqlite3_open_v2(path.c_str(), &m_db, SQLITE_OPEN_READWRITE, nullptr);
        if (rc != SQLITE_OK) {
            sqlite3_close(m_db);
            m_db = nullptr;
            rc = sqlite3_open_v2(path.c_str(), &m_db, SQLITE_OPEN_READONLY, nullptr);
        }
        if (rc != SQLITE_OK) {
            const std::string why = m_db != nullptr ? sqlite3_errmsg(m_db) : "out of memory";
            sqlite3_close(m_db);
            m_db = nullptr;
            fail(tr("%1: cannot open the session (%2)").arg(q(path), q(why)));
        }
        sqlite3_busy_timeout(m_db, 2000);
    }
    ~SessionDb() { sqlite3_close(m_db); }
    SessionDb(const SessionDb&) = delete;
    SessionDb& operator=(const SessionDb&) = delete;

    sqlite3_stmt* prepare(const std::string& sql, const char* table) const {
        sqlite3_stmt* s = nullptr;
        if (sqlite3_prepare_v2(m_db, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
            fail(tr("%1: table '%2' is missing or damaged (%3)")
                     .arg(q(m_path), QString::fromLatin1(table), QString::fromUtf8(sqlite3_errmsg(m_db))));
        }
        return s;
    }
    void finishStep(int rc, sqlite3_stmt* s, const char* table) const {
        sqlite3_finalize(s);
        if (rc != SQLITE_DONE) {
            fail(tr("%1: table '%2' cannot be read (%3)")
                     .arg(q(m_path), QString::fromLatin1(table), QString::fromUtf8(sqlite3_errmsg(m_db))));
        }
    }

private:
    std::string m_path;
    sqlite3* m_db = nullptr;
};

std::string columnText(sqlite3_stmt* s, int c) {
    const unsigned char* t = sqlite3_column_text(s, c);
    return t != nullptr ? std::string(reinterpret_cast<const char*>(t)) : std::string();
}

struct SampleRow {
    std::optional<int64_t> deviceUs;
    int64_t seq = -1;
    uint16_t present = 0;
    uint8_t flags = 0;
    std::array<int16_t, es::kFieldCount> v{};
};

/// Stream key and sensor of the three-axis groups, in `Group` order (quaternion, temperature and linear
/// acceleration are handled apart).
struct StreamOfGroup {
    es::Group group;
    legacy::Sensor sensor;
    const char* key;
};
constexpr StreamOfGroup kStreamGroups[] = {
    {es::Group::LsmGyro, legacy::Sensor::LsmGyr, streams::kLsmGyr},
    {es::Group::LsmAcc, legacy::Sensor::LsmAcc, streams::kLsmAcc},
    {es::Group::LisMag, legacy::Sensor::LisMag, streams::kLisMag},
    {es::Group::BnoAcc, legacy::Sensor::BnoAcc, streams::kBnoAcc},
    {es::Group::BnoMag, legacy::Sensor::BnoMag, streams::kBnoMag},
    {es::Group::BnoGyro, legacy::Sensor::BnoGyr, streams::kBnoGyr},
};

double parseNumber(const std::map<std::string, std::string>& meta, const char* key, const std::string& path) {
    const auto it = meta.find(key);
    if (it == meta.end()) {
        fail(tr("%1: meta value '%2' is missing").arg(q(path), QString::fromLatin1(key)));
    }
    bool ok = false;
    const double v = QString::fromStdString(it->second).toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        fail(tr("%1: meta value '%2' is not a number: '%3'").arg(q(path), QString::fromLatin1(key), q(it->second)));
    }
    return v;
}

std::vector<core::motion::JigCommand> parseCommands(const std::string& json, const std::string& path) {
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(json), &error);
    if (error.error != QJsonParseError::NoError || !doc.isArray()) {
        fail(
            tr("%1: meta value '%2' is not a JSON array").arg(q(path), QString::fromLatin1(es::metakey::kJigCommands)));
    }
    std::vector<core::motion::JigCommand> out;
    const QJsonArray array = doc.array();
    for (qsizetype i = 0; i < array.size(); ++i) {
        const QJsonArray c = array.at(i).toArray();
        bool ok = c.size() == 4;
        std::array<double, 4> v{};
        for (qsizetype k = 0; ok && k < 4; ++k) {
            const double d = c.at(k).toDouble(std::numeric_limits<double>::quiet_NaN());
            // speeds are int16, step/ms counts uint16 (the 8-byte wire command)
            const bool isSpeed = k % 2 == 0;
            ok = std::isfinite(d) && d == std::floor(d) &&
                 (isSpeed ? (d >= -32768.0 && d <= 32767.0) : (d >= 0.0 && d <= 65535.0));
            v[static_cast<size_t>(k)] = d;
        }
        if (!ok) {
            fail(tr("%1: jig command %2 in '%3' is not [b_speed, b_steps, t_speed, t_steps]")
                     .arg(q(path))
                     .arg(i)
                     .arg(QString::fromLatin1(es::metakey::kJigCommands)));
        }
        core::motion::JigCommand cmd;
        cmd.base.speed = static_cast<int16_t>(v[0]);
        cmd.base.steps = static_cast<uint16_t>(v[1]);
        cmd.top.speed = static_cast<int16_t>(v[2]);
        cmd.top.steps = static_cast<uint16_t>(v[3]);
        out.push_back(cmd);
    }
    return out;
}

}  // namespace

bool looksLikeSqlite(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char header[16] = {};
    in.read(header, sizeof header);
    return in.gcount() == static_cast<std::streamsize>(sizeof header) &&
           std::memcmp(header, "SQLite format 3\0", sizeof header) == 0;
}

Recording importSession(const std::string& path) {
    if (!looksLikeSqlite(path)) {
        fail(tr("%1: cannot read it as a session: not an SQLite database").arg(q(path)));
    }
    SessionDb db(path);

    std::map<std::string, std::string> meta;
    {
        sqlite3_stmt* s = db.prepare("SELECT key, value FROM meta", "meta");
        int rc = SQLITE_ROW;
        while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
            meta[columnText(s, 0)] = columnText(s, 1);
        }
        db.finishStep(rc, s, "meta");
    }
    if (meta[es::metakey::kFormat] != es::kFormatName) {
        fail(tr("%1: an SQLite database, but not a RIMU session (meta 'format' is not '%2')")
                 .arg(q(path), QString::fromLatin1(es::kFormatName)));
    }
    const double version = parseNumber(meta, es::metakey::kFormatVersion, path);
    if (version > es::kFormatVersion) {
        fail(tr("%1: session format version %2 is newer than this software reads (%3)")
                 .arg(q(path))
                 .arg(version)
                 .arg(es::kFormatVersion));
    }
    const double rate = parseNumber(meta, es::metakey::kRimuRateHz, path);
    if (!(rate > 0.0)) {
        fail(tr("%1: meta value '%2' must be positive").arg(q(path), QString::fromLatin1(es::metakey::kRimuRateHz)));
    }

    Recording rec;
    rec.path = path;
    {
        const size_t slash = path.find_last_of('/');
        std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
        const size_t dot = base.find_last_of('.');
        rec.name = dot == std::string::npos ? base : base.substr(0, dot);
    }
    rec.rateHz = rate;
    rec.labScaling = meta[es::metakey::kLabScaling] == "aquire_bno4" ? LabScaling::AquireBno4 : LabScaling::JigRun;
    rec.metadata = meta;
    rec.metadata["source"] = "rimu session";

    // Samples of the RIMU (the device named "rimu"), in arrival order.
    std::vector<SampleRow> rows;
    {
        std::string sql = "SELECT device_us, present, seq, flags";
        for (const char* column : es::kFieldColumns) {
            sql += std::string(", ") + column;
        }
        sql += " FROM samples WHERE device = 'rimu' ORDER BY id";
        sqlite3_stmt* s = db.prepare(sql, "samples");
        int rc = SQLITE_ROW;
        while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
            SampleRow r;
            if (sqlite3_column_type(s, 0) != SQLITE_NULL) {
                r.deviceUs = sqlite3_column_int64(s, 0);
            }
            r.present = static_cast<uint16_t>(sqlite3_column_int(s, 1));
            r.seq = sqlite3_column_type(s, 2) == SQLITE_NULL ? -1 : sqlite3_column_int64(s, 2);
            r.flags = static_cast<uint8_t>(sqlite3_column_int(s, 3));
            for (int f = 0; f < es::kFieldCount; ++f) {
                const int64_t v = sqlite3_column_int64(s, 4 + f);
                if (v < -32768 || v > 32767) {
                    sqlite3_finalize(s);
                    fail(tr("%1: samples row %2: '%3' = %4 is not an int16 count")
                             .arg(q(path))
                             .arg(rows.size() + 1)
                             .arg(QString::fromLatin1(es::kFieldColumns[f]))
                             .arg(v));
                }
                r.v[static_cast<size_t>(f)] = static_cast<int16_t>(v);
            }
            rows.push_back(r);
        }
        db.finishStep(rc, s, "samples");
    }
    const size_t n = rows.size();

    // Time: the device's clock when every sample has it (framed protocol), else the packet number over fs as in the
    // lab's files (t = (k−1)/fs), where the packet number counts the packets a resync found lost.
    bool deviceTime = n > 0;
    bool seqTime = n > 0;
    for (size_t k = 0; k < n; ++k) {
        deviceTime = deviceTime && rows[k].deviceUs.has_value();
        seqTime = seqTime && rows[k].seq >= 0 && (k == 0 || rows[k].seq > rows[k - 1].seq);
    }
    rec.time.resize(n);
    for (size_t k = 0; k < n; ++k) {
        if (deviceTime) {
            rec.time[k] = static_cast<double>(*rows[k].deviceUs - *rows[0].deviceUs) * 1e-6;
        } else {
            const double index = seqTime ? static_cast<double>(rows[k].seq - rows[0].seq) : static_cast<double>(k);
            rec.time[k] = index / rate;
        }
    }
    rec.metadata["time_base"] = deviceTime ? "device timestamps" : "nominal k/fs";
    // An implausible packet (a glitch, or while the decoder had lost sync) does not count.
    auto usable = [&](size_t k) { return (rows[k].flags & core::protocol::kRimuSampleImplausible) == 0; };

    auto groupPresent = [&](es::Group g) {
        for (const SampleRow& r : rows) {
            if ((r.present & es::groupBit(g)) != 0) {
                return true;
            }
        }
        return false;
    };
    // A stream that only some packets carry (0xA6, 0xA7) holds its last value and is marked invalid in between.
    for (const StreamOfGroup& sg : kStreamGroups) {
        if (!groupPresent(sg.group)) {
            continue;
        }
        Stream3 st;
        st.unit = legacy::unitOf(sg.sensor, rec.labScaling);
        st.rateHz = rate;
        st.values.resize(n);
        st.raw.resize(n);
        st.valid.assign(n, 1);
        const es::GroupSpan span = es::kGroupFields[static_cast<size_t>(sg.group)];
        Vec3 lastRaw{};
        for (size_t k = 0; k < n; ++k) {
            if ((rows[k].present & es::groupBit(sg.group)) != 0) {
                const size_t f0 = static_cast<size_t>(span.first);
                lastRaw = Vec3{static_cast<double>(rows[k].v[f0]), static_cast<double>(rows[k].v[f0 + 1]),
                               static_cast<double>(rows[k].v[f0 + 2])};
            } else {
                st.valid[k] = 0;
            }
            if (!usable(k)) {
                st.valid[k] = 0;
            }
            st.raw[k] = lastRaw;
            st.values[k] = Vec3{legacy::scaleRaw(sg.sensor, rec.labScaling, 0, lastRaw.x),
                                legacy::scaleRaw(sg.sensor, rec.labScaling, 1, lastRaw.y),
                                legacy::scaleRaw(sg.sensor, rec.labScaling, 2, lastRaw.z)};
        }
        rec.streams[sg.key] = std::move(st);
    }
    if (groupPresent(es::Group::BnoQuat)) {
        rec.bnoQuat.resize(n);
        const size_t f0 = static_cast<size_t>(es::Field::QuatW);
        Quat last{std::nan(""), std::nan(""), std::nan(""), std::nan("")};
        for (size_t k = 0; k < n; ++k) {
            if ((rows[k].present & es::groupBit(es::Group::BnoQuat)) != 0) {
                const Quat raw{static_cast<double>(rows[k].v[f0]), static_cast<double>(rows[k].v[f0 + 1]),
                               static_cast<double>(rows[k].v[f0 + 2]), static_cast<double>(rows[k].v[f0 + 3])};
                const double norm = std::sqrt(raw.w * raw.w + raw.x * raw.x + raw.y * raw.y + raw.z * raw.z);
                // A zero quaternion has no orientation (NaN, as quatnormalize gives in MATLAB).
                const double inv = 1.0 / norm;
                last = Quat{raw.w * inv, raw.x * inv, raw.y * inv, raw.z * inv};
            }
            rec.bnoQuat[k] = last;
        }
    }
    if (groupPresent(es::Group::LsmTemp)) {
        rec.temperature.resize(n, std::nan(""));
        double last = std::nan("");
        for (size_t k = 0; k < n; ++k) {
            if ((rows[k].present & es::groupBit(es::Group::LsmTemp)) != 0) {
                last = legacy::lsmTemperature(static_cast<double>(rows[k].v[static_cast<size_t>(es::Field::LsmTemp)]));
            }
            rec.temperature[k] = last;
        }
    }

    // The jig: the commands as sent and the reply times since "St" (['S', 'N'…, 'E'], as t_rec in the lab files).
    const auto commands = meta.find(es::metakey::kJigCommands);
    if (commands != meta.end()) {
        JigData jig;
        jig.commands = parseCommands(commands->second, path);
        std::optional<int64_t> startNs;
        std::vector<int64_t> replies;
        sqlite3_stmt* s = db.prepare("SELECT rx_ns, kind FROM jig ORDER BY id", "jig");
        int rc = SQLITE_ROW;
        while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
            const std::string kind = columnText(s, 1);
            if (kind == es::jigkind::kStartSent) {
                startNs = sqlite3_column_int64(s, 0);
                replies.clear();
            } else if (kind == es::jigkind::kReplyS || kind == es::jigkind::kReplyN || kind == es::jigkind::kReplyE) {
                replies.push_back(sqlite3_column_int64(s, 0));
            }
        }
        db.finishStep(rc, s, "jig");
        // An aborted or cut-off run has fewer replies than commands + 1: its commands are kept, its incomplete
        // timing is not (the evaluation needs every reply), and the metadata says so.
        if (startNs && replies.size() == jig.commands.size() + 1) {
            for (int64_t r : replies) {
                jig.replyTimes.push_back(static_cast<double>(r - *startNs) * 1e-9);
            }
        } else {
            rec.metadata["jig_incomplete"] =
                std::to_string(replies.size()) + " of " + std::to_string(jig.commands.size() + 1) + " replies";
        }
        rec.jig = std::move(jig);
        rec.kind = RecordingKind::JigRun;
    }

    if (const auto problem = checkConsistency(rec)) {
        fail(tr("%1: %2").arg(q(path), q(*problem)));
    }
    return rec;
}

}  // namespace rimu::engine
