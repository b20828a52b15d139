// SPDX-License-Identifier: Apache-2.0
#include "devices/sim/SimServer.hpp"

#include <QCoreApplication>

#include <algorithm>

namespace rimu::devices::sim {

SimServer::SimServer(SimClock clock, QObject* parent) : QObject(parent), m_clock(clock) {
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &SimServer::tick);
}

SimServer::~SimServer() { stop(); }

bool SimServer::addDevice(const QString& name, SimDevice& device) {
    auto pty = std::make_unique<PseudoTerminal>();
    pty->open();
    if (pty->state() != Transport::State::Open) {
        m_error = QCoreApplication::translate("rimu", "simulated %1: %2").arg(name, pty->errorString());
        return false;
    }
    PseudoTerminal* p = pty.get();
    SimDevice* d = &device;
    connect(p, &Transport::readyRead, this, &SimServer::tick);
    connect(p, &PseudoTerminal::clientConnected, this, [this, d, name] {
        // The device sees the open at the current time (the Arduino resets on DTR).
        tick();
        d->hostOpened();
        emit clientChanged(name, true);
    });
    connect(p, &PseudoTerminal::clientDisconnected, this, [this, d, name] {
        tick();
        d->hostClosed();
        emit clientChanged(name, false);
    });
    Entry entry;
    entry.name = name;
    entry.device = d;
    entry.pty = std::move(pty);
    m_entries.push_back(std::move(entry));
    return true;
}

QString SimServer::slavePath(const QString& name) const {
    for (const Entry& e : m_entries) {
        if (e.name == name) {
            return e.pty->slavePath();
        }
    }
    return QString();
}

void SimServer::start(int tickMs) {
    m_clock.start();
    m_timer.start(tickMs);
}

void SimServer::stop() {
    m_timer.stop();
    for (Entry& e : m_entries) {
        e.pty->close();
    }
}

SimServer::Entry* SimServer::find(const QString& name) {
    for (Entry& e : m_entries) {
        if (e.name == name) {
            return &e;
        }
    }
    return nullptr;
}

bool SimServer::injectToHost(const QString& name, const QByteArray& bytes) {
    Entry* e = find(name);
    if (e == nullptr) {
        return false;
    }
    e->inject += bytes;
    return true;
}

bool SimServer::dropToHost(const QString& name, qint64 count) {
    Entry* e = find(name);
    if (e == nullptr) {
        return false;
    }
    e->dropBytes += std::max<qint64>(0, count);
    return true;
}

bool SimServer::disconnectDevice(const QString& name) {
    Entry* e = find(name);
    if (e == nullptr) {
        return false;
    }
    e->gone = true;
    e->pty->close();
    return true;
}

void SimServer::tick() {
    if (m_inTick) {
        return;  // a signal emitted while serving (readyRead from a write) must not re-enter
    }
    m_inTick = true;
    const double t = m_clock.now();
    for (Entry& e : m_entries) {
        e.device->advanceTo(t);  // a vanished device still runs (the jig under the RIMU keeps moving)
        if (e.gone) {
            static_cast<void>(e.device->readAvailable());
            continue;
        }
        const QByteArray in = e.pty->readAll();
        if (!in.isEmpty()) {
            e.device->write(in);
        }
        QByteArray out = e.device->readAvailable();
        if (e.dropBytes > 0 && !out.isEmpty()) {
            const qint64 n = std::min<qint64>(e.dropBytes, out.size());
            out.remove(0, n);
            e.dropBytes -= n;
        }
        if (!e.inject.isEmpty()) {
            out += e.inject;
            e.inject.clear();
        }
        if (!out.isEmpty()) {
            e.pty->write(out);
        }
    }
    m_inTick = false;
}

}  // namespace rimu::devices::sim
