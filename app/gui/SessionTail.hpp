// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file SessionTail.hpp
/// Follows a session file while devices::LabRun writes it: every poll reads the RIMU samples and jig replies
/// committed since the last one (SQLite in WAL mode allows a reader next to the writer). This is how the live views
/// see a lab run, because LabRun keeps its links to itself; the writer commits every 250 ms, so the live views lag
/// the devices by at most that plus one poll.

#include "gui/LiveSample.hpp"

#include <QObject>
#include <QString>
#include <QTimer>

#include <cstdint>
#include <vector>

struct sqlite3;

namespace rimu::gui {

/// @brief A jig reply read from the session.
struct TailJigReply {
    double rxS = 0.0;       ///< receive time, s since the session's t0
    QString kind;           ///< engine::session::jigkind value ("S", "N", "E", "start", ...)
    int commandIndex = -1;  ///< command index, −1 when not applicable
};

/// @brief Polls a growing session file.
class SessionTail : public QObject {
    Q_OBJECT
public:
    /// @param path the session file (it may not exist yet) @param rateHz the RIMU's sample rate (t = seq/rate)
    SessionTail(const QString& path, double rateHz, QObject* parent = nullptr);
    ~SessionTail() override;

    /// @brief Starts polling every `intervalMs`.
    void start(int intervalMs = 100);
    /// @brief Stops polling (after one last poll).
    void stop();
    /// @brief Reads what was committed since the last poll; returns the number of samples read.
    int poll();
    /// @brief Samples read so far.
    uint64_t samplesRead() const { return m_samples; }

signals:
    /// @brief New samples in stream order.
    void samplesArrived(const std::vector<rimu::gui::LiveSample>& samples);
    /// @brief New jig rows in order.
    void jigArrived(const std::vector<rimu::gui::TailJigReply>& replies);

private:
    bool open();
    void close();

    QString m_path;
    double m_rateHz;
    sqlite3* m_db = nullptr;
    int64_t m_lastSampleId = 0;
    int64_t m_lastJigId = 0;
    uint64_t m_samples = 0;
    QTimer m_timer;
};

}  // namespace rimu::gui
