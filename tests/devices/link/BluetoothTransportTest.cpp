// SPDX-License-Identifier: Apache-2.0
// Bluetooth SPP without a usable adapter (as on the CI machines): every path must fail quickly with a clear message
// and never hang. On a machine with an adapter the same calls must still end within their bounds.
#include "LinkTestSupport.hpp"
#include "devices/link/BluetoothTransport.hpp"
#include "devices/link/DeviceLink.hpp"
#include "devices/link/PortSpec.hpp"

#include <QElapsedTimer>

#include <gtest/gtest.h>

namespace rimu::devices {
namespace {

using test::ensureApp;
using test::waitUntil;

constexpr int kDiscoveryMs = 3000;
constexpr int kConnectMs = 3000;
// Everything must be over well within this, adapter or not (discovery + connect bounds + slack).
constexpr int kBoundMs = kDiscoveryMs + kConnectMs + 5000;

bool hasAdapter() { return bluetoothUnavailableReason().isEmpty(); }

BluetoothSettings settingsFor(const char* port) {
    BluetoothSettings s;
    s.target = parsePortSpec(QString::fromUtf8(port)).bluetooth;
    s.discoveryTimeoutMs = kDiscoveryMs;
    s.connectTimeoutMs = kConnectMs;
    return s;
}

TEST(BluetoothTransportTest, UnavailableReasonIsQuickAndClear) {
    ensureApp();
    QElapsedTimer clock;
    clock.start();
    const QString reason = bluetoothUnavailableReason();
    EXPECT_LT(clock.elapsed(), kBoundMs);
    if (!reason.isEmpty()) {
        EXPECT_TRUE(reason.contains(QStringLiteral("Bluetooth"))) << reason.toStdString();
    }
}

TEST(BluetoothTransportTest, OpenByNameFailsWithinBoundNamingTheDevice) {
    ensureApp();
    BluetoothTransport transport(settingsFor("bt:RIMU_NOT_HERE_7F3A"));
    EXPECT_EQ(transport.name(), QStringLiteral("bt:RIMU_NOT_HERE_7F3A"));
    QElapsedTimer clock;
    clock.start();
    transport.open();
    ASSERT_TRUE(waitUntil([&] { return transport.state() == Transport::State::Failed; }, kBoundMs))
        << "state " << static_cast<int>(transport.state());
    EXPECT_LT(clock.elapsed(), kBoundMs);
    const QString error = transport.errorString();
    EXPECT_TRUE(error.contains(QStringLiteral("bt:RIMU_NOT_HERE_7F3A"))) << error.toStdString();
    if (!hasAdapter()) {
        EXPECT_TRUE(error.contains(QStringLiteral("no Bluetooth adapter"))) << error.toStdString();
    }
    EXPECT_FALSE(transport.write(QByteArrayLiteral("x")));
    EXPECT_TRUE(transport.readAll().isEmpty());
    transport.close();
    EXPECT_EQ(transport.state(), Transport::State::Closed);
}

TEST(BluetoothTransportTest, OpenByAddressAndChannelFailsWithinBound) {
    ensureApp();
    // A locally administered address that no real device has.
    BluetoothTransport transport(settingsFor("bt:02:00:00:C0:FF:EE#1"));
    transport.open();
    ASSERT_TRUE(waitUntil([&] { return transport.state() == Transport::State::Failed; }, kBoundMs));
    EXPECT_TRUE(transport.errorString().contains(QStringLiteral("bt:02:00:00:C0:FF:EE#1")))
        << transport.errorString().toStdString();
}

TEST(BluetoothTransportTest, DiscoveryEndsWithinBound) {
    ensureApp();
    BluetoothDiscovery discovery;
    bool finished = false;
    QString failure;
    QObject::connect(&discovery, &BluetoothDiscovery::finished, [&] { finished = true; });
    QObject::connect(&discovery, &BluetoothDiscovery::failed, [&](const QString& m) { failure = m; });
    discovery.start(kDiscoveryMs, QStringLiteral("RIMU"));
    EXPECT_TRUE(discovery.isActive());  // results always come later, from the event loop
    ASSERT_TRUE(waitUntil([&] { return finished || !failure.isEmpty(); }, kBoundMs));
    EXPECT_FALSE(discovery.isActive());
    if (!hasAdapter()) {
        EXPECT_FALSE(finished);
        EXPECT_TRUE(failure.contains(QStringLiteral("Bluetooth"))) << failure.toStdString();
    }
}

TEST(BluetoothTransportTest, DeviceLinkOverBluetoothFailsAndCanBeDestroyed) {
    ensureApp();
    const BluetoothSettings settings = settingsFor("bt:RIMU");
    QElapsedTimer clock;
    clock.start();
    {
        DeviceLink link([settings] { return std::make_unique<BluetoothTransport>(settings); });
        link.start();
        ASSERT_TRUE(link.waitForState({LinkState::Failed, LinkState::Connected}, kBoundMs));
        if (!hasAdapter()) {
            EXPECT_EQ(link.state(), LinkState::Failed);
            EXPECT_TRUE(link.message().contains(QStringLiteral("bt:RIMU"))) << link.message().toStdString();
            EXPECT_TRUE(link.message().contains(QStringLiteral("Bluetooth"))) << link.message().toStdString();
            EXPECT_EQ(link.portName(), QStringLiteral("bt:RIMU"));
        }
    }
    EXPECT_LT(clock.elapsed(), kBoundMs);
}

TEST(BluetoothTransportTest, LinkDestroyedWhileSearchingDoesNotHang) {
    ensureApp();
    QElapsedTimer clock;
    clock.start();
    {
        BluetoothSettings settings = settingsFor("bt:RIMU");
        settings.discoveryTimeoutMs = 60000;  // the destructor must not wait for it
        DeviceLink link([settings] { return std::make_unique<BluetoothTransport>(settings); });
        link.start();
    }
    EXPECT_LT(clock.elapsed(), 10000);
}

}  // namespace
}  // namespace rimu::devices
