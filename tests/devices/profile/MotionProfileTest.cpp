// SPDX-License-Identifier: Apache-2.0
// The profile model: conversion to the jig's command list against hand-computed bytes and the lab's recorded list,
// the way back, and validation at the right index for every limit of the jig.
#include "Datasets.hpp"
#include "ProfileTestSupport.hpp"
#include "devices/profile/MotionProfile.hpp"
#include "engine/io/Import.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace rimu::devices::test {
namespace {

using MP = MotorPart;
using PC = ProfileCommand;

TEST(MotionProfileConversion, HandComputedBytes) {
    MotionProfile p;
    p.commands = {PC::wait(5000),                                     // both wait 5000 ms = 0x1388
                  PC::move(MP::move(10, 60), MP::still()),            // round(10/0.1125) = 89 = 0x59
                  PC::move(MP::move(-180, 180), MP::move(180, 180)),  // 1600 = 0x0640, −180 = 0xFF4C
                  PC::move(MP::wait(1500), MP::move(30, 100))};       // 1500 = 0x05DC; round(266.67) = 267 = 0x010B
    const std::vector<uint8_t> expected = {0x00, 0x00, 0x88, 0x13, 0x00, 0x00, 0x88, 0x13,  //
                                           0x3C, 0x00, 0x59, 0x00, 0x00, 0x00, 0x00, 0x00,  //
                                           0x4C, 0xFF, 0x40, 0x06, 0xB4, 0x00, 0x40, 0x06,  //
                                           0x00, 0x00, 0xDC, 0x05, 0x64, 0x00, 0x0B, 0x01};
    EXPECT_EQ(commandBytes(toJigCommands(p)), expected);
}

TEST(MotionProfileConversion, ComandosTxtExample) {
    // reference-hardware.md §1.2: B4 00 40 06 B4 00 40 06 | 00 00 E8 03 00 00 E8 03 | 4C FF 40 06 4C FF 40 06
    MotionProfile p;
    p.commands = {PC::move(MP::move(180, 180), MP::move(180, 180)), PC::wait(1000),
                  PC::move(MP::move(-180, 180), MP::move(-180, 180))};
    const std::vector<uint8_t> expected = {0xB4, 0x00, 0x40, 0x06, 0xB4, 0x00, 0x40, 0x06, 0x00, 0x00, 0xE8, 0x03,
                                           0x00, 0x00, 0xE8, 0x03, 0x4C, 0xFF, 0x40, 0x06, 0x4C, 0xFF, 0x40, 0x06};
    EXPECT_EQ(commandBytes(toJigCommands(p)), expected);
}

TEST(MotionProfileConversion, MatlabRules) {
    // a still motor is MATLAB's (0 angle, 0 speed): a 0 ms wait
    const cm::MotorCommand still = toMotorCommand(MP::still());
    EXPECT_EQ(still.speed, 0);
    EXPECT_EQ(still.steps, 0);
    // the sign of the angle is the direction; the speed is rounded like int32()
    const cm::MotorCommand m = toMotorCommand(MP::move(-90, 99.5));
    EXPECT_EQ(m.speed, -100);
    EXPECT_EQ(m.steps, 800);
    // more than 65535 steps are clipped by MATLAB (and reported by validation)
    EXPECT_EQ(toMotorCommand(MP::move(8000, 100)).steps, 65535);
    // a per-motor wait rounds its ms
    EXPECT_EQ(toMotorCommand(MP::wait(1499.6)).steps, 1500);
}

TEST(MotionProfileConversion, MatlabListsGiveTheRecordedSlowRangeList) {
    const MatlabLists l = slowRangeLists();
    QString error;
    const MotionProfile p = fromMatlabLists(l.baseAngle, l.baseSpeed, l.topAngle, l.topSpeed, &error);
    EXPECT_TRUE(error.isEmpty()) << s(error);
    EXPECT_TRUE(sameCommands(toJigCommands(p), kSlowRangeRecorded));
    // the lab's numbers are kept where they give the same bytes: 20° at 100 °/s, not 20.025°
    ASSERT_GT(p.commands.size(), 12U);
    EXPECT_EQ(p.commands[12].top, MP::move(20, 100));
    EXPECT_EQ(p.commands[12].base, MP::wait(2000));
}

TEST(MotionProfileConversion, MatlabListsPaddingClippingAndErrors) {
    QString error;
    // the top list is shorter: padded with (0, 0); 800 °/s is clipped to 720 as createComVector does
    const MotionProfile p = fromMatlabLists({90, 1000}, {800, 0}, {45}, {-60}, &error);
    ASSERT_EQ(p.commands.size(), 2U);
    const std::vector<cm::JigCommand> c = toJigCommands(p);
    EXPECT_TRUE(sameCommands(c, {{{720, 800}, {-60, 400}}, {{0, 1000}, {0, 0}}}));
    fromMatlabLists({1, 2}, {10}, {}, {}, &error);
    EXPECT_NE(error.indexOf(QStringLiteral("2 angles but 1 speeds")), -1) << s(error);
}

TEST(MotionProfileConversion, RecordedListMatchesTheSharedRecording) {
    RIMU_REQUIRE_DATASET(path, "rimu/slow_range_data.mat");
    const engine::Recording r = engine::loadRecording(path);
    ASSERT_TRUE(r.jig.has_value());
    EXPECT_TRUE(sameCommands(r.jig->commands, kSlowRangeRecorded));
}

TEST(MotionProfileConversion, FromJigCommandsRoundTripsEveryListWithin720) {
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> speed(-720, 720);
    std::uniform_int_distribution<int> steps(0, 65535);
    std::uniform_int_distribution<int> kind(0, 5);
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<cm::JigCommand> list(20);
        for (cm::JigCommand& c : list) {
            for (cm::MotorCommand* m : {&c.base, &c.top}) {
                const int k = kind(rng);
                m->speed = k == 0 ? int16_t(0) : (k == 1 ? int16_t(speed(rng) % 10) : int16_t(speed(rng)));
                m->steps = k == 2 ? uint16_t(0) : uint16_t(steps(rng));
            }
            if (kind(rng) == 0) {
                c = cm::JigCommand::wait(c.base.steps);  // whole-command waits
            }
        }
        ASSERT_TRUE(sameCommands(toJigCommands(fromJigCommands(list)), list)) << "trial " << trial;
    }
    // a negative 0-step move keeps its direction
    const std::vector<cm::JigCommand> zero = {{{-60, 0}, {0, 0}}};
    EXPECT_TRUE(sameCommands(toJigCommands(fromJigCommands(zero)), zero));
    // readable angles: 178 steps read back as 20.025°
    EXPECT_EQ(fromJigCommands({{{100, 178}, {0, 0}}}).commands[0].base, MP::move(20.025, 100));
    // equal waits on both motors become one wait; unequal ones stay per motor
    EXPECT_EQ(fromJigCommands({cm::JigCommand::wait(700)}).commands[0], PC::wait(700));
    EXPECT_EQ(fromJigCommands({{{0, 5000}, {0, 0}}}).commands[0], PC::move(MP::wait(5000), MP::still()));
}

