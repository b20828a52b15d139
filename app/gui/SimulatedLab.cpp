// SPDX-License-Identifier: Apache-2.0
#include "gui/SimulatedLab.hpp"

#include "devices/sim/SimLab.hpp"
#include "devices/sim/SimServer.hpp"

#include <QSerialPortInfo>

namespace rimu::gui {

SimulatedLab::SimulatedLab(uint64_t seed, QObject* parent) : QObject(parent), m_seed(seed) {}

SimulatedLab::~SimulatedLab() { stop(); }

bool SimulatedLab::start() {
    if (m_running) {
        return true;
    }
    m_lab = std::make_unique<devices::sim::SimLab>(devices::sim::SimLabParams(), m_seed);
    m_server = std::make_unique<devices::sim::SimServer>();
    // The jig first: the RIMU mounted on it samples the jig's motion of the same tick.
    if (!m_server->addDevice(QStringLiteral("jig"), m_lab->jig()) ||
        !m_server->addDevice(QStringLiteral("rimu"), m_lab->rimu())) {
        m_error = tr("the simulated lab cannot create its pseudo-terminals: %1").arg(m_server->errorString());
        m_server.reset();
        m_lab.reset();
        return false;
    }
    m_server->start();
    m_running = true;
    return true;
}

void SimulatedLab::stop() {
    if (m_server) {
        m_server->stop();
    }
    m_server.reset();
    m_lab.reset();
    m_running = false;
}

QString SimulatedLab::rimuPort() const { return m_server ? m_server->slavePath(QStringLiteral("rimu")) : QString(); }

QString SimulatedLab::jigPort() const { return m_server ? m_server->slavePath(QStringLiteral("jig")) : QString(); }

bool SimulatedLab::owns(const QString& port) const {
    return m_running && !port.isEmpty() && (port == rimuPort() || port == jigPort());
}

bool hardwarePortsPresent() {
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
        const QString n = info.portName();
        if (n.startsWith(QLatin1String("ttyUSB")) || n.startsWith(QLatin1String("ttyACM")) ||
            n.startsWith(QLatin1String("rfcomm"))) {
            return true;
        }
    }
    return false;
}

}  // namespace rimu::gui
