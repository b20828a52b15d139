// SPDX-License-Identifier: Apache-2.0
// The host firmware served on a real pseudo-terminal (PtyRunner, as rimu-firmware-host does) and read by the app's
// DeviceLink through SerialTransport with the legacy stream decoder: the 5-byte command goes down the link, fs·T
// samples come back without a slip. Then the framed handshake over the same kind of link. Simulated time runs at 4×
// real time; the waits are generous bounds, nothing depends on their tightness.
#include "FirmwareTestSupport.hpp"
#include "board/host/PtyRunner.hpp"
#include "devices/link/DeviceLink.hpp"
#include "devices/link/SerialTransport.hpp"

#include <QCoreApplication>

#include <gtest/gtest.h>

namespace rimu::firmware::test {
namespace {

void ensureApp() {
    if (QCoreApplication::instance() == nullptr) {
        static int argc = 1;
        static char name[] = "rimu_firmware_pty_test";
        static char* argv[] = {name, nullptr};
        static auto* app = new QCoreApplication(argc, argv);
        static_cast<void>(app);
    }
}

devices::TransportFactory serialAt(const QString& path) {
    return [path]() -> std::unique_ptr<devices::Transport> {
        return std::make_unique<devices::SerialTransport>(devices::SerialSettings::rimu(path));
    };
}

TEST(RimuFirmwarePtyTest, LegacyStreamThroughDeviceLink) {
    ensureApp();
    host::HostFirmware firmware(host::HostBoardParams(), RimuAppConfig(), movingJig);
    firmware.powerUp();
    host::PtyRunner runner(firmware, 4.0);
    ASSERT_TRUE(runner.start()) << runner.errorString().toStdString();
    devices::DeviceLink link(serialAt(runner.path()),
                             [] { return std::make_unique<devices::RimuLegacyStreamDecoder>(0xA5); });
    link.start();
    ASSERT_TRUE(link.waitForState({devices::LinkState::Connected, devices::LinkState::Failed}, 15000));
    ASSERT_EQ(link.state(), devices::LinkState::Connected) << link.message().toStdString();

    std::uint8_t c[5];
    proto::encodeRimuCommand(proto::RimuCommand{0xA5, 3}, c);
    link.write(QByteArray(reinterpret_cast<const char*>(c), 5));
    std::size_t samples = 0;
    std::size_t slips = 0;
    std::uint64_t bytes = 0;
    auto take = [&] {
        for (devices::LinkBatch& batch : link.takeBatches()) {
            bytes += batch.byteCount;
            if (const auto* items = batch.itemsAs<devices::RimuLegacyItem>()) {
                for (const devices::RimuLegacyItem& i : *items) {
                    if (i.item.kind == proto::RimuStreamItemKind::Sample) {
                        ++samples;
                    } else {
                        ++slips;
                    }
                }
            }
        }
        return samples >= 300;
    };
    EXPECT_TRUE(link.waitFor(take, 30000)) << "samples " << samples;
    // Nothing after the stream.
    link.waitFor([] { return false; }, 600);
    take();
    EXPECT_EQ(samples, 300u);
    EXPECT_EQ(slips, 0u);
    EXPECT_EQ(bytes, 300u * 44u);
    EXPECT_EQ(firmware.app().stats().packets, 300u);
    link.stop();
    runner.stop();
}

TEST(RimuFirmwarePtyTest, FramedHandshakeThroughDeviceLink) {
    ensureApp();
    host::HostFirmware firmware;
    firmware.powerUp();
    host::PtyRunner runner(firmware, 1.0);
    ASSERT_TRUE(runner.start());
    devices::DeviceLink link(serialAt(runner.path()));
    link.start();
    ASSERT_TRUE(link.waitForState({devices::LinkState::Connected, devices::LinkState::Failed}, 15000));
    ASSERT_EQ(link.state(), devices::LinkState::Connected);
    proto::FramedHandshake hs;
    std::uint8_t hello[32];
    const std::uint16_t n = hs.start(0, 0x0777, hello, sizeof hello);
    link.write(QByteArray(reinterpret_cast<const char*>(hello), n));
    proto::FramedDecoder decoder;
    EXPECT_TRUE(link.waitFor(
        [&] {
            for (devices::LinkBatch& batch : link.takeBatches()) {
                for (const devices::RxChunk& chunk : batch.chunks) {
                    decoder.feed(reinterpret_cast<const std::uint8_t*>(chunk.bytes.constData()),
                                 static_cast<std::size_t>(chunk.bytes.size()),
                                 [&](const proto::FramedFrame& f) { hs.onFrame(f); });
                }
            }
            return hs.state() == proto::FramedHandshakeState::Framed;
        },
        15000));
    EXPECT_TRUE(hs.schemaMatches());
    EXPECT_EQ(hs.reply().deviceKind, static_cast<std::uint8_t>(proto::FramedDeviceKind::Rimu));
    link.stop();
    runner.stop();
}

}  // namespace
}  // namespace rimu::firmware::test
