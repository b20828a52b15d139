// SPDX-License-Identifier: Apache-2.0
// Templates: valid, the lab's alignment and gyro lists byte for byte, random profiles that return to the start for
// many seeds and have the speed statistics of the dissertation's ranges.
#include "ProfileTestSupport.hpp"
#include "devices/profile/ProfilePreview.hpp"
#include "devices/profile/ProfileTemplates.hpp"
#include "engine/Errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace rimu::devices::test {
namespace {

using PC = ProfileCommand;

std::string describe(const PC& c) {
    if (c.kind == PC::Kind::Wait) {
        return "wait " + std::to_string(int(c.waitMs)) + "; ";
    }
    const auto part = [](const MotorPart& m) {
        return QStringLiteral("[%1, %2]").arg(m.angleDeg).arg(m.speedDps).toStdString();
    };
    return part(c.base) + " " + part(c.top) + "; ";
}

const std::string kSlowSeed1 = "[77.4, 122] [0, 0]; wait 2316; [0, 0] [65.7, 145]; ";

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const engine::InputError& e) {
        return e.what();
    }
    return std::string();
}

TEST(ProfileTemplates, EveryTemplateIsValid) {
    for (const QString& name : templateNames()) {
        const MotionProfile p = makeTemplate(name);
        EXPECT_FALSE(p.name.isEmpty()) << s(name);
        EXPECT_FALSE(templateDescription(name).isEmpty()) << s(name);
        const std::vector<ProfileIssue> issues = validateProfile(p);
        EXPECT_FALSE(hasErrors(issues)) << s(name) << ": " << s(issues.front().toString());
        EXPECT_LE(p.commands.size(), cm::kMaxCommands) << s(name);
    }
    const std::string unknown = errorOf([] { makeTemplate(QStringLiteral("fastest")); });
    EXPECT_NE(unknown.find("unknown template 'fastest' (known: slow, mid, fast, yaw-steps"), std::string::npos)
        << unknown;
}

TEST(ProfileTemplates, YawStepsAreTheLabsList) {
    // yaw_comp_data.mat: a 5 s wait, then 36 × (+89 µsteps at 60 °/s; the base waits 5000 ms)
    std::vector<cm::JigCommand> expected = {{{0, 5000}, {0, 5000}}};
    for (int i = 0; i < 36; ++i) {
        expected.push_back({{60, 89}, {0, 0}});
        expected.push_back({{0, 5000}, {0, 0}});
    }
    EXPECT_TRUE(sameCommands(toJigCommands(makeTemplate(QStringLiteral("yaw-steps"))), expected));
    EXPECT_EQ(endPositions(expected).baseSteps, 36 * 89);  // 360.45°
}

TEST(ProfileTemplates, PitchStepsAreTheLabsList) {
    std::vector<cm::JigCommand> expected = {{{0, 5000}, {0, 5000}}};
    for (int i = 0; i < 36; ++i) {
        expected.push_back({{0, 0}, {60, 89}});
        expected.push_back({{0, 0}, {0, 5000}});
    }
    EXPECT_TRUE(sameCommands(toJigCommands(makeTemplate(QStringLiteral("pitch-steps"))), expected));
}

TEST(ProfileTemplates, GyroStepsAreTheLabsList) {
    // giro_test_filt2.mat: the top at −60 … −720 °/s for min(18 s × v, 6840°)
    const std::vector<cm::JigCommand> expected = {
        {{0, 0}, {-60, 9600}},   {{0, 0}, {-120, 19200}}, {{0, 0}, {-180, 28800}}, {{0, 0}, {-240, 38400}},
        {{0, 0}, {-360, 57600}}, {{0, 0}, {-540, 60800}}, {{0, 0}, {-720, 60800}}};
    EXPECT_TRUE(sameCommands(toJigCommands(makeTemplate(QStringLiteral("gyro-steps"))), expected));
    GyroStepOptions o;
    o.speedsDps = {100};
    o.negative = false;
    o.startWaitMs = 2000;
    EXPECT_TRUE(sameCommands(toJigCommands(gyroSpeedSteps(o)), {{{0, 2000}, {0, 2000}}, {{0, 0}, {100, 16000}}}));
    o.speedsDps.clear();
    EXPECT_FALSE(errorOf([&] { gyroSpeedSteps(o); }).empty());
}

TEST(ProfileTemplates, Static) {
    EXPECT_EQ(makeTemplate(QStringLiteral("static")).commands, std::vector<PC>{PC::wait(60000)});
    EXPECT_EQ(staticProfile(150).commands, (std::vector<PC>{PC::wait(60000), PC::wait(60000), PC::wait(30000)}));
    // beyond 249 minutes of 60 s the chunks grow to 65.535 s
    const MotionProfile longest = staticProfile(249 * 65.535);
    EXPECT_EQ(longest.commands.size(), 249U);
    EXPECT_FALSE(hasErrors(validateProfile(longest)));
    EXPECT_NE(errorOf([] { staticProfile(0); }).find("duration 0 s"), std::string::npos);
    EXPECT_NE(errorOf([] { staticProfile(20000); }).find("duration 20000 s"), std::string::npos);
    TemplateParams params;
    params.durationS = 2.5;
    EXPECT_EQ(makeTemplate(QStringLiteral("static"), params).commands, std::vector<PC>{PC::wait(2500)});
}

