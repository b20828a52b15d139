// SPDX-License-Identifier: Apache-2.0
// The RIMU mounted on the jig, in-process on a stepped clock: the sensors see the jig's motion, and a slow-range-like
// run goes through both devices like a real acquisition.
#include "devices/profile/MotionProfile.hpp"
#include "devices/profile/ProfileTemplates.hpp"
#include "devices/sim/SimLab.hpp"

#include "rimu/core/protocol/JigProtocol.hpp"
#include "rimu/core/protocol/RimuLegacy.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <vector>

namespace {

namespace sim = rimu::devices::sim;
namespace motion = rimu::core::motion;
namespace proto = rimu::core::protocol;

constexpr double kPi = 3.14159265358979323846;

QByteArray sequenceBytes(const std::vector<motion::JigCommand>& commands) {
    std::vector<uint8_t> buf(proto::jigSequenceBytes(static_cast<uint16_t>(commands.size())));
    const proto::JigEncodeResult r = proto::encodeJigSequence(commands.data(), static_cast<uint16_t>(commands.size()),
                                                              buf.data(), static_cast<uint16_t>(buf.size()));
    EXPECT_TRUE(r.ok());
    return QByteArray(reinterpret_cast<const char*>(buf.data()), r.length);
}

QByteArray rimuCommand(uint8_t action, uint16_t seconds) {
    uint8_t b[proto::kRimuCommandBytes];
    proto::encodeRimuCommand(proto::RimuCommand{action, seconds}, b);
    return QByteArray(reinterpret_cast<const char*>(b), proto::kRimuCommandBytes);
}

struct LabRun {
    QByteArray jig;
    QByteArray rimu;
    std::vector<proto::RimuSample> samples;
    proto::RimuStreamCounters counters;
};

// What `rimu acquire` does, in-process: sequence, RIMU command, "St", then read both until the end.
LabRun acquire(sim::SimLab& lab, const std::vector<motion::JigCommand>& commands, uint16_t seconds) {
    LabRun r;
    lab.jig().write(sequenceBytes(commands));
    lab.advanceTo(0.5);
    lab.rimu().write(rimuCommand(0xA5, seconds));
    lab.jig().write(QByteArrayLiteral("St"));
    proto::RimuStreamDecoder decoder(0xA5);
    for (double t = 0.5; t < seconds + 2.0;) {
        t += 0.002;
        lab.advanceTo(t);
        r.jig.append(lab.jig().readAvailable());
        const QByteArray bytes = lab.rimu().readAvailable();
        r.rimu.append(bytes);
        decoder.feed(reinterpret_cast<const uint8_t*>(bytes.constData()), static_cast<size_t>(bytes.size()),
                     [&](const proto::RimuStreamItem& item) {
                         if (item.kind == proto::RimuStreamItemKind::Sample) {
                             r.samples.push_back(item.sample);
                         }
                     });
    }
    r.counters = decoder.counters();
    return r;
}

TEST(SimLab, TheRimuSeesTheJigsMotion) {
    sim::SimLabParams params;
    params.rimu.model = sim::RimuModelParams::ideal();
    sim::SimLab lab(params, 5);
    const std::vector<motion::JigCommand> commands = {
        motion::JigCommand::wait(500),
        motion::JigCommand{motion::MotorCommand::move(90.0, 60.0), motion::MotorCommand::wait(0)},
        motion::JigCommand{motion::MotorCommand::wait(0), motion::MotorCommand::move(45.0, 90.0)},
        motion::JigCommand::wait(500)};
    const LabRun r = acquire(lab, commands, 5);
    EXPECT_EQ(r.jig.toStdString(), "SNNNE");
    ASSERT_EQ(r.samples.size(), 500U);
    EXPECT_EQ(r.counters.implausiblePackets, 0U);
    // Integrated LSM gyro (ideal chip, board on the plate, jig level): +90° about z, then pitch −45° about y.
    const double lsb = params.rimu.model.lsm.gyro.lsb;
    const double dt = 0.01 * (1.0 + params.rimu.clockDriftPpm * 1e-6);
    double z = 0.0;
    double y = 0.0;
    for (const proto::RimuSample& s : r.samples) {
        z += s.lsmGyro[2] * lsb * dt;
        y += s.lsmGyro[1] * lsb * dt;
    }
    EXPECT_NEAR(z, 90.0, 0.5);
    EXPECT_NEAR(y, -45.0, 0.5);
    // The BNO055 quaternion turned by the jig's rotation Rz(90°)·Ry(−45°).
    auto quat = [](const proto::RimuSample& s) {
        return sim::Quat{s.bnoQuat[0] / 16384.0, s.bnoQuat[1] / 16384.0, s.bnoQuat[2] / 16384.0, s.bnoQuat[3] / 16384.0}
            .normalized();
    };
    const sim::Quat turned = quat(r.samples.front()).conjugate() * quat(r.samples.back());
    const sim::Quat expected = sim::Quat::fromAxisAngle(sim::Vec3{0.0, 0.0, 1.0}, kPi / 2.0) *
                               sim::Quat::fromAxisAngle(sim::Vec3{0.0, 1.0, 0.0}, -kPi / 4.0);
    EXPECT_LT((turned.conjugate() * expected).angle() * 180.0 / kPi, 0.05);
    // Pitch −45° about y tilts the board's x axis 45° up: the accelerometer's +1 g (up) now has an x component.
    const proto::RimuSample& last = r.samples.back();
    const double g = params.rimu.model.lsm.acc.lsb;
    const double up = params.rimu.model.magnetic.earth.gravityUp.z / sim::kStandardGravity;
    EXPECT_NEAR(last.lsmAcc[0] * g, std::sin(kPi / 4.0) * up, 0.002);
    EXPECT_NEAR(last.lsmAcc[2] * g, std::cos(kPi / 4.0) * up, 0.002);
}

TEST(SimLab, SlowRangeLikeRunThroughBothDevices) {
    const std::vector<motion::JigCommand> commands = rimu::devices::toJigCommands(
        rimu::devices::randomProfile(rimu::devices::randomPreset(rimu::devices::RandomPreset::Slow)));
    double nominal = 0.0;
    for (const motion::JigCommand& c : commands) {
        nominal += motion::commandDuration<double>(c);
    }
    ASSERT_GT(nominal, 50.0);
    const auto seconds = static_cast<uint16_t>(std::ceil(nominal + 1.0));
    sim::SimLab lab(sim::SimLabParams(), 1);
    const auto wall = std::chrono::steady_clock::now();
    const LabRun r = acquire(lab, commands, seconds);
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - wall;
    std::printf("simulated %.1f s of lab (%zu commands, %zu samples) in %.2f s\n", seconds + 2.0, commands.size(),
                r.samples.size(), elapsed.count());
    // 'S', an 'N' per further command, 'E'.
    ASSERT_EQ(r.jig.size(), static_cast<qsizetype>(commands.size() + 1));
    EXPECT_EQ(r.jig.front(), 'S');
    EXPECT_EQ(r.jig.back(), 'E');
    EXPECT_EQ(r.jig.count('N'), static_cast<qsizetype>(commands.size() - 1));
    // Every packet arrives, each plausible, no slip.
    EXPECT_EQ(r.samples.size(), static_cast<size_t>(seconds) * 100U);
    EXPECT_EQ(r.rimu.size(), static_cast<qsizetype>(seconds) * 100 * 44);
    EXPECT_EQ(r.counters.slips, 0U);
    EXPECT_EQ(r.counters.implausiblePackets, 0U);
    // The profile returns to the start.
    const sim::JigMotionState end = lab.jig().stateAt(lab.jig().now());
    EXPECT_EQ(end.baseDeg, 0.0);
    EXPECT_EQ(end.topDeg, 0.0);
}

}  // namespace
