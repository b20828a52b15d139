// SPDX-License-Identifier: Apache-2.0
// Framed protocol: the message table (a round trip of every row, generated from the table itself), byte-exact
// known frames, the decoder (split anywhere, garbage and false candidates, CRC/header errors, sequence gaps,
// counters), the handshake with its fall-back to legacy, the Hello frame's safety towards legacy devices, and the
// timestamp unwrapper.

#include "rimu/core/protocol/Crc16.hpp"
#include "rimu/core/protocol/FramedProtocol.hpp"
#include "rimu/core/protocol/JigProtocol.hpp"
#include "rimu/core/protocol/RimuLegacy.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

namespace protocol = rimu::core::protocol;
using protocol::FramedDecoder;
using protocol::FramedFrame;
using protocol::FramedSender;
using Bytes = std::vector<uint8_t>;

// ---------------------------------------------------------------------------------------------------------------
// Helpers generated from the table: fill every field, compare every field.
// ---------------------------------------------------------------------------------------------------------------

#define FILL_S(type, name, doc) m.name = type(rng());
#define FILL_A(type, name, count, doc)  \
    for (int i = 0; i < (count); ++i) { \
        m.name[i] = type(rng());        \
    }
#define FILL_T(name, max, doc)                     \
    m.name##Length = uint8_t(rng() % ((max) + 1)); \
    for (int i = 0; i < m.name##Length; ++i) {     \
        m.name[i] = uint8_t(rng());                \
    }
#define EQ_S(type, name, doc) ok = ok && a.name == b.name;
#define EQ_A(type, name, count, doc)       \
    for (int i = 0; i < (count); ++i) {    \
        ok = ok && a.name[i] == b.name[i]; \
    }
#define EQ_T(name, max, doc) \
    ok = ok && a.name##Length == b.name##Length && std::memcmp(a.name, b.name, a.name##Length) == 0;
#define HELPERS(Name, id, dir, doc)                                                  \
    [[maybe_unused]] void fill(protocol::Name##Message& m, std::mt19937& rng) {      \
        RIMU_FRAMED_FIELDS_##Name(FILL_S, FILL_A, FILL_T)                            \
    }                                                                                \
    bool equal(const protocol::Name##Message& a, const protocol::Name##Message& b) { \
        bool ok = true;                                                              \
        RIMU_FRAMED_FIELDS_##Name(EQ_S, EQ_A, EQ_T) return ok;                       \
    }
using namespace rimu::core::protocol;  // the table macros name the field types unqualified
RIMU_FRAMED_MESSAGES(HELPERS)

struct Collected {
    std::vector<Bytes> frames;  // raw bytes of each frame
    std::vector<FramedFrame> headers;
};

Collected decodeAll(FramedDecoder& d, const Bytes& bytes, size_t chunk = 1000) {
    Collected c;
    for (size_t at = 0; at < bytes.size(); at += chunk) {
        d.feed(bytes.data() + at, std::min(chunk, bytes.size() - at), [&](const FramedFrame& f) {
            c.frames.emplace_back(f.bytes, f.bytes + f.frameBytes());
            c.headers.push_back(f);
            c.headers.back().payload = nullptr;  // not valid after the next write
            c.headers.back().bytes = nullptr;
        });
        const auto& k = d.counters();
        EXPECT_EQ(k.bytes, k.frameBytes + k.discardedBytes + d.buffered());
    }
    return c;
}

