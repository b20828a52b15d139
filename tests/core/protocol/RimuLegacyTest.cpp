// SPDX-License-Identifier: Apache-2.0
// RIMU legacy protocol: the 5-byte command (known answers from the spec and the stored runs), the BNO status reply,
// the packet table of §2.2, plausibility checks, and the stream decoder: clean streams split anywhere, one byte
// dropped or inserted anywhere in a packet, glitches, garbage, the end of a stream, and the stored lab recordings
// re-encoded as the RIMU sent them.

#include "Datasets.hpp"
#include "MatReader.hpp"

#include "rimu/core/protocol/RimuLegacy.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace {

namespace protocol = rimu::core::protocol;
using protocol::RimuField;
using protocol::RimuPacket;
using protocol::RimuSample;
using protocol::RimuStreamDecoder;
using protocol::RimuStreamItem;
using protocol::RimuStreamItemKind;

using Bytes = std::vector<uint8_t>;

// ---------------------------------------------------------------------------------------------------------------
// Command and status
// ---------------------------------------------------------------------------------------------------------------

Bytes command(uint8_t action, uint16_t seconds) {
    Bytes out(5);
    EXPECT_TRUE(protocol::encodeRimuCommand({action, seconds}, out.data()));
    return out;
}

TEST(RimuCommand, KnownAnswersOfTheSpec) {
    EXPECT_EQ(command(0xA5, 75), (Bytes{83, 172, 165, 0, 75}));
    EXPECT_EQ(command(0xA5, 400), (Bytes{83, 172, 165, 1, 145}));
    EXPECT_EQ(command(0xB0, 0), (Bytes{83, 172, 176, 0, 0}));    // BNO_status.m
    EXPECT_EQ(command(0xA5, 255), (Bytes{83, 172, 165, 1, 0}));  // base 255, not 256
    EXPECT_EQ(command(0xA5, 65279), (Bytes{83, 172, 165, 255, 254}));
    uint8_t out[5] = {1, 2, 3, 4, 5};
    EXPECT_FALSE(protocol::encodeRimuCommand({0xA5, 65280}, out));
    EXPECT_EQ(out[0], 1);  // nothing written
}

TEST(RimuCommand, StoredRunsByteExact) {
    for (const char* file :
         {"slow_range_data.mat", "giro_test_filt2.mat", "yaw_comp_data.mat", "pitch_comp_data.mat"}) {
        RIMU_REQUIRE_DATASET(path, std::string("rimu/") + file);
        rimu::test::MatReader mat(path);
        const auto msg = mat.numeric("msg");
        const auto action = mat.numeric("ACTION");
        const auto seconds = mat.numeric("time_sample");
        ASSERT_TRUE(msg && action && seconds) << file;
        Bytes stored;
        for (double v : msg->data) {
            stored.push_back(uint8_t(v));
        }
        EXPECT_EQ(command(uint8_t(action->data[0]), uint16_t(seconds->data[0])), stored) << file;
    }
}

TEST(RimuCommand, DecodeRoundTripAndParser) {
    for (uint32_t t = 0; t <= protocol::kRimuMaxDurationS; t += 97) {
        const Bytes b = command(0xA7, uint16_t(t));
        protocol::RimuCommand c;
        ASSERT_TRUE(protocol::decodeRimuCommand(b.data(), c));
        ASSERT_EQ(c.durationS, t);
        ASSERT_EQ(c.action, 0xA7);
    }
    const Bytes bad = {0x53, 0xAB, 0xA5, 0, 1};
    protocol::RimuCommand c;
    EXPECT_FALSE(protocol::decodeRimuCommand(bad.data(), c));

    // Device side: junk, a doubled 0x53, then the bytes one at a time (the scripts pause 0.1 s between them).
    protocol::RimuCommandParser p;
    const Bytes stream = {0x00, 0xAC, 0x53, 0x53, 0xAC, 0xA5, 0x01, 0x91, 0x53, 0x01, 0x53, 0xAC, 0x99, 0, 0};
    std::vector<protocol::RimuCommandEvent> events;
    std::vector<protocol::RimuCommand> commands;
    for (uint8_t b : stream) {
        events.push_back(p.push(b));
        if (events.back() == protocol::RimuCommandEvent::Command) {
            commands.push_back(p.command());
        }
    }
    EXPECT_EQ(events[0], protocol::RimuCommandEvent::HeaderError);
    EXPECT_EQ(events[1], protocol::RimuCommandEvent::HeaderError);
    EXPECT_EQ(events[9], protocol::RimuCommandEvent::HeaderError);  // 0x53 0x01
    ASSERT_EQ(commands.size(), 2u);
    EXPECT_EQ(commands[0].action, 0xA5);
    EXPECT_EQ(commands[0].durationS, 400);
    EXPECT_EQ(commands[1].action, 0x99);
    EXPECT_FALSE(p.commandKnown());
    EXPECT_TRUE(protocol::isKnownRimuAction(0xA5));
    EXPECT_TRUE(protocol::isKnownRimuAction(0xEE));
    EXPECT_FALSE(protocol::isKnownRimuAction(0xAB));
    EXPECT_FALSE(protocol::isKnownRimuAction(0x00));
}

