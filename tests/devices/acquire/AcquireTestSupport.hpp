// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file AcquireTestSupport.hpp
/// What the lab-run tests share: session paths in a per-process temporary folder, the short profile, and the
/// acceptance check of a simulated run's evaluation.

#include "devices/profile/MotionProfile.hpp"
#include "engine/Recording.hpp"
#include "engine/eval/JigEvaluation.hpp"

#include "rimu/core/motion/JigCommand.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace rimu::test {

/// @brief A fresh path `name` in the folder `prefix`-PID under the temporary directory (any old file removed).
inline std::string tempSession(const std::string& prefix, const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / (prefix + "-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    const auto p = dir / name;
    std::filesystem::remove(p);
    return p.string();
}

/// @brief A short profile: both motors move, a wait, the base returns (about 3.5 s).
inline std::vector<core::motion::JigCommand> shortProfile() {
    devices::MotionProfile p;
    p.commands.push_back(
        devices::ProfileCommand::move(devices::MotorPart::move(90.0, 60.0), devices::MotorPart::move(-45.0, 45.0)));
    p.commands.push_back(devices::ProfileCommand::wait(500.0));
    p.commands.push_back(
        devices::ProfileCommand::move(devices::MotorPart::move(-90.0, 60.0), devices::MotorPart::move(45.0, 45.0)));
    return devices::toJigCommands(p);
}

/// @brief A simulated slow-range run must evaluate like a real one: scenarios 1 and 6 (the BNO055 magnetometer; the
/// simulated LIS3MDL has no calibration file), default profile, every filter's mean KTE in (0.1°, 3.5°).
inline void expectRealisticErrors(const engine::Recording& rec) {
    for (const uint8_t scenario : {uint8_t{1}, uint8_t{6}}) {
        engine::JigEvalOptions options;
        options.profile = engine::EvalProfile::Default;
        options.scenario = scenario;
        const engine::JigEvaluation eval(rec, options);
        for (const char* filter : {"bno", "madgwick", "mahony", "mekf", "vqf"}) {
            const auto e = eval.evaluate(filter);
            std::printf("scenario %u %-9s mean KTE %.3f  mean RMSE %.3f  lag %d\n", scenario, filter, e.metrics.meanKte,
                        e.metrics.meanRmse, e.lag);
            EXPECT_GT(e.metrics.meanKte, 0.1) << filter;
            EXPECT_LT(e.metrics.meanKte, 3.5) << filter;
        }
    }
}

}  // namespace rimu::test
