// SPDX-License-Identifier: Apache-2.0
// The simulated jig: replies on core's exact schedule, the firmware's error replies, the true motion, the reset on
// open. Simulated time only.
#include "devices/sim/SimulatedJig.hpp"

#include "rimu/core/motion/JigCommand.hpp"
#include "rimu/core/motion/StepSchedule.hpp"
#include "rimu/core/protocol/JigProtocol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

namespace sim = rimu::devices::sim;
namespace motion = rimu::core::motion;
namespace proto = rimu::core::protocol;

QByteArray sequenceBytes(const std::vector<motion::JigCommand>& commands) {
    std::vector<uint8_t> buf(proto::jigSequenceBytes(static_cast<uint16_t>(commands.size())));
    const proto::JigEncodeResult r = proto::encodeJigSequence(commands.data(), static_cast<uint16_t>(commands.size()),
                                                              buf.data(), static_cast<uint16_t>(buf.size()));
    EXPECT_TRUE(r.ok());
    return QByteArray(reinterpret_cast<const char*>(buf.data()), r.length);
}

// The example of reference-hardware.md §1.2 (comandos.txt): ±180 °/s for 180° on both motors around a 1 s wait.
std::vector<motion::JigCommand> exampleCommands() {
    return {motion::JigCommand{motion::MotorCommand{180, 1600}, motion::MotorCommand{180, 1600}},
            motion::JigCommand::wait(1000),
            motion::JigCommand{motion::MotorCommand{-180, 1600}, motion::MotorCommand{-180, 1600}}};
}

sim::SimJigParams idealLink() {
    sim::SimJigParams p;
    p.link = sim::SimLinkParams{0.0, 0.0, 0.0};
    p.resetOnOpen = false;
    return p;
}

// Runs `jig` from its current time to `until` in steps of `step`, collecting what the host receives.
std::vector<sim::TimedBytes> run(sim::SimulatedJig& jig, double until, double step = 0.01) {
    std::vector<sim::TimedBytes> out;
    for (double t = jig.now(); t < until;) {
        t = std::min(until, t + step);
        jig.advanceTo(t);
        for (sim::TimedBytes& b : jig.readTimed()) {
            out.push_back(std::move(b));
        }
    }
    return out;
}

std::string text(const std::vector<sim::TimedBytes>& chunks) {
    std::string s;
    for (const sim::TimedBytes& c : chunks) {
        s += c.bytes.toStdString();
    }
    return s;
}

struct Expected {
    char reply;
    double time;
};

// The replies core's scheduler implies for a run started at `start`: 'S' at the start, 'N' at each further
// CommandStart, 'E' at SequenceEnd (cycles of the 16 MHz clock).
std::vector<Expected> expectedReplies(const std::vector<motion::JigCommand>& commands, double start,
                                      const motion::StepScheduleParams& params) {
    std::vector<Expected> e{{'S', start}};
    motion::StepScheduler s(commands.data(), static_cast<uint16_t>(commands.size()), params);
    motion::StepEvent ev;
    while (s.next(ev)) {
        const double t = start + static_cast<double>(ev.cycle) / 16000000.0;
        if (ev.kind == motion::StepEventKind::CommandStart && ev.commandIndex > 0) {
            e.push_back({'N', t});
        } else if (ev.kind == motion::StepEventKind::SequenceEnd) {
            e.push_back({'E', t});
        }
    }
    return e;
}

TEST(SimulatedJig, RepliesFollowCoresScheduleExactly) {
    motion::StepScheduleParams legacy;
    legacy.legacy = true;
    motion::StepScheduleParams gaps;
    gaps.interCommandCycles = 112000;  // 7 ms of main loop per command
    for (const motion::StepScheduleParams& schedule : {motion::StepScheduleParams(), legacy, gaps}) {
        sim::SimJigParams p = idealLink();
        p.schedule = schedule;
        sim::SimulatedJig jig(p);
        const std::vector<motion::JigCommand> commands = exampleCommands();
        jig.write(sequenceBytes(commands));
        jig.advanceTo(0.25);
        EXPECT_TRUE(jig.readAvailable().isEmpty());
        EXPECT_TRUE(jig.parser().sequenceLoaded());
        jig.write(QByteArrayLiteral("St"));
        // Step sizes that do not divide the event times: the replies still carry their exact times.
        const std::vector<sim::TimedBytes> got = run(jig, 10.0, 0.0137);
        const std::vector<Expected> want = expectedReplies(commands, 0.25, schedule);
        ASSERT_EQ(got.size(), want.size());
        ASSERT_EQ(want.size(), 4U);  // 'S', 2 × 'N', 'E'
        for (size_t i = 0; i < want.size(); ++i) {
            EXPECT_EQ(got[i].bytes, QByteArray(1, want[i].reply)) << i;
            EXPECT_EQ(got[i].time, want[i].time) << i;
        }
        EXPECT_FALSE(jig.running());
        EXPECT_EQ(jig.stats().completedRuns, 1U);
    }
}