TEST(BnoStatus, EncodeDecodeAndFields) {
    protocol::BnoStatus s;
    s.calibStat = 0xE4;  // sys 3, gyro 2, acc 1, mag 0
    s.selfTest = 0x0F;
    s.sysStatus = uint8_t(protocol::BnoSystemStatus::FusionRunning);
    s.sysClkStatus = 1;
    uint8_t out[protocol::kBnoStatusBytes];
    protocol::encodeBnoStatus(s, out);
    EXPECT_EQ(Bytes(out, out + 7), (Bytes{0x53, 0xCA, 0xB0, 0xE4, 0x0F, 5, 1}));
    protocol::BnoStatus d;
    ASSERT_TRUE(protocol::decodeBnoStatus(out, d));
    EXPECT_EQ(d.sysCalibration(), 3);
    EXPECT_EQ(d.gyroCalibration(), 2);
    EXPECT_EQ(d.accCalibration(), 1);
    EXPECT_EQ(d.magCalibration(), 0);
    EXPECT_EQ(d.echo, 0xB0);
    EXPECT_EQ(d.sysStatus, 5);
    out[1] = 0xC1;
    EXPECT_FALSE(protocol::decodeBnoStatus(out, d));
}

// ---------------------------------------------------------------------------------------------------------------
// Layouts
// ---------------------------------------------------------------------------------------------------------------

const uint8_t kStreamingActions[] = {0xA0, 0xA1, 0xA2, 0xA3, 0xA4, 0xA5, 0xA6, 0xA7, 0xA8, 0xA9, 0xAA, 0xC0, 0xC1};

TEST(RimuLayout, TableOfSection22) {
    struct Expect {
        uint8_t action;
        uint8_t cycleBytes;
        uint8_t cycleLength;
    };
    for (Expect e :
         {Expect{0xA0, 12, 1}, Expect{0xA1, 6, 1}, Expect{0xA2, 18, 1}, Expect{0xA3, 18, 1}, Expect{0xA4, 36, 1},
          Expect{0xA5, 44, 1}, Expect{0xA6, 4 * 12 + 44, 5}, Expect{0xA7, 9 * 12 + 18, 10}, Expect{0xA8, 18, 1},
          Expect{0xA9, 44, 1}, Expect{0xAA, 40, 1}, Expect{0xC0, 38, 1}, Expect{0xC1, 38, 1}}) {
        const auto* l = protocol::rimuStreamLayout(e.action);
        ASSERT_NE(l, nullptr) << int(e.action);
        EXPECT_EQ(l->cycleBytes, e.cycleBytes) << int(e.action);
        EXPECT_EQ(l->cycleLength, e.cycleLength) << int(e.action);
        unsigned bytes = 0;
        uint16_t fields = 0;
        for (uint8_t i = 0; i < l->cycleLength; ++i) {
            const auto& p = protocol::rimuPacketLayout(l->cycle[i]);
            bytes += p.bytes;
            unsigned packetBytes = 0;
            for (uint8_t f = 0; f < p.fieldCount; ++f) {
                packetBytes += 2u * protocol::rimuFieldComponents(p.fields[f]);
                fields = uint16_t(fields | protocol::rimuFieldBit(p.fields[f]));
            }
            EXPECT_EQ(packetBytes, p.bytes);
            EXPECT_LE(p.bytes, protocol::kRimuMaxPacketBytes);
        }
        EXPECT_EQ(bytes, l->cycleBytes);
        EXPECT_EQ(fields, l->fields) << int(e.action);
    }
    EXPECT_EQ(protocol::rimuStreamLayout(0xB0), nullptr);
    EXPECT_EQ(protocol::rimuStreamLayout(0xEE), nullptr);
    EXPECT_EQ(protocol::rimuStreamLayout(0x00), nullptr);
    // A6: the 5th packet is the 44-byte one; A7: the 10th adds the LIS field.
    EXPECT_EQ(protocol::rimuStreamLayout(0xA6)->cycle[4], RimuPacket::BothRawFusion);
    EXPECT_EQ(protocol::rimuStreamLayout(0xA7)->cycle[9], RimuPacket::Imu);
    EXPECT_EQ(protocol::rimuStreamLayout(0xA7)->cycle[8], RimuPacket::LsmGyroAcc);
    // AA: no BNO mag, LSM temperature last.
    const auto& aa = protocol::rimuPacketLayout(RimuPacket::Temperature);
    EXPECT_EQ(aa.fields[aa.fieldCount - 1], RimuField::LsmTemp);
    EXPECT_EQ(protocol::rimuStreamLayout(0xAA)->fields & protocol::rimuFieldBit(RimuField::BnoMag), 0);
}

