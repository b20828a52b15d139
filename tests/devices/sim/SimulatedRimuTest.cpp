// SPDX-License-Identifier: Apache-2.0
// The simulated RIMU: packet counts and layouts per action, counts against the host formulas, known answers at rest,
// determinism, clock drift, status, stop, and the framed protocol. Simulated time only.
#include "devices/sim/SimulatedRimu.hpp"
#include "engine/io/LegacyScaling.hpp"

#include "rimu/core/protocol/FramedProtocol.hpp"
#include "rimu/core/protocol/RimuLegacy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

namespace sim = rimu::devices::sim;
namespace proto = rimu::core::protocol;
namespace legacy = rimu::engine::legacy;
using rimu::engine::LabScaling;

constexpr uint8_t kStreamingActions[] = {0xA0, 0xA1, 0xA2, 0xA3, 0xA4, 0xA5, 0xA6, 0xA7, 0xA8, 0xA9, 0xAA, 0xC0, 0xC1};

sim::SimRimuParams quietLink(double driftPpm = 0.0) {
    sim::SimRimuParams p;
    p.link = sim::SimLinkParams{0.0, 0.0, 0.0};
    p.clockDriftPpm = driftPpm;
    return p;
}

QByteArray command(uint8_t action, uint16_t seconds) {
    uint8_t b[proto::kRimuCommandBytes];
    EXPECT_TRUE(proto::encodeRimuCommand(proto::RimuCommand{action, seconds}, b));
    return QByteArray(reinterpret_cast<const char*>(b), proto::kRimuCommandBytes);
}

std::vector<sim::TimedBytes> runFor(sim::SimulatedRimu& rimu, double until, double step = 0.01) {
    std::vector<sim::TimedBytes> out;
    for (double t = rimu.now(); t < until;) {
        t = std::min(until, t + step);
        rimu.advanceTo(t);
        for (sim::TimedBytes& b : rimu.readTimed()) {
            out.push_back(std::move(b));
        }
    }
    return out;
}

QByteArray concat(const std::vector<sim::TimedBytes>& chunks) {
    QByteArray all;
    for (const sim::TimedBytes& c : chunks) {
        all.append(c.bytes);
    }
    return all;
}

TEST(SimulatedRimu, StreamsFsTimesTPacketsOfTheActionsLayout) {
    for (const uint8_t action : kStreamingActions) {
        const proto::RimuStreamLayout* layout = proto::rimuStreamLayout(action);
        ASSERT_NE(layout, nullptr);
        sim::SimulatedRimu rimu(quietLink(), 5);
        std::vector<sim::RimuReading> readings;
        rimu.setReadingObserver([&](const sim::RimuReading& r) { readings.push_back(r); });
        const uint16_t seconds = 2;
        rimu.write(command(action, seconds));
        const std::vector<sim::TimedBytes> chunks = runFor(rimu, seconds + 1.0);
        const uint32_t n = static_cast<uint32_t>(layout->rateHz) * seconds;
        EXPECT_EQ(readings.size(), n) << std::hex << int(action);
        EXPECT_EQ(rimu.stats().packets, n);
        EXPECT_FALSE(rimu.streaming());
        // One chunk per packet, each of the length the cycle gives it.
        ASSERT_EQ(chunks.size(), n);
        for (uint32_t k = 0; k < n; ++k) {
            const proto::RimuPacket packet = layout->cycle[k % layout->cycleLength];
            ASSERT_EQ(chunks[k].bytes.size(), proto::rimuPacketLayout(packet).bytes) << k;
        }
        // Core's decoder reads the stream back sample by sample, plausible and without a slip.
        const QByteArray all = concat(chunks);
        proto::RimuStreamDecoder decoder(action);
        std::vector<proto::RimuSample> samples;
        decoder.feed(reinterpret_cast<const uint8_t*>(all.constData()), static_cast<size_t>(all.size()),
                     [&](const proto::RimuStreamItem& item) {
                         EXPECT_EQ(item.kind, proto::RimuStreamItemKind::Sample);
                         samples.push_back(item.sample);
                     });
        decoder.finish();
        proto::RimuStreamItem item;
        while (decoder.next(item)) {
            samples.push_back(item.sample);
        }
        ASSERT_EQ(samples.size(), n);
        EXPECT_EQ(decoder.counters().implausiblePackets, 0U) << std::hex << int(action);
        for (uint32_t k = 0; k < n; ++k) {
            const proto::RimuSample& s = samples[k];
            const proto::RimuSample& r = readings[k].raw;
            for (uint8_t f = 0; f < proto::kRimuFieldCount; ++f) {
                const auto field = static_cast<proto::RimuField>(f);
                if (!s.has(field)) {
                    continue;
                }
                const int16_t* got = proto::rimuFieldValues(s, field);
                const int16_t* want = proto::rimuFieldValues(r, field);
                for (uint8_t i = 0; i < proto::rimuFieldComponents(field); ++i) {
                    ASSERT_EQ(got[i], want[i]) << "action " << int(action) << " sample " << k << " field " << int(f);
                }
            }
        }
    }
}

