// SPDX-License-Identifier: Apache-2.0
// Every legacy action end to end on the host board: the 5-byte command goes in, the app's legacy stream decoder
// (RimuLegacyStreamDecoder) reads the output. Checked: fs·T packets and bytes, no slip, the packet period, every field
// equal to the counts of the chip's reading at the firmware's read (and within half a count of the sensor model's
// physical value at the datasheet scale), the trigger wait, the BNO055 status replies, stop, and commands sent
// byte by byte.
#include "FirmwareTestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace rimu::firmware::test {
namespace {

constexpr std::uint64_t kMs = 1000000ULL;

bool waits(std::uint8_t action) { return action == 0xA8 || action == 0xA9 || action == 0xC1; }

/// The reading behind the n-th data read of a chip, for the n-th packet that carries its fields.
struct ReadCursor {
    const std::vector<host::DataRead>* reads = nullptr;
    std::size_t next = 0;
    const sim::RimuReading* take() {
        if (reads == nullptr || next >= reads->size()) {
            return nullptr;
        }
        return &(*reads)[next++].reading;
    }
};

void expectTriad(const std::int16_t* got, const std::int16_t* counts, const sim::Vec3& physical, double lsb,
                 const char* what, std::size_t k) {
    for (std::uint8_t i = 0; i < 3; ++i) {
        EXPECT_EQ(got[i], counts[i]) << what << " axis " << int{i} << " packet " << k;
        EXPECT_LE(std::abs(got[i] * lsb - physical[i]), 0.5 * lsb + 1e-9)
            << what << " axis " << int{i} << " packet " << k;
    }
}

class LegacyActionTest : public ::testing::TestWithParam<std::uint8_t> {};

TEST_P(LegacyActionTest, StreamsFsTimesTPacketsOfTheSensorModelsValues) {
    const std::uint8_t action = GetParam();
    const proto::RimuStreamLayout* layout = proto::rimuStreamLayout(action);
    ASSERT_NE(layout, nullptr);
    constexpr std::uint16_t kSeconds = 2;
    Rig rig;
    host::HostBoard& board = rig.fw->board();
    board.lsm()->setRecording(true);
    board.lis()->setRecording(true);
    board.bno()->setRecording(true);
    const std::uint64_t commandAt = board.nowNs();
    const std::uint64_t triggerAt = commandAt + 300 * kMs;
    if (waits(action)) {
        board.setTrigger([triggerAt](std::uint64_t t) { return t >= triggerAt; });
    }
    rig.command(action, kSeconds);
    rig.run(kSeconds + 0.6);

    const std::uint32_t expected = std::uint32_t{layout->rateHz} * kSeconds;
    const std::vector<proto::RimuStreamItem> items = decodeLegacy(action, rig.capture.bytes);
    std::vector<proto::RimuSample> samples;
    for (const proto::RimuStreamItem& item : items) {
        ASSERT_EQ(item.kind, proto::RimuStreamItemKind::Sample) << "slip at offset " << item.slip.offset;
        EXPECT_EQ(item.sample.flags, 0) << "implausible packet " << item.sample.index;
        samples.push_back(item.sample);
    }
    ASSERT_EQ(samples.size(), expected);
    EXPECT_EQ(rig.capture.bytes.size(), std::size_t{expected} / layout->cycleLength * layout->cycleBytes);
    EXPECT_EQ(rig.fw->app().stats().packets, expected);
    EXPECT_EQ(rig.fw->app().stats().sensorErrors, 0u);
    EXPECT_EQ(rig.fw->app().state(), RimuAppState::Idle);

    // One UART chunk per packet; the packets leave at the action's rate, after the trigger for the waiting actions.
    ASSERT_EQ(rig.capture.chunks.size(), expected);
    const double first = static_cast<double>(rig.capture.chunks.front().second);
    const double last = static_cast<double>(rig.capture.chunks.back().second);
    // (Chunk times are when a packet's last byte left: packets of different lengths differ by their transmission.)
    EXPECT_NEAR((last - first) * 1e-9, (expected - 1.0) / layout->rateHz, 0.003);
    if (waits(action)) {
        EXPECT_GE(first, static_cast<double>(triggerAt));
        EXPECT_LE(first, static_cast<double>(triggerAt + 5 * kMs));  // a tick, the reads, 44 bytes at 230400 baud
    } else {
        EXPECT_LE(first, static_cast<double>(commandAt + 5 * kMs));
    }

    // Field values: packet k carries the reading of the chip's read for it.
    const sim::RimuModelParams& p = board.sensorModel().params();
    ReadCursor lsm{&board.lsm()->dataReads()}, lis{&board.lis()->dataReads()}, bno{&board.bno()->dataReads()};
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const proto::RimuSample& s = samples[k];
        if (s.has(proto::RimuField::LsmGyro)) {
            const sim::RimuReading* r = lsm.take();
            ASSERT_NE(r, nullptr);
            expectTriad(s.lsmGyro, r->raw.lsmGyro, r->lsmGyr, p.lsm.gyro.lsb, "LSM gyro", k);
            expectTriad(s.lsmAcc, r->raw.lsmAcc, r->lsmAcc, p.lsm.acc.lsb, "LSM acc", k);
            if (s.has(proto::RimuField::LsmTemp)) {
                EXPECT_EQ(s.lsmTemp, r->raw.lsmTemp);
                EXPECT_NEAR(s.lsmTemp / proto::kLsmTempLsbPerC + proto::kLsmTempOffsetC, r->temperature, 0.5 / 16.0);
            }
        }
        if (s.has(proto::RimuField::LisMag)) {
            const sim::RimuReading* r = lis.take();
            ASSERT_NE(r, nullptr);
            expectTriad(s.lisMag, r->raw.lisMag, r->lisMag, p.lis.mag.lsb, "LIS mag", k);
        }
        if (s.has(proto::RimuField::BnoAcc) || s.has(proto::RimuField::BnoQuat)) {
            const sim::RimuReading* r = bno.take();
            ASSERT_NE(r, nullptr);
            if (s.has(proto::RimuField::BnoAcc)) {
                expectTriad(s.bnoAcc, r->raw.bnoAcc, r->bnoAcc, p.bno.acc.lsb, "BNO acc", k);
                expectTriad(s.bnoGyro, r->raw.bnoGyro, r->bnoGyr, p.bno.gyro.lsb, "BNO gyro", k);
            }
            if (s.has(proto::RimuField::BnoMag)) {
                expectTriad(s.bnoMag, r->raw.bnoMag, r->bnoMag, p.bno.mag.lsb, "BNO mag", k);
            }
            if (s.has(proto::RimuField::BnoQuat)) {
                const double q[4] = {r->bnoQuat.w, r->bnoQuat.x, r->bnoQuat.y, r->bnoQuat.z};
                for (int i = 0; i < 4; ++i) {
                    EXPECT_EQ(s.bnoQuat[i], r->raw.bnoQuat[i]);
                    EXPECT_NEAR(s.bnoQuat[i] / proto::kBnoQuatLsb, q[i], 0.5 / 16384.0 + 1e-9);
                }
            }
            if (s.has(proto::RimuField::BnoLinAcc)) {
                expectTriad(s.bnoLinAcc, r->raw.bnoLinAcc, r->bnoLinAcc, p.bno.acc.lsb, "BNO linear acc", k);
            }
        }
    }
    // Exactly one chip read per packet that needs it (no extra reads, none missing).
    EXPECT_EQ(lsm.next, board.lsm()->dataReads().size());
    EXPECT_EQ(lis.next, board.lis()->dataReads().size());
    EXPECT_EQ(bno.next, board.bno()->dataReads().size());
}