// The A5 field order, byte by byte: gyro x at 0..1, …, quaternion z at 42..43.
TEST(RimuLayout, A5ByteOffsets) {
    Bytes packet(44);
    for (size_t i = 0; i < 22; ++i) {
        packet[2 * i] = uint8_t(i + 1);
        packet[2 * i + 1] = 0;
    }
    RimuSample s;
    protocol::decodeRimuPacket(RimuPacket::BothRawFusion, packet.data(), s);
    const int16_t expected[22] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22};
    const int16_t got[22] = {s.lsmGyro[0], s.lsmGyro[1], s.lsmGyro[2], s.lsmAcc[0],  s.lsmAcc[1],  s.lsmAcc[2],
                             s.lisMag[0],  s.lisMag[1],  s.lisMag[2],  s.bnoAcc[0],  s.bnoAcc[1],  s.bnoAcc[2],
                             s.bnoMag[0],  s.bnoMag[1],  s.bnoMag[2],  s.bnoGyro[0], s.bnoGyro[1], s.bnoGyro[2],
                             s.bnoQuat[0], s.bnoQuat[1], s.bnoQuat[2], s.bnoQuat[3]};
    for (int i = 0; i < 22; ++i) {
        EXPECT_EQ(got[i], expected[i]) << i;
    }
    EXPECT_EQ(s.packetBytes, 44);
    const uint8_t neg[2] = {0xFE, 0xFF};
    RimuSample m;
    protocol::decodeRimuPacket(RimuPacket::LisMag, Bytes{0xFE, 0xFF, 0x00, 0x80, 0xFF, 0x7F}.data(), m);
    EXPECT_EQ(m.lisMag[0], -2);
    EXPECT_EQ(m.lisMag[1], -32768);
    EXPECT_EQ(m.lisMag[2], 32767);
    (void)neg;
}

TEST(RimuLayout, EveryPacketRoundTrips) {
    std::mt19937 rng(3);
    for (uint8_t p = 0; p < protocol::kRimuPacketCount; ++p) {
        const auto packet = RimuPacket(p);
        const auto& layout = protocol::rimuPacketLayout(packet);
        Bytes in(layout.bytes);
        for (auto& b : in) {
            b = uint8_t(rng());
        }
        RimuSample s;
        protocol::decodeRimuPacket(packet, in.data(), s);
        Bytes out(layout.bytes);
        EXPECT_EQ(protocol::encodeRimuPacket(packet, s, out.data()), layout.bytes);
        EXPECT_EQ(out, in) << int(p);
    }
}

TEST(RimuLayout, StreamEncoderWalksTheCycle) {
    protocol::RimuStreamEncoder enc;
    uint8_t out[64];
    EXPECT_EQ(enc.encode(RimuSample(), out, 64), 0);  // no layout
    EXPECT_FALSE(enc.reset(0xB0));
    ASSERT_TRUE(enc.reset(0xA7));
    std::vector<int> lengths;
    for (int i = 0; i < 20; ++i) {
        lengths.push_back(enc.encode(RimuSample(), out, 64));
    }
    EXPECT_EQ(lengths,
              (std::vector<int>{12, 12, 12, 12, 12, 12, 12, 12, 12, 18, 12, 12, 12, 12, 12, 12, 12, 12, 12, 18}));
    ASSERT_TRUE(enc.reset(0xA6));
    EXPECT_EQ(enc.encode(RimuSample(), out, 11), 0);  // too small: the cycle does not advance
    lengths.clear();
    for (int i = 0; i < 6; ++i) {
        lengths.push_back(enc.encode(RimuSample(), out, 64));
    }
    EXPECT_EQ(lengths, (std::vector<int>{12, 12, 12, 12, 44, 12}));
}

// ---------------------------------------------------------------------------------------------------------------
// Synthetic RIMU on a moving jig
// ---------------------------------------------------------------------------------------------------------------

int16_t clampRaw(double v) { return int16_t(std::lround(std::clamp(v, -32768.0, 32767.0))); }