// Host formula of §2.3 for a count, and the model's sensitivity: physical = count·lsb within lsb/2, and the lab's
// formula gives count·hostPerCount, i.e. physical·hostPerCount/lsb.
void expectCounts(const int16_t* counts, const sim::Vec3& physical, double lsb, legacy::Sensor sensor,
                  double hostPerCount, const char* what) {
    for (uint8_t i = 0; i < 3; ++i) {
        const double host = legacy::scaleRaw(sensor, LabScaling::JigRun, i, counts[i]);
        EXPECT_NEAR(host, counts[i] * hostPerCount, 1e-12 * std::abs(host) + 1e-15) << what;
        EXPECT_NEAR(host * (lsb / hostPerCount), physical[i], 0.5 * lsb * (1.0 + 1e-9)) << what << " axis " << int(i);
    }
}

TEST(SimulatedRimu, CountsScaledByTheHostFormulasGiveThePhysicalValues) {
    for (const bool hostExact : {false, true}) {
        sim::SimRimuParams p = quietLink();
        if (hostExact) {
            p.model = p.model.hostExactScales();
        }
        sim::SimulatedRimu rimu(p, 9);
        // A scripted rotation about a tilted axis so that every axis carries signal.
        rimu.setMotion([](double t) {
            sim::JigMotionState s;
            s.baseRateDps = 40.0;
            s.baseDeg = 40.0 * t;
            s.topRateDps = -25.0;
            s.topDeg = -25.0 * t;
            return s;
        });
        std::vector<sim::RimuReading> readings;
        rimu.setReadingObserver([&](const sim::RimuReading& r) { readings.push_back(r); });
        rimu.write(command(0xA5, 3));
        runFor(rimu, 4.0);
        ASSERT_EQ(readings.size(), 300U);
        const sim::RimuModelParams& m = p.model;
        for (const sim::RimuReading& r : readings) {
            expectCounts(r.raw.lsmGyro, r.lsmGyr, m.lsm.gyro.lsb, legacy::Sensor::LsmGyr, 1000.0 / 32768.0, "lsm gyro");
            expectCounts(r.raw.lsmAcc, r.lsmAcc, m.lsm.acc.lsb, legacy::Sensor::LsmAcc, 8.0 / 32768.0, "lsm acc");
            expectCounts(r.raw.lisMag, r.lisMag, m.lis.mag.lsb, legacy::Sensor::LisMag, 40.0 / 32768.0, "lis");
            expectCounts(r.raw.bnoAcc, r.bnoAcc, m.bno.acc.lsb, legacy::Sensor::BnoAcc, 8.0 / 8192.0, "bno acc");
            expectCounts(r.raw.bnoGyro, r.bnoGyr, m.bno.gyro.lsb, legacy::Sensor::BnoGyr, 2000.0 / 32768.0, "bno gyro");
            expectCounts(r.raw.bnoMag, r.bnoMag, m.bno.mag.lsb, legacy::Sensor::BnoMag, 40.0 / 16384.0, "bno mag");
            const double q[4] = {r.bnoQuat.w, r.bnoQuat.x, r.bnoQuat.y, r.bnoQuat.z};
            for (int i = 0; i < 4; ++i) {
                EXPECT_NEAR(r.raw.bnoQuat[i] / legacy::kQuatLsb, q[i], 0.5 / legacy::kQuatLsb);
            }
            EXPECT_NEAR(legacy::lsmTemperature(r.raw.lsmTemp), r.temperature, 0.5 / 16.0);
        }
        if (hostExact) {
            // With the host's own full scales the lab's formulas give back the physical gyro and acc values.
            const sim::RimuReading& r = readings.back();
            for (uint8_t i = 0; i < 3; ++i) {
                EXPECT_NEAR(legacy::scaleRaw(legacy::Sensor::LsmGyr, LabScaling::JigRun, i, r.raw.lsmGyro[i]),
                            r.lsmGyr[i], 0.5 * 1000.0 / 32768.0);
                EXPECT_NEAR(legacy::scaleRaw(legacy::Sensor::BnoAcc, LabScaling::JigRun, i, r.raw.bnoAcc[i]),
                            r.bnoAcc[i], 0.5 / 1024.0);
            }
        }
    }
}

