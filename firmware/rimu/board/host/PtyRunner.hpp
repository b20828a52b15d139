// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file PtyRunner.hpp
/// Serves a HostFirmware on a pseudo-terminal: the firmware's UART bytes go to the pty as the simulated
/// transmitter sends them, the bytes a client writes reach the firmware's receiver, and simulated time follows the
/// wall clock times `speed` (driven from the Qt event loop of the calling thread).

#include "board/host/HostBoard.hpp"
#include "devices/link/PseudoTerminal.hpp"

#include <QElapsedTimer>
#include <QTimer>

namespace rimu::firmware::host {

/// @brief A HostFirmware on a PseudoTerminal, paced by a timer on the calling thread's event loop.
class PtyRunner {
public:
    /// @param firmware the firmware (already powered up; must outlive the runner) @param speed simulated seconds
    /// per real second (> 0)
    PtyRunner(HostFirmware& firmware, double speed = 1.0);
    ~PtyRunner();
    PtyRunner(const PtyRunner&) = delete;
    PtyRunner& operator=(const PtyRunner&) = delete;

    /// @brief Opens the pseudo-terminal and starts the clock; false when no pseudo-terminal is available.
    bool start();
    /// @brief Stops the clock and closes the pseudo-terminal.
    void stop();
    /// @brief The slave path a client opens (e.g. /dev/pts/4).
    QString path() const { return m_pty.slavePath(); }
    /// @brief The pseudo-terminal's error text after a failed start().
    QString errorString() const { return m_pty.errorString(); }
    /// @brief The pseudo-terminal (its signals: client connected/disconnected, failure).
    devices::PseudoTerminal& pty() { return m_pty; }
    /// @brief Bytes sent to the pty so far.
    std::uint64_t bytesSent() const { return m_sent; }

private:
    void step();

    HostFirmware& m_firmware;
    double m_speed;
    devices::PseudoTerminal m_pty;
    QTimer m_timer;
    QElapsedTimer m_wall;
    std::uint64_t m_simStartNs = 0;
    std::uint64_t m_sent = 0;
};

}  // namespace rimu::firmware::host