// A sample of a RIMU that yaws and pitches: every field consistent with the others, with small noise.
RimuSample syntheticSample(uint32_t k, double rateHz, std::mt19937& rng) {
    std::normal_distribution<double> noise(0.0, 1.0);
    const double t = k / rateHz;
    const double yaw = 2.0 * std::sin(0.7 * t);
    const double pitch = 0.6 * std::sin(0.4 * t);
    const double yawRate = 1.4 * std::cos(0.7 * t) * 180.0 / M_PI;     // deg/s
    const double pitchRate = 0.24 * std::cos(0.4 * t) * 180.0 / M_PI;  // deg/s
    const double g[3] = {-std::sin(pitch), 0.0, std::cos(pitch)};      // gravity in the body frame, g
    const double w[3] = {-std::sin(pitch) * yawRate, pitchRate, std::cos(pitch) * yawRate};
    // Earth field (µT) seen in the body frame: yaw then pitch.
    const double mn[3] = {18.0 * std::cos(yaw), -18.0 * std::sin(yaw), -15.0};
    const double m[3] = {std::cos(pitch) * mn[0] - std::sin(pitch) * mn[2], mn[1],
                         std::sin(pitch) * mn[0] + std::cos(pitch) * mn[2]};
    const double lsmGyro = double(protocol::kLsmGyroLsbPerDps);
    const double lsmAcc = double(protocol::kLsmAccLsbPerG);
    const double lis = double(protocol::kLisMagLsbPerGauss);
    const double bnoAcc = double(protocol::kBnoAccLsbPerG);
    const double bnoMag = double(protocol::kBnoMagLsbPerUt);
    const double bnoGyro = double(protocol::kBnoGyroLsbPerDps);
    const double hardIron[3] = {15680, 8680, 2760};  // LSB, as the lab's LIS3MDL (§2.3)
    RimuSample s;
    for (int i = 0; i < 3; ++i) {
        s.lsmGyro[i] = clampRaw(w[i] * lsmGyro + 3.0 * noise(rng) + 20.0);
        s.lsmAcc[i] = clampRaw(g[i] * lsmAcc + 8.0 * noise(rng));
        s.lisMag[i] = clampRaw(m[i] / 100.0 * lis + hardIron[i]);
        s.bnoAcc[i] = clampRaw(g[i] * bnoAcc + 2.0 * noise(rng));
        s.bnoMag[i] = clampRaw(m[i] * bnoMag + 2.0 * noise(rng));
        s.bnoGyro[i] = clampRaw(w[i] * bnoGyro + noise(rng));
        s.bnoLinAcc[i] = clampRaw(0.02 * bnoAcc * noise(rng));
    }
    const double q[4] = {std::cos(yaw / 2) * std::cos(pitch / 2), -std::sin(yaw / 2) * std::sin(pitch / 2),
                         std::cos(yaw / 2) * std::sin(pitch / 2), std::sin(yaw / 2) * std::cos(pitch / 2)};
    for (int i = 0; i < 4; ++i) {
        s.bnoQuat[i] = clampRaw(q[i] * 16384.0);
    }
    s.lsmTemp = clampRaw(16.0 * (31.0 - 25.0) + noise(rng));
    return s;
}

struct Stream {
    Bytes bytes;
    std::vector<RimuSample> samples;  // as the decoder should deliver them (fields of the packet only)
    std::vector<uint32_t> offsets;    // offset of each packet
};

Stream synthetic(uint8_t action, uint32_t count, uint32_t seed = 1) {
    std::mt19937 rng(seed);
    protocol::RimuStreamEncoder enc;
    EXPECT_TRUE(enc.reset(action));
    Stream s;
    for (uint32_t k = 0; k < count; ++k) {
        const RimuSample v = syntheticSample(k, enc.layout()->rateHz, rng);
        uint8_t out[64];
        const RimuPacket packet = enc.nextPacket();
        const uint8_t n = enc.encode(v, out, 64);
        RimuSample expected;
        protocol::decodeRimuPacket(packet, out, expected);
        expected.index = k;
        expected.offset = uint32_t(s.bytes.size());
        s.offsets.push_back(expected.offset);
        s.samples.push_back(expected);
        s.bytes.insert(s.bytes.end(), out, out + n);
    }
    return s;
}

bool sameValues(const RimuSample& a, const RimuSample& b) {
    if (a.fields != b.fields || a.packetBytes != b.packetBytes) {
        return false;
    }
    for (uint8_t f = 0; f < protocol::kRimuFieldCount; ++f) {
        const auto field = RimuField(f);
        if (!a.has(field)) {
            continue;
        }
        const int16_t* x = protocol::rimuFieldValues(a, field);
        const int16_t* y = protocol::rimuFieldValues(b, field);
        for (uint8_t i = 0; i < protocol::rimuFieldComponents(field); ++i) {
            if (x[i] != y[i]) {
                return false;
            }
        }
    }
    return true;
}

struct Decoded {
    std::vector<RimuSample> samples;
    std::vector<RimuStreamItem> events;
    protocol::RimuStreamCounters counters;
};

void checkInvariants(const RimuStreamDecoder& d) {
    const auto& c = d.counters();
    ASSERT_EQ(c.bytes, c.packetBytes + c.discardedBytes + d.buffered());
    ASSERT_LE(c.resyncs, c.slips);  // every realignment follows a detected slip (or the LostSync before it)
    ASSERT_LE(c.implausiblePackets, c.packets);
}

