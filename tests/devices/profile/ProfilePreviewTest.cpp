// SPDX-License-Identifier: Apache-2.0
// Preview: durations against hand-computed trapezoids and against core's planner/kinematics run independently,
// the sampled curves of both models, the JSON/CSV forms, and bad options.
#include "ProfileTestSupport.hpp"
#include "devices/profile/ProfilePreview.hpp"
#include "engine/Errors.hpp"

#include "rimu/core/motion/ReferenceKinematics.hpp"
#include "rimu/core/motion/StepSchedule.hpp"

#include <QJsonArray>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace rimu::devices::test {
namespace {

using MP = MotorPart;
using PC = ProfileCommand;

MotionProfile profileOf(const std::vector<PC>& commands) {
    MotionProfile p;
    p.commands = commands;
    return p;
}

// Trapezoid of the jig by hand: start/end 10 °/s, ±360 °/s², n = round((v² − 100)/81) µsteps per ramp.
double accelTime(double angle) { return (-10.0 + std::sqrt(100.0 + 720.0 * angle)) / 360.0; }
double brakeTime(double v, double angle) { return (v - std::sqrt(v * v - 720.0 * angle)) / 360.0; }

TEST(ProfilePreview, TrapezoidMoveHandComputed) {
    // 90° at 100 °/s: 800 µsteps, n = round(9900/81) = 122 per ramp (13.725°), 556 at cruise
    const double ramp = 122 * 0.1125;
    const double expected = accelTime(ramp) + (800 - 244) * 0.1125 / 100.0 + brakeTime(100.0, ramp);
    EXPECT_NEAR(expected, 1.122853, 1e-6);  // 0.249750 + 0.625500 + 0.247603
    PreviewOptions o;
    o.curve = false;
    const ProfilePreview p = previewProfile(profileOf({PC::move(MP::move(90, 100), MP::still())}), o);
    ASSERT_EQ(p.commands.size(), 1U);
    EXPECT_NEAR(p.nominalDurationS, expected, 1e-12);
    EXPECT_NEAR(p.commands[0].nominalS, expected, 1e-12);
    // reconstructCinematic: t = 0:dt:floor(T/dt)·dt, t(end) = floor(404.23)/360
    EXPECT_NEAR(p.referenceDurationS, 404.0 / 360.0, 1e-12);
    // the firmware's staircase ends within ~60 ms of the continuous trapezoid
    EXPECT_NEAR(p.durationS, expected, 0.06);
    EXPECT_EQ(p.commands[0].base.cruiseDps, 100);
    EXPECT_EQ(p.commands[0].base.steps, 800);
    EXPECT_DOUBLE_EQ(p.commands[0].base.endDeg, 90.0);
    EXPECT_DOUBLE_EQ(p.endBaseDeg, 90.0);
}

TEST(ProfilePreview, CutSpeedMoveHandComputed) {
    // 10° at 300 °/s: 89 µsteps < 2·1110, so the firmware accelerates for floor(89/2) = 44 µsteps to
    // round(sqrt(100 + 81·44)) = 61 °/s and brakes over the other 45
    const double expected = accelTime(44 * 0.1125) + brakeTime(61.0, 45 * 0.1125);
    EXPECT_NEAR(expected, 0.285592, 1e-6);  // 0.140364 + 0.145228
    const ProfilePreview p = previewProfile(profileOf({PC::move(MP::still(), MP::move(-10, 300))}));
    EXPECT_EQ(p.commands[0].top.cruiseDps, -61);
    EXPECT_NEAR(p.nominalDurationS, expected, 1e-12);
    EXPECT_NEAR(p.durationS, expected, 0.02);
    EXPECT_DOUBLE_EQ(p.endTopDeg, -10.0125);
}

TEST(ProfilePreview, WaitIsExact) {
    const ProfilePreview p = previewProfile(profileOf({PC::wait(1000)}));
    EXPECT_DOUBLE_EQ(p.durationS, 1.0);  // 1000 periods of 16000 cycles
    EXPECT_DOUBLE_EQ(p.nominalDurationS, 1.0);
    EXPECT_NEAR(p.referenceDurationS, 1.0, 1e-12);  // t = 0:dt:1
}

TEST(ProfilePreview, DurationsEqualCoresPlannerAndKinematics) {
    const std::vector<cm::JigCommand>& c = kSlowRangeRecorded;
    // independently: the step schedule's 'E' and the last reference sample + dt
    cm::StepScheduler schedule(c.data(), uint16_t(c.size()));
    cm::StepEvent e;
    uint64_t end = 0;
    std::vector<uint64_t> starts;
    while (schedule.next(e)) {
        if (e.kind == cm::StepEventKind::CommandStart) {
            starts.push_back(e.cycle);
        }
        end = e.cycle;
    }
    cm::ReferenceKinematics<double> reference(c.data(), uint16_t(c.size()));
    cm::ReferenceSample<double> sample;
    double last = 0.0;
    while (reference.next(sample)) {
        last = sample.time;
    }
    PreviewOptions o;
    o.curve = false;
    const ProfilePreview p = previewCommands(c, o);
    EXPECT_DOUBLE_EQ(p.durationS, double(end) / 16e6);
    EXPECT_DOUBLE_EQ(p.referenceDurationS, last);
    double nominal = 0.0;
    double sum = 0.0;
    ASSERT_EQ(p.commands.size(), c.size());
    for (size_t i = 0; i < c.size(); ++i) {
        EXPECT_DOUBLE_EQ(p.commands[i].startS, double(starts[i]) / 16e6);
        nominal += cm::commandDuration<double>(c[i]);
        sum += p.commands[i].durationS;
    }
    EXPECT_NEAR(p.nominalDurationS, nominal, 1e-9);
    EXPECT_NEAR(sum, p.durationS, 1e-9);
    // reference-hardware.md §1.7: the slow run reconstructs to 71.164 s; its 'E' came at 71.205 s and the firmware
    // model ends 0.1–0.5 s early
    EXPECT_NEAR(p.referenceDurationS, 71.164, 0.001);
    EXPECT_GT(p.durationS, 71.205 - 0.5);
    EXPECT_LT(p.durationS, 71.205 - 0.1);
    EXPECT_DOUBLE_EQ(p.endBaseDeg, -3 * 0.1125);
    EXPECT_DOUBLE_EQ(p.endTopDeg, -2 * 0.1125);
}

TEST(ProfilePreview, FirmwareCurve) {
    PreviewOptions o;
    o.rateHz = 1000.0;
    const ProfilePreview p =
        previewProfile(profileOf({PC::wait(200), PC::move(MP::move(90, 100), MP::move(-45, 200))}), o);
    ASSERT_EQ(p.samples.size(), size_t(std::floor(p.durationS * 1000.0 + 1e-9)) + 1U);
    EXPECT_DOUBLE_EQ(p.samples[0].timeS, 0.0);
    EXPECT_DOUBLE_EQ(p.samples[1].timeS, 0.001);
    double maxBase = 0.0;
    for (size_t k = 0; k < p.samples.size(); ++k) {
        const PreviewSample& v = p.samples[k];
        if (v.timeS < 0.2 - 1e-9) {  // the wait
            EXPECT_EQ(v.baseDeg, 0.0);
            EXPECT_EQ(v.baseDps, 0.0);
        }
        if (k > 0) {
            EXPECT_GE(v.baseDeg, p.samples[k - 1].baseDeg);  // a positive move never goes back
            EXPECT_LE(v.topDeg, p.samples[k - 1].topDeg);
        }
        EXPECT_GE(v.baseDps, 0.0);
        EXPECT_LE(v.topDps, 0.0);
        maxBase = std::max(maxBase, v.baseDps);
    }
    // the time-based ramp overshoots the cruise speed by about 1 °/s; mid-cruise it runs at 100 °/s
    EXPECT_GT(maxBase, 99.9);
    EXPECT_LT(maxBase, 102.5);
    const PreviewSample& mid = p.samples[size_t(0.2 * 1000 + 0.56 * 1000)];
    EXPECT_NEAR(mid.baseDps, 100.0, 1.5);
    EXPECT_NEAR(p.samples.back().baseDeg, 90.0, 0.1125);
    EXPECT_NEAR(p.samples.back().topDeg, -45.0, 0.1125);
}

TEST(ProfilePreview, ReferenceCurveFollowsReconstructCinematic) {
    const std::vector<cm::JigCommand> c = {{{0, 300}, {0, 300}}, {{100, 800}, {-200, 400}}, {{-50, 178}, {0, 700}}};
    std::vector<cm::ReferenceSample<double>> expected(cm::referenceSampleCount<double>(c.data(), 3));
    cm::reconstructReference(c.data(), 3, expected.data(), uint32_t(expected.size()));
    PreviewOptions o;
    o.rateHz = 360.0;  // on the reference grid
    o.model = PreviewModel::Reference;
    const ProfilePreview p = previewCommands(c, o);
    EXPECT_EQ(p.model, PreviewModel::Reference);
    ASSERT_GE(p.samples.size(), expected.size() - 2U);
    for (size_t k = 0; k < expected.size() - 3U; ++k) {
        // the grid drifts from k/360 by one dt per command (reconstructCinematic's concatenation): compare at the
        // reference's own times by interpolating the preview
        const double t = expected[k].time;
        const size_t j = size_t(std::floor(t * 360.0 + 1e-6));
        if (j + 1U >= p.samples.size()) {
            break;
        }
        const PreviewSample& a = p.samples[j];
        const PreviewSample& b = p.samples[j + 1U];
        const double f = (t - a.timeS) / (b.timeS - a.timeS);
        EXPECT_NEAR(a.baseDeg + f * (b.baseDeg - a.baseDeg), expected[k].base, 1e-6) << k;
        EXPECT_NEAR(a.topDeg + f * (b.topDeg - a.topDeg), expected[k].top, 1e-6) << k;
    }
    EXPECT_NEAR(p.samples.back().baseDeg, 90.0 - 20.025, 1e-9);
    EXPECT_NEAR(p.samples.back().topDeg, -45.0, 1e-9);
}

TEST(ProfilePreview, BaseStopsAtTheLimitInTheFirmwareModel) {
    // 800° (7111 µsteps) in one command: the firmware stops pulsing at +6400 (720°)
    const ProfilePreview p = previewProfile(profileOf({PC::move(MP::move(800, 720), MP::still())}));
    EXPECT_DOUBLE_EQ(p.endBaseDeg, 720.0);
    EXPECT_NEAR(p.samples.back().baseDeg, 720.0, 1e-9);
    EXPECT_DOUBLE_EQ(p.maxBaseExcursionDeg, 720.0);
}

TEST(ProfilePreview, JsonAndCsv) {
    PreviewOptions o;
    o.rateHz = 50.0;
    const ProfilePreview p = previewProfile(profileOf({PC::wait(100), PC::move(MP::move(9, 60), MP::still())}), o);
    const QJsonObject j = previewToJson(p);
    for (const char* key : {"model", "rate_hz", "commands_count", "duration_s", "nominal_duration_s",
                            "reference_duration_s", "end_deg", "max_base_excursion_deg", "commands", "curve"}) {
        EXPECT_TRUE(j.contains(QLatin1String(key))) << key;
    }
    EXPECT_EQ(j.value(QStringLiteral("model")).toString(), QStringLiteral("firmware"));
    EXPECT_EQ(j.value(QStringLiteral("commands_count")).toInt(), 2);
    const QJsonObject row = j.value(QStringLiteral("commands")).toArray().at(1).toObject();
    for (const char* key : {"index", "start_s", "duration_s", "nominal_s", "reference_s", "base", "top"}) {
        EXPECT_TRUE(row.contains(QLatin1String(key))) << key;
    }
    const QJsonObject base = row.value(QStringLiteral("base")).toObject();
    EXPECT_EQ(base.value(QStringLiteral("speed_dps")).toInt(), 60);
    EXPECT_EQ(base.value(QStringLiteral("steps")).toInt(), 80);
    EXPECT_DOUBLE_EQ(base.value(QStringLiteral("end_deg")).toDouble(), 9.0);
    const QJsonObject curve = j.value(QStringLiteral("curve")).toObject();
    for (const char* key : {"t_s", "base_deg", "top_deg", "base_dps", "top_dps"}) {
        EXPECT_EQ(curve.value(QLatin1String(key)).toArray().size(), qsizetype(p.samples.size())) << key;
    }
    const QList<QByteArray> lines = previewCurveCsv(p).split('\n');
    EXPECT_EQ(lines.front().toStdString(), "t [s],base [deg],top [deg],base speed [deg/s],top speed [deg/s]");
    EXPECT_EQ(size_t(lines.size()), p.samples.size() + 2U);  // header, rows, empty after the last newline
    EXPECT_EQ(lines.at(1).toStdString(), "0,0,0,0,0");
}

TEST(ProfilePreview, BadOptions) {
    const MotionProfile p = profileOf({PC::wait(60000)});
    for (double rate : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), 1e6}) {
        PreviewOptions o;
        o.rateHz = rate;
        EXPECT_THROW(previewProfile(p, o), engine::InputError) << rate;
    }
    PreviewOptions o;
    o.rateHz = 1000.0;
    o.maxSamples = 10000;  // 60 s at 1 kHz is 60001
    try {
        previewProfile(p, o);
        ADD_FAILURE() << "no error";
    } catch (const engine::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("lower the rate"), std::string::npos) << e.what();
    }
    o.curve = false;  // no curve, no limit
    EXPECT_DOUBLE_EQ(previewProfile(p, o).durationS, 60.0);
    EXPECT_TRUE(previewProfile(MotionProfile()).samples.empty());
}

}  // namespace
}  // namespace rimu::devices::test
