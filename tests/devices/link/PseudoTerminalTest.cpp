// SPDX-License-Identifier: Apache-2.0
// The pseudo-terminal server: raw 8-bit transparency both ways, clients coming and going (EIO on the master is "no
// client", not a failure, and does not spin), dropping output without a client, and close() hanging up the client.
#include "LinkTestSupport.hpp"
#include "devices/link/PseudoTerminal.hpp"

#include <QFileInfo>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>

namespace rimu::devices {
namespace {

using test::ensureApp;
using test::waitUntil;

/// A plain POSIX client of the slave, as another process would be.
class RawClient {
public:
    explicit RawClient(const QString& path) {
        m_fd = ::open(path.toLocal8Bit().constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    }
    ~RawClient() { closeFd(); }
    RawClient(const RawClient&) = delete;
    RawClient& operator=(const RawClient&) = delete;
    bool ok() const { return m_fd >= 0; }
    void closeFd() {
        if (m_fd >= 0) {
            ::close(m_fd);
            m_fd = -1;
        }
    }
    bool send(const QByteArray& data) {
        return ::write(m_fd, data.constData(), static_cast<size_t>(data.size())) == static_cast<ssize_t>(data.size());
    }
    /// Reads until `count` bytes or a hang-up/timeout; runs the event loop meanwhile (the server lives on it).
    QByteArray receive(qsizetype count, bool* hungUp = nullptr) {
        QByteArray out;
        waitUntil([&] {
            char buf[4096];
            const ssize_t n = ::read(m_fd, buf, sizeof buf);
            if (n > 0) {
                out.append(buf, static_cast<qsizetype>(n));
            } else if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK)) {
                if (hungUp != nullptr) {
                    *hungUp = true;
                }
                return true;
            }
            return out.size() >= count;
        });
        return out;
    }

private:
    int m_fd = -1;
};

double threadCpuSeconds() {
    timespec ts{};
    ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

QByteArray allByteValues() {
    QByteArray all;
    for (int i = 0; i < 256; ++i) {
        all.append(static_cast<char>(i));
    }
    return all + all;  // twice, so that CR LF, ^C, ^D, ^S, ^Q, DEL appear in every neighbourhood
}

TEST(PseudoTerminalTest, OpensWithASlavePathAndNoClient) {
    ensureApp();
    PseudoTerminal pty;
    EXPECT_EQ(pty.state(), Transport::State::Closed);
    pty.open();
    ASSERT_EQ(pty.state(), Transport::State::Open) << pty.errorString().toStdString();
    EXPECT_TRUE(pty.slavePath().startsWith(QStringLiteral("/dev/pts/"))) << pty.slavePath().toStdString();
    EXPECT_EQ(pty.name(), pty.slavePath());
    EXPECT_TRUE(QFileInfo::exists(pty.slavePath()));
    EXPECT_FALSE(pty.hasClient());
    // Output with no one listening is dropped (counted), as a device's output is lost on an unplugged cable.
    EXPECT_TRUE(pty.write(QByteArrayLiteral("lost")));
    EXPECT_EQ(pty.droppedBytes(), 4u);
    const QString path = pty.slavePath();
    pty.close();
    EXPECT_EQ(pty.state(), Transport::State::Closed);
    EXPECT_TRUE(pty.slavePath().isEmpty());
    EXPECT_FALSE(QFileInfo::exists(path));
    EXPECT_FALSE(pty.write(QByteArrayLiteral("x")));
}

TEST(PseudoTerminalTest, RawEightBitBothWays) {
    ensureApp();
    PseudoTerminal pty;
    pty.open();
    int connects = 0;
    QObject::connect(&pty, &PseudoTerminal::clientConnected, [&] { ++connects; });
    QByteArray fromClient;
    QObject::connect(&pty, &Transport::readyRead, [&] { fromClient += pty.readAll(); });
    RawClient client(pty.slavePath());
    ASSERT_TRUE(client.ok());
    ASSERT_TRUE(waitUntil([&] { return pty.hasClient(); }));
    EXPECT_EQ(connects, 1);

    const QByteArray all = allByteValues();
    ASSERT_TRUE(client.send(all));
    ASSERT_TRUE(waitUntil([&] { return fromClient.size() >= all.size(); }));
    EXPECT_EQ(fromClient, all);  // no echo, no CR/LF translation, no signal characters

    ASSERT_TRUE(pty.write(all));
    EXPECT_EQ(client.receive(all.size()), all);
}

TEST(PseudoTerminalTest, ClientsComeAndGoWithoutFailureOrSpinning) {
    ensureApp();
    PseudoTerminal pty;
    pty.open();
    int connects = 0;
    int disconnects = 0;
    QObject::connect(&pty, &PseudoTerminal::clientConnected, [&] { ++connects; });
    QObject::connect(&pty, &PseudoTerminal::clientDisconnected, [&] { ++disconnects; });
    QByteArray fromClient;
    QObject::connect(&pty, &Transport::readyRead, [&] { fromClient += pty.readAll(); });

    for (int round = 1; round <= 3; ++round) {
        auto client = std::make_unique<RawClient>(pty.slavePath());
        ASSERT_TRUE(client->ok());
        ASSERT_TRUE(waitUntil([&] { return connects == round; })) << "round " << round;
        const QByteArray hello = QByteArrayLiteral("hello ") + QByteArray::number(round);
        ASSERT_TRUE(pty.write(hello));
        EXPECT_EQ(client->receive(hello.size()), hello);
        // Bytes sent just before closing are still read before the server notices the hang-up.
        const QByteArray bye = QByteArrayLiteral("bye ") + QByteArray::number(round);
        ASSERT_TRUE(client->send(bye));
        client.reset();
        ASSERT_TRUE(waitUntil([&] { return disconnects == round; })) << "round " << round;
        EXPECT_TRUE(fromClient.endsWith(bye)) << fromClient.toStdString();
        EXPECT_EQ(pty.state(), Transport::State::Open);
        EXPECT_FALSE(pty.hasClient());
    }

    // With no client, the master reports hang-up all the time; the server must not busy-loop on it.
    const double cpu0 = threadCpuSeconds();
    QElapsedTimer wall;
    wall.start();
    test::spin(400);
    const double cpu = threadCpuSeconds() - cpu0;
    EXPECT_LT(cpu, 0.25 * static_cast<double>(wall.elapsed()) * 1e-3) << "CPU " << cpu << " s while idle";
    EXPECT_EQ(pty.state(), Transport::State::Open);
}

TEST(PseudoTerminalTest, CloseHangsUpTheClient) {
    ensureApp();
    PseudoTerminal pty;
    pty.open();
    RawClient client(pty.slavePath());
    ASSERT_TRUE(client.ok());
    ASSERT_TRUE(waitUntil([&] { return pty.hasClient(); }));
    pty.close();
    bool hungUp = false;
    client.receive(1, &hungUp);
    EXPECT_TRUE(hungUp);
}

TEST(PseudoTerminalTest, WriteBacklogIsBoundedWhenTheClientDoesNotRead) {
    ensureApp();
    PseudoTerminal pty;
    pty.setMaxWriteBacklog(64 * 1024);
    pty.open();
    RawClient client(pty.slavePath());
    ASSERT_TRUE(waitUntil([&] { return pty.hasClient(); }));
    const QByteArray block(16 * 1024, 'x');
    for (int i = 0; i < 64; ++i) {  // 1 MiB, far more than the kernel and the backlog hold
        ASSERT_TRUE(pty.write(block));
    }
    EXPECT_LE(pty.bytesToWrite(), 64 * 1024);
    EXPECT_GT(pty.droppedBytes(), 0u);
    EXPECT_EQ(pty.state(), Transport::State::Open);
}

}  // namespace
}  // namespace rimu::devices