TEST(MotionProfileConversion, EndPositions) {
    const MotorPositions p = endPositions(kSlowRangeRecorded);
    // the slow run ends 3 µsteps (0.3375°) short on the base and 2 (0.225°) on the top (rounded 10°/15°/30° moves)
    EXPECT_EQ(p.baseSteps, -3);
    EXPECT_EQ(p.topSteps, -2);
}

// ---------------------------------------------------------------------------------------------------------------

std::vector<ProfileIssue> validate(const std::vector<PC>& commands) {
    MotionProfile p;
    p.commands = commands;
    return validateProfile(p);
}

::testing::AssertionResult onlyError(const std::vector<ProfileIssue>& issues, IssueCode code, int index,
                                     cm::Motor motor) {
    int errors = 0;
    for (const ProfileIssue& i : issues) {
        if (i.severity != IssueSeverity::Error) {
            continue;
        }
        ++errors;
        if (i.code != code || i.commandIndex != index || i.motor != motor) {
            return ::testing::AssertionFailure() << "unexpected error " << s(i.toString());
        }
        if (i.message.isEmpty()) {
            return ::testing::AssertionFailure() << "no message";
        }
    }
    if (errors != 1) {
        return ::testing::AssertionFailure() << errors << " errors, expected one";
    }
    return ::testing::AssertionSuccess();
}

const PC kWait = PC::wait(1000);

TEST(MotionProfileValidation, ValidProfileHasNoError) {
    const std::vector<ProfileIssue> issues = validate({PC::wait(5000), PC::move(MP::move(90, 100), MP::still())});
    EXPECT_TRUE(issues.empty()) << s(issues.front().toString());
    EXPECT_FALSE(hasErrors(issues));
}

TEST(MotionProfileValidation, EmptyProfile) {
    const std::vector<ProfileIssue> issues = validate({});
    EXPECT_TRUE(onlyError(issues, IssueCode::EmptyProfile, -1, cm::Motor::None));
}

TEST(MotionProfileValidation, TooManyCommandsAtIndex249) {
    EXPECT_FALSE(hasErrors(validate(std::vector<PC>(249, kWait))));
    const std::vector<ProfileIssue> issues = validate(std::vector<PC>(250, kWait));
    EXPECT_TRUE(onlyError(issues, IssueCode::TooManyCommands, 249, cm::Motor::None));
    EXPECT_NE(issues[0].message.indexOf(QStringLiteral("250 commands")), -1) << s(issues[0].message);
}

