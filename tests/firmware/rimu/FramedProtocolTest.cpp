// SPDX-License-Identifier: Apache-2.0
// Our framed protocol on the host board: the capability/version handshake answered by the device (core's host
// FramedHandshake reaches Framed), Start/Stop with their Acks, sample frames with device timestamps at the sample
// period and gap-free sequence numbers, the heartbeat, the on-board Madgwick filter against the true tilt, bad
// requests, and the legacy protocol still working after a Hello.
#include "FirmwareTestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rimu::firmware::test {
namespace {

/// Says Hello with core's host handshake and returns it after the reply (or the timeout).
proto::FramedHandshake handshake(Rig& rig) {
    proto::FramedHandshake hs;
    std::uint8_t hello[32];
    const std::uint16_t n = hs.start(0, 0x1234, hello, sizeof hello);
    EXPECT_EQ(n, 20u);
    rig.fw->hostWrite(hello, n);
    rig.run(0.05);
    proto::FramedDecoder decoder;
    decoder.feed(rig.capture.bytes.data(), rig.capture.bytes.size(),
                 [&](const proto::FramedFrame& f) { hs.onFrame(f); });
    return hs;
}

proto::StartMessage startMessage(std::uint8_t action, std::uint32_t durationMs, std::uint16_t rateHz = 0) {
    proto::StartMessage s;
    s.action = action;
    s.durationMs = durationMs;
    s.rateHz = rateHz;
    return s;
}

TEST(FramedHandshakeTest, TheDeviceAnswersHelloWithItsIdentityAndRanges) {
    Rig rig;
    const proto::FramedHandshake hs = handshake(rig);
    ASSERT_EQ(hs.state(), proto::FramedHandshakeState::Framed);
    EXPECT_TRUE(hs.versionCompatible());
    EXPECT_TRUE(hs.schemaMatches());
    const proto::HelloReplyMessage& r = hs.reply();
    EXPECT_EQ(r.protocolVersion, proto::kFramedProtocolVersion);
    EXPECT_EQ(r.deviceKind, static_cast<std::uint8_t>(proto::FramedDeviceKind::Rimu));
    EXPECT_EQ(r.firmwareVersion[0], kFirmwareVersion[0]);
    const std::uint32_t caps = proto::kFramedCapLsm6ds33 | proto::kFramedCapLis3mdl | proto::kFramedCapBno055 |
                               proto::kFramedCapBnoQuaternion | proto::kFramedCapTemperature |
                               proto::kFramedCapFusedOrientation | proto::kFramedCapTrigger |
                               proto::kFramedCapSimulated;
    EXPECT_EQ(r.capabilities, caps);
    EXPECT_EQ(r.maxRateHz, 750);
    EXPECT_EQ(r.lsmGyroRangeDps, 1000);
    EXPECT_EQ(r.lsmAccRangeG, 8);
    EXPECT_EQ(r.lisMagRangeGauss, 4);
    EXPECT_TRUE(rig.fw->app().framedMode());
    // The reply is the device's first frame, stamped with its µs clock.
    const std::vector<Frame> frames = decodeFrames(rig.capture.bytes);
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0].sequence, 0);
    const double deviceUs = static_cast<double>(rig.fw->board().nowNs()) / 1000.0;
    EXPECT_NEAR(static_cast<double>(frames[0].timestampUs), deviceUs - 50000.0, 1000.0);
}

TEST(FramedHandshakeTest, WithoutSensorsTheCapabilitiesSaySo) {
    host::HostBoardParams params;
    params.lisPresent = false;
    params.bnoPresent = false;
    RimuAppConfig config;
    config.fusion = false;
    Rig rig(params, config);
    const proto::FramedHandshake hs = handshake(rig);
    ASSERT_EQ(hs.state(), proto::FramedHandshakeState::Framed);
    EXPECT_EQ(hs.reply().capabilities, proto::kFramedCapLsm6ds33 | proto::kFramedCapTemperature |
                                           proto::kFramedCapTrigger | proto::kFramedCapSimulated);
}