Decoded decode(uint8_t action, const Bytes& bytes, size_t chunk = 61,
               const protocol::RimuPlausibilityParams& params = protocol::RimuPlausibilityParams()) {
    RimuStreamDecoder d(action, params);
    Decoded out;
    auto sink = [&](const RimuStreamItem& item) {
        if (item.kind == RimuStreamItemKind::Sample) {
            out.samples.push_back(item.sample);
        } else {
            out.events.push_back(item);
        }
    };
    for (size_t at = 0; at < bytes.size(); at += chunk) {
        d.feed(bytes.data() + at, std::min(chunk, bytes.size() - at), sink);
        checkInvariants(d);
    }
    d.finish();
    RimuStreamItem item;
    while (d.next(item)) {
        sink(item);
    }
    checkInvariants(d);
    EXPECT_EQ(d.buffered(), 0);
    out.counters = d.counters();
    // Indices strictly increase; offsets are increasing and inside the stream.
    for (size_t i = 1; i < out.samples.size(); ++i) {
        EXPECT_GT(out.samples[i].index, out.samples[i - 1].index);
        EXPECT_GT(out.samples[i].offset, out.samples[i - 1].offset);
    }
    for (const auto& s : out.samples) {
        EXPECT_LE(s.offset + s.packetBytes, bytes.size());
    }
    return out;
}

// ---------------------------------------------------------------------------------------------------------------
// Plausibility
// ---------------------------------------------------------------------------------------------------------------

TEST(RimuPlausibility, SyntheticSamplesPassEveryCheck) {
    for (uint8_t action : kStreamingActions) {
        const Stream s = synthetic(action, 500);
        for (const auto& v : s.samples) {
            ASSERT_EQ(protocol::rimuFailedChecks(v, {}), 0) << int(action) << " " << v.index;
        }
    }
}

TEST(RimuPlausibility, EachCheckTriggers) {
    std::mt19937 rng(9);
    RimuSample base = syntheticSample(10, 100.0, rng);
    base.fields = protocol::rimuStreamLayout(0xA5)->fields | protocol::rimuFieldBit(RimuField::LsmTemp) |
                  protocol::rimuFieldBit(RimuField::BnoLinAcc);
    ASSERT_EQ(protocol::rimuFailedChecks(base, {}), 0);
    auto fails = [&](auto change) {
        RimuSample s = base;
        change(s);
        return protocol::rimuFailedChecks(s, {});
    };
    EXPECT_EQ(fails([](RimuSample& s) { s.bnoQuat[0] = int16_t(s.bnoQuat[0] / 2); }) & protocol::kRimuCheckQuatNorm,
              protocol::kRimuCheckQuatNorm);
    EXPECT_EQ(fails([](RimuSample& s) { s.bnoQuat[0] = s.bnoQuat[1] = s.bnoQuat[2] = s.bnoQuat[3] = 0; }), 0);
    EXPECT_NE(fails([](RimuSample& s) { s.lsmAcc[2] = 30000; }) & protocol::kRimuCheckLsmAccRange, 0);
    EXPECT_NE(fails([](RimuSample& s) { s.lsmAcc[2] = 30000; }) & protocol::kRimuCheckAccCross, 0);
    EXPECT_NE(fails([](RimuSample& s) { s.bnoAcc[0] = 9000; }) & protocol::kRimuCheckBnoAccRange, 0);
    EXPECT_EQ(fails([](RimuSample& s) { s.bnoAcc[0] = s.bnoAcc[1] = s.bnoAcc[2] = 0; }), 0);  // BNO not running
    EXPECT_NE(fails([](RimuSample& s) { s.bnoMag[1] = 30000; }) & protocol::kRimuCheckBnoMagRange, 0);
    EXPECT_NE(fails([](RimuSample& s) { s.lsmTemp = 2000; }) & protocol::kRimuCheckTempRange, 0);
    EXPECT_NE(fails([](RimuSample& s) { s.bnoLinAcc[0] = 20000; }) & protocol::kRimuCheckLinAccRange, 0);
    EXPECT_NE(fails([](RimuSample& s) { s.bnoGyro[2] = 16000; }) & protocol::kRimuCheckGyroCross, 0);
    // Only the fields present take part.
    RimuSample lisOnly = base;
    lisOnly.fields = protocol::rimuFieldBit(RimuField::LisMag);
    lisOnly.lsmAcc[0] = 32000;
    EXPECT_EQ(protocol::rimuFailedChecks(lisOnly, {}), 0);
}

// ---------------------------------------------------------------------------------------------------------------
// Stream decoder
// ---------------------------------------------------------------------------------------------------------------