template <typename Message>
void roundTrip(const char* name) {
    std::mt19937 rng(uint32_t(Message::kTypeId) * 7919U);
    FramedSender sender(65530);  // wraps during the test
    FramedDecoder decoder;
    for (int trial = 0; trial < 200; ++trial) {
        Message m;
        fill(m, rng);
        Bytes frame(protocol::kFramedMaxFrameBytes);
        const uint32_t ts = uint32_t(rng());
        const uint16_t seq = sender.nextSequence();
        const uint16_t n = sender.encode(m, ts, frame.data(), uint16_t(frame.size()));
        ASSERT_GE(n, Message::kMinPayload + protocol::kFramedOverheadBytes) << name;
        ASSERT_LE(n, Message::kMaxPayload + protocol::kFramedOverheadBytes) << name;
        frame.resize(n);
        const Collected c = decodeAll(decoder, frame);
        ASSERT_EQ(c.frames.size(), 1u) << name;
        EXPECT_EQ(c.frames[0], frame) << name;
        EXPECT_EQ(c.headers[0].type, Message::kTypeId);
        EXPECT_EQ(uint8_t(Message::type()), Message::kTypeId);
        EXPECT_EQ(c.headers[0].sequence, seq);
        EXPECT_EQ(c.headers[0].timestampUs, ts);
        Message back;
        ASSERT_TRUE(decodePayload(frame.data() + protocol::kFramedHeaderBytes, uint8_t(n - 12), back)) << name;
        EXPECT_TRUE(equal(m, back)) << name << " trial " << trial;
        // Re-encoding the decoded message gives the same bytes.
        Bytes again(protocol::kFramedMaxFrameBytes);
        again.resize(protocol::encodeMessage(back, seq, ts, again.data(), uint16_t(again.size())));
        EXPECT_EQ(again, frame) << name;
        // A payload length outside the table's range is refused.
        EXPECT_FALSE(decodePayload(frame.data() + 10, uint8_t(Message::kMaxPayload + 1), back));
        if (Message::kMinPayload > 0) {
            EXPECT_FALSE(decodePayload(frame.data() + 10, uint8_t(Message::kMinPayload - 1), back));
        }
    }
    EXPECT_EQ(decoder.counters().frames, 200u);
    EXPECT_EQ(decoder.counters().sequenceGaps, 0u);
    EXPECT_EQ(decoder.counters().sequenceErrors, 0u);
}

