// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file SimulatedLab.hpp
/// The simulated lab the application opens on when no hardware is attached: devices::sim::SimLab (the RIMU mounted
/// on the jig) served on two pseudo-terminals in real time by devices::sim::SimServer, in this process. The links
/// and the lab run then open the pseudo-terminals exactly as they would open real ports.

#include <QObject>
#include <QString>

#include <cstdint>
#include <memory>

namespace rimu::devices::sim {
class SimLab;
class SimServer;
}  // namespace rimu::devices::sim

namespace rimu::gui {

/// @brief The in-process simulated jig and RIMU on pseudo-terminals.
class SimulatedLab : public QObject {
    Q_OBJECT
public:
    /// @brief A stopped lab. @param seed master seed of the simulation (runs are repeatable)
    explicit SimulatedLab(uint64_t seed = 1, QObject* parent = nullptr);
    ~SimulatedLab() override;

    /// @brief Creates the pseudo-terminals and starts serving in real time.
    /// @return false when no pseudo-terminal could be made (errorString() says why)
    bool start();
    /// @brief Stops serving; clients see a hang-up.
    void stop();
    /// @brief True between a successful start() and stop().
    bool isRunning() const { return m_running; }
    /// @brief The RIMU's pseudo-terminal (e.g. /dev/pts/5), empty when not running.
    QString rimuPort() const;
    /// @brief The jig's pseudo-terminal, empty when not running.
    QString jigPort() const;
    /// @brief Why start() failed (translated).
    QString errorString() const { return m_error; }
    /// @brief True when `port` is one of this lab's pseudo-terminals.
    bool owns(const QString& port) const;

private:
    uint64_t m_seed;
    std::unique_ptr<devices::sim::SimLab> m_lab;
    std::unique_ptr<devices::sim::SimServer> m_server;
    QString m_error;
    bool m_running = false;
};

/// @brief True when the system lists a serial port that looks like lab hardware (USB-UART, ACM, rfcomm).
bool hardwarePortsPresent();

}  // namespace rimu::gui
