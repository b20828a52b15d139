// SPDX-License-Identifier: Apache-2.0
#include "board/host/PtyRunner.hpp"

#include <QByteArray>

namespace rimu::firmware::host {

PtyRunner::PtyRunner(HostFirmware& firmware, double speed) : m_firmware(firmware), m_speed(speed > 0.0 ? speed : 1.0) {
    m_timer.setTimerType(Qt::PreciseTimer);
    QObject::connect(&m_timer, &QTimer::timeout, [this] { step(); });
    QObject::connect(&m_pty, &devices::Transport::readyRead, [this] {
        const QByteArray bytes = m_pty.readAll();
        step();  // the firmware sees the bytes at the current time
        m_firmware.hostWrite(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                             static_cast<std::size_t>(bytes.size()));
    });
    m_firmware.board().setTxSink([this](const std::uint8_t* data, std::size_t length, std::uint64_t) {
        m_pty.write(QByteArray(reinterpret_cast<const char*>(data), static_cast<qsizetype>(length)));
        m_sent += length;
    });
}

PtyRunner::~PtyRunner() {
    stop();
    m_firmware.board().setTxSink({});
}

bool PtyRunner::start() {
    m_pty.open();
    if (m_pty.state() != devices::Transport::State::Open) {
        return false;
    }
    m_simStartNs = m_firmware.board().nowNs();
    m_wall.start();
    m_timer.start(1);
    return true;
}

void PtyRunner::stop() {
    m_timer.stop();
    m_pty.close();
}

void PtyRunner::step() {
    if (!m_wall.isValid()) {
        return;
    }
    const auto elapsed = static_cast<double>(m_wall.nsecsElapsed());
    m_firmware.runUntil(m_simStartNs + static_cast<std::uint64_t>(elapsed * m_speed));
}

}  // namespace rimu::firmware::host