TEST(FramedStreamTest, SampleFramesCarryDeviceTimestampsAndGapFreeSequenceNumbers) {
    Rig rig;
    handshake(rig);
    rig.capture.clear();
    rig.frame(startMessage(0xA5, 2000), 7);
    rig.run(2.6);
    proto::FramedCounters counters;
    const std::vector<Frame> frames = decodeFrames(rig.capture.bytes, &counters);
    EXPECT_EQ(counters.discardedBytes, 0u);
    EXPECT_EQ(counters.crcErrors, 0u);
    ASSERT_FALSE(frames.empty());
    // Ack of the Start first; sequence numbers continue from the HelloReply (0) without a gap.
    proto::AckMessage ack;
    ASSERT_TRUE(frames[0].decode(ack));
    EXPECT_EQ(ack.messageType, static_cast<std::uint8_t>(proto::FramedType::Start));
    EXPECT_EQ(ack.sequence, 7);
    EXPECT_EQ(ack.status, static_cast<std::uint8_t>(proto::FramedAckStatus::Ok));
    for (std::size_t i = 0; i < frames.size(); ++i) {
        EXPECT_EQ(frames[i].sequence, static_cast<std::uint16_t>(i + 1)) << "frame " << i;
    }
    const std::vector<Frame> lsm = ofType(frames, proto::FramedType::RawLsm6ds33);
    const std::vector<Frame> lis = ofType(frames, proto::FramedType::RawLis3mdl);
    const std::vector<Frame> bno = ofType(frames, proto::FramedType::RawBno055);
    const std::vector<Frame> quat = ofType(frames, proto::FramedType::BnoQuaternion);
    EXPECT_EQ(lsm.size(), 200u);
    EXPECT_EQ(lis.size(), 200u);
    EXPECT_EQ(bno.size(), 200u);
    EXPECT_EQ(quat.size(), 200u);
    EXPECT_EQ(ofType(frames, proto::FramedType::FusedOrientation).size(), 100u);  // 50 Hz
    EXPECT_GE(ofType(frames, proto::FramedType::Heartbeat).size(), 2u);
    EXPECT_GE(ofType(frames, proto::FramedType::BnoCalibration).size(), 2u);
    // Timestamps: the sampling time on the device clock, one period apart; one sample's frames share it.
    for (std::size_t k = 1; k < lsm.size(); ++k) {
        const std::int64_t d = static_cast<std::int64_t>(lsm[k].timestampUs) - lsm[k - 1].timestampUs;
        EXPECT_NEAR(static_cast<double>(d), 10000.0, 2.0) << "sample " << k;
        EXPECT_EQ(lis[k].timestampUs, lsm[k].timestampUs);
        EXPECT_EQ(quat[k].timestampUs, lsm[k].timestampUs);
    }
    // Quaternion frames: unit norm at 2^14.
    for (const Frame& f : quat) {
        proto::BnoQuaternionMessage q;
        ASSERT_TRUE(f.decode(q));
        double n = 0.0;
        for (std::int16_t c : q.quat) {
            n += static_cast<double>(c) * c;
        }
        EXPECT_NEAR(std::sqrt(n), 16384.0, 10.0);
    }
    EXPECT_EQ(rig.fw->app().stats().framesDropped, 0u);
}

TEST(FramedStreamTest, AnOverloadedLinkDropsWholeFramesThatTheSequenceNumbersReveal) {
    // At 115200 baud the 500 Hz framed stream (≈ 22.5 kB/s) does not fit: the firmware drops whole frames when its
    // transmit buffer is full, and the host counts exactly those as lost from the sequence numbers.
    host::HostBoardParams params;
    params.uartBaud = 115200.0;
    Rig rig(params);
    handshake(rig);
    rig.capture.clear();
    rig.frame(startMessage(0xA2, 2000));
    rig.run(3.5);  // the stream, then heartbeats after it
    proto::FramedCounters counters;
    const std::vector<Frame> frames = decodeFrames(rig.capture.bytes, &counters);
    const RimuAppStats& stats = rig.fw->app().stats();
    EXPECT_GT(stats.framesDropped, 500u);
    EXPECT_EQ(counters.discardedBytes, 0u);  // never a partial frame
    EXPECT_EQ(counters.crcErrors, 0u);
    EXPECT_EQ(counters.lostFrames, stats.framesDropped);
    EXPECT_EQ(frames.size(), stats.frames - 1u);  // every frame sent arrived whole (all but the HelloReply)
    const std::size_t lsm = ofType(frames, proto::FramedType::RawLsm6ds33).size();
    EXPECT_LT(lsm, 1000u);
    EXPECT_GT(lsm, 300u);
    proto::HeartbeatMessage last;
    ASSERT_TRUE(ofType(frames, proto::FramedType::Heartbeat).back().decode(last));
    EXPECT_GT(last.framesDropped, 0u);
}