TEST(RimuStreamDecoder, CleanStreamsOfEveryAction) {
    for (uint8_t action : kStreamingActions) {
        const Stream s = synthetic(action, 600);
        const Decoded d = decode(action, s.bytes);
        ASSERT_EQ(d.samples.size(), s.samples.size()) << int(action);
        EXPECT_TRUE(d.events.empty()) << int(action);
        for (size_t i = 0; i < s.samples.size(); ++i) {
            ASSERT_TRUE(sameValues(d.samples[i], s.samples[i])) << int(action) << " " << i;
            ASSERT_EQ(d.samples[i].index, i);
            ASSERT_EQ(d.samples[i].offset, s.offsets[i]);
            ASSERT_EQ(d.samples[i].flags, 0);
        }
        EXPECT_EQ(d.counters.packets, s.samples.size());
        EXPECT_EQ(d.counters.slips, 0u);
        EXPECT_EQ(d.counters.discardedBytes, 0u);
        EXPECT_EQ(d.counters.bytes, s.bytes.size());
    }
}

TEST(RimuStreamDecoder, EverySplitPointGivesTheSameSamples) {
    const Stream s = synthetic(0xA6, 40);  // 8 cycles of 92 bytes
    for (size_t split = 0; split <= s.bytes.size(); ++split) {
        RimuStreamDecoder d(0xA6);
        std::vector<RimuSample> got;
        auto sink = [&](const RimuStreamItem& item) {
            ASSERT_EQ(item.kind, RimuStreamItemKind::Sample);
            got.push_back(item.sample);
        };
        d.feed(s.bytes.data(), split, sink);
        d.feed(s.bytes.data() + split, s.bytes.size() - split, sink);
        d.finish();
        RimuStreamItem item;
        while (d.next(item)) {
            sink(item);
        }
        ASSERT_EQ(got.size(), s.samples.size()) << split;
        for (size_t i = 0; i < got.size(); ++i) {
            ASSERT_TRUE(sameValues(got[i], s.samples[i])) << split << " " << i;
        }
    }
    // One byte at a time, too.
    const Decoded bytewise = decode(0xA6, s.bytes, 1);
    EXPECT_EQ(bytewise.samples.size(), s.samples.size());
}

// Checks a decode of `stream` with one byte removed or added at `at`: one slip, reported near `at`, and every
// sample after it equal to the original of the same index.
// Packets with little evidence (the LSM-only packets of 0xA6 and 0xA7) may pass after the slip until a packet fails:
// up to `maxWrong` samples can be wrong there.
void expectOneSlip(uint8_t action, const Stream& s, size_t at, bool drop, size_t maxWrong = 1) {
    Bytes damaged = s.bytes;
    if (drop) {
        damaged.erase(damaged.begin() + long(at));
    } else {
        damaged.insert(damaged.begin() + long(at), uint8_t(0x5A));
    }
    const Decoded d = decode(action, damaged);
    ASSERT_EQ(d.events.size(), 1u) << int(action) << " at " << at;
    const auto& e = d.events[0];
    ASSERT_EQ(e.kind, RimuStreamItemKind::Slip) << at;
    EXPECT_EQ(e.slip.shiftBytes, drop ? -1 : 1) << at;
    EXPECT_LE(e.slip.offset, at + (maxWrong + 1) * protocol::kRimuMaxPacketBytes) << at;
    EXPECT_GE(e.slip.offset + protocol::kRimuMaxPacketBytes, at) << at;
    EXPECT_EQ(d.counters.slips, 1u);
    EXPECT_EQ(d.counters.resyncs, 1u);
    EXPECT_LE(d.counters.lostSamples, 1u + maxWrong);
    EXPECT_EQ(d.counters.packets + d.counters.lostSamples, s.samples.size());
    size_t wrong = 0;
    for (const auto& got : d.samples) {
        ASSERT_LT(got.index, s.samples.size());
        if (!sameValues(got, s.samples[got.index])) {
            ++wrong;  // only packets between the slip and its detection can be wrong
            EXPECT_GE(got.offset + got.packetBytes, at);
            EXPECT_LE(got.offset, std::max<size_t>(at, e.slip.offset));
        } else if (got.offset > e.slip.offset) {
            EXPECT_EQ(got.offset, s.offsets[got.index] - (drop ? 1 : 0) + (drop ? 0 : 1)) << at;
        }
    }
    EXPECT_LE(wrong, maxWrong) << at;
    // Without the detection every later sample would be shifted; here all of them are right.
    EXPECT_GE(d.samples.size() + 2, s.samples.size());
}

TEST(RimuStreamDecoder, DroppedByteAnywhereInAPacketA5) {
    const Stream s = synthetic(0xA5, 60);
    for (size_t at = 20 * 44; at < 21 * 44; ++at) {
        expectOneSlip(0xA5, s, at, true);
    }
}

TEST(RimuStreamDecoder, InsertedByteAnywhereInAPacketA5) {
    const Stream s = synthetic(0xA5, 60);
    for (size_t at = 20 * 44; at <= 21 * 44; ++at) {
        expectOneSlip(0xA5, s, at, false);
    }
}

