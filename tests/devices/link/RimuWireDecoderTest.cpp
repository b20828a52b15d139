// SPDX-License-Identifier: Apache-2.0
// The RIMU decoder stage of both protocols: framed sample frames of one instant become one sample with the device
// time, a lost frame is a gap (the sample keeps the frames that came), garbage is a resync, other frames pass
// through; after the host's switch the same stage decodes the legacy stream. Frames come from core's encoder, the
// known answers are the values put in.
#include "devices/link/RimuWireDecoder.hpp"

#include "rimu/core/protocol/FramedProtocol.hpp"
#include "rimu/core/protocol/RimuLegacy.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

namespace cp = rimu::core::protocol;
using rimu::devices::RimuWireDecoder;
using rimu::devices::RimuWireItem;
using rimu::devices::RimuWireItemKind;
using rimu::devices::RimuWireMode;

struct Wire {
    cp::FramedSender sender{100};
    std::vector<uint8_t> bytes;
    template <typename M>
    void add(const M& m, uint32_t us) {
        uint8_t buf[cp::kFramedMaxFrameBytes];
        const uint16_t n = sender.encode(m, us, buf, sizeof buf);
        bytes.insert(bytes.end(), buf, buf + n);
    }
    /// The frames of one 0xA5 instant: LSM, LIS, BNO raw, quaternion; values from `k`.
    void instant(int16_t k, uint32_t us, bool skipLis = false) {
        cp::RawLsm6ds33Message lsm;
        for (int i = 0; i < 3; ++i) {
            lsm.gyro[i] = static_cast<int16_t>(k + i);
            lsm.acc[i] = static_cast<int16_t>(100 + k + i);
        }
        add(lsm, us);
        cp::RawLis3mdlMessage lis;
        lis.mag[0] = static_cast<int16_t>(-k);
        if (skipLis) {
            sender = cp::FramedSender(static_cast<uint16_t>(sender.nextSequence() + 1));  // a frame lost on the link
        } else {
            add(lis, us);
        }
        cp::RawBno055Message bno;
        bno.gyro[2] = static_cast<int16_t>(7 * k);
        add(bno, us);
        cp::BnoQuaternionMessage q;
        q.quat[0] = 16384;
        add(q, us);
    }
};

std::vector<RimuWireItem> feedAll(RimuWireDecoder& d, const std::vector<uint8_t>& bytes, size_t chunk) {
    std::vector<RimuWireItem> out;
    for (size_t off = 0; off < bytes.size(); off += chunk) {
        d.feed(bytes.data() + off, std::min(chunk, bytes.size() - off), static_cast<int64_t>(off));
        if (auto items = d.takeItems()) {
            const auto& v = static_cast<rimu::devices::DecodedVector<RimuWireItem>&>(*items).items;
            out.insert(out.end(), v.begin(), v.end());
        }
    }
    return out;
}

std::vector<RimuWireItem> ofKind(const std::vector<RimuWireItem>& items, RimuWireItemKind kind) {
    std::vector<RimuWireItem> out;
    for (const auto& i : items) {
        if (i.kind == kind) {
            out.push_back(i);
        }
    }
    return out;
}

