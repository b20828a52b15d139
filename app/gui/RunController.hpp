// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file RunController.hpp
/// One lab run started from the GUI: devices::LabRun (the synchronised start, the recording into a session file)
/// and a SessionTail that feeds the live views from the session while it is written.

#include "devices/acquire/LabRun.hpp"
#include "devices/profile/MotionProfile.hpp"
#include "gui/LiveSample.hpp"
#include "gui/SessionTail.hpp"

#include <QObject>
#include <QString>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace rimu::gui {

/// @brief What a run needs.
struct RunRequest {
    devices::MotionProfile profile;           ///< the profile (validated by the caller)
    QString rimuPort;                         ///< RIMU port (PortSpec syntax)
    QString jigPort;                          ///< jig port
    uint8_t action = 0xA5;                    ///< RIMU action code
    uint16_t durationS = 0;                   ///< RIMU time, s; 0: the profile's duration + 2 s
    QString sessionDir;                       ///< where the session file is created
    bool jigResetWait = true;                 ///< wait for the Arduino's reset (off for the simulated jig)
    std::map<std::string, std::string> meta;  ///< more meta values (live filter parameters, ...)
};

/// @brief Runs one profile at a time.
class RunController : public QObject {
    Q_OBJECT
public:
    explicit RunController(QObject* parent = nullptr);
    ~RunController() override;

    /// @brief Starts a run. @return false with `error` (translated) when it cannot start
    bool start(const RunRequest& request, QString* error);
    /// @brief Aborts the running run (the session keeps what was received).
    void abort();
    /// @brief True while a run is going on.
    bool isRunning() const { return m_run != nullptr && !m_run->isFinished(); }
    /// @brief The session file of the current or last run.
    QString sessionPath() const { return m_session; }
    /// @brief The jig commands of the current or last run.
    const std::vector<core::motion::JigCommand>& commands() const { return m_commands; }

signals:
    /// @brief Samples read from the session (live views).
    void samplesArrived(const std::vector<rimu::gui::LiveSample>& samples);
    /// @brief The device time (s) at which the jig started the profile ('S').
    void referenceStarted(double deviceTimeS);
    /// @brief The jig runs command `command` of `count`.
    void progress(int command, int count);
    /// @brief A status line.
    void status(const QString& text);
    /// @brief The run ended; the session file is closed.
    void finished(const rimu::devices::LabRunResult& result, const QString& sessionPath);

private:
    void onSamples(const std::vector<LiveSample>& samples);
    void onJig(const std::vector<TailJigReply>& replies);
    void emitReference();

    std::unique_ptr<devices::LabRun> m_run;
    std::unique_ptr<SessionTail> m_tail;
    QString m_session;
    std::vector<core::motion::JigCommand> m_commands;
    double m_offsetS = 0.0;  // min(rx − device time) over the samples: receive time of device time 0
    bool m_haveOffset = false;
    double m_startRxS = -1.0;  // 'S' receive time, s since the session's t0
};

}  // namespace rimu::gui
