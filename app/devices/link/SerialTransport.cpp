// SPDX-License-Identifier: Apache-2.0
#include "devices/link/SerialTransport.hpp"

#include <QLoggingCategory>
#include <QSerialPortInfo>

#include <algorithm>

namespace rimu::devices {

namespace {

Q_LOGGING_CATEGORY(lcSerial, "rimu.devices.link.serial", QtWarningMsg)

constexpr quint16 kArduinoVendor = 0x2341;
constexpr quint16 kArduinoOrgVendor = 0x2A03;
constexpr quint16 kCh340Vendor = 0x1A86;

}  // namespace

SerialSettings SerialSettings::jig(const QString& port) {
    SerialSettings s;
    s.portName = port;
    s.baudRate = 57600;
    s.resetWaitMs = 3000;
    return s;
}

SerialSettings SerialSettings::rimu(const QString& port) {
    SerialSettings s;
    s.portName = port;
    s.baudRate = 230400;
    return s;
}

bool SerialPortEntry::looksLikeArduino() const {
    return vendorId && (*vendorId == kArduinoVendor || *vendorId == kArduinoOrgVendor || *vendorId == kCh340Vendor);
}

std::vector<SerialPortEntry> availableSerialPorts() {
    std::vector<SerialPortEntry> ports;
    const auto infos = QSerialPortInfo::availablePorts();
    for (const QSerialPortInfo& info : infos) {
        SerialPortEntry e;
        e.name = info.portName();
        e.systemLocation = info.systemLocation();
        e.description = info.description();
        e.manufacturer = info.manufacturer();
        e.serialNumber = info.serialNumber();
        if (info.hasVendorIdentifier()) {
            e.vendorId = info.vendorIdentifier();
        }
        if (info.hasProductIdentifier()) {
            e.productId = info.productIdentifier();
        }
        ports.push_back(std::move(e));
    }
    std::sort(ports.begin(), ports.end(),
              [](const SerialPortEntry& a, const SerialPortEntry& b) { return a.systemLocation < b.systemLocation; });
    return ports;
}

SerialTransport::SerialTransport(SerialSettings settings, QObject* parent)
    : Transport(parent), m_settings(std::move(settings)) {
    m_resetTimer.setSingleShot(true);
    connect(&m_resetTimer, &QTimer::timeout, this, &SerialTransport::onResetWaitOver);
}

SerialTransport::~SerialTransport() { releasePort(); }

void SerialTransport::open() {
    releasePort();
    m_tail.clear();
    m_lossPending = false;
    setState(State::Opening);
    if (m_settings.portName.isEmpty()) {
        setState(State::Failed, tr("no serial port given"));
        return;
    }
    m_port = new QSerialPort(this);
    m_port->setPortName(m_settings.portName);
    m_port->setBaudRate(m_settings.baudRate);
    m_port->setDataBits(m_settings.dataBits);
    m_port->setParity(m_settings.parity);
    m_port->setStopBits(m_settings.stopBits);
    m_port->setFlowControl(m_settings.flowControl);
    connect(m_port, &QSerialPort::readyRead, this, &SerialTransport::onReadyRead);
    connect(m_port, &QSerialPort::bytesWritten, this, &SerialTransport::bytesWritten);
    connect(m_port, &QSerialPort::errorOccurred, this, &SerialTransport::onError);
    m_opening = true;
    const bool ok = m_port->open(QIODevice::ReadWrite);
    m_opening = false;
    if (!ok) {
        const QString reason = m_port->errorString();
        releasePort();
        setState(State::Failed, tr("cannot open %1: %2").arg(m_settings.portName, reason));
        return;
    }
    if (m_settings.resetWaitMs > 0) {
        m_resetTimer.start(m_settings.resetWaitMs);
        return;
    }
    setState(State::Open);
}

void SerialTransport::onResetWaitOver() {
    if (m_port == nullptr || state() != State::Opening) {
        return;
    }
    // Whatever the boot loader printed meanwhile is not part of the device's protocol.
    m_port->clear(QSerialPort::Input);
    m_port->readAll();
    setState(State::Open);
}

void SerialTransport::close() {
    releasePort();
    m_tail.clear();
    m_lossPending = false;
    setState(State::Closed);
}

void SerialTransport::releasePort() {
    m_resetTimer.stop();
    if (m_port == nullptr) {
        return;
    }
    m_port->disconnect(this);
    if (m_port->isOpen()) {
        m_port->close();
    }
    // Deferred: this may run inside one of the port's own signals.
    m_port->deleteLater();
    m_port = nullptr;
}

bool SerialTransport::write(const QByteArray& data) {
    if (m_port == nullptr || state() != State::Open) {
        return false;
    }
    return m_port->write(data) == data.size();
}

QByteArray SerialTransport::readAll() {
    QByteArray out = std::move(m_tail);
    m_tail = QByteArray();
    if (m_port != nullptr && m_port->isOpen() && state() == State::Open) {
        out += m_port->readAll();
    }
    return out;
}

qint64 SerialTransport::bytesToWrite() const { return m_port != nullptr ? m_port->bytesToWrite() : 0; }

void SerialTransport::onReadyRead() {
    if (state() == State::Opening) {
        m_port->readAll();  // boot loader output during the reset wait
        return;
    }
    emit readyRead();
}

void SerialTransport::onError(QSerialPort::SerialPortError error) {
    if (m_opening || m_port == nullptr) {
        return;
    }
    switch (error) {
        case QSerialPort::ReadError:
        case QSerialPort::WriteError:
        case QSerialPort::ResourceError:
        case QSerialPort::UnknownError:
        case QSerialPort::PermissionError:
        case QSerialPort::DeviceNotFoundError:
            break;
        default:
            qCDebug(lcSerial) << m_settings.portName << "non-fatal error" << error << m_port->errorString();
            return;
    }
    if (m_lossPending) {
        return;
    }
    // QSerialPort keeps its read notifier on after a ReadError (a hung-up tty reports it again on every event loop
    // pass), so the port is closed right away, but the state changes in a fresh call stack.
    m_lossPending = true;
    qCDebug(lcSerial) << m_settings.portName << "lost:" << error << m_port->errorString();
    switch (error) {
        case QSerialPort::ResourceError:
            m_lossReason = tr("the device disappeared or hung up");
            break;
        case QSerialPort::ReadError:
            // On a hang-up read() returns 0 and the errno Qt reports is stale, so it is not shown.
            m_lossReason = tr("the device hung up or cannot be read");
            break;
        case QSerialPort::WriteError:
            m_lossReason = tr("cannot write to the device (%1)").arg(m_port->errorString());
            break;
        default:
            m_lossReason = m_port->errorString();
            break;
    }
    if (state() == State::Open) {
        m_tail += m_port->readAll();
    }
    m_port->disconnect(this);
    m_port->close();
    QMetaObject::invokeMethod(this, &SerialTransport::finishLoss, Qt::QueuedConnection);
}

void SerialTransport::finishLoss() {
    if (!m_lossPending) {
        return;  // closed or reopened meanwhile
    }
    m_lossPending = false;
    releasePort();
    setState(State::Failed, tr("lost %1: %2").arg(m_settings.portName, m_lossReason));
}

}  // namespace rimu::devices
