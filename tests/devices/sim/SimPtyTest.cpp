// SPDX-License-Identifier: Apache-2.0
// `rimu sim lab --pty` as a script uses it: two lines with the slave paths, then a jig "St" and a RIMU command are
// answered on them; SIGTERM ends it cleanly. Timeouts are generous (the machine may be busy); nothing depends on
// exact wall-clock timing.
#include "rimu/core/motion/JigCommand.hpp"
#include "rimu/core/protocol/JigProtocol.hpp"
#include "rimu/core/protocol/RimuLegacy.hpp"

#include <QCoreApplication>
#include <QProcess>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <thread>
#include <vector>

namespace {

namespace motion = rimu::core::motion;
namespace proto = rimu::core::protocol;

int openRaw(const QString& path) {
    const int fd = ::open(path.toLocal8Bit().constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd >= 0) {
        termios tio{};
        ::tcgetattr(fd, &tio);
        ::cfmakeraw(&tio);
        ::tcsetattr(fd, TCSANOW, &tio);
    }
    return fd;
}

bool writeAll(int fd, const std::vector<uint8_t>& bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n > 0) {
            done += static_cast<size_t>(n);
        } else if (n < 0 && errno != EAGAIN && errno != EINTR) {
            return false;
        }
    }
    return true;
}

// Reads from `fd` until `want` bytes have arrived or `timeoutS` has passed.
std::vector<uint8_t> readFor(int fd, size_t want, double timeoutS) {
    std::vector<uint8_t> got;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutS);
    while (got.size() < want && std::chrono::steady_clock::now() < end) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, 50) > 0 && (p.revents & POLLIN) != 0) {
            uint8_t buf[4096];
            const ssize_t n = ::read(fd, buf, sizeof buf);
            if (n > 0) {
                got.insert(got.end(), buf, buf + n);
            }
        }
    }
    return got;
}

TEST(SimPty, LabServesTheJigAndTheRimu) {
    int argc = 1;
    char name[] = "SimPtyTest";
    char* argv[] = {name, nullptr};
    QCoreApplication app(argc, argv);
    QProcess sim;
    sim.start(QStringLiteral(RIMU_CLI), {QStringLiteral("sim"), QStringLiteral("lab"), QStringLiteral("--pty"),
                                         QStringLiteral("--seed"), QStringLiteral("4")});
    ASSERT_TRUE(sim.waitForStarted(10000));
    QByteArray out;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (out.count('\n') < 2 && std::chrono::steady_clock::now() < deadline) {
        sim.waitForReadyRead(200);
        out.append(sim.readAllStandardOutput());
    }
    const QList<QByteArray> lines = out.trimmed().split('\n');
    ASSERT_EQ(lines.size(), 2) << out.toStdString();
    ASSERT_TRUE(lines[0].startsWith("jig: /dev/")) << lines[0].toStdString();
    ASSERT_TRUE(lines[1].startsWith("rimu: /dev/")) << lines[1].toStdString();
    const QString jigPath = QString::fromLocal8Bit(lines[0].mid(5));
    const QString rimuPath = QString::fromLocal8Bit(lines[1].mid(6));

    const int jig = openRaw(jigPath);
    const int rimu = openRaw(rimuPath);
    ASSERT_GE(jig, 0);
    ASSERT_GE(rimu, 0);
    // Opening the jig's port resets the Arduino (1 s boot); the lab's host waits 3 s, we wait 2.
    std::this_thread::sleep_for(std::chrono::seconds(2));

    const std::vector<motion::JigCommand> commands = {motion::JigCommand::wait(300)};
    std::vector<uint8_t> seq(proto::jigSequenceBytes(1));
    ASSERT_TRUE(proto::encodeJigSequence(commands.data(), 1, seq.data(), static_cast<uint16_t>(seq.size())).ok());
    std::vector<uint8_t> cmd(proto::kRimuCommandBytes);
    ASSERT_TRUE(proto::encodeRimuCommand(proto::RimuCommand{0xA2, 1}, cmd.data()));
    ASSERT_TRUE(writeAll(jig, seq));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ASSERT_TRUE(writeAll(rimu, cmd));
    ASSERT_TRUE(writeAll(jig, {'S', 't'}));

    const std::vector<uint8_t> replies = readFor(jig, 2, 20.0);
    EXPECT_EQ(std::string(replies.begin(), replies.end()), "SE");
    // 0xA2: 500 Hz, 18 bytes, 1 s.
    const std::vector<uint8_t> stream = readFor(rimu, 500 * 18, 30.0);
    EXPECT_EQ(stream.size(), 500U * 18U);
    proto::RimuStreamDecoder decoder(0xA2);
    size_t samples = 0;
    decoder.feed(stream.data(), stream.size(), [&](const proto::RimuStreamItem& item) {
        samples += item.kind == proto::RimuStreamItemKind::Sample ? 1U : 0U;
    });
    decoder.finish();
    proto::RimuStreamItem item;
    while (decoder.next(item)) {
        samples += item.kind == proto::RimuStreamItemKind::Sample ? 1U : 0U;
    }
    EXPECT_EQ(samples, 500U);
    EXPECT_EQ(decoder.counters().implausiblePackets, 0U);
    // Nothing more after the stream's end.
    EXPECT_TRUE(readFor(rimu, 1, 0.5).empty());
    ::close(jig);
    ::close(rimu);

    ::kill(static_cast<pid_t>(sim.processId()), SIGTERM);
    ASSERT_TRUE(sim.waitForFinished(20000));
    EXPECT_EQ(sim.exitStatus(), QProcess::NormalExit);
    EXPECT_EQ(sim.exitCode(), 0) << sim.readAllStandardError().toStdString();
}

}  // namespace
