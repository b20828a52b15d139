// SPDX-License-Identifier: Apache-2.0
// `rimu demo`: a simulated jig runs a built-in profile through the core's reference kinematics, a simulated IMU on it
// reports seeded noisy readings, every filter runs on them, and the dissertation's error pipeline (bias from the
// static start, initial orientation removed by the Markley average, 'ZXY' Euler errors, KTE/RMSE) scores them.
#include "bench/OrientationFilter.hpp"
#include "cli/CliSupport.hpp"
#include "cli/Command.hpp"
#include "sim/SyntheticImu.hpp"

#include "rimu/core/fusion/FilterCommon.hpp"
#include "rimu/core/math/AngleMath.hpp"
#include "rimu/core/math/Euler.hpp"
#include "rimu/core/math/QuaternionAverage.hpp"
#include "rimu/core/metrics/ErrorMetrics.hpp"
#include "rimu/core/motion/JigCommand.hpp"
#include "rimu/core/motion/ReferenceKinematics.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace rimu::cli {
namespace {

using core::motion::JigCommand;
using core::motion::MotorCommand;
using Quat = core::Quaternion<double>;
using Vec3 = core::Vector3<double>;

constexpr double kImuRate = 100.0;    // Hz, the RIMU's 0xA5 rate
constexpr uint32_t kRestFirst = 199;  // 0-based window 200:350 (MATLAB, 1-based) of the static start
constexpr uint32_t kRestLast = 349;

/// A slow/mid profile in the spirit of the lab's: 5 s static start, single and combined moves, back to the start.
std::vector<JigCommand> demoProfile() {
    auto move = [](double base, double baseSpeed, double top, double topSpeed) {
        JigCommand c;
        c.base = base != 0.0 ? MotorCommand::move(base, baseSpeed) : MotorCommand::wait(0);
        c.top = top != 0.0 ? MotorCommand::move(top, topSpeed) : MotorCommand::wait(0);
        return c;
    };
    return {JigCommand::wait(5000), move(90, 30, 0, 0),    move(0, 0, 45, 20),     move(-180, 45, -90, 30),
            JigCommand::wait(1000), move(135, 90, 90, 60), move(-45, 20, -45, 15), JigCommand::wait(2000)};
}

/// The jig orientation at the IMU's sample times (nearest sample of the 360 Hz reference).
std::vector<Quat> trajectory(const std::vector<JigCommand>& profile) {
    const auto count = static_cast<uint16_t>(profile.size());
    const uint32_t n = core::motion::referenceSampleCount<double>(profile.data(), count);
    std::vector<core::motion::ReferenceSample<double>> ref(n);
    core::motion::reconstructReference<double>(profile.data(), count, ref.data(), n);
    const double duration = ref.back().time;
    std::vector<Quat> out;
    for (uint32_t k = 0; static_cast<double>(k) / kImuRate <= duration; ++k) {
        const double t = static_cast<double>(k) / kImuRate;
        const auto i = std::min<size_t>(static_cast<size_t>(std::lround(t * 360.0)), ref.size() - 1);
        out.push_back(sim::jigOrientation(ref[i].base, ref[i].top));
    }
    return out;
}

Quat restAverage(const std::vector<Quat>& q) {
    core::QuaternionAverager<double> avg;
    for (uint32_t k = kRestFirst; k <= kRestLast && k < q.size(); ++k) {
        avg.add(q[k]);
    }
    return avg.mean();
}

/// 'ZXY' Euler angles of q relative to its static-start average (the dissertation's q0* ⊗ q), rad.
std::vector<Vec3> relativeEuler(const std::vector<Quat>& q) {
    const Quat q0 = restAverage(q);
    std::vector<Vec3> e;
    e.reserve(q.size());
    for (const Quat& qi : q) {
        e.push_back(core::quatToEuler(q0.conjugate() * qi, core::EulerSequence::Zxy));
    }
    return e;
}

}  // namespace

