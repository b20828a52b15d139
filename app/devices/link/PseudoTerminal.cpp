// SPDX-License-Identifier: Apache-2.0
#include "devices/link/PseudoTerminal.hpp"

#include <QSocketNotifier>

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace rimu::devices {

namespace {

QString systemError(int code) { return QString::fromLocal8Bit(std::strerror(code)); }

constexpr qint64 kReadChunk = 65536;

}  // namespace

PseudoTerminal::PseudoTerminal(QObject* parent) : Transport(parent) {
    m_pollTimer.setInterval(50);
    connect(&m_pollTimer, &QTimer::timeout, this, &PseudoTerminal::pollForClient);
}

PseudoTerminal::~PseudoTerminal() { release(); }

QString PseudoTerminal::name() const { return m_slavePath.isEmpty() ? tr("pseudo-terminal") : m_slavePath; }

void PseudoTerminal::setClientPollInterval(int ms) { m_pollTimer.setInterval(ms); }

void PseudoTerminal::open() {
    release();
    m_dropped = 0;
    setState(State::Opening);
    int master = -1;
    int slave = -1;
    if (::openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) {
        const QString reason = systemError(errno);
        setState(State::Failed, tr("cannot create a pseudo-terminal: %1").arg(reason));
        return;
    }
    // Raw: no echo, no line editing, no CR/LF translation; the settings stay with the pair when the slave closes.
    termios tio{};
    if (::tcgetattr(slave, &tio) == 0) {
        ::cfmakeraw(&tio);
        ::tcsetattr(slave, TCSANOW, &tio);
    }
    char path[128] = {};
    if (::ttyname_r(slave, path, sizeof path) != 0) {
        const int code = errno;
        ::close(master);
        ::close(slave);
        setState(State::Failed, tr("cannot create a pseudo-terminal: %1").arg(systemError(code)));
        return;
    }
    // Our own slave descriptor is closed so that the master's hang-up tells whether a client is there.
    ::close(slave);
    const int flags = ::fcntl(master, F_GETFL);
    ::fcntl(master, F_SETFL, flags | O_NONBLOCK);
    ::fcntl(master, F_SETFD, FD_CLOEXEC);
    m_master = master;
    m_slavePath = QString::fromLocal8Bit(path);
    m_readNotifier = new QSocketNotifier(m_master, QSocketNotifier::Read, this);
    m_readNotifier->setEnabled(false);
    connect(m_readNotifier, &QSocketNotifier::activated, this, &PseudoTerminal::onReadable);
    m_writeNotifier = new QSocketNotifier(m_master, QSocketNotifier::Write, this);
    m_writeNotifier->setEnabled(false);
    connect(m_writeNotifier, &QSocketNotifier::activated, this, &PseudoTerminal::flushWrites);
    m_client = false;
    setState(State::Open);
    pollForClient();
    if (!m_client) {
        m_pollTimer.start();
    }
}

void PseudoTerminal::pollForClient() {
    if (m_master < 0 || m_client) {
        m_pollTimer.stop();
        return;
    }
    pollfd p{m_master, POLLIN, 0};
    if (::poll(&p, 1, 0) < 0 || (p.revents & POLLHUP) != 0) {
        return;  // still nobody on the slave
    }
    m_pollTimer.stop();
    m_client = true;
    m_readNotifier->setEnabled(true);
    emit clientConnected();
    if (m_master >= 0) {
        onReadable();  // the client may have written already
    }
}

void PseudoTerminal::onReadable() {
    if (m_master < 0) {
        return;
    }
    bool got = false;
    bool gone = false;
    char buffer[kReadChunk];
    for (;;) {
        const ssize_t n = ::read(m_master, buffer, sizeof buffer);
        if (n > 0) {
            m_readBuffer.append(buffer, static_cast<qsizetype>(n));
            got = true;
            continue;
        }
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
            break;
        }
        if (n == 0 || errno == EIO) {
            gone = true;  // the last client closed the slave
            break;
        }
        const int code = errno;
        if (got) {
            emit readyRead();
        }
        fail(tr("read error on %1: %2").arg(m_slavePath, systemError(code)));
        return;
    }
    if (got) {
        emit readyRead();
    }
    if (gone && m_master >= 0 && m_client) {
        clientGone();
    }
}

void PseudoTerminal::clientGone() {
    m_client = false;
    m_readNotifier->setEnabled(false);
    m_writeNotifier->setEnabled(false);
    m_dropped += static_cast<std::uint64_t>(m_writeBuffer.size() - m_writeOffset);
    m_writeBuffer.clear();
    m_writeOffset = 0;
    m_pollTimer.start();
    emit clientDisconnected();
}

bool PseudoTerminal::write(const QByteArray& data) {
    if (m_master < 0 || state() != State::Open) {
        return false;
    }
    if (!m_client || m_writeBuffer.size() - m_writeOffset + data.size() > m_maxBacklog) {
        m_dropped += static_cast<std::uint64_t>(data.size());
        return true;
    }
    m_writeBuffer.append(data);
    if (!m_writeNotifier->isEnabled()) {
        flushWrites();
    }
    return true;
}

void PseudoTerminal::flushWrites() {
    if (m_master < 0) {
        return;
    }
    qint64 written = 0;
    bool gone = false;
    while (m_writeOffset < m_writeBuffer.size()) {
        const ssize_t n = ::write(m_master, m_writeBuffer.constData() + m_writeOffset,
                                  static_cast<size_t>(m_writeBuffer.size() - m_writeOffset));
        if (n > 0) {
            m_writeOffset += n;
            written += n;
            continue;
        }
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n < 0 && errno == EIO) {
            gone = true;
        } else if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
            const QString reason = systemError(errno);
            fail(tr("write error on %1: %2").arg(m_slavePath, reason));
            return;
        }
        break;
    }
    if (m_writeOffset >= m_writeBuffer.size()) {
        m_writeBuffer.clear();
        m_writeOffset = 0;
    } else if (m_writeOffset > (qint64{1} << 20) && m_writeOffset > m_writeBuffer.size() / 2) {
        m_writeBuffer.remove(0, m_writeOffset);
        m_writeOffset = 0;
    }
    m_writeNotifier->setEnabled(m_client && !gone && m_writeOffset < m_writeBuffer.size());
    if (written > 0) {
        emit bytesWritten(written);
    }
    if (gone && m_client) {
        // Read first: what the client sent before closing is still in the master.
        onReadable();
        if (m_client) {
            clientGone();
        }
    }
}

QByteArray PseudoTerminal::readAll() {
    QByteArray out = std::move(m_readBuffer);
    m_readBuffer = QByteArray();
    return out;
}

qint64 PseudoTerminal::bytesToWrite() const { return m_writeBuffer.size() - m_writeOffset; }

void PseudoTerminal::fail(const QString& reason) {
    release();
    setState(State::Failed, reason);
}

void PseudoTerminal::close() {
    release();
    m_readBuffer.clear();
    setState(State::Closed);
}

void PseudoTerminal::release() {
    m_pollTimer.stop();
    // Deferred: this may run inside a notifier's own activated() signal.
    for (QSocketNotifier** notifier : {&m_readNotifier, &m_writeNotifier}) {
        if (*notifier != nullptr) {
            (*notifier)->setEnabled(false);
            (*notifier)->disconnect(this);
            (*notifier)->deleteLater();
            *notifier = nullptr;
        }
    }
    if (m_master >= 0) {
        ::close(m_master);
        m_master = -1;
    }
    m_slavePath.clear();
    m_writeBuffer.clear();
    m_writeOffset = 0;
    m_client = false;
}

}  // namespace rimu::devices