TEST(SimulatedJig, LinkDelaysRepliesByByteTimeAndLatency) {
    sim::SimJigParams p = idealLink();
    p.link = sim::SimLinkParams{57600.0, 0.002, 0.001};
    sim::SimulatedJig jig(p, 7);
    const std::vector<motion::JigCommand> commands = exampleCommands();
    jig.write(sequenceBytes(commands));
    // 42 bytes at 57600 baud take 7.3 ms to arrive.
    jig.advanceTo(0.5);
    jig.write(QByteArrayLiteral("St"));
    const std::vector<sim::TimedBytes> got = run(jig, 10.0);
    // 'S' is sent when the second byte has arrived (2 byte times), then takes one byte time + latency + jitter.
    const std::vector<Expected> want = expectedReplies(commands, 0.5 + 2.0 * 10.0 / 57600.0, p.schedule);
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < want.size(); ++i) {
        const double delay = got[i].time - want[i].time;
        EXPECT_GE(delay, 10.0 / 57600.0 + 0.002 - 1e-12) << i;
        EXPECT_LT(delay, 10.0 / 57600.0 + 0.002 + 0.006) << i;  // |N(0, 1 ms)| < 6 ms (1e-9 probability)
    }
}

TEST(SimulatedJig, BadInputGetsTheFirmwaresErrorReplies) {
    sim::SimulatedJig jig(idealLink());
    // Known answers from reference-hardware.md §1.3.
    jig.write(QByteArrayLiteral("X"));
    EXPECT_EQ(text(run(jig, 0.3)), "Header errado\r\n");
    jig.write(QByteArrayLiteral("St"));
    EXPECT_EQ(text(run(jig, 0.4)), "Comandos nao enviados\r\n");
    jig.write(QByteArrayLiteral("Sx"));
    EXPECT_EQ(text(run(jig, 0.5)), "Header errado\r\n");
    EXPECT_EQ(jig.stats().errors, 3U);

    // "Sc" + end marker: empty, rejected; then "St" has nothing to start.
    jig.write(QByteArray::fromHex("53630080000000800000"));
    uint8_t len = 0;
    const uint8_t* empty = proto::jigReplyBytes(proto::JigReply::EmptySequence, len);
    EXPECT_EQ(text(run(jig, 0.6)), std::string(reinterpret_cast<const char*>(empty), len));
    EXPECT_EQ(jig.stats().sequencesRejected, 1U);

    // 250 commands: rejected when the end marker arrives, nothing loaded.
    QByteArray tooMany = QByteArrayLiteral("Sc");
    uint8_t cmd[8];
    motion::encodeCommand(motion::JigCommand::wait(1), cmd);
    for (int i = 0; i < 250; ++i) {
        tooMany.append(reinterpret_cast<const char*>(cmd), 8);
    }
    tooMany.append(QByteArray::fromHex("0080000000800000"));
    jig.write(tooMany);
    const uint8_t* many = proto::jigReplyBytes(proto::JigReply::TooManyCommands, len);
    EXPECT_EQ(text(run(jig, 1.0)), std::string(reinterpret_cast<const char*>(many), len));
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(many), len), "Comandos demais\r\n");
    EXPECT_FALSE(jig.parser().sequenceLoaded());
    jig.write(QByteArrayLiteral("St"));
    EXPECT_EQ(text(run(jig, 1.1)), "Comandos nao enviados\r\n");
    EXPECT_EQ(jig.stats().runs, 0U);
}

TEST(SimulatedJig, BytesWhileRunningAreDiscardedAndTheSequenceIsUnloadedAtTheEnd) {
    sim::SimulatedJig jig(idealLink());
    jig.write(sequenceBytes({motion::JigCommand::wait(500)}));
    jig.advanceTo(0.1);
    jig.write(QByteArrayLiteral("St"));
    jig.advanceTo(0.2);
    jig.write(QByteArrayLiteral("XSt"));  // ignored while running, as the old firmware does
    EXPECT_EQ(text(run(jig, 1.0)), "SE");
    jig.write(QByteArrayLiteral("St"));
    EXPECT_EQ(text(run(jig, 1.1)), "Comandos nao enviados\r\n");
}

