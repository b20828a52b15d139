// SPDX-License-Identifier: Apache-2.0
// The `rimu` port syntax: tty paths, bt:NAME, bt:ADDRESS, the #CHANNEL suffix, and malformed arguments.
#include "devices/link/PortSpec.hpp"
#include "engine/Errors.hpp"

#include <gtest/gtest.h>

namespace rimu::devices {
namespace {

PortSpec parse(const char* text) { return parsePortSpec(QString::fromUtf8(text)); }

TEST(PortSpecTest, PathsAndNamesAreSerialPorts) {
    for (const char* text : {"/dev/ttyUSB0", "/dev/pts/7", "/dev/rfcomm0", "ttyACM1",
                             "/dev/serial/by-id/usb-Arduino_Mega-if00", "COM16"}) {
        const PortSpec spec = parse(text);
        EXPECT_EQ(spec.kind, PortSpec::Kind::Serial) << text;
        EXPECT_EQ(spec.serialPath, QString::fromUtf8(text));
        EXPECT_EQ(spec.text, QString::fromUtf8(text));
    }
    EXPECT_EQ(parse("  /dev/ttyUSB0 ").serialPath, QStringLiteral("/dev/ttyUSB0"));
}

TEST(PortSpecTest, BluetoothByName) {
    const PortSpec rimu = parse("bt:RIMU");
    ASSERT_EQ(rimu.kind, PortSpec::Kind::Bluetooth);
    EXPECT_EQ(rimu.bluetooth.name, QStringLiteral("RIMU"));
    EXPECT_TRUE(rimu.bluetooth.address.isNull());
    EXPECT_EQ(rimu.bluetooth.channel, 0);
    EXPECT_EQ(rimu.bluetooth.toString(), QStringLiteral("bt:RIMU"));

    EXPECT_EQ(parse("bt:RIMU2").bluetooth.name, QStringLiteral("RIMU2"));
    EXPECT_EQ(parse("BT:RIMU").bluetooth.name, QStringLiteral("RIMU"));        // prefix in any case
    EXPECT_EQ(parse("bt:My RIMU").bluetooth.name, QStringLiteral("My RIMU"));  // names may have spaces
    // Not an address: too many letters for hex pairs, so it is a name.
    EXPECT_EQ(parse("bt:RIMU:1").bluetooth.name, QStringLiteral("RIMU:1"));
}

TEST(PortSpecTest, BluetoothByAddress) {
    const PortSpec spec = parse("bt:00:1A:7d:DA:71:13");
    ASSERT_EQ(spec.kind, PortSpec::Kind::Bluetooth);
    EXPECT_TRUE(spec.bluetooth.name.isEmpty());
    ASSERT_FALSE(spec.bluetooth.address.isNull());
    EXPECT_EQ(spec.bluetooth.address.toUInt64(), 0x001A7DDA7113ull);
    EXPECT_EQ(spec.bluetooth.toString(), QStringLiteral("bt:00:1A:7D:DA:71:13"));
}

TEST(PortSpecTest, ChannelSuffix) {
    const PortSpec byName = parse("bt:RIMU#1");
    EXPECT_EQ(byName.bluetooth.name, QStringLiteral("RIMU"));
    EXPECT_EQ(byName.bluetooth.channel, 1);
    EXPECT_EQ(byName.bluetooth.toString(), QStringLiteral("bt:RIMU#1"));
    const PortSpec byAddress = parse("bt:AA:BB:CC:DD:EE:FF#30");
    EXPECT_EQ(byAddress.bluetooth.address.toUInt64(), 0xAABBCCDDEEFFull);
    EXPECT_EQ(byAddress.bluetooth.channel, 30);
}

TEST(PortSpecTest, MalformedArgumentsAreInputErrorsNamingThem) {
    struct Case {
        const char* text;
        const char* mentions;
    };
    for (const Case& c : {Case{"", "empty"}, Case{"   ", "empty"}, Case{"bt:", "bt:"}, Case{"bt:#1", "bt:#1"},
                          Case{"bt:AA:BB:CC", "AA:BB:CC"}, Case{"bt:AA:BB:CC:DD:EE:FF:00", "AA:BB:CC:DD:EE:FF:00"},
                          Case{"bt:RIMU#0", "bt:RIMU#0"}, Case{"bt:RIMU#31", "31"}, Case{"bt:RIMU#x", "bt:RIMU#x"}}) {
        try {
            parse(c.text);
            ADD_FAILURE() << "accepted '" << c.text << "'";
        } catch (const engine::InputError& e) {
            EXPECT_NE(std::string(e.what()).find(c.mentions), std::string::npos) << c.text << ": " << e.what();
        }
        PortSpec unused;
        QString error;
        EXPECT_FALSE(tryParsePortSpec(QString::fromUtf8(c.text), &unused, &error)) << c.text;
        EXPECT_FALSE(error.isEmpty());
    }
}

TEST(PortSpecTest, FactoryMakesTheMatchingTransport) {
    const TransportFactory serial = transportFactoryFor(parse("/dev/ttyUSB3"), SerialSettings::jig(QString()));
    const std::unique_ptr<Transport> tty = serial();
    auto* s = dynamic_cast<SerialTransport*>(tty.get());
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->settings().portName, QStringLiteral("/dev/ttyUSB3"));
    EXPECT_EQ(s->settings().baudRate, 57600);  // the template's settings are kept
    EXPECT_EQ(s->settings().resetWaitMs, 3000);

    const std::unique_ptr<Transport> bt = transportFactoryFor(parse("bt:RIMU2#1"), SerialSettings())();
    ASSERT_NE(dynamic_cast<BluetoothTransport*>(bt.get()), nullptr);
    EXPECT_EQ(bt->name(), QStringLiteral("bt:RIMU2#1"));
}

TEST(PortSpecTest, PresetSettingsMatchTheReferenceHardware) {
    const SerialSettings jig = SerialSettings::jig(QStringLiteral("/dev/ttyACM0"));
    EXPECT_EQ(jig.baudRate, 57600);
    EXPECT_EQ(jig.dataBits, QSerialPort::Data8);
    EXPECT_EQ(jig.parity, QSerialPort::NoParity);
    EXPECT_EQ(jig.stopBits, QSerialPort::OneStop);
    EXPECT_EQ(jig.resetWaitMs, 3000);
    const SerialSettings rimu = SerialSettings::rimu(QStringLiteral("/dev/ttyUSB0"));
    EXPECT_EQ(rimu.baudRate, 230400);
    EXPECT_EQ(rimu.resetWaitMs, 0);
}

}  // namespace
}  // namespace rimu::devices
