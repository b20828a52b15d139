// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file SerialTransport.hpp
/// Any tty through QSerialPort: USB-UART adapters, the Arduino of the jig, rfcomm ttys, pseudo-terminals.

#include "devices/link/Transport.hpp"

#include <QSerialPort>
#include <QTimer>

#include <optional>
#include <vector>

namespace rimu::devices {

/// @brief How to open a serial port.
struct SerialSettings {
    QString portName;          ///< a path (/dev/ttyUSB0, /dev/pts/3, /dev/rfcomm0, a udev symlink) or a name (ttyUSB0)
    qint32 baudRate = 230400;  ///< bit/s. Default: the RIMU's 230400
    QSerialPort::DataBits dataBits = QSerialPort::Data8;                ///< Default: 8
    QSerialPort::Parity parity = QSerialPort::NoParity;                 ///< Default: none
    QSerialPort::StopBits stopBits = QSerialPort::OneStop;              ///< Default: 1
    QSerialPort::FlowControl flowControl = QSerialPort::NoFlowControl;  ///< Default: none
    /// Time to wait after opening before the port counts as open (ms); the bytes received meanwhile are dropped and
    /// the input is flushed at its end. Opening resets an Arduino through DTR, and its boot loader needs this time
    /// (the lab's MATLAB waits 3 s, then flushes). Default: 0.
    int resetWaitMs = 0;

    /// @brief The jig (ATmega2560 Arduino): 57600 8N1 and the 3 s reset wait.
    static SerialSettings jig(const QString& port);
    /// @brief The RIMU over a USB-UART or an rfcomm tty: 230400 8N1, no wait.
    static SerialSettings rimu(const QString& port);
};

/// @brief A serial port found on this machine.
struct SerialPortEntry {
    QString name;                      ///< e.g. "ttyUSB0"
    QString systemLocation;            ///< e.g. "/dev/ttyUSB0"; what SerialSettings::portName should be
    QString description;               ///< from the USB descriptor or the driver (may be empty)
    QString manufacturer;              ///< may be empty
    QString serialNumber;              ///< may be empty
    std::optional<quint16> vendorId;   ///< USB vendor id, when a USB device
    std::optional<quint16> productId;  ///< USB product id, when a USB device
    /// @brief True for Arduino boards (vendor 0x2341 or 0x2A03) and the CH340 clones (0x1A86) used for the jig.
    bool looksLikeArduino() const;
};

/// @brief The serial ports the system knows about (pseudo-terminals are not listed by the OS). Sorted by location.
std::vector<SerialPortEntry> availableSerialPorts();

/// @brief A Transport over QSerialPort.
///
/// A read, write or resource error on an open port (cable pulled, USB device gone, the far side of a pseudo-terminal
/// closed) is a loss: the port is closed and the state becomes Failed with the reason; the bytes received before it
/// remain readable.
class SerialTransport final : public Transport {
    Q_OBJECT
public:
    /// @brief A closed transport for `settings`.
    explicit SerialTransport(SerialSettings settings, QObject* parent = nullptr);
    ~SerialTransport() override;

    QString name() const override { return m_settings.portName; }
    void open() override;
    void close() override;
    bool write(const QByteArray& data) override;
    QByteArray readAll() override;
    qint64 bytesToWrite() const override;

    /// @brief The settings used by open().
    const SerialSettings& settings() const { return m_settings; }

private:
    void onReadyRead();
    void onError(QSerialPort::SerialPortError error);
    void onResetWaitOver();
    void finishLoss();
    void releasePort();

    SerialSettings m_settings;
    QSerialPort* m_port = nullptr;
    QTimer m_resetTimer;
    QByteArray m_tail;  // bytes saved from the port when it was lost
    QString m_lossReason;
    bool m_opening = false;  // inside QSerialPort::open(): its errors are handled by open() itself
    bool m_lossPending = false;
};

}  // namespace rimu::devices
