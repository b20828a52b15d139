// SPDX-License-Identifier: Apache-2.0
// SerialTransport on a pseudo-terminal (a loopback for a real tty): open errors naming the port, both directions,
// the Arduino reset wait dropping boot output, and the far end vanishing with the bytes before it kept.
#include "LinkTestSupport.hpp"
#include "devices/link/PseudoTerminal.hpp"
#include "devices/link/SerialTransport.hpp"

#include <QCoreApplication>

#include <gtest/gtest.h>

namespace rimu::devices {
namespace {

using test::ensureApp;
using test::waitUntil;

SerialSettings settingsFor(const QString& path, int resetWaitMs = 0) {
    SerialSettings s = SerialSettings::rimu(path);
    s.resetWaitMs = resetWaitMs;
    return s;
}

TEST(SerialTransportTest, MissingPortFailsNamingIt) {
    ensureApp();
    const QString path = QStringLiteral("/dev/ttyRIMU_missing_%1").arg(QCoreApplication::applicationPid());
    SerialTransport transport(settingsFor(path));
    transport.open();
    ASSERT_EQ(transport.state(), Transport::State::Failed);
    EXPECT_TRUE(transport.errorString().contains(path)) << transport.errorString().toStdString();
    EXPECT_FALSE(transport.write(QByteArrayLiteral("x")));
    // It can be tried again (and fails again the same way).
    transport.open();
    EXPECT_EQ(transport.state(), Transport::State::Failed);
    transport.close();
    EXPECT_EQ(transport.state(), Transport::State::Closed);
    EXPECT_TRUE(transport.errorString().isEmpty());
}

TEST(SerialTransportTest, EmptyPortNameFails) {
    ensureApp();
    SerialTransport transport(settingsFor(QString()));
    transport.open();
    EXPECT_EQ(transport.state(), Transport::State::Failed);
    EXPECT_FALSE(transport.errorString().isEmpty());
}

TEST(SerialTransportTest, DiscoveryListsRealPortsSorted) {
    ensureApp();
    const std::vector<SerialPortEntry> ports = availableSerialPorts();
    for (std::size_t i = 0; i < ports.size(); ++i) {
        EXPECT_TRUE(ports[i].systemLocation.startsWith(QStringLiteral("/dev/")))
            << ports[i].systemLocation.toStdString();
        EXPECT_FALSE(ports[i].name.isEmpty());
        EXPECT_EQ(ports[i].looksLikeArduino(),
                  ports[i].vendorId &&
                      (*ports[i].vendorId == 0x2341 || *ports[i].vendorId == 0x2A03 || *ports[i].vendorId == 0x1A86));
        if (i > 0) {
            EXPECT_LE(ports[i - 1].systemLocation, ports[i].systemLocation);
        }
    }
    SerialPortEntry mega;
    mega.vendorId = 0x2341;
    mega.productId = 0x0042;  // Arduino Mega 2560 R3, the jig's board
    EXPECT_TRUE(mega.looksLikeArduino());
    SerialPortEntry ftdi;
    ftdi.vendorId = 0x0403;
    EXPECT_FALSE(ftdi.looksLikeArduino());
    EXPECT_FALSE(SerialPortEntry().looksLikeArduino());
}

TEST(SerialTransportTest, LoopbackBothDirections) {
    ensureApp();
    PseudoTerminal far;
    far.open();
    QByteArray atFar;
    QObject::connect(&far, &Transport::readyRead, [&] { atFar += far.readAll(); });
    SerialTransport transport(settingsFor(far.slavePath()));
    QByteArray atNear;
    QObject::connect(&transport, &Transport::readyRead, [&] { atNear += transport.readAll(); });
    qint64 written = 0;
    QObject::connect(&transport, &Transport::bytesWritten, [&](qint64 n) { written += n; });
    transport.open();
    ASSERT_EQ(transport.state(), Transport::State::Open) << transport.errorString().toStdString();
    ASSERT_TRUE(waitUntil([&] { return far.hasClient(); }));

    const QByteArray down = test::pattern(5000, 1);
    ASSERT_TRUE(transport.write(down));
    ASSERT_TRUE(waitUntil([&] { return atFar.size() >= down.size(); }));
    EXPECT_EQ(atFar, down);
    EXPECT_TRUE(waitUntil([&] { return written == down.size(); }));
    EXPECT_EQ(transport.bytesToWrite(), 0);

    const QByteArray up = test::pattern(5000, 2);
    ASSERT_TRUE(far.write(up));
    ASSERT_TRUE(waitUntil([&] { return atNear.size() >= up.size(); }));
    EXPECT_EQ(atNear, up);

    transport.close();
    EXPECT_EQ(transport.state(), Transport::State::Closed);
    EXPECT_TRUE(waitUntil([&] { return !far.hasClient(); }));
}

TEST(SerialTransportTest, ResetWaitDropsBootOutput) {
    ensureApp();
    PseudoTerminal far;
    far.open();
    SerialTransport transport(settingsFor(far.slavePath(), 2000));
    QByteArray atNear;
    QObject::connect(&transport, &Transport::readyRead, [&] { atNear += transport.readAll(); });
    transport.open();
    EXPECT_EQ(transport.state(), Transport::State::Opening);
    ASSERT_TRUE(waitUntil([&] { return far.hasClient(); }));
    // Nothing here runs the event loop, so the reset wait cannot have ended between this check and the write.
    ASSERT_EQ(transport.state(), Transport::State::Opening) << "the machine is too slow for this test's wait";
    ASSERT_TRUE(far.write(QByteArrayLiteral("boot loader noise")));
    EXPECT_FALSE(transport.write(QByteArrayLiteral("too early")));  // not open yet

    ASSERT_TRUE(waitUntil([&] { return transport.state() == Transport::State::Open; }));
    ASSERT_TRUE(far.write(QByteArrayLiteral("protocol")));
    ASSERT_TRUE(waitUntil([&] { return atNear.size() >= 8; }));
    test::spin(50);
    EXPECT_EQ(atNear, QByteArrayLiteral("protocol"));
}

TEST(SerialTransportTest, FarEndVanishingIsALossThatKeepsTheBytes) {
    ensureApp();
    auto far = std::make_unique<PseudoTerminal>();
    far->open();
    const QString path = far->slavePath();
    SerialTransport transport(settingsFor(path));
    bool ready = false;
    QObject::connect(&transport, &Transport::readyRead, [&] { ready = true; });  // deliberately not reading
    transport.open();
    ASSERT_EQ(transport.state(), Transport::State::Open);
    ASSERT_TRUE(waitUntil([&] { return far->hasClient(); }));
    ASSERT_TRUE(far->write(QByteArrayLiteral("last words")));
    ASSERT_TRUE(waitUntil([&] { return ready; }));
    far.reset();  // the device disappears (as a pulled USB adapter's tty does)

    ASSERT_TRUE(waitUntil([&] { return transport.state() == Transport::State::Failed; }));
    EXPECT_TRUE(transport.errorString().contains(path)) << transport.errorString().toStdString();
    EXPECT_EQ(transport.readAll(), QByteArrayLiteral("last words"));
    EXPECT_FALSE(transport.write(QByteArrayLiteral("x")));
}

}  // namespace
}  // namespace rimu::devices
