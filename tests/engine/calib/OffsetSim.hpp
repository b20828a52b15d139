// SPDX-License-Identifier: Apache-2.0
#pragma once
// A synthetic jig run with the IMU mounted at a known constant misalignment, for the constant-offset tests: the
// board's orientation is q = E ⊗ q_jig ⊗ M (E: the jig's home frame in ENU, M: the IMU body in the top plate), its
// BNO055 quaternion is q exactly, and the BNO055 triads see q through the simulated sensors.
#include "engine/Recording.hpp"
#include "sim/SyntheticImu.hpp"

#include "rimu/core/math/Euler.hpp"
#include "rimu/core/motion/JigCommand.hpp"
#include "rimu/core/motion/ReferenceKinematics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace rimu::test {

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// 'ZXY' angles (yaw, roll, pitch) in degrees as a quaternion.
inline engine::Quat zxyDeg(double yaw, double roll, double pitch) {
    return core::eulerToQuat(engine::Vec3{yaw * kDeg, roll * kDeg, pitch * kDeg}, core::EulerSequence::Zxy);
}

/// Rests after moves of both axes, then a combined move: every static pose differs from home in yaw, pitch or both.
inline std::vector<core::motion::JigCommand> offsetProfile(bool yawOnly) {
    using core::motion::JigCommand;
    using core::motion::MotorCommand;
    auto move = [](double b, double bs, double t, double ts) {
        JigCommand c;
        c.base = b != 0.0 ? MotorCommand::move(b, bs) : MotorCommand::wait(0);
        c.top = t != 0.0 ? MotorCommand::move(t, ts) : MotorCommand::wait(0);
        return c;
    };
    if (yawOnly) {
        return {JigCommand::wait(5000), move(60, 30, 0, 0),   JigCommand::wait(2000), move(70, 40, 0, 0),
                JigCommand::wait(2000), move(-160, 45, 0, 0), JigCommand::wait(2000)};
    }
    return {JigCommand::wait(5000), move(60, 30, 0, 0),     JigCommand::wait(2000),
            move(0, 0, 40, 20),     JigCommand::wait(2000), move(-100, 45, -70, 30),
            JigCommand::wait(2000), move(30, 20, 0, 0),     JigCommand::wait(2000)};
}

/// Settings of the synthetic run.
struct OffsetRunSpec {
    engine::Quat mounting = zxyDeg(2.0, -1.5, 3.0);  ///< M, the injected misalignment
    engine::Quat home = zxyDeg(37.0, 1.2, -0.8);     ///< E, the jig's home frame in ENU
    bool yawOnly = false;                            ///< only base moves
    bool noise = false;                              ///< sensor noise on the triads
    double tailSeconds = 2.0;                        ///< IMU data after the last command, s
    std::vector<core::motion::JigCommand> commands;  ///< empty: `offsetProfile(yawOnly)`
};

/// The run as an importer would give it: BNO055 triads (°/s, g, µT) and quaternion at 100 Hz, the command list and
/// reply times equal to the nominal command starts.
inline engine::Recording offsetJigRun(const OffsetRunSpec& spec, const std::string& path) {
    const std::vector<core::motion::JigCommand> cmds =
        spec.commands.empty() ? offsetProfile(spec.yawOnly) : spec.commands;
    const auto count = static_cast<uint16_t>(cmds.size());
    const uint32_t m = core::motion::referenceSampleCount<double>(cmds.data(), count);
    std::vector<core::motion::ReferenceSample<double>> ref(m);
    core::motion::reconstructReference<double>(cmds.data(), count, ref.data(), m);
    constexpr double rate = 100.0;
    const auto samples = static_cast<size_t>((ref.back().time + spec.tailSeconds) * rate);
    std::vector<engine::Quat> truth(samples);
    for (size_t k = 0; k < samples; ++k) {
        const double x = std::min(static_cast<double>(k) / rate * 360.0, static_cast<double>(ref.size() - 1));
        const auto i = std::min<size_t>(static_cast<size_t>(std::floor(x)), ref.size() - 2);
        const double f = x - static_cast<double>(i);
        const engine::Quat plate = sim::jigOrientation(ref[i].base + f * (ref[i + 1].base - ref[i].base),
                                                       ref[i].top + f * (ref[i + 1].top - ref[i].top));
        truth[k] = (spec.home * plate * spec.mounting).normalized();
    }
    sim::SensorErrors errors;
    if (!spec.noise) {
        errors.gyrNoise = errors.accNoise = errors.magNoise = 0.0;
    }
    sim::SyntheticImu imu(errors, sim::EarthModel{}, 21);
    const std::vector<sim::ImuSample> s = imu.sample(truth, rate);

    engine::Recording rec;
    rec.path = path;
    rec.name = "offset_run";
    rec.kind = engine::RecordingKind::JigRun;
    rec.rateHz = rate;
    rec.time.resize(samples);
    auto stream = [&](const char* unit) {
        engine::Stream3 st;
        st.unit = unit;
        st.rateHz = rate;
        st.values.resize(samples);
        return st;
    };
    engine::Stream3 g = stream("deg/s"), a = stream("g"), mg = stream("uT");
    for (size_t k = 0; k < samples; ++k) {
        rec.time[k] = static_cast<double>(k) / rate;
        g.values[k] = s[k].gyr / kDeg;
        a.values[k] = s[k].acc / 9.81;
        mg.values[k] = s[k].mag;
    }
    rec.streams[engine::streams::kBnoGyr] = g;
    rec.streams[engine::streams::kBnoAcc] = a;
    rec.streams[engine::streams::kBnoMag] = mg;
    rec.bnoQuat = truth;
    engine::JigData jig;
    jig.commands = cmds;
    std::vector<core::motion::ReferenceSample<double>> starts(count);
    core::motion::referenceCommandStarts<double>(cmds.data(), count, starts.data(), count);
    for (const auto& st : starts) {
        jig.replyTimes.push_back(st.time);
    }
    jig.replyTimes.push_back(ref.back().time);
    rec.jig = jig;
    return rec;
}

/// Angle between two rotations, °.
inline double angleBetweenDeg(const engine::Quat& a, const engine::Quat& b) {
    return (a.conjugate() * b).angle() / kDeg;
}

}  // namespace rimu::test