TEST(SimulatedRimu, IdealBoardAtRestGivesKnownCounts) {
    sim::SimRimuParams p = quietLink();
    p.model = sim::RimuModelParams::ideal();
    sim::SimulatedRimu rimu(p, 1);
    std::vector<sim::RimuReading> readings;
    rimu.setReadingObserver([&](const sim::RimuReading& r) { readings.push_back(r); });
    rimu.write(command(0xA5, 1));
    runFor(rimu, 2.0);
    ASSERT_EQ(readings.size(), 100U);
    const proto::RimuSample& s = readings.back().raw;
    // Gravity 9.7865 m/s² (0.997945 g) up, field (0, 18.72, 14.37) µT, board level and facing east (x).
    EXPECT_EQ(s.lsmAcc[0], 0);
    EXPECT_EQ(s.lsmAcc[2], 4090);  // 0.997945 g / 0.244 mg = 4089.9
    EXPECT_EQ(s.bnoAcc[2], 979);   // 9.7865 m/s² at 100 LSB per m/s²
    EXPECT_EQ(s.lisMag[0], 0);
    EXPECT_EQ(s.lisMag[1], 1281);  // 18.72 µT · 68.42 LSB/µT = 1280.8
    EXPECT_EQ(s.lisMag[2], 983);   // 14.37 µT · 68.42 = 983.2
    EXPECT_EQ(s.bnoMag[1], 300);   // 18.72 µT · 16 = 299.5
    EXPECT_EQ(s.bnoMag[2], 230);   // 14.37 µT · 16 = 229.9
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(s.lsmGyro[i], 0);
        EXPECT_EQ(s.bnoGyro[i], 0);
    }
    EXPECT_EQ(s.bnoQuat[0], 16384);
    EXPECT_EQ(s.lsmTemp, 0);  // 25 °C
}

TEST(SimulatedRimu, SameSeedSameBytesOtherSeedOtherBytes) {
    auto stream = [](uint64_t seed) {
        sim::SimulatedRimu rimu(sim::SimRimuParams(), seed);
        rimu.write(command(0xA5, 2));
        return concat(runFor(rimu, 3.0, 0.007));
    };
    const QByteArray a = stream(11);
    EXPECT_EQ(a.size(), 200 * 44);
    EXPECT_EQ(stream(11), a);
    EXPECT_NE(stream(12), a);
}