TEST(MotionProfileValidation, SpeedLimitsAtTheirIndexAndMotor) {
    EXPECT_TRUE(onlyError(validate({kWait, kWait, PC::move(MP::move(90, 5), MP::still())}), IssueCode::SpeedTooLow, 2,
                          cm::Motor::Base));
    // 0.4 °/s rounds to 0: on the wire that would be a silent wait of 800 ms
    EXPECT_TRUE(
        onlyError(validate({PC::move(MP::still(), MP::move(90, 0.4))}), IssueCode::SpeedTooLow, 0, cm::Motor::Top));
    EXPECT_TRUE(onlyError(validate({kWait, PC::move(MP::move(90, 800), MP::still())}), IssueCode::SpeedTooHigh, 1,
                          cm::Motor::Base));
    EXPECT_FALSE(hasErrors(validate({PC::move(MP::move(90, 10), MP::move(720, 720))})));
    EXPECT_TRUE(
        onlyError(validate({PC::move(MP::move(90, -100), MP::still())}), IssueCode::NegativeSpeed, 0, cm::Motor::Base));
    const std::vector<ProfileIssue> missing = validate({PC::move(MP::still(), MP::move(10, 0))});
    EXPECT_TRUE(onlyError(missing, IssueCode::MissingSpeed, 0, cm::Motor::Top));
    EXPECT_NE(missing[0].message.indexOf(QStringLiteral("wait_ms")), -1) << s(missing[0].message);
}

TEST(MotionProfileValidation, StepAndWaitOverflow) {
    // 65535 µsteps = 7372.6875° is the longest move of one command, 65535 ms the longest wait
    EXPECT_FALSE(hasErrors(validate({PC::move(MP::still(), MP::move(7372.6875, 720)), PC::wait(65535)})));
    EXPECT_TRUE(onlyError(validate({kWait, PC::move(MP::still(), MP::move(-7400, 720))}), IssueCode::StepsOverflow, 1,
                          cm::Motor::Top));
    EXPECT_TRUE(onlyError(validate({kWait, kWait, PC::wait(70000)}), IssueCode::StepsOverflow, 2, cm::Motor::None));
    EXPECT_TRUE(
        onlyError(validate({PC::move(MP::wait(65536), MP::still())}), IssueCode::StepsOverflow, 0, cm::Motor::Base));
    EXPECT_TRUE(onlyError(validate({PC::wait(-5)}), IssueCode::NegativeWait, 0, cm::Motor::None));
}

TEST(MotionProfileValidation, BaseTravelLimit) {
    // 700° = 6222 µsteps, then 30° = 267: 6489 > 6400 at command 2
    const std::vector<ProfileIssue> issues =
        validate({kWait, PC::move(MP::move(700, 200), MP::still()), PC::move(MP::move(30, 200), MP::move(3000, 720))});
    EXPECT_TRUE(onlyError(issues, IssueCode::BaseTravelExceeded, 2, cm::Motor::Base));
    const auto travel = issuesOf(issues, IssueCode::BaseTravelExceeded);
    ASSERT_EQ(travel.size(), 1U);
    EXPECT_NE(travel[0].message.indexOf(QStringLiteral("730.0125°")), -1) << s(travel[0].message);
    // exactly ±720° is allowed, both ways; the top has no limit
    EXPECT_FALSE(hasErrors(validate(
        {PC::move(MP::move(720, 360), MP::move(7000, 720)), PC::move(MP::move(-1440, 360), MP::move(7000, 720))})));
}

TEST(MotionProfileValidation, ZeroStepMoves) {
    EXPECT_TRUE(
        onlyError(validate({PC::move(MP::move(0.05, 60), MP::still())}), IssueCode::ZeroStepMove, 0, cm::Motor::Base));
    const std::vector<ProfileIssue> zero = validate({kWait, PC::move(MP::still(), MP::move(0, 60))});
    EXPECT_TRUE(onlyError(zero, IssueCode::ZeroStepMove, 1, cm::Motor::Top));
    EXPECT_NE(zero[0].message.indexOf(QStringLiteral("[0, 0]")), -1) << s(zero[0].message);
}

TEST(MotionProfileValidation, NotFinite) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(
        onlyError(validate({PC::move(MP::move(nan, 60), MP::still())}), IssueCode::NotFinite, 0, cm::Motor::Base));
    EXPECT_TRUE(
        onlyError(validate({PC::move(MP::still(), MP::move(10, inf))}), IssueCode::NotFinite, 0, cm::Motor::Top));
    EXPECT_TRUE(onlyError(validate({kWait, PC::wait(nan)}), IssueCode::NotFinite, 1, cm::Motor::None));
}

