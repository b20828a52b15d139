// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file PseudoTerminal.hpp
/// The server side of a pseudo-terminal pair: simulated devices serve on it, and tests use it as a serial loopback.

#include "devices/link/Transport.hpp"

#include <QTimer>

#include <cstdint>

class QSocketNotifier;

namespace rimu::devices {

/// @brief A pseudo-terminal master (openpty, raw mode, non-blocking) whose slave path (/dev/pts/N) a client opens as
/// if it were a serial port.
///
/// open() creates the pair and the transport is Open from then on, with or without a client. A client may open and
/// close the slave any number of times: while no one has it open the kernel reports EIO/hang-up on the master, which
/// here means "no client" (hasClient() false, clientDisconnected()), not a failure; the master then checks for a new
/// client every clientPollIntervalMs. Bytes written while there is no client are dropped and counted, as a real
/// device's output is lost when nothing listens. close() removes the slave; a client sees its tty hang up.
class PseudoTerminal final : public Transport {
    Q_OBJECT
public:
    /// @brief A closed pseudo-terminal.
    explicit PseudoTerminal(QObject* parent = nullptr);
    ~PseudoTerminal() override;

    /// @brief The slave path once open, otherwise "pseudo-terminal".
    QString name() const override;
    /// @brief Creates the pair; the state becomes Open, or Failed if the system has no pseudo-terminal left.
    void open() override;
    void close() override;
    /// @brief Queues `data` for the client; without a client the bytes are dropped (counted) and true is returned.
    bool write(const QByteArray& data) override;
    QByteArray readAll() override;
    qint64 bytesToWrite() const override;

    /// @brief The slave's path (e.g. /dev/pts/4) while open, otherwise empty.
    QString slavePath() const { return m_slavePath; }
    /// @brief True while a client has the slave open.
    bool hasClient() const { return m_client; }
    /// @brief How often to look for a client while there is none (ms). Default: 50.
    void setClientPollInterval(int ms);
    /// @brief Largest write backlog while the client does not read (bytes); beyond it writes are dropped (counted),
    /// like a UART without flow control. Default: 16 MiB.
    void setMaxWriteBacklog(qint64 bytes) { m_maxBacklog = bytes; }
    /// @brief Bytes dropped by write(): no client, or the backlog was full.
    std::uint64_t droppedBytes() const { return m_dropped; }

signals:
    /// @brief A client opened the slave.
    void clientConnected();
    /// @brief The last client closed the slave (bytes it sent before are readable first).
    void clientDisconnected();

private:
    void onReadable();
    void flushWrites();
    void pollForClient();
    void clientGone();
    void fail(const QString& reason);
    void release();

    int m_master = -1;
    QString m_slavePath;
    QSocketNotifier* m_readNotifier = nullptr;
    QSocketNotifier* m_writeNotifier = nullptr;
    QTimer m_pollTimer;
    QByteArray m_readBuffer;
    QByteArray m_writeBuffer;
    qint64 m_writeOffset = 0;  // bytes at the front of m_writeBuffer already written
    qint64 m_maxBacklog = qint64{16} << 20;
    std::uint64_t m_dropped = 0;
    bool m_client = false;
};

}  // namespace rimu::devices