TEST(RimuStreamDecoder, DroppedByteInOtherLayouts) {
    // Actions with BNO evidence: every byte of a cycle.
    for (uint8_t action : {uint8_t(0xA3), uint8_t(0xA4), uint8_t(0xA6), uint8_t(0xAA), uint8_t(0xC0)}) {
        const Stream s = synthetic(action, 120);
        const auto* l = protocol::rimuStreamLayout(action);
        const size_t from = 6u * l->cycleBytes;
        for (size_t at = from; at < from + l->cycleBytes; ++at) {
            expectOneSlip(action, s, at, true, l->cycleLength);
        }
    }
    // LSM only (the accelerometer norm is the only evidence): every byte of an A7 cycle. Misaligned LSM values can
    // look plausible for a while (here up to 60 packets, 80 ms at 750 Hz); the slip is still found and repaired.
    const Stream s = synthetic(0xA7, 400);
    for (size_t at = 5 * 126; at < 6 * 126; ++at) {
        expectOneSlip(0xA7, s, at, true, 80);
    }
}

TEST(RimuStreamDecoder, GlitchIsFlaggedNotASlip) {
    Stream s = synthetic(0xA5, 50);
    s.bytes[10 * 44 + 36] = 0x00;  // quaternion w of packet 10: |q| far from 2^14
    s.bytes[10 * 44 + 37] = 0x10;
    const Decoded d = decode(0xA5, s.bytes);
    EXPECT_TRUE(d.events.empty());
    ASSERT_EQ(d.samples.size(), 50u);
    EXPECT_EQ(d.samples[10].flags, protocol::kRimuSampleImplausible);
    EXPECT_NE(d.samples[10].failedChecks & protocol::kRimuCheckQuatNorm, 0);
    EXPECT_EQ(d.counters.implausiblePackets, 1u);
    EXPECT_EQ(d.counters.slips, 0u);
    for (size_t i = 11; i < 50; ++i) {
        EXPECT_TRUE(sameValues(d.samples[i], s.samples[i]));
    }
}

TEST(RimuStreamDecoder, GarbageBurstThenBackInSync) {
    const Stream s = synthetic(0xA5, 80);
    std::mt19937 rng(5);
    for (size_t length : {size_t(7), size_t(100), size_t(300)}) {
        Bytes damaged = s.bytes;
        Bytes garbage(length);
        for (auto& b : garbage) {
            b = uint8_t(rng());
        }
        damaged.insert(damaged.begin() + 30 * 44 + 5, garbage.begin(), garbage.end());
        const Decoded d = decode(0xA5, damaged);
        ASSERT_FALSE(d.events.empty()) << length;
        EXPECT_EQ(d.counters.resyncs, 1u) << length;
        // Every sample after the last event is an original, in order, and the last 40 are all there.
        const uint32_t resume = d.events.back().slip.resumeOffset;
        size_t after = 0;
        int64_t indexShift = 0;
        bool first = true;
        for (const auto& got : d.samples) {
            if (got.offset < resume) {
                continue;
            }
            ASSERT_EQ((got.offset - length) % 44, 0u) << length;
            const size_t original = (got.offset - length) / 44;
            ASSERT_LT(original, s.samples.size());
            ASSERT_TRUE(sameValues(got, s.samples[original])) << length;
            if (first) {
                indexShift = int64_t(got.index) - int64_t(original);
                first = false;
            }
            EXPECT_EQ(int64_t(got.index) - int64_t(original), indexShift);  // a constant offset of whole packets
            ++after;
        }
        EXPECT_GE(after, 40u) << length;
        EXPECT_LE(std::abs(indexShift), int64_t(length / 44 + 1)) << length;
    }
}

TEST(RimuStreamDecoder, NoPlausibleAlignmentKeepsTheCurrentOneFlagged) {
    // A stream of random bytes: nothing is plausible. The decoder reports the loss of sync once and delivers every
    // packet, flagged, without shifting.
    std::mt19937 rng(11);
    Bytes noise(44 * 30);
    for (auto& b : noise) {
        b = uint8_t(rng());
    }
    const Decoded d = decode(0xA5, noise);
    ASSERT_GE(d.events.size(), 1u);
    EXPECT_EQ(d.events[0].kind, RimuStreamItemKind::LostSync);
    EXPECT_EQ(d.counters.resyncs, 0u);
    EXPECT_EQ(d.counters.slips, 1u);
    EXPECT_EQ(d.samples.size(), 30u);
    EXPECT_EQ(d.counters.implausiblePackets, 30u);
    // Then the real stream: back in sync without another slip report.
    Bytes both = noise;
    const Stream s = synthetic(0xA5, 40);
    both.insert(both.end(), s.bytes.begin(), s.bytes.end());
    const Decoded d2 = decode(0xA5, both);
    size_t good = 0;
    for (const auto& got : d2.samples) {
        good += (got.flags & protocol::kRimuSampleImplausible) == 0 ? 1 : 0;
    }
    EXPECT_GE(good, 39u);
    EXPECT_EQ(d2.counters.slips, 1u);
}

