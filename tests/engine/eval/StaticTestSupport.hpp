// SPDX-License-Identifier: Apache-2.0
#pragma once
// Synthetic recordings of a resting or hand-turned RIMU board with known answers, for the static analyses: the
// board follows a given orientation exactly, its sensors are SyntheticImu's (seeded noise), streams as the lab's
// importer gives them (LSM6DS33 gyro reading 1/1.1692104 low plus a bias, LIS3MDL in µT with the calibration
// Ca = I/23.6), the BNO055 quaternion is the truth, and a magnetic disturbance can rotate the field the
// magnetometers see.
#include "engine/Calibration.hpp"
#include "engine/Recording.hpp"
#include "sim/SyntheticImu.hpp"

#include "rimu/core/fusion/FilterCommon.hpp"
#include "rimu/core/motion/ReferenceKinematics.hpp"

#include <cmath>
#include <functional>
#include <random>
#include <vector>

namespace rimu::test {

using engine::Quat;
using engine::Vec3;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kD2r = kPi / 180.0;

/// The dissertation's hard-coded rest orientation of codeCompare_v2.m's quasi-static block (Madgwick/Mahony),
/// filter frame NWU, as an orientation body → ENU (SyntheticImu's earth frame).
inline Quat quasiStaticStart() {
    const Quat nwu = Quat{-0.7887, -0.0261, -0.0199, 0.6139}.normalized();
    return core::fusion::frameChange<double>(core::EarthFrame::Nwu, core::EarthFrame::Enu) * nwu;
}

/// The same for the mag-test block's Madgwick quaternion.
inline Quat magneticTestStart() {
    const Quat nwu = Quat{0.648534959592992, -0.007766459751053, 6.502279072075808e-04, 0.761141240600150}.normalized();
    return core::fusion::frameChange<double>(core::EarthFrame::Nwu, core::EarthFrame::Enu) * nwu;
}

/// A rest at `yawDeg` (about the board's own z axis, relative to the start) from `from` to `to` seconds.
struct Rest {
    double from = 0.0;
    double to = 0.0;
    double yawDeg = 0.0;
};

/// Yaw at time t of a schedule of rests joined by cosine turns (before the first rest: its angle).
inline double scheduleYaw(const std::vector<Rest>& rests, double t) {
    if (rests.empty() || t <= rests.front().to) {
        return rests.empty() ? 0.0 : rests.front().yawDeg;
    }
    for (size_t i = 0; i + 1 < rests.size(); ++i) {
        if (t < rests[i + 1].from) {
            if (t <= rests[i].to) {
                return rests[i].yawDeg;
            }
            const double f = (t - rests[i].to) / (rests[i + 1].from - rests[i].to);
            return rests[i].yawDeg + (rests[i + 1].yawDeg - rests[i].yawDeg) * 0.5 * (1.0 - std::cos(kPi * f));
        }
    }
    return rests.back().yawDeg;
}

/// Orientations start ⊗ Rz(yaw(t)) at t = k/rate for k < duration·rate.
inline std::vector<Quat> yawTrajectory(const Quat& start, const std::function<double(double)>& yawDeg, double duration,
                                       double rateHz) {
    const auto n = static_cast<size_t>(std::lround(duration * rateHz));
    std::vector<Quat> q(n);
    for (size_t k = 0; k < n; ++k) {
        q[k] = start * Quat::fromAxisAngle(Vec3{0.0, 0.0, 1.0}, yawDeg(static_cast<double>(k) / rateHz) * kD2r);
    }
    return q;
}

/// Settings of a synthetic board recording.
struct BoardSpec {
    double rateHz = 100.0;
    uint64_t seed = 7;
    double gyrNoise = 0.002;  ///< rad/s
    double accNoise = 0.02;   ///< m/s²
    double magNoise = 0.05;   ///< µT
    /// Rotation of the field about the vertical that both magnetometers see at time t, ° (a disturbance)
    std::function<double(double)> fieldRotationDeg;
    /// Temperature at time t, °C (empty: none recorded)
    std::function<double(double)> temperatureC;
    /// White noise added to the BNO055 quaternion's yaw (a rotation about the body z axis), σ in °. Default 0
    double bnoYawNoiseDeg = 0.0;
};

/// The LIS3MDL calibration matching `boardRecording` (µT → about unit length).
inline engine::MagCalibration unitCalibration() {
    engine::MagCalibration c;
    c.ca = core::Matrix3<double>::identity() * (1.0 / 23.6);
    c.source = "synthetic (I/23.6)";
    return c;
}

/// A recording of the board following `truth` (body → ENU), as an aquireIMU_BNO_4 run without jig data.
inline engine::Recording boardRecording(const std::vector<Quat>& truth, const BoardSpec& spec) {
    sim::SensorErrors lsmErr;
    lsmErr.gyrNoise = spec.gyrNoise;
    lsmErr.accNoise = spec.accNoise;
    lsmErr.magNoise = spec.magNoise;
    sim::SensorErrors bnoErr = lsmErr;
    bnoErr.gyrNoise *= 2.0;
    const sim::EarthModel earth;
    sim::SyntheticImu lsm(lsmErr, earth, spec.seed);
    sim::SyntheticImu bno(bnoErr, earth, spec.seed + 1);
    const std::vector<sim::ImuSample> a = lsm.sample(truth, spec.rateHz);
    const std::vector<sim::ImuSample> b = bno.sample(truth, spec.rateHz);
    const size_t n = truth.size();
    engine::Recording rec;
    rec.path = "synthetic_board.mat";
    rec.name = "synthetic_board";
    rec.kind = engine::RecordingKind::Free;
    rec.labScaling = engine::LabScaling::AquireBno4;
    rec.rateHz = spec.rateHz;
    auto stream = [&](const char* unit) {
        engine::Stream3 s;
        s.unit = unit;
        s.rateHz = spec.rateHz;
        s.values.resize(n);
        return s;
    };
    engine::Stream3 lg = stream("deg/s"), la = stream("g"), lm = stream("uT"), bg = stream("deg/s"), ba = stream("g"),
                    bm = stream("uT");
    rec.time.resize(n);
    rec.bnoQuat = truth;
    if (spec.bnoYawNoiseDeg > 0.0) {
        std::mt19937_64 rng(spec.seed + 2);
        std::normal_distribution<double> normal(0.0, spec.bnoYawNoiseDeg * kD2r);
        for (Quat& x : rec.bnoQuat) {
            x = x * Quat::fromAxisAngle(Vec3{0.0, 0.0, 1.0}, normal(rng));
        }
    }
    const double r2d = 180.0 / kPi;
    for (size_t k = 0; k < n; ++k) {
        const double t = static_cast<double>(k) / spec.rateHz;
        rec.time[k] = t;
        Vec3 disturbance{0.0, 0.0, 0.0};
        if (spec.fieldRotationDeg) {
            const Vec3 field = earth.magneticField;
            const Vec3 rotated =
                Quat::fromAxisAngle(Vec3{0.0, 0.0, 1.0}, spec.fieldRotationDeg(t) * kD2r).rotate(field);
            disturbance = truth[k].rotateInverse(rotated - field);
        }
        lg.values[k] = a[k].gyr * r2d / 1.1692104 + Vec3{2.0, -5.5, -4.8};
        la.values[k] = a[k].acc / 9.81;
        lm.values[k] = a[k].mag + disturbance;
        bg.values[k] = b[k].gyr * r2d;
        ba.values[k] = b[k].acc / 9.81;
        bm.values[k] = b[k].mag + disturbance;
        if (spec.temperatureC) {
            rec.temperature.push_back(spec.temperatureC(t));
        }
    }
    rec.streams[engine::streams::kLsmGyr] = lg;
    rec.streams[engine::streams::kLsmAcc] = la;
    rec.streams[engine::streams::kLisMag] = lm;
    rec.streams[engine::streams::kBnoGyr] = bg;
    rec.streams[engine::streams::kBnoAcc] = ba;
    rec.streams[engine::streams::kBnoMag] = bm;
    return rec;
}

/// A jig run of yaw steps: a 10 s wait, then `steps` × (base move of `stepDeg` at 20 °/s, `holdMs` wait), the replies
/// at the nominal command starts. The board turns `yawScale` times the jig's base angle (a known scale error), so the
/// quasi-static error of step i is (1 − yawScale)·nominal_i.
inline engine::Recording jigStepRun(int steps, double stepDeg, uint16_t holdMs, double yawScale, double tailSeconds,
                                    const BoardSpec& spec) {
    using core::motion::JigCommand;
    using core::motion::MotorCommand;
    std::vector<JigCommand> cmds{JigCommand::wait(10000)};
    for (int i = 0; i < steps; ++i) {
        JigCommand move;
        move.base = MotorCommand::move(stepDeg, 20.0);
        move.top = MotorCommand::wait(0);
        cmds.push_back(move);
        cmds.push_back(JigCommand::wait(holdMs));
    }
    const auto nc = static_cast<uint16_t>(cmds.size());
    const uint32_t m = core::motion::referenceSampleCount<double>(cmds.data(), nc);
    std::vector<core::motion::ReferenceSample<double>> ref(m);
    core::motion::reconstructReference<double>(cmds.data(), nc, ref.data(), m);
    std::vector<core::motion::ReferenceSample<double>> starts(nc);
    core::motion::referenceCommandStarts<double>(cmds.data(), nc, starts.data(), nc);
    const double duration = ref.back().time + tailSeconds;
    const auto base = [&](double t) {
        const double x = std::min(t * 360.0, static_cast<double>(ref.size() - 1));
        const auto i = std::min<size_t>(static_cast<size_t>(std::floor(x)), ref.size() - 2);
        const double f = x - static_cast<double>(i);
        return ref[i].base + f * (ref[i + 1].base - ref[i].base);
    };
    const std::vector<Quat> truth = yawTrajectory(
        quasiStaticStart(), [&](double t) { return yawScale * base(t); }, duration, spec.rateHz);
    engine::Recording rec = boardRecording(truth, spec);
    rec.path = "synthetic_jig_steps.mat";
    rec.kind = engine::RecordingKind::JigRun;
    rec.labScaling = engine::LabScaling::JigRun;
    engine::JigData jig;
    jig.commands = cmds;
    for (const auto& s : starts) {
        jig.replyTimes.push_back(s.time);
    }
    jig.replyTimes.push_back(ref.back().time);
    rec.jig = jig;
    return rec;
}

/// KTE, RMSE and σ (N − 1) of equally weighted per-step errors e_i, each repeated `perStep` times.
struct ExpectedStats {
    double kte, rmse, std;
};
inline ExpectedStats expectedStats(const std::vector<double>& stepErrors, size_t perStep) {
    const double n = static_cast<double>(stepErrors.size() * perStep);
    double sumAbs = 0.0;
    double sum = 0.0;
    double sum2 = 0.0;
    for (double e : stepErrors) {
        sumAbs += std::fabs(e) * static_cast<double>(perStep);
        sum += e * static_cast<double>(perStep);
        sum2 += e * e * static_cast<double>(perStep);
    }
    const double mean = sum / n;
    const double var = (sum2 - n * mean * mean) / (n - 1.0);
    const double meanAbs = sumAbs / n;
    return ExpectedStats{std::sqrt(meanAbs * meanAbs + var), std::sqrt(sum2 / n), std::sqrt(var)};
}

}  // namespace rimu::test