TEST(RimuWireDecoder, FramesOfOneInstantMakeOneSampleWithTheDeviceTime) {
    for (const size_t chunk : {size_t{1}, size_t{7}, size_t{4096}}) {
        Wire w;
        w.instant(1, 4'294'950'000U);  // 17.3 ms before the 32-bit µs counter wraps
        w.instant(2, 4'294'960'000U);
        w.instant(3, 2'704U);  // after the wrap: 10 ms later
        w.instant(4, 12'704U);
        RimuWireDecoder d(0xA5, rimu::devices::makeRimuWireModeSwitch(RimuWireMode::Framed));
        const auto samples = ofKind(feedAll(d, w.bytes, chunk), RimuWireItemKind::Sample);
        ASSERT_EQ(samples.size(), 4u) << "chunk " << chunk;
        EXPECT_EQ(samples[0].deviceUs, 4'294'950'000LL);
        EXPECT_EQ(samples[1].deviceUs, 4'294'960'000LL);
        EXPECT_EQ(samples[2].deviceUs, 4'294'970'000LL) << "the wrap is unwrapped";
        EXPECT_EQ(samples[3].deviceUs, 4'294'980'000LL);
        EXPECT_EQ(samples[1].sequence - samples[0].sequence, 4) << "four frames per instant";
        const cp::RimuSample& s = samples[1].sample;
        EXPECT_EQ(s.fields, cp::rimuStreamLayout(0xA5)->fields);
        EXPECT_EQ(s.lsmGyro[2], 4);
        EXPECT_EQ(s.lsmAcc[0], 102);
        EXPECT_EQ(s.lisMag[0], -2);
        EXPECT_EQ(s.bnoGyro[2], 14);
        EXPECT_EQ(s.bnoQuat[0], 16384);
        EXPECT_EQ(samples[1].sample.index, 1u);
    }
}

TEST(RimuWireDecoder, ALostFrameIsAGapAndTheInstantKeepsTheOtherFrames) {
    Wire w;
    w.instant(1, 10'000);
    w.instant(2, 20'000, true);
    w.instant(3, 30'000);
    RimuWireDecoder d(0xA5, rimu::devices::makeRimuWireModeSwitch(RimuWireMode::Framed));
    const auto items = feedAll(d, w.bytes, 5);
    const auto samples = ofKind(items, RimuWireItemKind::Sample);
    ASSERT_EQ(samples.size(), 3u);
    EXPECT_FALSE(samples[1].sample.has(cp::RimuField::LisMag));
    EXPECT_TRUE(samples[1].sample.has(cp::RimuField::BnoGyro));
    const auto gaps = ofKind(items, RimuWireItemKind::Gap);
    ASSERT_EQ(gaps.size(), 1u);
    EXPECT_EQ(gaps[0].count, 1u);
    EXPECT_EQ(d.counters().gaps, 1u);
}

TEST(RimuWireDecoder, GarbageIsAResyncAndOtherFramesPassThrough) {
    Wire w;
    w.instant(1, 10'000);
    const std::vector<uint8_t> garbage{0xB6, 0x49, 0x05, 0x90, 0x00, 0x13, 0x37, 0xFF, 0x00};
    w.bytes.insert(w.bytes.end(), garbage.begin(), garbage.end());
    cp::HeartbeatMessage h;
    h.uptimeMs = 1234;
    w.add(h, 15'000);
    w.instant(2, 20'000);
    RimuWireDecoder d(0xA5, rimu::devices::makeRimuWireModeSwitch(RimuWireMode::Framed));
    const auto items = feedAll(d, w.bytes, 3);
    EXPECT_EQ(ofKind(items, RimuWireItemKind::Sample).size(), 2u);
    const auto resyncs = ofKind(items, RimuWireItemKind::Resync);
    ASSERT_EQ(resyncs.size(), 1u);
    EXPECT_EQ(resyncs[0].count, garbage.size());
    const auto frames = ofKind(items, RimuWireItemKind::Frame);
    ASSERT_EQ(frames.size(), 1u);
    cp::HeartbeatMessage back;
    ASSERT_TRUE(frames[0].frame.decode(back));
    EXPECT_EQ(back.uptimeMs, 1234u);
}

TEST(RimuWireDecoder, TheHostsSwitchMakesItDecodeTheLegacyStream) {
    const auto mode = rimu::devices::makeRimuWireModeSwitch(RimuWireMode::Framed);
    RimuWireDecoder d(0xA5, mode);
    Wire w;
    w.instant(1, 10'000);
    EXPECT_EQ(ofKind(feedAll(d, w.bytes, 16), RimuWireItemKind::Sample).size(), 1u);

    mode->store(RimuWireMode::Legacy);
    cp::RimuStreamEncoder enc;
    ASSERT_TRUE(enc.reset(0xA5));
    std::vector<uint8_t> legacy;
    for (int k = 0; k < 20; ++k) {
        cp::RimuSample s;
        s.lsmAcc[2] = 4098;  // 1 g: plausible packets
        s.bnoAcc[2] = 981;
        s.bnoQuat[0] = 16384;
        s.lsmGyro[0] = static_cast<int16_t>(k);
        uint8_t buf[cp::kRimuMaxPacketBytes];
        const uint8_t n = enc.encode(s, buf, sizeof buf);
        legacy.insert(legacy.end(), buf, buf + n);
    }
    const auto samples = ofKind(feedAll(d, legacy, 50), RimuWireItemKind::Sample);
    ASSERT_GE(samples.size(), 15u);  // the decoder may hold back the last packets until it is sure of the alignment
    EXPECT_EQ(samples[3].sample.lsmGyro[0], 3);
    EXPECT_EQ(samples[3].deviceUs, -1) << "legacy packets have no device time";
    EXPECT_GE(d.counters().frames, 4u + 15u) << "counters add up across the switch";
}

}  // namespace