TEST(RimuStreamDecoder, EndOfStream) {
    Stream s = synthetic(0xA5, 20);
    s.bytes.resize(s.bytes.size() - 10);  // the last packet is incomplete
    const Decoded d = decode(0xA5, s.bytes);
    EXPECT_EQ(d.samples.size(), 19u);
    EXPECT_EQ(d.counters.discardedBytes, 34u);
    EXPECT_TRUE(d.events.empty());
    // The all-zero last sample of the stored runs (never read): plausible evidence is missing → a flagged glitch.
    Stream z = synthetic(0xA5, 20);
    std::fill(z.bytes.end() - 44, z.bytes.end(), 0);
    const Decoded dz = decode(0xA5, z.bytes);
    ASSERT_EQ(dz.samples.size(), 20u);
    EXPECT_EQ(dz.samples.back().flags, protocol::kRimuSampleImplausible);
    EXPECT_TRUE(dz.events.empty());
    // A decoder without a layout counts what it is given as discarded.
    RimuStreamDecoder none;
    EXPECT_EQ(none.write(z.bytes.data(), 100), 100);
    EXPECT_EQ(none.counters().discardedBytes, 100u);
    RimuStreamItem item;
    EXPECT_FALSE(none.next(item));
    EXPECT_FALSE(none.reset(0xB0));
}

TEST(RimuStreamDecoder, LisOnlyStreamHasNoEvidence) {
    // Documented limit: 0xA1 carries no checkable quantity, so a slip there goes unnoticed.
    const Stream s = synthetic(0xA1, 100);
    Bytes damaged = s.bytes;
    damaged.erase(damaged.begin() + 301);
    const Decoded d = decode(0xA1, damaged);
    EXPECT_TRUE(d.events.empty());
}

// The stored lab recordings (0xA5, 100 Hz) re-encoded as the RIMU sent them: no false slip on real data, and a
// dropped byte is found and repaired.
TEST(RimuStreamDecoder, StoredRecordings) {
    for (const char* file :
         {"slow_range_data.mat", "giro_test_filt2.mat", "yaw_comp_data.mat", "pitch_comp_data.mat"}) {
        RIMU_REQUIRE_DATASET(path, std::string("rimu/") + file);
        rimu::test::MatReader mat(path);
        const char* names[7] = {"giro_imu", "acc_imu", "mag_imu", "acc_bno", "mag_bno", "giro_bno", "Q"};
        std::vector<rimu::test::MatArray> v;
        for (const char* n : names) {
            const auto a = mat.numeric(n);
            ASSERT_TRUE(a) << file << " " << n;
            v.push_back(*a);
        }
        const size_t n = v[0].cols;
        Bytes stream;
        std::vector<RimuSample> original;
        for (size_t k = 0; k < n; ++k) {
            RimuSample s;
            for (size_t i = 0; i < 3; ++i) {
                s.lsmGyro[i] = int16_t(v[0].at(i, k));
                s.lsmAcc[i] = int16_t(v[1].at(i, k));
                s.lisMag[i] = int16_t(v[2].at(i, k));
                s.bnoAcc[i] = int16_t(v[3].at(i, k));
                s.bnoMag[i] = int16_t(v[4].at(i, k));
                s.bnoGyro[i] = int16_t(v[5].at(i, k));
            }
            for (size_t i = 0; i < 4; ++i) {
                s.bnoQuat[i] = int16_t(v[6].at(i, k));
            }
            uint8_t out[44];
            protocol::encodeRimuPacket(RimuPacket::BothRawFusion, s, out);
            stream.insert(stream.end(), out, out + 44);
            protocol::decodeRimuPacket(RimuPacket::BothRawFusion, out, s);
            original.push_back(s);
        }
        const Decoded d = decode(0xA5, stream, 997);
        EXPECT_TRUE(d.events.empty()) << file;
        EXPECT_EQ(d.samples.size(), n) << file;
        // Only the never-read, all-zero last sample(s) may be flagged.
        EXPECT_LE(d.counters.implausiblePackets, 2u) << file;
        std::printf("%s: %zu packets, %u flagged\n", file, n, d.counters.implausiblePackets);

        std::mt19937 rng(42);
        for (int trial = 0; trial < 10; ++trial) {
            const size_t at = 44 * 100 + rng() % (stream.size() - 44 * 200);
            Bytes damaged = stream;
            damaged.erase(damaged.begin() + long(at));
            const Decoded dd = decode(0xA5, damaged, 997);
            ASSERT_EQ(dd.counters.resyncs, 1u) << file << " at " << at;
            EXPECT_LE(dd.counters.lostSamples, 2u);
            size_t wrong = 0;
            for (const auto& got : dd.samples) {
                if (got.index < n && !sameValues(got, original[got.index])) {
                    ++wrong;
                }
            }
            EXPECT_LE(wrong, 1u + d.counters.implausiblePackets) << file << " at " << at;
        }
    }
}

}  // namespace