TEST(SimulatedJig, TrueMotionFollowsTheSteps) {
    sim::SimulatedJig jig(idealLink());
    const std::vector<motion::JigCommand> commands = exampleCommands();
    EXPECT_FALSE(jig.stateAt(0.0).driversEnabled);
    jig.write(sequenceBytes(commands));
    jig.advanceTo(0.1);
    EXPECT_TRUE(jig.stateAt(0.1).driversEnabled);  // enabled as soon as a sequence is parsed
    jig.write(QByteArrayLiteral("St"));
    jig.advanceTo(0.1);
    // Sample the state every 1 ms and integrate the rates: they must give back the angles.
    double integralBase = 0.0;
    double integralTop = 0.0;
    double maxRate = 0.0;
    double midCruiseRate = 0.0;
    const double dt = 0.0001;
    sim::JigMotionState s;
    std::vector<char> replies;
    for (int k = 1; k <= 60000; ++k) {
        const double t = 0.1 + k * dt;
        jig.advanceTo(t);
        s = jig.stateAt(t);
        integralBase += s.baseRateDps * dt;
        integralTop += s.topRateDps * dt;
        maxRate = std::max(maxRate, std::abs(s.baseRateDps));
        if (k == 7200) {  // 0.72 s after the start: in the 180 °/s cruise of command 0
            midCruiseRate = s.baseRateDps;
            EXPECT_EQ(s.topRateDps, s.baseRateDps);
        }
        for (char c : jig.readAvailable()) {
            replies.push_back(c);
            if (c == 'N' && replies.size() == 2) {
                // Command 1 (the wait) starts with both motors 1600 steps = 180° from the start.
                const sim::JigMotionState w = jig.stateAt(t);
                EXPECT_NEAR(w.baseDeg, 180.0, 0.1125);
                EXPECT_NEAR(w.topDeg, 180.0, 0.1125);
            }
        }
    }
    EXPECT_EQ(std::string(replies.begin(), replies.end()), "SNNE");
    // Cruise at timerPeriod[180] = 5000: exactly 0.1125°/(2·5000/16 MHz) = 180 °/s.
    EXPECT_NEAR(midCruiseRate, 180.0, 1e-9);
    EXPECT_LT(maxRate, 183.0);
    EXPECT_EQ(s.baseDeg, 0.0);
    EXPECT_EQ(s.topDeg, 0.0);
    EXPECT_EQ(s.baseRateDps, 0.0);
    EXPECT_FALSE(s.driversEnabled);  // switched off at 'E'
    EXPECT_NEAR(integralBase, 0.0, 0.05);
    EXPECT_NEAR(integralTop, 0.0, 0.05);
}

TEST(SimulatedJig, ResetOnOpenAbortsTheRunAndLosesBytesWhileBooting) {
    sim::SimJigParams p = idealLink();
    p.resetOnOpen = true;
    p.bootTime = 1.0;
    sim::SimulatedJig jig(p);
    jig.write(sequenceBytes({motion::JigCommand{motion::MotorCommand{90, 6400}, motion::MotorCommand::wait(0)}}));
    jig.advanceTo(0.1);
    jig.write(QByteArrayLiteral("St"));
    EXPECT_EQ(text(run(jig, 1.0)), "S");
    const double before = jig.stateAt(1.0).baseDeg;
    EXPECT_GT(before, 20.0);
    jig.hostOpened();
    EXPECT_FALSE(jig.running());
    jig.write(QByteArrayLiteral("St"));  // during the bootloader: lost
    EXPECT_EQ(text(run(jig, 1.5)), "");
    EXPECT_EQ(jig.stats().bytesLost, 2U);
    EXPECT_NEAR(jig.stateAt(1.5).baseDeg, before, 0.2);  // the motor stopped where it was
    EXPECT_FALSE(jig.stateAt(1.5).driversEnabled);
    EXPECT_EQ(text(run(jig, 2.01)), "");
    jig.write(QByteArrayLiteral("St"));  // after booting: nothing is loaded any more
    EXPECT_EQ(text(run(jig, 2.5)), "Comandos nao enviados\r\n");
    EXPECT_EQ(jig.stats().resets, 1U);
}

}  // namespace
