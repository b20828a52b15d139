// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file SimServer.hpp
/// Serves simulated devices on pseudo-terminals in real time (or scaled real time): what `rimu sim --pty` runs.
/// Every tick (2 ms, and whenever a client writes) each device is advanced to the clock's time in the order the
/// devices were added, receives what its client wrote, and its output goes to the client.

#include "devices/link/PseudoTerminal.hpp"
#include "devices/sim/SimClock.hpp"
#include "devices/sim/SimDevice.hpp"

#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>
#include <vector>

namespace rimu::devices::sim {

/// @brief Pseudo-terminal server of simulated devices.
class SimServer final : public QObject {
    Q_OBJECT
public:
    /// @param clock the time source (real time for clients such as `rimu acquire`) @param parent QObject parent
    explicit SimServer(SimClock clock = SimClock::realTime(), QObject* parent = nullptr);
    ~SimServer() override;

    /// @brief Creates a pseudo-terminal for `device` (which must outlive the server); devices are advanced in the
    /// order they are added (the jig before the RIMU mounted on it).
    /// @param name device name ("jig", "rimu"), used in messages
    /// @param device the device
    /// @return false when no pseudo-terminal could be created (errorString() says why)
    bool addDevice(const QString& name, SimDevice& device);
    /// @brief The slave path of device `name` (e.g. /dev/pts/4), empty if unknown.
    QString slavePath(const QString& name) const;
    /// @brief Why addDevice() failed.
    QString errorString() const { return m_error; }
    /// @brief Starts the clock and serving.
    /// @param tickMs serving period, ms (default 2: bytes reach the client in chunks, as through a USB-serial adapter)
    void start(int tickMs = 2);
    /// @brief Stops serving and closes the pseudo-terminals (clients see a hang-up).
    void stop();
    /// @brief Simulated time now, s.
    double now() const { return m_clock.now(); }

    // Fault hooks (tests, demonstrations): what a flaky cable or radio link does to the device's output.
    /// @brief Sends `bytes` to device `name`'s client at the next tick, after what the device sent by then (noise).
    /// @return false when there is no such device
    bool injectToHost(const QString& name, const QByteArray& bytes);
    /// @brief Discards the next `count` bytes device `name` sends to its client (lost bytes).
    /// @return false when there is no such device
    bool dropToHost(const QString& name, qint64 count);
    /// @brief Closes device `name`'s pseudo-terminal (the device vanishes: its client sees a hang-up); the others
    /// go on. @return false when there is no such device
    bool disconnectDevice(const QString& name);

signals:
    /// @brief A client opened or closed a device's pseudo-terminal.
    void clientChanged(const QString& name, bool connected);

private:
    struct Entry {
        QString name;
        SimDevice* device = nullptr;
        std::unique_ptr<PseudoTerminal> pty;
        QByteArray inject;     // noise to send after the device's next output
        qint64 dropBytes = 0;  // device bytes still to discard
        bool gone = false;     // disconnectDevice(): no more serving
    };

    Entry* find(const QString& name);

    void tick();

    SimClock m_clock;
    std::vector<Entry> m_entries;
    QTimer m_timer;
    QString m_error;
    bool m_inTick = false;
};

}  // namespace rimu::devices::sim
