// SPDX-License-Identifier: Apache-2.0
#include "gui/SessionTail.hpp"

#include "engine/io/SessionSchema.hpp"

#include <QFileInfo>

#include <sqlite3.h>

#include <string>

namespace rimu::gui {

namespace {

namespace cp = core::protocol;
namespace es = engine::session;

std::string sampleQuery() {
    std::string q = "SELECT id, rx_ns, seq, present, flags";
    for (const char* column : es::kFieldColumns) {
        q += std::string(", ") + column;
    }
    q += " FROM samples WHERE id > ?1 AND device = 'rimu' ORDER BY id LIMIT 20000";
    return q;
}

/// Finalizes a statement on every path.
struct Statement {
    sqlite3_stmt* s = nullptr;
    ~Statement() { sqlite3_finalize(s); }
};

}  // namespace

SessionTail::SessionTail(const QString& path, double rateHz, QObject* parent)
    : QObject(parent), m_path(path), m_rateHz(rateHz > 0.0 ? rateHz : 100.0) {
    connect(&m_timer, &QTimer::timeout, this, [this] { poll(); });
}

SessionTail::~SessionTail() { close(); }

void SessionTail::start(int intervalMs) { m_timer.start(intervalMs); }

void SessionTail::stop() {
    m_timer.stop();
    poll();
    close();
}

bool SessionTail::open() {
    if (m_db != nullptr) {
        return true;
    }
    if (!QFileInfo::exists(m_path)) {
        return false;
    }
    const QByteArray path = m_path.toUtf8();
    if (sqlite3_open_v2(path.constData(), &m_db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
        close();
        return false;
    }
    sqlite3_busy_timeout(m_db, 50);
    return true;
}

void SessionTail::close() {
    if (m_db != nullptr) {
        sqlite3_close(m_db);
        m_db = nullptr;
    }
}

int SessionTail::poll() {
    if (!open()) {
        return 0;
    }
    std::vector<LiveSample> samples;
    {
        Statement st;
        const std::string q = sampleQuery();
        // The tables appear with the writer's first commit; until then there is nothing to read.
        if (sqlite3_prepare_v2(m_db, q.c_str(), -1, &st.s, nullptr) != SQLITE_OK) {
            return 0;
        }
        sqlite3_bind_int64(st.s, 1, m_lastSampleId);
        while (sqlite3_step(st.s) == SQLITE_ROW) {
            m_lastSampleId = sqlite3_column_int64(st.s, 0);
            LiveSample s;
            s.rxS = static_cast<double>(sqlite3_column_int64(st.s, 1)) * 1e-9;
            const int64_t seq = sqlite3_column_int64(st.s, 2);
            s.t = static_cast<double>(seq) / m_rateHz;
            s.raw.index = static_cast<uint32_t>(seq);
            s.raw.fields = static_cast<uint16_t>(sqlite3_column_int(st.s, 3));
            s.raw.flags = static_cast<uint8_t>(sqlite3_column_int(st.s, 4));
            for (int g = 0; g < es::kGroupCount; ++g) {
                const auto field = static_cast<cp::RimuField>(g);
                if (!s.raw.has(field)) {
                    continue;
                }
                int16_t* v = cp::rimuFieldValues(s.raw, field);
                const es::GroupSpan span = es::kGroupFields[g];
                for (uint8_t k = 0; k < span.count; ++k) {
                    v[k] = static_cast<int16_t>(sqlite3_column_int(st.s, 5 + static_cast<int>(span.first) + k));
                }
            }
            samples.push_back(s);
        }
    }
    std::vector<TailJigReply> replies;
    {
        Statement st;
        if (sqlite3_prepare_v2(m_db, "SELECT id, rx_ns, kind, command_index FROM jig WHERE id > ?1 ORDER BY id", -1,
                               &st.s, nullptr) == SQLITE_OK) {
            sqlite3_bind_int64(st.s, 1, m_lastJigId);
            while (sqlite3_step(st.s) == SQLITE_ROW) {
                m_lastJigId = sqlite3_column_int64(st.s, 0);
                TailJigReply r;
                r.rxS = static_cast<double>(sqlite3_column_int64(st.s, 1)) * 1e-9;
                r.kind = QString::fromUtf8(reinterpret_cast<const char*>(sqlite3_column_text(st.s, 2)));
                r.commandIndex = sqlite3_column_type(st.s, 3) == SQLITE_NULL ? -1 : sqlite3_column_int(st.s, 3);
                replies.push_back(r);
            }
        }
    }
    m_samples += samples.size();
    if (!replies.empty()) {
        emit jigArrived(replies);
    }
    if (!samples.empty()) {
        emit samplesArrived(samples);
    }
    return static_cast<int>(samples.size());
}

}  // namespace rimu::gui
