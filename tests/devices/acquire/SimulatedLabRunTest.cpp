// SPDX-License-Identifier: Apache-2.0
// The lab run in simulated time (runSimulatedLab): the same session as LabRun over ptys, for both RIMU protocols, in
// a fraction of the real time; and the slow-range profile through it, evaluated like the real recording.
#include "AcquireTestSupport.hpp"
#include "devices/acquire/SimulatedLabRun.hpp"
#include "devices/profile/MotionProfile.hpp"
#include "devices/profile/ProfileJson.hpp"
#include "devices/profile/ProfilePreview.hpp"
#include "engine/eval/JigEvaluation.hpp"
#include "engine/io/Import.hpp"

#include <QCoreApplication>

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#ifndef RIMU_PROFILES_DIR
#error "RIMU_PROFILES_DIR must name resources/profiles"
#endif

namespace {

std::string tempSession(const std::string& name) { return rimu::test::tempSession("rimu-simlabrun", name); }
using rimu::test::shortProfile;

using namespace rimu;

struct Vec3Mean {
    double sx = 0.0, sy = 0.0, sz = 0.0;
    size_t n = 0;
    void add(double x, double y, double z) {
        sx += x;
        sy += y;
        sz += z;
        ++n;
    }
    double x() const { return n > 0 ? sx / static_cast<double>(n) : 0.0; }
    double y() const { return n > 0 ? sy / static_cast<double>(n) : 0.0; }
    double z() const { return n > 0 ? sz / static_cast<double>(n) : 0.0; }
};

class SimulatedLabRun : public ::testing::TestWithParam<bool> {};

TEST_P(SimulatedLabRun, RecordsTheShortProfileCompletelyInEitherProtocol) {
    const bool framedBoard = GetParam();
    devices::SimulatedLabRunConfig c;
    c.lab.rimu.framed = framedBoard;
    c.seed = 11;
    c.commands = shortProfile();
    c.sessionPath = tempSession(framedBoard ? "short-framed.rimu" : "short-legacy.rimu");
    const devices::LabRunResult r = devices::runSimulatedLab(c);
    ASSERT_EQ(r.outcome, devices::LabRunOutcome::Completed) << r.message.toStdString();
    const double duration = devices::previewCommands(c.commands).durationS;
    const uint64_t expected = 100 * static_cast<uint64_t>(std::ceil(duration) + 2.0);
    EXPECT_EQ(r.expectedSamples, expected);
    EXPECT_EQ(r.samples, expected);
    EXPECT_EQ(r.replies, c.commands.size() + 1);
    EXPECT_EQ(r.slips, 0u);
    EXPECT_EQ(r.protocol, framedBoard ? devices::RimuProtocol::Framed : devices::RimuProtocol::Legacy);

    const engine::Recording rec = engine::loadRecording(c.sessionPath);
    EXPECT_EQ(rec.size(), expected);
    EXPECT_EQ(rec.metadata.at("rimu_protocol"), framedBoard ? "framed" : "legacy");
    EXPECT_EQ(rec.metadata.at("time_base"), framedBoard ? "device timestamps" : "nominal k/fs");
    ASSERT_TRUE(rec.jig.has_value());
    ASSERT_EQ(rec.jig->replyTimes.size(), c.commands.size() + 1);
    // 'E' − 'S' is the planned duration: the simulated jig keeps the firmware's schedule (link jitter is ms).
    EXPECT_NEAR(rec.jig->replyTimes.back() - rec.jig->replyTimes.front(), duration, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Board, SimulatedLabRun, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& p) { return p.param ? "framed" : "legacy"; });

TEST(SimulatedLabRunErrors, AnExistingSessionIsRefusedNamingIt) {
    devices::SimulatedLabRunConfig c;
    c.commands = shortProfile();
    c.sessionPath = tempSession("exists.rimu");
    {
        std::FILE* f = std::fopen(c.sessionPath.c_str(), "w");
        std::fputs("x", f);
        std::fclose(f);
    }
    const devices::LabRunResult r = devices::runSimulatedLab(c);
    EXPECT_EQ(r.outcome, devices::LabRunOutcome::Failed);
    EXPECT_TRUE(r.message.contains(QString::fromStdString(c.sessionPath))) << r.message.toStdString();
}

// The slow-range profile (80 s) in simulated time, evaluated with the default profile as the real recording is
// (1.2–2.1° mean KTE). Prints the numbers for the closing notes.
TEST(SimulatedLabRunEvaluation, SlowRangeErrorsAreOfTheRealRecordingsOrder) {
    const devices::MotionProfile profile = devices::loadProfileJson(RIMU_PROFILES_DIR "/slow-range.json");
    devices::SimulatedLabRunConfig c;
    c.seed = 2018;
    c.commands = devices::toJigCommands(profile);
    c.sessionPath = tempSession("slow.rimu");
    const devices::LabRunResult r = devices::runSimulatedLab(c);
    ASSERT_EQ(r.outcome, devices::LabRunOutcome::Completed) << r.message.toStdString();
    const engine::Recording rec = engine::loadRecording(c.sessionPath);

    // At rest on the jig (the first 2 s) both accelerometers read what the lab's board reads in slow_range_data.mat
    // (host formulas, g): jig tilt and chip bias together, not the tilt counted twice.
    auto meanOf = [&](const char* stream) {
        const auto& v = rec.streams.at(stream).values;
        Vec3Mean m;
        for (size_t k = 0; k < 200 && k < v.size(); ++k) {
            m.add(v[k].x, v[k].y, v[k].z);
        }
        return m;
    };
    const Vec3Mean bno = meanOf("bno055.acc");
    const Vec3Mean lsm = meanOf("lsm6ds33.acc");
    EXPECT_NEAR(bno.x(), -0.0435, 0.006);
    EXPECT_NEAR(bno.y(), -0.0347, 0.006);
    EXPECT_NEAR(bno.z(), 0.9519, 0.006);
    EXPECT_NEAR(lsm.x(), -0.0221, 0.006);
    EXPECT_NEAR(lsm.y(), 0.0042, 0.006);
    EXPECT_NEAR(lsm.z(), 1.0082, 0.006);
    // The BNO055 field magnitude over every orientation of the run varies as little as the lab board's (2.5 % sd;
    // its 0.5 µT noise alone makes 2.1 %): the residual iron after the chip's calibration is small.
    {
        const auto& mag = rec.streams.at("bno055.mag");
        double s1 = 0.0, s2 = 0.0;
        size_t n = 0;
        for (size_t k = 0; k < mag.values.size(); ++k) {
            const auto& v = mag.values[k];
            const double m = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
            s1 += m;
            s2 += m * m;
            ++n;
        }
        ASSERT_GT(n, 1000u);
        const double mean = s1 / static_cast<double>(n);
        const double sd = std::sqrt(std::max(0.0, s2 / static_cast<double>(n) - mean * mean));
        EXPECT_LT(sd / mean, 0.035);
        EXPECT_GT(sd / mean, 0.015);
    }

    rimu::test::expectRealisticErrors(rec);
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