TEST(FramedStreamTest, HeartbeatReportsTheDevicesCounters) {
    Rig rig;
    handshake(rig);
    rig.capture.clear();
    rig.run(2.05);
    const std::vector<Frame> beats = ofType(decodeFrames(rig.capture.bytes), proto::FramedType::Heartbeat);
    ASSERT_EQ(beats.size(), 2u);
    proto::HeartbeatMessage a, b;
    ASSERT_TRUE(beats[0].decode(a));
    ASSERT_TRUE(beats[1].decode(b));
    EXPECT_NEAR(static_cast<double>(b.uptimeMs - a.uptimeMs), 1000.0, 1.0);
    EXPECT_EQ(b.state, 0);
    EXPECT_EQ(b.rxFrames, 1);                    // the Hello
    EXPECT_EQ(b.framesSent, a.framesSent + 2u);  // the first heartbeat and its BnoCalibration
    EXPECT_EQ(b.framesDropped, 0u);
}

TEST(FramedStreamTest, OnBoardFusionFollowsTheTrueTilt) {
    // A still board tilted by the jig's mount: the Madgwick IMU filter's gravity direction must match the truth.
    Rig rig{host::HostBoardParams{}, RimuAppConfig{}, sim::MotionSource{}};
    handshake(rig);
    rig.capture.clear();
    rig.frame(startMessage(0xA2, 3000));
    rig.run(3.2);
    const std::vector<Frame> fused = ofType(decodeFrames(rig.capture.bytes), proto::FramedType::FusedOrientation);
    ASSERT_EQ(fused.size(), 150u);
    proto::FusedOrientationMessage m;
    ASSERT_TRUE(fused.back().decode(m));
    EXPECT_EQ(m.filter, kFusionFilterMadgwickImu);
    EXPECT_EQ(m.flags & 2U, 2U);  // converged
    const double w = m.quat[0] / 1073741824.0, x = m.quat[1] / 1073741824.0, y = m.quat[2] / 1073741824.0,
                 z = m.quat[3] / 1073741824.0;
    EXPECT_NEAR(w * w + x * x + y * y + z * z, 1.0, 1e-5);
    // Earth z in body coordinates: the third row of R(q) (q: body → earth).
    const sim::Vec3 up{2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)};
    const sim::Vec3 truth = rig.fw->board().truthAt(rig.fw->board().nowNs()).specificForce;
    const double cosAngle = (up[0] * truth[0] + up[1] * truth[1] + up[2] * truth[2]) /
                            std::sqrt(truth[0] * truth[0] + truth[1] * truth[1] + truth[2] * truth[2]);
    const double angleDeg = std::acos(std::min(1.0, cosAngle)) * 180.0 / 3.14159265358979;
    EXPECT_LT(angleDeg, 2.5);  // the LSM's bias (≈ 30 mg) and misalignment (≈ 0.5°) bound it
    const double truthTilt =
        std::acos(truth[2] / std::sqrt(truth[0] * truth[0] + truth[1] * truth[1] + truth[2] * truth[2])) * 180.0 /
        3.14159265358979;
    EXPECT_GT(truthTilt, 2.0);  // the board is really tilted: the check is not trivially met by identity
}