int runDemo(const QStringList& arguments, Io& io) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QCoreApplication::translate("rimu", "Runs every filter on a simulated jig profile and prints its errors."));
    parser.addHelpOption();
    const QCommandLineOption seedOption(QStringLiteral("seed"), QCoreApplication::translate("rimu", "Noise seed."),
                                        QStringLiteral("N"), QStringLiteral("1"));
    parser.addOption(seedOption);
    if (const auto exit = parseCommandLine(parser, arguments, QStringLiteral("demo"), io)) {
        return *exit;
    }
    bool seedOk = false;
    const qulonglong seed = parser.value(seedOption).toULongLong(&seedOk);
    if (!seedOk) {
        io.err << QCoreApplication::translate("rimu", "rimu demo: --seed needs a non-negative integer, not '%1'")
                      .arg(parser.value(seedOption))
               << "\n";
        return 2;
    }

    const std::vector<JigCommand> profile = demoProfile();
    const std::vector<Quat> truth = trajectory(profile);
    sim::SensorErrors errors;
    errors.gyrBias = Vec3{0.02, -0.01, 0.015};  // rad/s, about 1 °/s, like an uncalibrated MEMS gyro
    sim::SyntheticImu imu(errors, sim::EarthModel{}, seed);
    const std::vector<sim::ImuSample> samples = imu.sample(truth, kImuRate);

    // Gyro bias from the static start, as the dissertation does before running any filter.
    Vec3 bias = Vec3::zero();
    for (uint32_t k = kRestFirst; k <= kRestLast; ++k) {
        bias += samples[k].gyr;
    }
    bias = bias / static_cast<double>(kRestLast - kRestFirst + 1);

    const std::vector<Vec3> truthEuler = relativeEuler(truth);
    io.out << QCoreApplication::translate("rimu", "Simulated jig: %1 commands, %2 s; IMU at %3 Hz, seed %4")
                  .arg(profile.size())
                  .arg(static_cast<double>(truth.size()) / kImuRate, 0, 'f', 1)
                  .arg(kImuRate)
                  .arg(seed)
           << "\n\n";
    io.out << QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
                  .arg(QCoreApplication::translate("rimu", "filter"), -10)
                  .arg(QCoreApplication::translate("rimu", "KTE yaw°"), 10)
                  .arg(QCoreApplication::translate("rimu", "roll°"), 8)
                  .arg(QCoreApplication::translate("rimu", "pitch°"), 8)
                  .arg(QCoreApplication::translate("rimu", "mean KTE°"), 10)
                  .arg(QCoreApplication::translate("rimu", "mean RMSE°"), 11)
                  .arg(QCoreApplication::translate("rimu", "ns/update"), 10);
    const double dt = 1.0 / kImuRate;
    for (const std::string& name : bench::filterNames()) {
        auto filter = bench::createFilter(name);
        const core::EarthFrame frame = filter->frame();
        filter->reset(core::fusion::frameChange<double>(core::EarthFrame::Enu, frame) * truth.front());
        const Quat back = core::fusion::frameChange<double>(frame, core::EarthFrame::Enu);
        std::vector<Quat> estimate;
        estimate.reserve(samples.size());
        const auto start = std::chrono::steady_clock::now();
        for (const sim::ImuSample& s : samples) {
            filter->update(s.gyr - bias, s.acc, s.mag, dt);
            estimate.push_back(back * filter->quaternion());
        }
        const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() /
                          static_cast<double>(samples.size());
        const std::vector<Vec3> e = relativeEuler(estimate);
        std::vector<Vec3> diff(e.size());
        for (size_t k = 0; k < e.size(); ++k) {
            for (uint8_t a = 0; a < 3; ++a) {
                diff[k][a] = core::angleDifference(truthEuler[k][a], e[k][a]) * core::sc::degPerRad<double>();
            }
        }
        const auto stats = core::metrics::axisErrorStats(diff.data(), static_cast<uint32_t>(diff.size()));
        io.out << QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
                      .arg(QString::fromStdString(name), -10)
                      .arg(stats.axis[0].kte, 10, 'f', 3)
                      .arg(stats.axis[1].kte, 8, 'f', 3)
                      .arg(stats.axis[2].kte, 8, 'f', 3)
                      .arg(stats.meanKte, 10, 'f', 3)
                      .arg(stats.meanRmse, 11, 'f', 3)
                      .arg(ns, 10, 'f', 0);
    }
    io.out.flush();
    return 0;
}

}  // namespace rimu::cli