std::string actionName(const ::testing::TestParamInfo<std::uint8_t>& info) {
    char name[8];
    std::snprintf(name, sizeof name, "x%02X", info.param);
    return name;
}

INSTANTIATE_TEST_SUITE_P(EveryStreamingAction, LegacyActionTest,
                         ::testing::Values(0xA0, 0xA1, 0xA2, 0xA3, 0xA4, 0xA5, 0xA6, 0xA7, 0xA8, 0xA9, 0xAA, 0xC0,
                                           0xC1),
                         actionName);

proto::BnoStatus statusReply(Rig& rig, std::uint8_t action, double wait = 0.05) {
    rig.capture.clear();
    rig.command(action, 0);
    rig.run(wait);
    proto::BnoStatus st;
    EXPECT_EQ(rig.capture.bytes.size(), proto::kBnoStatusBytes);
    EXPECT_TRUE(rig.capture.bytes.size() >= 7 && proto::decodeBnoStatus(rig.capture.bytes.data(), st));
    return st;
}

TEST(LegacyStatusTest, BnoStatusReportsCalibrationSelfTestAndFusion) {
    Rig rig;
    const proto::BnoStatus early = statusReply(rig, 0xB0);
    EXPECT_EQ(early.echo, 0xB0);
    EXPECT_EQ(early.calibStat, 0x00);  // NDOF entered during power-up, not calibrated yet
    EXPECT_EQ(early.selfTest, 0x0F);
    EXPECT_EQ(early.sysStatus, static_cast<std::uint8_t>(proto::BnoSystemStatus::FusionRunning));
    EXPECT_EQ(early.sysClkStatus, 0);
    rig.run(1.5);
    const proto::BnoStatus mid = statusReply(rig, 0xB1);  // READ_CALIBRATION: the same reply, its own echo
    EXPECT_EQ(mid.echo, 0xB1);
    EXPECT_EQ(mid.gyroCalibration(), 3);
    EXPECT_EQ(mid.accCalibration(), 1);
    EXPECT_EQ(mid.magCalibration(), 2);
    EXPECT_EQ(mid.sysCalibration(), 1);
    rig.run(3.0);
    EXPECT_EQ(statusReply(rig, 0xB0).calibStat, 0xFF);
    // TRIGGER_AUTO_TEST: the self-test runs (about 0.5 s), then the reply carries its result.
    rig.fw->board().bno()->options().selfTestResult = 0x0B;  // magnetometer failed
    const proto::BnoStatus tested = statusReply(rig, 0xB2, 1.0);
    EXPECT_EQ(tested.echo, 0xB2);
    EXPECT_EQ(tested.selfTest, 0x0B);
    EXPECT_EQ(tested.sysStatus, 5);  // back in NDOF
    EXPECT_EQ(rig.fw->app().stats().statusReplies, 4u);
}

