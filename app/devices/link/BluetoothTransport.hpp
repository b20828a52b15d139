// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file BluetoothTransport.hpp
/// The RIMU over Bluetooth SPP: an RFCOMM socket (QtBluetooth), found by device name or address.

#include "devices/link/Transport.hpp"

#include <QBluetoothAddress>
#include <QBluetoothDeviceInfo>
#include <QBluetoothSocket>
#include <QList>
#include <QTimer>

class QBluetoothDeviceDiscoveryAgent;

namespace rimu::devices {

/// @brief Which Bluetooth device to connect to, and where on it.
struct BluetoothTarget {
    QString name;               ///< device name to search for ("RIMU", "RIMU2"; compared case-insensitively), or empty
    QBluetoothAddress address;  ///< the device's address, or null to search by name
    /// RFCOMM channel 1..30, or 0 to look up the Serial Port Profile service (UUID 0x1101) by SDP. The lab's MATLAB
    /// used channel 1. Default: 0.
    quint16 channel = 0;

    /// @brief The CLI syntax for this target: "bt:NAME" or "bt:AA:BB:CC:DD:EE:FF", with "#CHANNEL" if one is set.
    QString toString() const;
};

/// @brief Timeouts of a Bluetooth connection.
struct BluetoothSettings {
    BluetoothTarget target;          ///< what to connect to
    int discoveryTimeoutMs = 15000;  ///< longest search for a device by name (ms). Default: 15 s
    int connectTimeoutMs = 20000;    ///< longest RFCOMM connect, SDP included (ms). Default: 20 s
};

/// @brief Why Bluetooth cannot be used here ("no Bluetooth adapter"), or an empty string if an adapter exists.
QString bluetoothUnavailableReason();

/// @brief Searches for classic Bluetooth devices (to list them, or to find one by name). Never blocks; bounded in time.
class BluetoothDiscovery final : public QObject {
    Q_OBJECT
public:
    /// @brief An idle search.
    explicit BluetoothDiscovery(QObject* parent = nullptr);
    ~BluetoothDiscovery() override;

    /// @brief Starts searching for at most `timeoutMs`. Without an adapter, failed() comes at once.
    /// @param name when not empty, the search ends as soon as a device of this name (case-insensitive) is seen
    void start(int timeoutMs, const QString& name = QString());
    /// @brief Stops searching; no further signals.
    void stop();
    /// @brief True while searching.
    bool isActive() const { return m_active; }
    /// @brief The devices seen so far.
    const QList<QBluetoothDeviceInfo>& devices() const { return m_devices; }

signals:
    /// @brief A device was seen (each address once).
    void deviceFound(const QBluetoothDeviceInfo& device);
    /// @brief The search ended normally (timeout, the agent finished, or the named device was found).
    void finished();
    /// @brief The search could not run or broke off; `message` is translated.
    void failed(const QString& message);

private:
    void onDiscovered(const QBluetoothDeviceInfo& info);
    void end(bool ok, const QString& message);

    QBluetoothDeviceDiscoveryAgent* m_agent = nullptr;
    QTimer m_timeout;
    QString m_name;
    QList<QBluetoothDeviceInfo> m_devices;
    bool m_active = false;
};

/// @brief A Transport over a QBluetoothSocket (RFCOMM). Searches by name first when no address is given.
///
/// Every step is bounded: no adapter fails at once, the search after discoveryTimeoutMs, the connect after
/// connectTimeoutMs. A remote disconnect or socket error after connecting is a loss (state Failed).
class BluetoothTransport final : public Transport {
    Q_OBJECT
public:
    /// @brief A closed transport for `settings`.
    explicit BluetoothTransport(BluetoothSettings settings, QObject* parent = nullptr);
    ~BluetoothTransport() override;

    QString name() const override { return m_settings.target.toString(); }
    void open() override;
    void close() override;
    bool write(const QByteArray& data) override;
    QByteArray readAll() override;
    qint64 bytesToWrite() const override;

    /// @brief The address connected to (after a search by name), or null.
    QBluetoothAddress resolvedAddress() const { return m_address; }

private:
    void connectSocket();
    void onSocketError(QBluetoothSocket::SocketError error);
    void onDisconnected();
    void failLater(const QString& message);
    void finishFailure();
    void release();

    BluetoothSettings m_settings;
    BluetoothDiscovery* m_discovery = nullptr;
    QBluetoothSocket* m_socket = nullptr;
    QBluetoothAddress m_address;
    QTimer m_connectTimer;
    QByteArray m_tail;
    QString m_failure;
    bool m_failurePending = false;
};

}  // namespace rimu::devices