TEST(MotionProfileValidation, WarningsForQuantisationAndCutSpeed) {
    const std::vector<ProfileIssue> issues =
        validate({PC::move(MP::move(10, 60), MP::still()),    // 89 µsteps = 10.0125°
                  PC::move(MP::move(90, 60.4), MP::still()),  // runs at 60 °/s
                  PC::wait(100.5),                            // 101 ms (MATLAB int32 rounding)
                  PC::move(MP::still(), MP::move(9, 300)),    // 80 µsteps: too short for 300 °/s
                  PC::move(MP::still(), MP::still())});       // does nothing
    EXPECT_FALSE(hasErrors(issues));
    const auto quantised = issuesOf(issues, IssueCode::AngleQuantised);
    ASSERT_EQ(quantised.size(), 1U);
    EXPECT_EQ(quantised[0].commandIndex, 0);
    EXPECT_NE(quantised[0].message.indexOf(QStringLiteral("10.0125")), -1) << s(quantised[0].message);
    ASSERT_EQ(issuesOf(issues, IssueCode::SpeedRounded).size(), 1U);
    EXPECT_EQ(issuesOf(issues, IssueCode::SpeedRounded)[0].commandIndex, 1);
    ASSERT_EQ(issuesOf(issues, IssueCode::WaitRounded).size(), 1U);
    EXPECT_NE(issuesOf(issues, IssueCode::WaitRounded)[0].message.indexOf(QStringLiteral("101 ms")), -1);
    // n(300) = round((300² − 100)/81) = 1110 > 80/2: cut at 40 µsteps, peak round(sqrt(100 + 81·40)) = 58 °/s
    const auto cut = issuesOf(issues, IssueCode::SpeedCut);
    ASSERT_EQ(cut.size(), 1U);
    EXPECT_EQ(cut[0].commandIndex, 3);
    EXPECT_EQ(cut[0].motor, cm::Motor::Top);
    EXPECT_NE(cut[0].message.indexOf(QStringLiteral("peaks at 58 °/s")), -1) << s(cut[0].message);
    const auto empty = issuesOf(issues, IssueCode::EmptyCommand);
    ASSERT_EQ(empty.size(), 1U);
    EXPECT_EQ(empty[0].commandIndex, 4);
    EXPECT_EQ(countIssues(issues, IssueSeverity::Warning), 5);
}

TEST(MotionProfileValidation, IssuesInCommandOrderWithLinesAndText) {
    MotionProfile p;
    p.commands = {PC::wait(1000, 3), PC::move(MP::move(10, 800), MP::move(10, 5), 7),
                  PC::move(MP::move(-7400, 100), MP::still(), 9)};
    const std::vector<ProfileIssue> issues = validateProfile(p);
    ASSERT_EQ(countIssues(issues, IssueSeverity::Error), 3);
    std::vector<ProfileIssue> errors;
    for (const ProfileIssue& i : issues) {
        if (i.severity == IssueSeverity::Error) {
            errors.push_back(i);
        }
    }
    EXPECT_EQ(errors[0].code, IssueCode::SpeedTooHigh);
    EXPECT_EQ(errors[0].line, 7);
    EXPECT_EQ(errors[1].code, IssueCode::SpeedTooLow);
    EXPECT_EQ(errors[1].motor, cm::Motor::Top);
    EXPECT_EQ(errors[2].code, IssueCode::StepsOverflow);
    EXPECT_EQ(errors[2].commandIndex, 2);
    EXPECT_EQ(s(errors[0].toString(QStringLiteral("p.js"))),
              "p.js:7: command 1 (base): error: speed 800 °/s is above the jig's maximum of 720 °/s");
    ProfileIssue noLine = errors[0];
    noLine.line = 0;
    EXPECT_EQ(s(noLine.toString(QStringLiteral("p.json"))),
              "p.json: command 1 (base): error: speed 800 °/s is above the jig's maximum of 720 °/s");
}

TEST(MotionProfileValidation, RawJigCommands) {
    // an end-marker speed in the middle of a list and a 1..9 °/s "move" that the firmware runs as a wait
    const std::vector<cm::JigCommand> list = {{{0, 100}, {0, 100}}, {{-32768, 5}, {0, 0}}, {{0, 0}, {5, 250}}};
    const std::vector<ProfileIssue> issues = validateJigCommands(list);
    ASSERT_EQ(issues.size(), 2U);
    EXPECT_EQ(issues[0].code, IssueCode::EndMarkerCollision);
    EXPECT_EQ(issues[0].commandIndex, 1);
    EXPECT_EQ(issues[1].code, IssueCode::SpeedTooLow);
    EXPECT_EQ(issues[1].commandIndex, 2);
    EXPECT_NE(issues[1].message.indexOf(QStringLiteral("waits 250 ms")), -1) << s(issues[1].message);
    EXPECT_TRUE(validateJigCommands(kSlowRangeRecorded).empty());
}

}  // namespace
}  // namespace rimu::devices::test