TEST(LegacyStatusTest, WithoutABno055TheReplySaysSystemError) {
    host::HostBoardParams params;
    params.bnoPresent = false;
    Rig rig(params);
    EXPECT_EQ(rig.fw->app().bnoStatus(), SensorStatus::NotFound);
    const proto::BnoStatus st = statusReply(rig, 0xB0);
    EXPECT_EQ(st.sysStatus, static_cast<std::uint8_t>(proto::BnoSystemStatus::SystemError));
    EXPECT_EQ(st.calibStat, 0);
}

TEST(LegacyControlTest, StopEndsTheStreamAtOnce) {
    Rig rig;
    rig.command(0xA5, 60);
    rig.run(1.0);
    rig.command(0xEE, 0);
    rig.run(0.001);
    const std::size_t atStop = rig.capture.bytes.size();
    rig.run(1.0);
    EXPECT_EQ(rig.capture.bytes.size(), atStop);
    EXPECT_EQ(atStop % 44, 0u);
    EXPECT_NEAR(static_cast<double>(atStop / 44), 100.0, 1.0);
    EXPECT_EQ(rig.fw->app().stats().stops, 1u);
    EXPECT_EQ(rig.fw->app().state(), RimuAppState::Idle);
}

TEST(LegacyControlTest, ANewCommandReplacesTheRunningStream) {
    Rig rig;
    rig.command(0xA0, 60);
    rig.run(0.5);
    rig.command(0xA3, 1);
    rig.run(1.5);
    // Whole 12-byte LSM packets, then exactly the 100 BNO packets of the second command.
    const std::size_t total = rig.capture.bytes.size();
    ASSERT_GT(total, 100u * 18u);
    const std::size_t lsmBytes = total - 100u * 18u;
    EXPECT_EQ(lsmBytes % 12, 0u);
    EXPECT_NEAR(static_cast<double>(lsmBytes / 12), 250.0, 2.0);
    const std::vector<std::uint8_t> tail(rig.capture.bytes.begin() + static_cast<std::ptrdiff_t>(lsmBytes),
                                         rig.capture.bytes.end());
    std::size_t n = 0;
    for (const proto::RimuStreamItem& item : decodeLegacy(0xA3, tail)) {
        EXPECT_EQ(item.kind, proto::RimuStreamItemKind::Sample);
        EXPECT_EQ(item.sample.flags, 0);
        ++n;
    }
    EXPECT_EQ(n, 100u);
    EXPECT_EQ(rig.fw->app().stats().stops, 1u);
}