TEST(FramedControlTest, StopAndBadRequests) {
    Rig rig;
    handshake(rig);
    rig.capture.clear();
    rig.frame(startMessage(0xA0, 0), 1);  // until Stop
    rig.run(1.0);
    rig.frame(startMessage(0xA1, 1000), 2);  // busy
    rig.run(0.01);
    proto::StopMessage stop;
    rig.frame(stop, 3);
    rig.run(0.01);
    rig.frame(startMessage(0xA5, 1000, 200), 4);  // a rate the mode does not have
    rig.frame(startMessage(0x42, 1000), 5);       // not a mode
    proto::HeartbeatMessage strange;              // a device-to-host type sent by the host
    rig.frame(strange, 6);
    rig.run(0.5);
    const std::vector<Frame> frames = decodeFrames(rig.capture.bytes);
    std::vector<proto::AckMessage> acks;
    for (const Frame& f : ofType(frames, proto::FramedType::Ack)) {
        proto::AckMessage a;
        ASSERT_TRUE(f.decode(a));
        acks.push_back(a);
    }
    ASSERT_EQ(acks.size(), 6u);
    const proto::FramedAckStatus want[6] = {proto::FramedAckStatus::Ok,          proto::FramedAckStatus::Busy,
                                            proto::FramedAckStatus::Ok,          proto::FramedAckStatus::Unsupported,
                                            proto::FramedAckStatus::Unsupported, proto::FramedAckStatus::UnknownType};
    for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_EQ(acks[i].sequence, i + 1);
        EXPECT_EQ(acks[i].status, static_cast<std::uint8_t>(want[i])) << "ack " << i;
    }
    const std::size_t samples = ofType(frames, proto::FramedType::RawLsm6ds33).size();
    EXPECT_NEAR(static_cast<double>(samples), 505.0, 3.0);  // 1.01 s at 500 Hz
    EXPECT_EQ(ofType(frames, proto::FramedType::RawLis3mdl).size(), 0u);
    EXPECT_EQ(rig.fw->app().state(), RimuAppState::Idle);
}

TEST(FramedControlTest, LegacyStreamsStillWorkAfterHelloAndHaveNoHeartbeatInside) {
    Rig rig;
    handshake(rig);
    rig.run(0.5);
    rig.capture.clear();
    rig.command(0xA5, 3);  // longer than the heartbeat period
    rig.run(3.2);
    EXPECT_EQ(rig.capture.bytes.size(), 300u * 44u);
    std::size_t n = 0;
    for (const proto::RimuStreamItem& item : decodeLegacy(0xA5, rig.capture.bytes)) {
        EXPECT_EQ(item.kind, proto::RimuStreamItemKind::Sample);
        EXPECT_EQ(item.sample.flags, 0);
        ++n;
    }
    EXPECT_EQ(n, 300u);
    // After the stream the heartbeat resumes.
    rig.capture.clear();
    rig.run(1.1);
    EXPECT_EQ(ofType(decodeFrames(rig.capture.bytes), proto::FramedType::Heartbeat).size(), 1u);
}

TEST(FramedControlTest, FramedTriggerWaitsForPa1) {
    Rig rig;
    handshake(rig);
    const std::uint64_t triggerAt = rig.fw->board().nowNs() + 400000000ULL;
    rig.fw->board().setTrigger([triggerAt](std::uint64_t t) { return t >= triggerAt; });
    rig.capture.clear();
    proto::StartMessage s = startMessage(0xA3, 500);
    s.flags = 1;
    rig.frame(s);
    rig.run(0.3);
    EXPECT_EQ(rig.fw->app().state(), RimuAppState::WaitingTrigger);
    EXPECT_TRUE(ofType(decodeFrames(rig.capture.bytes), proto::FramedType::RawBno055).empty());
    rig.run(0.7);
    const std::vector<Frame> bno = ofType(decodeFrames(rig.capture.bytes), proto::FramedType::RawBno055);
    ASSERT_EQ(bno.size(), 50u);
    EXPECT_GE(static_cast<std::uint64_t>(bno.front().timestampUs) * 1000ULL, triggerAt);
    EXPECT_LE(static_cast<std::uint64_t>(bno.front().timestampUs) * 1000ULL, triggerAt + 1000000ULL);
}

}  // namespace
}  // namespace rimu::firmware::test