TEST(SimulatedRimu, ClockDriftStretchesTheStream) {
    for (const double ppm : {0.0, 2500.0, -800.0}) {
        sim::SimulatedRimu rimu(quietLink(ppm), 3);
        rimu.advanceTo(0.3);
        rimu.write(command(0xA5, 60));
        const std::vector<sim::TimedBytes> chunks = runFor(rimu, 62.0, 0.05);
        ASSERT_EQ(chunks.size(), 6000U);
        const double span = chunks.back().time - chunks.front().time;
        EXPECT_NEAR(span, 5999.0 / 100.0 * (1.0 + ppm * 1e-6), 1e-9) << ppm;
        // Sample 0 starts startDelay after the command, on the device clock.
        EXPECT_NEAR(chunks.front().time, 0.3 + 0.005, 1e-12);
        for (size_t k = 1; k < chunks.size(); ++k) {
            EXPECT_GT(chunks[k].time, chunks[k - 1].time);
        }
    }
}

TEST(SimulatedRimu, LinkLatencyAndJitterKeepTheOrder) {
    sim::SimRimuParams p;  // 230400 baud, 12 ms, jitter 6 ms
    sim::SimulatedRimu rimu(p, 3);
    rimu.write(command(0xA5, 5));
    const std::vector<sim::TimedBytes> chunks = runFor(rimu, 6.0, 0.003);
    // A packet whose jitter would make it overtake the one before arrives together with it (one chunk).
    std::vector<double> arrival;
    for (const sim::TimedBytes& c : chunks) {
        ASSERT_EQ(c.bytes.size() % 44, 0);
        for (qsizetype i = 0; i < c.bytes.size() / 44; ++i) {
            arrival.push_back(c.time);
        }
    }
    ASSERT_EQ(arrival.size(), 500U);
    for (size_t k = 0; k < arrival.size(); ++k) {
        // The command arrives after its line time and the latency; sample k follows 5 ms later on the slow device
        // clock; the packet then takes its own line time and the latency (plus jitter).
        const double command = 5.0 * 10.0 / 230400.0 + 0.012;
        const double sample = command + 0.005 + static_cast<double>(k) / 100.0 * (1.0 + 2500e-6);
        EXPECT_GE(arrival[k], sample + 44 * 10.0 / 230400.0 + 0.012 - 1e-9) << k;
        EXPECT_LT(arrival[k], sample + 44 * 10.0 / 230400.0 + 0.012 + 0.04) << k;
        if (k > 0) {
            EXPECT_GE(arrival[k], arrival[k - 1]);
        }
    }
    EXPECT_LT(chunks.size(), arrival.size());  // jitter of 6 ms against 10 ms spacing merges some
}

TEST(SimulatedRimu, StatusStopAndUnknownCommands) {
    sim::SimulatedRimu rimu(quietLink(), 1);
    rimu.write(command(0xB0, 0));
    const QByteArray status = concat(runFor(rimu, 0.1));
    ASSERT_EQ(status.size(), proto::kBnoStatusBytes);
    proto::BnoStatus s;
    ASSERT_TRUE(proto::decodeBnoStatus(reinterpret_cast<const uint8_t*>(status.constData()), s));
    EXPECT_EQ(static_cast<uint8_t>(status.at(0)), 0x53);
    EXPECT_EQ(static_cast<uint8_t>(status.at(1)), 0xCA);
    EXPECT_EQ(s.sysCalibration(), 3);
    EXPECT_EQ(s.magCalibration(), 3);
    EXPECT_EQ(s.sysStatus, static_cast<uint8_t>(proto::BnoSystemStatus::FusionRunning));

    rimu.write(command(0xA5, 10));
    const QByteArray before = concat(runFor(rimu, 1.0));
    EXPECT_TRUE(rimu.streaming());
    rimu.write(command(0xEE, 0));
    const QByteArray after = concat(runFor(rimu, 3.0));
    EXPECT_FALSE(rimu.streaming());
    EXPECT_EQ(before.size() % 44, 0);
    EXPECT_LE(after.size(), 44);  // at most the packet already on its way
    EXPECT_EQ(rimu.stats().stops, 1U);

    rimu.write(command(0xB1, 0));
    rimu.write(QByteArray::fromHex("ffff53"));  // noise, then a header that never completes
    EXPECT_TRUE(concat(runFor(rimu, 4.0)).isEmpty());
    EXPECT_EQ(rimu.stats().unknownCommands, 1U);
}

