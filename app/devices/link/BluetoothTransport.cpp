// SPDX-License-Identifier: Apache-2.0
#include "devices/link/BluetoothTransport.hpp"

#include <QBluetoothDeviceDiscoveryAgent>
#include <QBluetoothLocalDevice>
#include <QBluetoothUuid>
#include <QCoreApplication>
#include <QLoggingCategory>

namespace rimu::devices {

namespace {
Q_LOGGING_CATEGORY(lcBluetooth, "rimu.devices.link.bluetooth", QtWarningMsg)

QString seconds(int ms) { return QString::number(ms / 1000.0, 'g', 3); }
}  // namespace

QString BluetoothTarget::toString() const {
    QString text = QStringLiteral("bt:") + (address.isNull() ? name : address.toString());
    if (channel != 0) {
        text += QLatin1Char('#') + QString::number(channel);
    }
    return text;
}

QString bluetoothUnavailableReason() {
    const QList<QBluetoothHostInfo> adapters = QBluetoothLocalDevice::allDevices();
    if (adapters.isEmpty()) {
        return QCoreApplication::translate("rimu", "no Bluetooth adapter");
    }
    QBluetoothLocalDevice local;
    if (!local.isValid()) {
        return QCoreApplication::translate("rimu", "the Bluetooth adapter cannot be used");
    }
    if (local.hostMode() == QBluetoothLocalDevice::HostPoweredOff) {
        return QCoreApplication::translate("rimu", "the Bluetooth adapter is switched off");
    }
    return QString();
}

// --- BluetoothDiscovery ------------------------------------------------------------------------------------------

BluetoothDiscovery::BluetoothDiscovery(QObject* parent) : QObject(parent) {
    m_timeout.setSingleShot(true);
    connect(&m_timeout, &QTimer::timeout, this, [this] { end(true, QString()); });
}

BluetoothDiscovery::~BluetoothDiscovery() { stop(); }

void BluetoothDiscovery::start(int timeoutMs, const QString& name) {
    stop();
    m_name = name;
    m_devices.clear();
    m_active = true;
    // Results are always reported from a fresh call stack, even when the agent fails inside start().
    const QString reason = bluetoothUnavailableReason();
    if (!reason.isEmpty()) {
        QMetaObject::invokeMethod(
            this, [this, reason] { end(false, reason); }, Qt::QueuedConnection);
        return;
    }
    m_agent = new QBluetoothDeviceDiscoveryAgent(this);
    connect(m_agent, &QBluetoothDeviceDiscoveryAgent::deviceDiscovered, this, &BluetoothDiscovery::onDiscovered);
    connect(m_agent, &QBluetoothDeviceDiscoveryAgent::finished, this, [this] {
        QMetaObject::invokeMethod(
            this, [this] { end(true, QString()); }, Qt::QueuedConnection);
    });
    connect(m_agent, &QBluetoothDeviceDiscoveryAgent::errorOccurred, this,
            [this](QBluetoothDeviceDiscoveryAgent::Error) {
                const QString message = m_agent->errorString();
                QMetaObject::invokeMethod(
                    this, [this, message] { end(false, message); }, Qt::QueuedConnection);
            });
    m_timeout.start(timeoutMs);
    m_agent->start(QBluetoothDeviceDiscoveryAgent::ClassicMethod);
}

void BluetoothDiscovery::stop() {
    m_active = false;
    m_timeout.stop();
    if (m_agent != nullptr) {
        m_agent->disconnect(this);
        if (m_agent->isActive()) {
            m_agent->stop();
        }
        m_agent->deleteLater();
        m_agent = nullptr;
    }
}

void BluetoothDiscovery::onDiscovered(const QBluetoothDeviceInfo& info) {
    if (!m_active) {
        return;
    }
    for (const QBluetoothDeviceInfo& known : std::as_const(m_devices)) {
        if (known.address() == info.address()) {
            return;
        }
    }
    m_devices.push_back(info);
    emit deviceFound(info);
    if (!m_name.isEmpty() && info.name().compare(m_name, Qt::CaseInsensitive) == 0) {
        QMetaObject::invokeMethod(
            this, [this] { end(true, QString()); }, Qt::QueuedConnection);
    }
}

void BluetoothDiscovery::end(bool ok, const QString& message) {
    if (!m_active) {
        return;
    }
    stop();
    if (ok) {
        emit finished();
    } else {
        emit failed(message);
    }
}

// --- BluetoothTransport ------------------------------------------------------------------------------------------

BluetoothTransport::BluetoothTransport(BluetoothSettings settings, QObject* parent)
    : Transport(parent), m_settings(std::move(settings)) {
    m_connectTimer.setSingleShot(true);
    connect(&m_connectTimer, &QTimer::timeout, this, [this] {
        failLater(tr("cannot connect to %1: no answer within %2 s").arg(name(), seconds(m_settings.connectTimeoutMs)));
    });
}

BluetoothTransport::~BluetoothTransport() { release(); }

void BluetoothTransport::open() {
    release();
    m_tail.clear();
    m_failurePending = false;
    m_address = m_settings.target.address;
    setState(State::Opening);
    const QString reason = bluetoothUnavailableReason();
    if (!reason.isEmpty()) {
        setState(State::Failed, tr("cannot connect to %1: %2").arg(name(), reason));
        return;
    }
    if (!m_address.isNull()) {
        connectSocket();
        return;
    }
    const QString wanted = m_settings.target.name;
    if (wanted.isEmpty()) {
        setState(State::Failed, tr("cannot connect to %1: no device name or address given").arg(name()));
        return;
    }
    m_discovery = new BluetoothDiscovery(this);
    connect(m_discovery, &BluetoothDiscovery::failed, this,
            [this](const QString& message) { failLater(tr("cannot connect to %1: %2").arg(name(), message)); });
    connect(m_discovery, &BluetoothDiscovery::finished, this, [this, wanted] {
        for (const QBluetoothDeviceInfo& info : m_discovery->devices()) {
            if (info.name().compare(wanted, Qt::CaseInsensitive) == 0) {
                m_address = info.address();
                qCInfo(lcBluetooth) << "found" << wanted << "at" << m_address.toString();
                connectSocket();
                return;
            }
        }
        failLater(tr("cannot connect to %1: no Bluetooth device named \"%2\" found within %3 s")
                      .arg(name(), wanted, seconds(m_settings.discoveryTimeoutMs)));
    });
    m_discovery->start(m_settings.discoveryTimeoutMs, wanted);
}

void BluetoothTransport::connectSocket() {
    if (m_discovery != nullptr) {
        m_discovery->disconnect(this);
        m_discovery->deleteLater();
        m_discovery = nullptr;
    }
    m_socket = new QBluetoothSocket(QBluetoothServiceInfo::RfcommProtocol, this);
    connect(m_socket, &QBluetoothSocket::connected, this, [this] {
        m_connectTimer.stop();
        if (!m_failurePending) {
            setState(State::Open);
        }
    });
    connect(m_socket, &QBluetoothSocket::readyRead, this, [this] {
        if (state() == State::Open) {
            emit readyRead();
        }
    });
    connect(m_socket, &QBluetoothSocket::bytesWritten, this, &BluetoothTransport::bytesWritten);
    connect(m_socket, &QBluetoothSocket::errorOccurred, this, &BluetoothTransport::onSocketError);
    connect(m_socket, &QBluetoothSocket::disconnected, this, &BluetoothTransport::onDisconnected);
    m_connectTimer.start(m_settings.connectTimeoutMs);
    if (m_settings.target.channel != 0) {
        m_socket->connectToService(m_address, m_settings.target.channel);
    } else {
        m_socket->connectToService(m_address, QBluetoothUuid(QBluetoothUuid::ServiceClassUuid::SerialPort));
    }
}

void BluetoothTransport::onSocketError(QBluetoothSocket::SocketError error) {
    Q_UNUSED(error)
    const QString reason = m_socket != nullptr ? m_socket->errorString() : QString();
    if (state() == State::Open) {
        failLater(tr("lost %1: %2").arg(name(), reason));
    } else {
        failLater(tr("cannot connect to %1: %2").arg(name(), reason));
    }
}

void BluetoothTransport::onDisconnected() {
    if (state() == State::Open) {
        failLater(tr("lost %1: the device closed the connection").arg(name()));
    }
}

void BluetoothTransport::failLater(const QString& message) {
    if (m_failurePending || state() == State::Closed || state() == State::Failed) {
        return;
    }
    m_failurePending = true;
    m_failure = message;
    if (m_socket != nullptr && state() == State::Open) {
        m_tail += m_socket->readAll();
    }
    QMetaObject::invokeMethod(this, &BluetoothTransport::finishFailure, Qt::QueuedConnection);
}

void BluetoothTransport::finishFailure() {
    if (!m_failurePending) {
        return;
    }
    m_failurePending = false;
    release();
    setState(State::Failed, m_failure);
}

void BluetoothTransport::close() {
    release();
    m_tail.clear();
    m_failurePending = false;
    setState(State::Closed);
}

void BluetoothTransport::release() {
    m_connectTimer.stop();
    if (m_discovery != nullptr) {
        m_discovery->disconnect(this);
        m_discovery->stop();
        m_discovery->deleteLater();
        m_discovery = nullptr;
    }
    if (m_socket != nullptr) {
        m_socket->disconnect(this);
        m_socket->abort();
        m_socket->deleteLater();
        m_socket = nullptr;
    }
}

bool BluetoothTransport::write(const QByteArray& data) {
    if (m_socket == nullptr || state() != State::Open) {
        return false;
    }
    return m_socket->write(data) == data.size();
}

QByteArray BluetoothTransport::readAll() {
    QByteArray out = std::move(m_tail);
    m_tail = QByteArray();
    if (m_socket != nullptr && state() == State::Open) {
        out += m_socket->readAll();
    }
    return out;
}

qint64 BluetoothTransport::bytesToWrite() const { return m_socket != nullptr ? m_socket->bytesToWrite() : 0; }

}  // namespace rimu::devices