#define ROUND_TRIP_TEST(Name, id, dir, doc) \
    TEST(FramedRoundTrip, Name) { roundTrip<Name##Message>(#Name); }
RIMU_FRAMED_MESSAGES(ROUND_TRIP_TEST)

// ---------------------------------------------------------------------------------------------------------------
// Table
// ---------------------------------------------------------------------------------------------------------------

uint8_t fieldBytes(FramedFieldType t) {
    switch (t) {
        case FramedFieldType::U8:
        case FramedFieldType::I8:
        case FramedFieldType::Bytes:
            return 1;
        case FramedFieldType::U16:
        case FramedFieldType::I16:
            return 2;
        case FramedFieldType::U32:
        case FramedFieldType::I32:
            return 4;
    }
    return 0;
}

TEST(FramedTable, DescriptionIsConsistent) {
    std::set<uint8_t> ids;
    std::set<std::string> names;
    for (uint8_t i = 0; i < kFramedMessageCount; ++i) {
        const FramedMessageInfo& m = kFramedMessages[i];
        EXPECT_TRUE(ids.insert(uint8_t(m.type)).second) << m.name;
        EXPECT_TRUE(names.insert(m.name).second) << m.name;
        EXPECT_EQ(protocol::framedMessageInfo(uint8_t(m.type)), &m);
        // Convention: ids ≥ 0x80 are sent by the device.
        EXPECT_EQ(uint8_t(m.type) >= 0x80, m.direction == FramedDirection::DeviceToHost) << m.name;
        unsigned fixed = 0;
        unsigned tail = 0;
        ASSERT_GE(m.fieldCount, 1) << m.name;
        for (uint8_t f = 0; f < m.fieldCount; ++f) {
            const FramedFieldInfo& fi = m.fields[f];
            EXPECT_GT(std::strlen(fi.description), 3u) << m.name << "." << fi.name;
            if (fi.type == FramedFieldType::Bytes) {
                EXPECT_EQ(f, m.fieldCount - 1) << "a tail must be last: " << m.name;
                tail = fi.count;
            } else {
                fixed += unsigned(fieldBytes(fi.type)) * fi.count;
            }
        }
        EXPECT_EQ(m.minPayload, fixed) << m.name;
        EXPECT_EQ(m.maxPayload, fixed + tail) << m.name;
        EXPECT_LE(m.maxPayload, protocol::kFramedMaxPayload) << m.name;
    }
    EXPECT_EQ(protocol::framedMessageInfo(0x00), nullptr);
    EXPECT_EQ(protocol::framedMessageInfo(0x7F), nullptr);
    EXPECT_EQ(RawLsm6ds33Message::kMaxPayload, 12);
    EXPECT_EQ(RawBno055Message::kMaxPayload, 18);
    EXPECT_EQ(HelloMessage::kMaxPayload, 8);
    EXPECT_EQ(LogMessage::kMinPayload, 3);
    EXPECT_EQ(LogMessage::kMaxPayload, 51);
}

// The hash of the wire format. It changes whenever a row, a field, a type or the frame format changes: update this
// value only together with kFramedProtocolVersion (or the firmware's table).
TEST(FramedTable, SchemaHashIsPinned) {
    static_assert(kFramedSchemaHash != 0, "computed at compile time");
    EXPECT_EQ(kFramedSchemaHash, 0xA0FB73E2u) << std::hex << kFramedSchemaHash;
    EXPECT_EQ(protocol::fnv1a32(""), 2166136261u);
    EXPECT_EQ(protocol::fnv1a32("a"), 0xE40C292Cu);  // FNV-1a 32 test vector
}

// ---------------------------------------------------------------------------------------------------------------
// Known frames
// ---------------------------------------------------------------------------------------------------------------

uint16_t bitwiseCrc(const uint8_t* p, size_t n) {
    uint16_t crc = 0xFFFF;
    for (size_t i = 0; i < n; ++i) {
        crc ^= uint16_t(p[i] << 8);
        for (int b = 0; b < 8; ++b) {
            crc = (crc & 0x8000) != 0 ? uint16_t((crc << 1) ^ 0x1021) : uint16_t(crc << 1);
        }
    }
    return crc;
}

TEST(FramedFrames, KnownBytes) {
    HelloMessage hello;
    hello.protocolVersion = 0x0100;
    hello.nonce = 0x1234;
    Bytes f(20);
    ASSERT_EQ(protocol::encodeMessage(hello, 0x0201, 0x04030201u, f.data(), 20), 20);
    const Bytes head = {0xB6, 0x49, 0x08, 0x01, 0x01, 0x02, 0x01, 0x02, 0x03,
                        0x04, 0x00, 0x01, 0x34, 0x12, 0x00, 0x00, 0x00, 0x00};
    EXPECT_TRUE(std::equal(head.begin(), head.end(), f.begin()));
    const uint16_t crc = bitwiseCrc(f.data() + 2, 16);
    EXPECT_EQ(f[18], crc & 0xFF);
    EXPECT_EQ(f[19], crc >> 8);

    RawLsm6ds33Message lsm;
    lsm.gyro[0] = -1;
    lsm.gyro[1] = 256;
    lsm.gyro[2] = 32767;
    lsm.acc[0] = -32768;
    lsm.acc[1] = 0;
    lsm.acc[2] = 1;
    uint8_t payload[12];
    EXPECT_EQ(encodePayload(lsm, payload), 12);
    EXPECT_EQ(Bytes(payload, payload + 12),
              (Bytes{0xFF, 0xFF, 0x00, 0x01, 0xFF, 0x7F, 0x00, 0x80, 0x00, 0x00, 0x01, 0x00}));

    FusedOrientationMessage fo;
    fo.quat[0] = -1073741824;  // -1 in Q30
    uint8_t p2[18];
    ASSERT_EQ(encodePayload(fo, p2), 18);
    EXPECT_EQ(Bytes(p2 + 2, p2 + 6), (Bytes{0x00, 0x00, 0x00, 0xC0}));

    LogMessage log;
    log.level = uint8_t(FramedLogLevel::Error);
    log.code = 7;
    std::memcpy(log.text, "BNO055 lost", 11);
    log.textLength = 11;
    uint8_t p3[64];
    ASSERT_EQ(encodePayload(log, p3), 14);
    EXPECT_EQ(std::string(reinterpret_cast<char*>(p3 + 3), 11), "BNO055 lost");
    log.textLength = 200;  // longer than the field: cut at 48
    EXPECT_EQ(encodePayload(log, p3), 51);
}

TEST(FramedFrames, EncodeFrameChecksLengths) {
    uint8_t out[100];
    uint8_t payload[64] = {};
    EXPECT_EQ(protocol::encodeFrame(0x01, 0, 0, payload, 7, out, 100), 0);  // Hello needs 8
    EXPECT_EQ(protocol::encodeFrame(0x01, 0, 0, payload, 8, out, 19), 0);   // does not fit
    EXPECT_EQ(protocol::encodeFrame(0x01, 0, 0, payload, 8, out, 20), 20);
    EXPECT_EQ(protocol::encodeFrame(0x7F, 0, 0, payload, 64, out, 100), 76);  // unknown type: any length ≤ 64
    EXPECT_EQ(protocol::encodeFrame(0x7F, 0, 0, payload, 65, out, 100), 0);
    EXPECT_EQ(protocol::encodeFrame(0x7F, 0, 0, nullptr, 0, out, 100), 12);
    HelloMessage h;
    EXPECT_EQ(protocol::encodeMessage(h, 0, 0, out, 19), 0);
}

// ---------------------------------------------------------------------------------------------------------------
// Decoder
// ---------------------------------------------------------------------------------------------------------------

// A mixed stream of valid frames of every kind.
struct FrameStream {
    Bytes bytes;
    std::vector<Bytes> frames;
};

FrameStream someFrames(size_t count, uint32_t seed, uint16_t firstSequence = 0) {
    std::mt19937 rng(seed);
    FramedSender sender(firstSequence);
    FrameStream s;
    for (size_t i = 0; i < count; ++i) {
        Bytes f(protocol::kFramedMaxFrameBytes);
        uint16_t n = 0;
        switch (rng() % 5) {
            case 0: {
                RawLsm6ds33Message m;
                fill(m, rng);
                n = sender.encode(m, uint32_t(i * 1000), f.data(), uint16_t(f.size()));
                break;
            }
            case 1: {
                RawBno055Message m;
                fill(m, rng);
                n = sender.encode(m, uint32_t(i * 1000), f.data(), uint16_t(f.size()));
                break;
            }
            case 2: {
                LogMessage m;
                fill(m, rng);
                n = sender.encode(m, uint32_t(i * 1000), f.data(), uint16_t(f.size()));
                break;
            }
            case 3: {
                HeartbeatMessage m;
                fill(m, rng);
                n = sender.encode(m, uint32_t(i * 1000), f.data(), uint16_t(f.size()));
                break;
            }
            default: {
                StopMessage m;
                n = sender.encode(m, uint32_t(i * 1000), f.data(), uint16_t(f.size()));
                break;
            }
        }
        f.resize(n);
        s.frames.push_back(f);
        s.bytes.insert(s.bytes.end(), f.begin(), f.end());
    }
    return s;
}

TEST(FramedDecoder, BackToBackFramesSplitAnywhere) {
    const FrameStream s = someFrames(12, 1);
    for (size_t split = 0; split <= s.bytes.size(); ++split) {
        FramedDecoder d;
        Collected c;
        auto sink = [&](const FramedFrame& f) { c.frames.emplace_back(f.bytes, f.bytes + f.frameBytes()); };
        d.feed(s.bytes.data(), split, sink);
        d.feed(s.bytes.data() + split, s.bytes.size() - split, sink);
        ASSERT_EQ(c.frames, s.frames) << split;
        EXPECT_EQ(d.counters().discardedBytes, 0u);
        EXPECT_EQ(d.counters().resyncs, 0u);
    }
    FramedDecoder d;
    EXPECT_EQ(decodeAll(d, s.bytes, 1).frames, s.frames);  // one byte at a time
}

TEST(FramedDecoder, RandomGarbageThenValidFrames) {
    std::mt19937 rng(99);
    for (int trial = 0; trial < 2000; ++trial) {
        Bytes garbage(rng() % 300);
        for (auto& b : garbage) {
            // Plenty of sync bytes and plausible headers, so that false candidates swallow the real frames.
            const uint32_t r = rng() % 8;
            b = r == 0 ? protocol::kFramedSync0 : r == 1 ? protocol::kFramedSync1 : uint8_t(rng());
        }
        const FrameStream s = someFrames(5, uint32_t(trial));
        Bytes stream = garbage;
        stream.insert(stream.end(), s.bytes.begin(), s.bytes.end());
        FramedDecoder d;
        const Collected c = decodeAll(d, stream, 1 + rng() % 80);
        ASSERT_EQ(c.frames, s.frames) << "trial " << trial;  // the first valid frame after the garbage included
        EXPECT_EQ(c.headers[0].offset, garbage.size());
        EXPECT_EQ(d.counters().discardedBytes, garbage.size());
        EXPECT_EQ(d.counters().resyncs, garbage.empty() ? 0u : 1u);
    }
}

TEST(FramedDecoder, FalseCandidateCoveringTheRealFrame) {
    const FrameStream s = someFrames(3, 4);
    // A fake header claiming 64 payload bytes just before the real frames, and a truncated real frame.
    Bytes stream = {protocol::kFramedSync0, protocol::kFramedSync1, 64, 0x7F, 0, 0, 0, 0, 0, 0};
    stream.insert(stream.end(), s.frames[0].begin(), s.frames[0].begin() + 9);
    stream.insert(stream.end(), s.bytes.begin(), s.bytes.end());
    FramedDecoder d;
    const Collected c = decodeAll(d, stream, 7);
    EXPECT_EQ(c.frames, s.frames);
    EXPECT_GE(d.counters().crcErrors, 1u);
    EXPECT_EQ(d.counters().resyncs, 1u);
    EXPECT_EQ(d.counters().discardedBytes, 19u);
}

TEST(FramedDecoder, ErrorsAndSequenceCounters) {
    FrameStream s = someFrames(10, 8);
    FramedDecoder d;
    // Frame 2 with a flipped payload bit (CRC error), frames 4 and 5 missing (a gap of 2 after the lost one).
    Bytes stream;
    for (size_t i = 0; i < s.frames.size(); ++i) {
        Bytes f = s.frames[i];
        if (i == 2) {
            f[11] ^= 0x10;
        }
        if (i == 4 || i == 5) {
            continue;
        }
        stream.insert(stream.end(), f.begin(), f.end());
    }
    // A Hello header with a wrong length (header error), then a frame going backwards in sequence.
    const Bytes badHeader = {protocol::kFramedSync0, protocol::kFramedSync1, 3, 0x01};
    stream.insert(stream.end(), badHeader.begin(), badHeader.end());
    stream.insert(stream.end(), s.frames[0].begin(), s.frames[0].end());
    const Collected c = decodeAll(d, stream, 13);
    ASSERT_EQ(c.frames.size(), 8u);
    const auto& k = d.counters();
    EXPECT_EQ(k.crcErrors, 1u);
    EXPECT_EQ(k.headerErrors, 1u);
    EXPECT_EQ(k.sequenceGaps, 2u);  // 1 → 3 (frame 2 lost to the CRC error) and 3 → 6
    EXPECT_EQ(k.lostFrames, 3u);
    EXPECT_EQ(k.sequenceErrors, 1u);  // 9 → 0
    EXPECT_EQ(k.frames, 8u);
    EXPECT_EQ(k.resyncs, 2u);
    EXPECT_EQ(k.discardedBytes, s.frames[2].size() + badHeader.size());
    EXPECT_EQ(k.bytes, stream.size());
}

TEST(FramedDecoder, SequenceWrapIsNoGapAndUnknownTypesAreDelivered) {
    const FrameStream s = someFrames(6, 2, 65533);
    FramedDecoder d;
    decodeAll(d, s.bytes);
    EXPECT_EQ(d.counters().sequenceGaps, 0u);
    EXPECT_EQ(d.counters().sequenceErrors, 0u);

    uint8_t payload[5] = {1, 2, 3, 4, 5};
    Bytes f(17);
    ASSERT_EQ(protocol::encodeFrame(0x7E, 0, 0, payload, 5, f.data(), 17), 17);
    FramedDecoder d2;
    const Collected c = decodeAll(d2, f);
    ASSERT_EQ(c.frames.size(), 1u);
    EXPECT_EQ(c.headers[0].type, 0x7E);
    EXPECT_EQ(d2.counters().unknownTypes, 1u);
    HelloMessage h;
    FramedFrame view = c.headers[0];
    EXPECT_FALSE(view.decode(h));  // wrong type
}

TEST(FramedDecoder, EndlessGarbageNeverStallsOrOverruns) {
    std::mt19937 rng(17);
    Bytes garbage(100000);
    for (auto& b : garbage) {
        b = rng() % 4 == 0 ? protocol::kFramedSync0 : rng() % 3 == 0 ? protocol::kFramedSync1 : uint8_t(rng());
    }
    FramedDecoder d;
    size_t frames = 0;
    d.feed(garbage.data(), garbage.size(), [&](const FramedFrame&) { ++frames; });
    EXPECT_EQ(frames, 0u);
    EXPECT_LE(d.buffered(), protocol::kFramedMaxFrameBytes);
    EXPECT_EQ(d.counters().bytes, garbage.size());
    EXPECT_EQ(d.counters().discardedBytes + d.buffered(), garbage.size());
}

// ---------------------------------------------------------------------------------------------------------------
// Handshake
// ---------------------------------------------------------------------------------------------------------------

// A framed device: answers Hello.
Bytes deviceAnswer(const Bytes& request, uint16_t replyNonceDelta = 0) {
    FramedDecoder d;
    Bytes out;
    d.feed(request.data(), request.size(), [&](const FramedFrame& f) {
        HelloMessage hello;
        if (!f.decode(hello)) {
            return;
        }
        HelloReplyMessage reply;
        protocol::prepareHelloReply(hello, reply);
        reply.nonce = uint16_t(reply.nonce + replyNonceDelta);
        reply.deviceKind = uint8_t(FramedDeviceKind::Rimu);
        reply.firmwareVersion[0] = 2;
        reply.capabilities = kFramedCapLsm6ds33 | kFramedCapBno055 | kFramedCapSimulated;
        reply.lsmGyroRangeDps = 1000;
        out.resize(protocol::kFramedMaxFrameBytes);
        out.resize(protocol::encodeMessage(reply, 0, 123, out.data(), uint16_t(out.size())));
    });
    return out;
}

bool feedHost(protocol::FramedHandshake& h, const Bytes& bytes) {
    FramedDecoder d;
    bool any = false;
    d.feed(bytes.data(), bytes.size(), [&](const FramedFrame& f) { any = h.onFrame(f) || any; });
    return any;
}

TEST(FramedHandshake, FramedDeviceAnswers) {
    protocol::FramedHandshake h;
    Bytes hello(32);
    hello.resize(h.start(1000, 0x4242, hello.data(), uint16_t(hello.size())));
    ASSERT_EQ(hello.size(), 20u);
    EXPECT_EQ(h.state(), protocol::FramedHandshakeState::AwaitingReply);
    EXPECT_EQ(std::count(hello.begin(), hello.end(), 0x53), 0);
    EXPECT_FALSE(feedHost(h, deviceAnswer(hello, 1)));  // another nonce: not our reply
    EXPECT_EQ(h.state(), protocol::FramedHandshakeState::AwaitingReply);
    EXPECT_TRUE(feedHost(h, deviceAnswer(hello)));
    EXPECT_EQ(h.state(), protocol::FramedHandshakeState::Framed);
    EXPECT_TRUE(h.versionCompatible());
    EXPECT_TRUE(h.schemaMatches());
    EXPECT_EQ(h.reply().deviceKind, uint8_t(FramedDeviceKind::Rimu));
    EXPECT_EQ(h.reply().lsmGyroRangeDps, 1000);
    uint8_t out[32];
    EXPECT_EQ(h.poll(999999, out, 32), 0);  // done: nothing more to send
    EXPECT_EQ(h.state(), protocol::FramedHandshakeState::Framed);
}

TEST(FramedHandshake, SilenceMeansLegacyAfterEveryAttempt) {
    protocol::FramedHandshake h({250, 3});
    Bytes first(32);
    first.resize(h.start(0xFFFFFF00u, 7, first.data(), 32));  // the clock wraps during the handshake
    uint8_t out[32];
    EXPECT_EQ(h.poll(0xFFFFFF00u + 249u, out, 32), 0);
    const uint16_t n2 = h.poll(0xFFFFFF00u + 250u, out, 32);
    ASSERT_EQ(n2, 20);
    const Bytes second(out, out + n2);
    EXPECT_NE(second, first);  // a new nonce
    EXPECT_EQ(h.attemptsMade(), 2);
    EXPECT_FALSE(feedHost(h, deviceAnswer(first)));  // a late answer to the first Hello is not taken
    EXPECT_EQ(h.poll(0x00000100u, out, 32), 20);     // 262 ms after the second
    EXPECT_EQ(h.attemptsMade(), 3);
    EXPECT_EQ(h.poll(0x00000100u + 249u, out, 32), 0);
    EXPECT_EQ(h.state(), protocol::FramedHandshakeState::AwaitingReply);
    EXPECT_EQ(h.poll(0x00000100u + 250u, out, 32), 0);
    EXPECT_EQ(h.state(), protocol::FramedHandshakeState::Legacy);
    EXPECT_FALSE(feedHost(h, deviceAnswer(second)));  // too late
    EXPECT_EQ(h.state(), protocol::FramedHandshakeState::Legacy);
}

TEST(FramedHandshake, HelloIsHarmlessToLegacyDevices) {
    for (uint32_t nonce = 0; nonce < 65536; nonce += 5) {
        uint8_t f[20];
        uint16_t used = 0;
        ASSERT_EQ(protocol::encodeHelloFrame(uint16_t(nonce), f, 20, used), 20);
        ASSERT_EQ(std::count(f, f + 20, 0x53), 0) << nonce;
        // A legacy jig answers "Header errado" per byte and never starts receiving; a legacy RIMU sees no command.
        protocol::JigDeviceParser jig;
        protocol::RimuCommandParser rimu;
        for (uint8_t b : f) {
            ASSERT_EQ(jig.push(b).event, protocol::JigDeviceEvent::HeaderError);
            ASSERT_NE(rimu.push(b), protocol::RimuCommandEvent::Command);
        }
        ASSERT_EQ(jig.stage(), protocol::JigParserStage::WaitHeader);
    }
    // A nonce whose bytes hold 0x53 is skipped.
    uint8_t f[20];
    uint16_t used = 0;
    protocol::encodeHelloFrame(0x5300, f, 20, used);
    EXPECT_NE(used, 0x5300);
    EXPECT_EQ(protocol::encodeHelloFrame(0, f, 19, used), 0);
}

// ---------------------------------------------------------------------------------------------------------------
// Timestamps
// ---------------------------------------------------------------------------------------------------------------

TEST(TimestampUnwrapper, ExtendsAcrossWraps) {
    protocol::TimestampUnwrapper u;
    EXPECT_EQ(u.unwrap(0xFFFFFF00u), 0xFFFFFF00ull);
    EXPECT_EQ(u.unwrap(0x00000010u), 0x100000010ull);
    EXPECT_EQ(u.unwrap(0x00000005u), 0x100000005ull);  // slightly older: just below
    EXPECT_EQ(u.unwrap(0x7FFFFFFFu), 0x17FFFFFFFull);
    EXPECT_EQ(u.unwrap(0xF0000000u), 0x1F0000000ull);
    EXPECT_EQ(u.unwrap(0x00000000u), 0x200000000ull);
    u.reset();
    EXPECT_EQ(u.unwrap(10), 10ull);
    EXPECT_EQ(u.unwrap(5), 5ull);
    EXPECT_EQ(u.unwrap(0xFFFFFFF0u), 0ull);  // older than the first: clamped at 0
    // One timestamp a second for 3 hours, starting near the wrap.
    protocol::TimestampUnwrapper v;
    uint64_t t = 4000000000ull;
    for (int i = 0; i < 10800; ++i, t += 1000000ull) {
        ASSERT_EQ(v.unwrap(uint32_t(t & 0xFFFFFFFFull)), t);
    }
}

}  // namespace