TEST(SimulatedRimu, FramedHandshakeStartAndStop) {
    sim::SimulatedRimu rimu(quietLink(2500.0), 4);
    proto::FramedHandshake handshake;
    uint8_t hello[32];
    const uint16_t n = handshake.start(0, 1234, hello, sizeof hello);
    ASSERT_GT(n, 0);
    rimu.write(QByteArray(reinterpret_cast<const char*>(hello), n));
    proto::FramedDecoder decoder;
    std::vector<proto::FramedFrame> frames;
    std::vector<QByteArray> frameBytes;  // the decoder's pointers do not outlive the window
    auto take = [&](double until) {
        const QByteArray bytes = concat(runFor(rimu, until));
        decoder.feed(reinterpret_cast<const uint8_t*>(bytes.constData()), static_cast<size_t>(bytes.size()),
                     [&](const proto::FramedFrame& f) {
                         frames.push_back(f);
                         frameBytes.emplace_back(reinterpret_cast<const char*>(f.bytes), f.frameBytes());
                     });
    };
    take(0.1);
    ASSERT_EQ(frames.size(), 1U);
    // Decode again from our copy (the frame's pointers refer to the decoder's window).
    proto::FramedDecoder copy;
    proto::FramedFrame reply;
    copy.write(reinterpret_cast<const uint8_t*>(frameBytes[0].constData()),
               static_cast<uint16_t>(frameBytes[0].size()));
    ASSERT_TRUE(copy.next(reply));
    EXPECT_TRUE(handshake.onFrame(reply));
    EXPECT_EQ(handshake.state(), proto::FramedHandshakeState::Framed);
    EXPECT_TRUE(handshake.versionCompatible());
    EXPECT_TRUE(handshake.schemaMatches());
    EXPECT_NE(handshake.reply().capabilities & proto::kFramedCapSimulated, 0U);
    EXPECT_TRUE(rimu.framedMode());

    proto::StartMessage start;
    start.action = 0xA5;
    start.durationMs = 2000;
    uint8_t buf[proto::kFramedMaxFrameBytes];
    proto::FramedSender host;
    const uint16_t m = host.encode(start, 0, buf, sizeof buf);
    rimu.write(QByteArray(reinterpret_cast<const char*>(buf), m));
    frames.clear();
    frameBytes.clear();
    take(3.0);
    // Ack, then per sample RawLsm6ds33, RawLis3mdl, RawBno055, BnoQuaternion (200 samples), plus heartbeats.
    std::vector<proto::FramedFrame> lsm;
    int acks = 0;
    int beats = 0;
    int others = 0;
    for (const proto::FramedFrame& f : frames) {
        if (f.type == proto::AckMessage::kTypeId) {
            ++acks;
        } else if (f.type == proto::RawLsm6ds33Message::kTypeId) {
            lsm.push_back(f);
        } else if (f.type == proto::HeartbeatMessage::kTypeId) {
            ++beats;
        } else {
            ++others;
        }
    }
    EXPECT_EQ(acks, 1);
    EXPECT_EQ(others, 3 * 200);
    EXPECT_GE(beats, 2);
    ASSERT_EQ(lsm.size(), 200U);
    for (size_t k = 1; k < lsm.size(); ++k) {
        // Device timestamps 10 ms apart on the device clock (±1 µs rounding); each LSM frame is 5 frames later.
        EXPECT_NEAR(static_cast<double>(lsm[k].timestampUs - lsm[k - 1].timestampUs), 10000.0, 1.0);
        const int gap = static_cast<uint16_t>(lsm[k].sequence - lsm[k - 1].sequence);
        EXPECT_TRUE(gap == 4 || gap == 5) << gap;  // 4 frames per sample, and a heartbeat now and then
    }
    EXPECT_EQ(decoder.counters().crcErrors, 0U);
    EXPECT_EQ(decoder.counters().sequenceGaps, 0U);
    EXPECT_FALSE(rimu.streaming());
}

}  // namespace