TEST(LegacyControlTest, ZeroDurationUnknownCodesAndWrongHeadersSendNothing) {
    Rig rig;
    rig.command(0xA5, 0);
    rig.command(0x42, 10);
    const std::uint8_t garbage[] = {0x00, 0x53, 0x00, 0xAC, 0xA5, 0x00, 0x01};  // the header is broken
    rig.fw->hostWrite(garbage, sizeof garbage);
    rig.run(1.5);
    EXPECT_TRUE(rig.capture.bytes.empty());
    EXPECT_EQ(rig.fw->app().stats().unknownCommands, 1u);
    EXPECT_EQ(rig.fw->app().stats().streams, 0u);
}

TEST(LegacyControlTest, CommandBytesSentOneAtATimeWithPauses) {
    // The 1 kHz and 0xA6 scripts send the five bytes with 0.1 s pauses.
    Rig rig;
    std::uint8_t c[5];
    proto::encodeRimuCommand(proto::RimuCommand{0xA7, 1}, c);
    for (std::uint8_t b : c) {
        rig.fw->hostWrite(&b, 1);
        rig.run(0.1);
    }
    rig.run(1.2);
    std::size_t n = 0;
    for (const proto::RimuStreamItem& item : decodeLegacy(0xA7, rig.capture.bytes)) {
        EXPECT_EQ(item.kind, proto::RimuStreamItemKind::Sample);
        ++n;
    }
    EXPECT_EQ(n, 750u);
    EXPECT_EQ(rig.capture.bytes.size(), 75u * (9u * 12u + 18u));
}

TEST(LegacyRobustnessTest, BnoClockStretchingBeyondTheTimeoutKeepsTheStreamLength) {
    Rig rig;
    rig.fw->board().bno()->options().stretchUs = 300.0;  // within the timeout: only slower
    rig.command(0xA5, 1);
    rig.run(1.2);
    EXPECT_EQ(rig.capture.bytes.size(), 100u * 44u);
    EXPECT_EQ(rig.fw->app().stats().sensorErrors, 0u);
    EXPECT_EQ(rig.fw->app().stats().samplesLate, 0u);
    // Beyond the 10 ms timeout: the BNO fields repeat the last good values and every packet is still sent, late
    // (two 10 ms timeouts per sample exceed the 10 ms period).
    rig.capture.clear();
    rig.fw->board().bno()->options().stretchUs = 20000.0;
    rig.command(0xA5, 1);
    rig.run(5.0);
    ASSERT_EQ(rig.capture.bytes.size(), 100u * 44u);
    const std::vector<proto::RimuStreamItem> items = decodeLegacy(0xA5, rig.capture.bytes);
    ASSERT_EQ(items.size(), 100u);
    for (const proto::RimuStreamItem& item : items) {
        EXPECT_EQ(item.kind, proto::RimuStreamItemKind::Sample);
        for (int i = 0; i < 4; ++i) {
            EXPECT_EQ(item.sample.bnoQuat[i], items.front().sample.bnoQuat[i]);
        }
    }
    EXPECT_EQ(rig.fw->app().stats().sensorErrors, 100u);
    EXPECT_GT(rig.fw->app().stats().samplesLate, 50u);
    EXPECT_EQ(rig.fw->app().bno().errors(), 200u);  // each read tried twice
}

}  // namespace
}  // namespace rimu::firmware::test
