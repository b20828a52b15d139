// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file Transport.hpp
/// A byte-level link to one device (serial tty, Bluetooth RFCOMM socket, pseudo-terminal), with its errors as states.

#include <QByteArray>
#include <QObject>
#include <QString>

#include <functional>
#include <memory>

namespace rimu::devices {

/// @brief A byte pipe to one device. Everything is asynchronous and event driven; nothing blocks the calling thread.
///
/// A transport lives on one thread (the one that created it) and is used only from there; DeviceLink runs it on a
/// worker thread. `open()` may complete at once or later (a reset wait, a Bluetooth search); the result is reported
/// by stateChanged(). A failure is a state, never an exception: `Failed` plus errorString(). After a failure
/// readAll() still returns the bytes that had been received before it, so nothing read from the device is lost.
/// A transport can be opened again after `Closed` or `Failed`.
class Transport : public QObject {
    Q_OBJECT
public:
    /// @brief Where the transport is in its life cycle.
    enum class State {
        Closed,   ///< not open (initially, and after close())
        Opening,  ///< open() in progress: searching, connecting, or waiting for the device to boot
        Open,     ///< bytes flow
        Failed,   ///< could not open, or the device went away; errorString() says why
    };
    Q_ENUM(State)

    /// @brief A transport that is not open.
    explicit Transport(QObject* parent = nullptr);
    ~Transport() override;

    /// @brief The device as the user names it (a tty path, "bt:RIMU", a pseudo-terminal's slave path); used in
    /// messages.
    virtual QString name() const = 0;
    /// @brief Starts opening. The outcome arrives through stateChanged() (Open or Failed), possibly before this
    /// returns.
    virtual void open() = 0;
    /// @brief Closes the device and drops what was not yet written; the state becomes Closed. Safe in any state.
    virtual void close() = 0;
    /// @brief Queues `data` for sending. Returns false (and sends nothing) when the transport is not open.
    virtual bool write(const QByteArray& data) = 0;
    /// @brief Takes every byte received so far (also after a failure: the bytes received before it).
    virtual QByteArray readAll() = 0;
    /// @brief Bytes accepted by write() and not yet handed to the operating system.
    virtual qint64 bytesToWrite() const = 0;

    /// @brief The current state.
    State state() const { return m_state; }
    /// @brief Why the transport failed (translated, names the device); empty unless the state is Failed.
    QString errorString() const { return m_error; }

signals:
    /// @brief The state changed; on Failed, errorString() holds the reason.
    void stateChanged(rimu::devices::Transport::State state);
    /// @brief New bytes can be taken with readAll().
    void readyRead();
    /// @brief `bytes` were handed to the operating system.
    void bytesWritten(qint64 bytes);

protected:
    /// @brief Sets the state (clearing the error unless `state` is Failed) and emits stateChanged() if it changed.
    void setState(State state, const QString& error = QString());

private:
    State m_state = State::Closed;
    QString m_error;
};

/// @brief Creates a transport; DeviceLink calls it on its worker thread so that the transport lives there.
using TransportFactory = std::function<std::unique_ptr<Transport>()>;

}  // namespace rimu::devices