/// Per-axis mean |rate| over the reference reconstruction, °/s.
double meanRate(const MotionProfile& p) {
    PreviewOptions o;
    o.rateHz = 360.0;
    o.model = PreviewModel::Reference;
    const ProfilePreview v = previewProfile(p, o);
    double sum = 0.0;
    for (size_t i = 1; i < v.samples.size(); ++i) {
        sum += std::fabs(v.samples[i].baseDeg - v.samples[i - 1].baseDeg) +
               std::fabs(v.samples[i].topDeg - v.samples[i - 1].topDeg);
    }
    return sum / 2.0 / v.referenceDurationS;
}

TEST(ProfileTemplates, RandomProfilesReturnToTheStartForManySeeds) {
    for (RandomPreset preset : {RandomPreset::Slow, RandomPreset::Mid, RandomPreset::Fast}) {
        const RandomProfileOptions base = randomPreset(preset);
        for (uint64_t seed = 0; seed < 40; ++seed) {
            RandomProfileOptions o = base;
            o.seed = seed * 7919U + 3U;
            const MotionProfile p = randomProfile(o);
            const std::vector<cm::JigCommand> c = toJigCommands(p);
            const MotorPositions end = endPositions(c);
            EXPECT_EQ(end.baseSteps, 0) << "seed " << o.seed;
            EXPECT_EQ(end.topSteps, 0) << "seed " << o.seed;
            const std::vector<ProfileIssue> issues = validateProfile(p);
            EXPECT_FALSE(hasErrors(issues)) << "seed " << o.seed << ": " << s(issues.front().toString());
            EXPECT_TRUE(issuesOf(issues, IssueCode::AngleQuantised).empty()) << "angles are whole 0.9° steps";
            ASSERT_FALSE(p.commands.empty());
            EXPECT_EQ(p.commands.front(), PC::wait(5000));
            EXPECT_EQ(p.commands.back(), PC::wait(5000));
            // speeds in range, every motor within ±maxExcursion at every command boundary
            int64_t position[2] = {0, 0};
            for (const cm::JigCommand& j : c) {
                for (const cm::MotorCommand* m : {&j.base, &j.top}) {
                    if (m->isMove()) {
                        EXPECT_GE(std::abs(int(m->speed)), int(o.minSpeedDps));
                        EXPECT_LE(std::abs(int(m->speed)), int(o.maxSpeedDps));
                    }
                }
                position[0] += j.base.signedSteps();
                position[1] += j.top.signedSteps();
                EXPECT_LE(std::llabs(position[0]), 3200);  // 360° = 3200 µsteps
                EXPECT_LE(std::llabs(position[1]), 3200);
            }
        }
    }
}

TEST(ProfileTemplates, RandomIsReproducibleAndSeedDependent) {
    TemplateParams a;
    a.seed = 11;
    TemplateParams b = a;
    b.seed = 12;
    EXPECT_EQ(makeTemplate(QStringLiteral("mid"), a), makeTemplate(QStringLiteral("mid"), a));
    EXPECT_NE(makeTemplate(QStringLiteral("mid"), a).commands, makeTemplate(QStringLiteral("mid"), b).commands);
    // known first commands of seed 1 (SplitMix64): equal on every platform and standard library
    const MotionProfile p = makeTemplate(QStringLiteral("slow"));
    ASSERT_GT(p.commands.size(), 3U);
    EXPECT_EQ(describe(p.commands[1]) + describe(p.commands[2]) + describe(p.commands[3]), kSlowSeed1);
}

TEST(ProfileTemplates, RandomSpeedStatisticsLikeTheDissertation) {
    // per-axis mean |rate| of the lab's runs: slow 13.5, mid ≈ 44, fast ≈ 67 °/s
    const std::pair<const char*, std::pair<double, double>> ranges[] = {
        {"slow", {10.0, 17.0}}, {"mid", {35.0, 52.0}}, {"fast", {55.0, 85.0}}};
    for (const auto& [name, range] : ranges) {
        double sum = 0.0;
        const int seeds = 6;
        for (int seed = 1; seed <= seeds; ++seed) {
            TemplateParams t;
            t.seed = uint64_t(seed);
            sum += meanRate(makeTemplate(QString::fromLatin1(name), t));
        }
        const double mean = sum / seeds;
        EXPECT_GE(mean, range.first) << name;
        EXPECT_LE(mean, range.second) << name;
    }
}

TEST(ProfileTemplates, RandomOptionsAreChecked) {
    RandomProfileOptions o;
    o.count = 0;
    EXPECT_NE(errorOf([&] { randomProfile(o); }).find("count = 0 is outside 1..123"), std::string::npos);
    o = RandomProfileOptions();
    o.minSpeedDps = 5;
    EXPECT_NE(errorOf([&] { randomProfile(o); }).find("minSpeed = 5"), std::string::npos);
    o = RandomProfileOptions();
    o.maxSpeedDps = 50;  // below minSpeed 60
    EXPECT_NE(errorOf([&] { randomProfile(o); }).find("maxSpeed = 50"), std::string::npos);
    o = RandomProfileOptions();
    o.maxExcursionDeg = 800;
    EXPECT_NE(errorOf([&] { randomProfile(o); }).find("maxExcursion = 800"), std::string::npos);
    // without rests or waits nearly the whole buffer is available
    o = RandomProfileOptions();
    o.restProbability = 0;
    o.startWaitMs = 0;
    o.endWaitMs = 0;
    EXPECT_EQ(maxRandomMoves(o), 248);
    o.count = 248;
    EXPECT_FALSE(hasErrors(validateProfile(randomProfile(o))));
    // one motor only
    o = RandomProfileOptions();
    o.motors = RandomMotors::Base;
    for (const cm::JigCommand& j : toJigCommands(randomProfile(o))) {
        EXPECT_TRUE(j.top.isWait());
    }
}

}  // namespace
}  // namespace rimu::devices::test
