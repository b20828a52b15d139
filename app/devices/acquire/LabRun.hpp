// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file LabRun.hpp
/// The synchronised run of the lab (com_jig_rimu.m done right): load the jig sequence, send the RIMU its command,
/// start the jig, and record the RIMU's samples and the jig's replies with their receive times into a session file
/// until the jig reports the end (or the run is aborted, or a link is lost — then everything received is kept).

#include "devices/acquire/RimuConnector.hpp"
#include "devices/link/DeviceLink.hpp"
#include "devices/session/SessionWriter.hpp"

#include "rimu/core/motion/JigCommand.hpp"

#include <QObject>
#include <QString>
#include <QTimer>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace rimu::devices {

/// @brief What a lab run needs.
struct LabRunConfig {
    QString rimuPort;                                ///< a tty path or `bt:NAME` / `bt:ADDRESS` (PortSpec syntax)
    QString jigPort;                                 ///< a tty path
    std::vector<core::motion::JigCommand> commands;  ///< the jig sequence (1..249 commands, validated by the caller)
    double profileDurationS = 0.0;  ///< the sequence's duration from the planner, s (for the RIMU time and timeouts)
    std::string profileJson;        ///< recorded as meta `profile`
    uint8_t action = 0xA5;          ///< RIMU action code (a streaming action). Default 0xA5
    /// RIMU acquisition time sent in its command, s; 0: ceil(profileDurationS) + 2 s, so it outlasts the jig
    uint16_t durationS = 0;
    std::string sessionPath;       ///< the session file to create (must not exist)
    std::string softwareVersion;   ///< recorded in the session
    bool jigResetWait = true;      ///< wait 3 s after opening the jig for the Arduino's reset (off for simulators)
    int connectTimeoutMs = 40000;  ///< both links must be connected by then (Bluetooth may search for 15 s)
    /// After the jig's 'E', how long to wait for the RIMU's remaining samples, ms. Default 3000
    int drainTimeoutMs = 3000;
    /// The RIMU's protocol detection: a framed Hello, `handshakeTimeoutMs` per attempt (default 300 ms, 2
    /// attempts); `handshakeAttempts` 0 skips it (legacy at once)
    RimuConnectorOptions rimu;
    std::map<std::string, std::string> meta;  ///< more meta values (calibrations, parameters, ...)
    std::vector<std::string> notes;           ///< operator notes for the session
};

/// @brief How a lab run ended.
enum class LabRunOutcome : uint8_t {
    Completed,  ///< the jig reported 'E' and the RIMU delivered its samples
    Aborted,    ///< abort() was called
    Failed,     ///< a link failed or was lost, the jig reported an error, or a timeout passed
};

/// @brief The result of a run.
struct LabRunResult {
    LabRunOutcome outcome = LabRunOutcome::Failed;
    QString message;               ///< translated; names the port or the reason
    uint64_t samples = 0;          ///< RIMU samples recorded
    uint64_t expectedSamples = 0;  ///< fs·T
    uint32_t replies = 0;          ///< jig 'S'/'N'/'E' replies
    uint32_t slips = 0;       ///< byte slips (legacy) or resynchronisations after garbage (framed) the decoder reported
    uint32_t lostFrames = 0;  ///< framed: frames the sequence numbers show lost
    RimuProtocol protocol = RimuProtocol::Unknown;  ///< the RIMU's protocol found by the handshake
    uint64_t rimuBytes = 0;                         ///< bytes received from the RIMU
    double seconds = 0.0;                           ///< wall time from "St" to the end, s
};

/// @brief The session row of a decoded RIMU sample: raw counts by field, the device time and the framed sequence
/// number when the board sent them (else seq is the legacy packet index).
/// @param item a RimuWireItem of kind Sample
/// @param rxNs receive time relative to the session's t0, ns
SessionSample toSessionSample(const RimuWireItem& item, int64_t rxNs);

/// @brief Records one decoded RIMU item: a sample goes to `samples` (the caller appends them as one batch); a slip,
/// resync or gap becomes an `events` row and is counted in `result`.
/// @param rxNs receive time relative to the session's t0, ns
/// @return false for a Frame item (Ack, Log, Heartbeat, ...), which the caller handles
bool recordRimuItem(SessionWriter& session, const RimuWireItem& item, int64_t rxNs, std::vector<SessionSample>& samples,
                    LabRunResult& result);

/// @brief One lab run. Asynchronous (signals), or `runBlocking()` for the command line.
class LabRun : public QObject {
    Q_OBJECT
public:
    /// @brief Prepares a run; nothing is opened before start().
    explicit LabRun(LabRunConfig config, QObject* parent = nullptr);
    ~LabRun() override;

    /// @brief Creates the session and opens both links; the run then proceeds on its own.
    void start();
    /// @brief Stops the run: the jig's port is closed, which resets the Arduino (DTR) and so stops the motors;
    /// the RIMU gets its stop command; what was received is kept.
    void abort();
    /// @brief start(), then runs the caller's event loop until the run has finished.
    LabRunResult runBlocking();
    /// @brief True once finished() has been emitted.
    bool isFinished() const { return m_finished; }
    /// @brief The result (final once finished).
    const LabRunResult& result() const { return m_result; }

signals:
    /// @brief A jig reply arrived: the command now running (0-based; `count` when the sequence has ended).
    void progress(int command, int count);
    /// @brief A translated status line (connecting, loading, running, ...).
    void status(const QString& text);
    /// @brief The run has ended; the session file is closed.
    void finished(const rimu::devices::LabRunResult& result);

private:
    void onLinkState(const char* device, LinkState state, const QString& message);
    void takeRimu();
    void takeRimuFrame(const RimuFrameCopy& frame, int64_t t);
    void takeJig();
    void probeJig();
    void onRimuReady(RimuProtocol protocol, const QString& reason);
    bool linksReady() const;
    void beginRun();
    void checkEnd();
    void finish(LabRunOutcome outcome, const QString& message);
    int64_t now() const;

    LabRunConfig m_config;
    uint16_t m_rateHz = 0;
    std::unique_ptr<SessionWriter> m_session;
    std::unique_ptr<RimuConnector> m_rimu;
    std::unique_ptr<DeviceLink> m_jig;
    QTimer m_timer;  // connect timeout, end timeout, drain
    int64_t m_t0 = 0;
    int64_t m_startNs = 0;  // "St" sent (0: not yet)
    int64_t m_endNs = 0;    // 'E' received (0: not yet)
    int64_t m_lastRimuNs = 0;
    bool m_running = false;
    bool m_jigReady = false;    // the jig answered the readiness probe
    int64_t m_lastProbeNs = 0;  // when the last probe was sent
    bool m_finished = false;
    LabRunResult m_result;
};

}  // namespace rimu::devices
