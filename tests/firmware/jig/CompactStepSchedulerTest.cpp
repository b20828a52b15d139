// SPDX-License-Identifier: Apache-2.0
// core's CompactStepScheduler (the jig firmware's 32-bit scheduler) against StepScheduler, event by event: same
// kind, motor, direction, pulse, command index and cycle (modulo 2^32) for edge cases, long commands whose times wrap
// 2^32, the stored lab profiles' kind of lists and seeded random lists.
#include "rimu/core/motion/CompactStepScheduler.hpp"
#include "rimu/core/motion/StepSchedule.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace {

namespace cm = rimu::core::motion;
using Commands = std::vector<cm::JigCommand>;

cm::JigCommand cmd(int16_t baseSpeed, uint16_t baseSteps, int16_t topSpeed, uint16_t topSteps) {
    return cm::JigCommand{cm::MotorCommand{baseSpeed, baseSteps}, cm::MotorCommand{topSpeed, topSteps}};
}

// Returns the number of events compared; fails at the first difference.
size_t compareSchedules(const Commands& commands, const std::string& what) {
    cm::StepScheduleParams params;
    params.baseLimit = false;
    cm::StepScheduler reference(commands.data(), static_cast<uint16_t>(commands.size()), params);
    cm::CompactStepScheduler compact(commands.data(), static_cast<uint16_t>(commands.size()));
    cm::StepEvent r;
    cm::CompactStepEvent c;
    size_t n = 0;
    for (;;) {
        const bool hasR = reference.next(r);
        const bool hasC = compact.next(c);
        EXPECT_EQ(hasR, hasC) << what << ": event " << n;
        if (!hasR || !hasC) {
            break;
        }
        const bool same = uint32_t(r.cycle) == c.cycle && r.kind == c.kind && r.motor == c.motor &&
                          r.direction == c.direction && r.pulse == c.pulse && r.commandIndex == c.commandIndex;
        if (!same) {
            ADD_FAILURE() << what << ": event " << n << " differs: reference cycle " << r.cycle << " kind "
                          << int(r.kind) << " motor " << int(r.motor) << " command " << r.commandIndex
                          << ", compact cycle " << c.cycle << " kind " << int(c.kind) << " motor " << int(c.motor)
                          << " command " << c.commandIndex;
            return n;
        }
        ++n;
    }
    return n;
}

TEST(CompactStepScheduler, EmptyList) {
    cm::CompactStepScheduler s(nullptr, 0);
    cm::CompactStepEvent e;
    EXPECT_FALSE(s.next(e));
    EXPECT_EQ(compareSchedules({}, "empty"), 0u);
}

TEST(CompactStepScheduler, EdgeCasesMatchStepScheduler) {
    const Commands c = {
        cmd(720, 41, -600, 33),    cmd(-150, 101, 400, 7),     cmd(10, 1, -10, 2),
        cmd(100, 0, 0, 3),         cmd(-720, 250, 720, 251),   cmd(0, 0, 0, 0),
        cmd(5, 20, -3, 7),         cmd(15, 120, -16, 120),     cmd(16, 40, -14, 40),
        cmd(720, 12798, 0, 1),     cmd(-720, 12799, 9, 0),     cmd(11, 3, 12, 4),
        cmd(360, 6400, -90, 1600), cm::JigCommand::wait(1000), cmd(-9, 5, 9, 5),
    };
    EXPECT_GT(compareSchedules(c, "edge cases"), 30000u);
}

TEST(CompactStepScheduler, TimesWrapModulo2To32) {
    // 30000 steps at 10 °/s: 30000 · 180000 cycles = 5.4e9 > 2^32; the second command starts after the wrap.
    const Commands c = {cmd(10, 30000, 0, 5), cmd(-200, 500, 300, 700)};
    EXPECT_EQ(compareSchedules(c, "wrap"), 1u + 30000u + 5u + 1u + 500u + 700u + 1u);
}

TEST(CompactStepScheduler, SeededRandomListsMatchStepScheduler) {
    std::mt19937 rng(20180820U);
    std::uniform_int_distribution<int> kind(0, 9);
    std::uniform_int_distribution<int> speed(10, 720);
    std::uniform_int_distribution<int> steps(0, 1200);
    std::uniform_int_distribution<int> ms(0, 300);
    std::uniform_int_distribution<int> count(1, 12);
    size_t events = 0;
    for (int list = 0; list < 60; ++list) {
        Commands c(static_cast<size_t>(count(rng)));
        for (auto& k : c) {
            auto motor = [&]() {
                const int t = kind(rng);
                if (t < 3) {
                    return cm::MotorCommand::wait(static_cast<uint16_t>(ms(rng)));
                }
                const int v = speed(rng) * (t % 2 == 0 ? 1 : -1);
                return cm::MotorCommand{static_cast<int16_t>(v), static_cast<uint16_t>(steps(rng))};
            };
            k.base = motor();
            k.top = motor();
        }
        events += compareSchedules(c, "random list " + std::to_string(list));
        if (HasFailure()) {
            break;
        }
    }
    EXPECT_GT(events, 100000u);
}

}  // namespace
