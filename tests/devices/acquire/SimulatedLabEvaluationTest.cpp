// SPDX-License-Identifier: Apache-2.0
// Issue 4's acceptance run: the slow-range profile through the simulated jig and RIMU on pseudo-terminals, recorded
// by the lab run in real time (about 80 s, label slow) and evaluated like a lab file. The filters' errors must be of
// the order of the real slow-range recording's (1.2–2.1° mean KTE with the default profile): not zero (the models
// have errors), not diverged.
#include "AcquireTestSupport.hpp"
#include "devices/acquire/LabRun.hpp"
#include "devices/profile/MotionProfile.hpp"
#include "devices/profile/ProfileJson.hpp"
#include "devices/profile/ProfilePreview.hpp"
#include "devices/sim/SimLab.hpp"
#include "devices/sim/SimServer.hpp"
#include "engine/eval/JigEvaluation.hpp"
#include "engine/io/Import.hpp"

#include <QCoreApplication>

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#ifndef RIMU_PROFILES_DIR
#error "RIMU_PROFILES_DIR must name resources/profiles"
#endif

namespace {

using namespace rimu;

TEST(SimulatedLab, SlowRangeEvaluatesLikeTheRealRecording) {
    const devices::MotionProfile profile = devices::loadProfileJson(RIMU_PROFILES_DIR "/slow-range.json");
    devices::sim::SimLab lab(devices::sim::SimLabParams(), 2018);
    devices::sim::SimServer server;
    ASSERT_TRUE(server.addDevice("jig", lab.jig()));
    ASSERT_TRUE(server.addDevice("rimu", lab.rimu()));
    server.start();

    const auto dir = std::filesystem::temp_directory_path() / ("rimu-simlab-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    const std::string session = (dir / "slow.rimu").string();
    std::filesystem::remove(session);

    devices::LabRunConfig config;
    config.rimuPort = server.slavePath("rimu");
    config.jigPort = server.slavePath("jig");
    config.commands = devices::toJigCommands(profile);
    config.profileDurationS = devices::previewCommands(config.commands).durationS;
    config.sessionPath = session;
    config.jigResetWait = false;
    devices::LabRun run(config);
    const auto result = run.runBlocking();
    ASSERT_EQ(result.outcome, devices::LabRunOutcome::Completed) << result.message.toStdString();
    EXPECT_EQ(result.slips, 0u);

    const engine::Recording rec = engine::loadRecording(session);
    rimu::test::expectRealisticErrors(rec);
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
