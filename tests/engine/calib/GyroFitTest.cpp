// SPDX-License-Identifier: Apache-2.0
#include "GyroSim.hpp"
#include "engine/Errors.hpp"
#include "engine/calib/GyroFit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace rimu::engine {
namespace {

using test::simulateSpeedSteps;
using test::SpeedStepSpec;

// The headline behaviour: a simulated speed-step run with known gain, bias, noise and clock errors; the fit must
// find the windows and the timing and recover the truth within its own confidence intervals.
TEST(GyroFit, RecoversGainBiasAndTimingOfASimulatedRun) {
    const SpeedStepSpec spec;
    const GyroFitResult f = fitGyroSpeedSteps(simulateSpeedSteps(spec), streams::kLsmGyr);

    EXPECT_EQ(f.motor, core::motion::Motor::Top);
    EXPECT_EQ(f.axis, 1);
    EXPECT_TRUE(f.axisDetected);
    EXPECT_EQ(f.axisSign, -1);
    EXPECT_NEAR(f.timeOffsetS, spec.timeOffsetS, 0.01);
    EXPECT_NEAR(f.clockRatio, spec.clockRatio, 2e-4);
    EXPECT_GT(std::fabs(f.correlation), 0.99);

    // One window per move plus the rest after 'E', in time order, at the commanded speeds.
    ASSERT_EQ(f.windows.size(), spec.speeds.size() + 1);
    for (size_t i = 0; i < spec.speeds.size(); ++i) {
        EXPECT_EQ(f.windows[i].command, static_cast<int32_t>(i));
        EXPECT_FALSE(f.windows[i].rest);
        EXPECT_DOUBLE_EQ(f.windows[i].commandedDps, spec.speeds[i]);
        EXPECT_GT(f.windows[i].samples, 300U);                // 6 s cruise minus 2 × 0.5 s margins
        EXPECT_NEAR(f.windows[i].stdDev.y, spec.noise, 0.3);  // no ramp sample leaked into the window
    }
    EXPECT_TRUE(f.windows.back().rest);
    EXPECT_EQ(f.windows.back().command, -1);

    // Within twice the 95 % intervals here (each misses one time in twenty, and there are eleven of them); that
    // the intervals themselves are right is checked over many seeds below.
    for (uint8_t a = 0; a < 3; ++a) {
        const LineFit& fit = f.fits[a];
        EXPECT_EQ(fit.points, spec.speeds.size() + 1);
        EXPECT_LE(std::fabs(fit.slope - spec.slope[a]), 2.0 * fit.slopeCi95) << "axis " << int(a);
        EXPECT_LT(fit.slopeCi95, 2e-3);
        EXPECT_LE(std::fabs(fit.offset - spec.bias[a]), 2.0 * fit.offsetCi95) << "axis " << int(a);
        // Bias from the rest window.
        EXPECT_LE(std::fabs(f.calibration.bias[a] - spec.bias[a]), 2.0 * f.biasCi95[a]) << "axis " << int(a);
    }
    EXPECT_TRUE(f.biasFromRest);
    EXPECT_GT(f.restSamples, 200U);
    EXPECT_NEAR(f.calibration.gain.y, 1.0 / 0.85, 2.0 * f.gainCi95.y);
    EXPECT_DOUBLE_EQ(f.calibration.gain.x, 1.0);
    EXPECT_DOUBLE_EQ(f.calibration.gain.z, 1.0);
    EXPECT_TRUE(f.gainKnown[1]);
    EXPECT_FALSE(f.gainKnown[0]);
    EXPECT_FALSE(f.gainKnown[2]);

    // Ramps of 240 … 720 °/s are long enough (≥ 0.3 s after 0.1 s margins), both accelerating and braking.
    EXPECT_EQ(f.ramps.size(), 8U);
    EXPECT_NEAR(f.rampAccelerationDps2, 360.0, f.rampAccelerationCi95 + 0.2);
    EXPECT_LT(f.rampAccelerationCi95, 2.0);
    EXPECT_NEAR(f.rampAccelerationRawDps2, 360.0 * 0.85, f.rampAccelerationRawCi95 + 0.2);
    for (const GyroRamp& r : f.ramps) {
        EXPECT_NEAR(r.slopeDps2, 360.0 * 0.85, 20.0);
    }
    EXPECT_EQ(f.samples, simulateSpeedSteps(spec).size());
    EXPECT_TRUE(f.warnings.empty());
}

TEST(GyroFit, WarnsWhenTheReadingDoesNotFollowTheJig) {
    SpeedStepSpec spec;
    spec.slope = Vec3{0.0, 0.0, 0.0};  // a gyro that sees nothing of the motion
    const GyroFitResult f = fitGyroSpeedSteps(simulateSpeedSteps(spec), streams::kLsmGyr);
    EXPECT_LT(std::fabs(f.correlation), 0.9);
    bool warned = false;
    for (const std::string& w : f.warnings) {
        warned = warned || w.find("correlation") != std::string::npos;
    }
    EXPECT_TRUE(warned);
}

// Over repeated noisy runs the 95 % intervals of the driven axis' slope and gain, of the bias and of the ramp
// acceleration must hold the truth about 95 % of the time.
TEST(GyroFit, ConfidenceIntervalsHaveTheirNominalCoverage) {
    SpeedStepSpec spec;
    spec.speeds = {-120, -360, -720};
    spec.cruiseS = 3.0;
    spec.restAfterS = 2.0;
    // A known clock: on a run this short the fitted clock ratio is uncertain to ~5e-4, which the ramp interval
    // does not include (documented); the timing itself is checked on the long run above.
    spec.clockRatio = 1.0;
    GyroFitOptions options;
    options.maxClockError = 0.0;
    const int runs = 40;
    int slopeHits = 0, gainHits = 0, biasHits = 0, rampHits = 0;
    // The 50 % interval of the same fit: slopeCi95 · t(0.75, ν) / t(0.975, ν), ν = points − 2, in closed form for ν = 1
    // (Cauchy: t(0.75) = 1) and ν = 2 (t(0.75) = √(2/3)); t(0.975, ν) from tables (12.706…, 4.3027…). It must cover
    // about half of the runs: intervals too wide (or too narrow) by a factor 3 move that share to ~80 % (~20 %).
    const auto fiftyOverNinetyFive = [](uint32_t points) {
        return points == 3U ? 1.0 / 12.706204736174705 : std::sqrt(2.0 / 3.0) / 4.302652729749464;
    };
    int slopeHalfHits = 0;
    for (int i = 0; i < runs; ++i) {
        spec.seed = static_cast<uint32_t>(100 + i);
        const GyroFitResult f = fitGyroSpeedSteps(simulateSpeedSteps(spec), streams::kLsmGyr, options);
        ASSERT_TRUE(f.fits[1].points == 3U || f.fits[1].points == 4U) << f.fits[1].points;
        slopeHits += std::fabs(f.fits[1].slope - spec.slope.y) <= f.fits[1].slopeCi95 ? 1 : 0;
        slopeHalfHits +=
            std::fabs(f.fits[1].slope - spec.slope.y) <= f.fits[1].slopeCi95 * fiftyOverNinetyFive(f.fits[1].points)
                ? 1
                : 0;
        gainHits += std::fabs(f.calibration.gain.y - 1.0 / 0.85) <= f.gainCi95.y ? 1 : 0;
        biasHits += std::fabs(f.calibration.bias.y - spec.bias.y) <= f.biasCi95.y ? 1 : 0;
        rampHits += std::fabs(f.rampAccelerationDps2 - 360.0) <= f.rampAccelerationCi95 ? 1 : 0;
    }
    // Binomial(40, 0.95): mean 38, σ ≈ 1.4; at least 34 (−3σ). A wrong interval (e.g. without the t quantile, or
    // from the sample noise instead of the residuals) falls far below.
    EXPECT_GE(slopeHits, 34);
    EXPECT_GE(gainHits, 34);
    EXPECT_GE(biasHits, 34);
    EXPECT_GE(rampHits, 34);
    // Binomial(40, 0.5): σ ≈ 3.2; ±3σ.
    EXPECT_GE(slopeHalfHits, 10);
    EXPECT_LE(slopeHalfHits, 30);
}

TEST(GyroFit, WithoutRestTheBiasIsTheFitOffset) {
    SpeedStepSpec spec;
    spec.restAfterS = 0.0;
    spec.timeOffsetS = 0.2;
    spec.clockRatio = 0.998;
    spec.seed = 4;
    const GyroFitResult f = fitGyroSpeedSteps(simulateSpeedSteps(spec), streams::kLsmGyr);
    EXPECT_FALSE(f.biasFromRest);
    EXPECT_EQ(f.windows.size(), spec.speeds.size());
    EXPECT_NEAR(f.timeOffsetS, 0.2, 0.01);
    for (uint8_t a = 0; a < 3; ++a) {
        EXPECT_DOUBLE_EQ(f.calibration.bias[a], f.fits[a].offset);
        EXPECT_LE(std::fabs(f.calibration.bias[a] - spec.bias[a]), 2.0 * f.biasCi95[a]) << "axis " << int(a);
    }
}

TEST(GyroFit, RestBeforeTheFirstCommandAndWaitsAreRestWindows) {
    SpeedStepSpec spec;
    spec.restBeforeS = 4.0;
    spec.timeOffsetS = 0.0;
    spec.speeds = {100, 0, 300, 500};  // positive speeds and a 6 s wait of both motors
    const GyroFitResult f = fitGyroSpeedSteps(simulateSpeedSteps(spec), streams::kLsmGyr);
    ASSERT_EQ(f.windows.size(), 6U);
    const int32_t commands[] = {-1, 0, 1, 2, 3, -1};
    const bool rest[] = {true, false, true, false, false, true};
    const double speed[] = {0, 100, 0, 300, 500, 0};
    for (size_t i = 0; i < 6; ++i) {
        EXPECT_EQ(f.windows[i].command, commands[i]) << i;
        EXPECT_EQ(f.windows[i].rest, rest[i]) << i;
        EXPECT_DOUBLE_EQ(f.windows[i].commandedDps, speed[i]) << i;
    }
    EXPECT_EQ(f.axisSign, -1);  // positive speeds, negative slope: the sign follows the mounting, not the speed
    EXPECT_NEAR(f.fits[1].slope, spec.slope.y, f.fits[1].slopeCi95);
    EXPECT_TRUE(f.biasFromRest);
    EXPECT_GT(f.restSamples, 3U * 300U);
    for (uint8_t a = 0; a < 3; ++a) {
        EXPECT_LE(std::fabs(f.calibration.bias[a] - spec.bias[a]), 2.0 * f.biasCi95[a]) << "axis " << int(a);
    }
}

TEST(GyroFit, WorksWithoutReplyTimesAndInRadiansPerSecond) {
    SpeedStepSpec spec;
    spec.replies = false;
    spec.seed = 9;
    Recording r = simulateSpeedSteps(spec);
    Stream3& s = r.streams[streams::kLsmGyr];
    s.unit = "rad/s";
    for (Vec3& v : s.values) {
        v = v * (3.14159265358979323846 / 180.0);
    }
    const GyroFitResult f = fitGyroSpeedSteps(r, streams::kLsmGyr);
    EXPECT_FALSE(f.warnings.empty());  // says that the nominal times were used
    EXPECT_EQ(f.unit, "rad/s");
    EXPECT_NEAR(f.timeOffsetS, spec.timeOffsetS + spec.clockRatio * spec.startS, 0.01);
    EXPECT_NEAR(f.fits[1].slope, spec.slope.y, f.fits[1].slopeCi95);
    EXPECT_NEAR(f.calibration.bias.z, spec.bias.z, 2.0 * f.biasCi95.z);
}

TEST(GyroFit, AxisCanBeForcedAndInvalidSamplesAreSkipped) {
    SpeedStepSpec spec;
    spec.seed = 3;
    Recording r = simulateSpeedSteps(spec);
    Stream3& s = r.streams[streams::kLsmGyr];
    s.valid.assign(s.values.size(), 1);
    s.values[500] = Vec3{std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0};
    s.valid[500] = 0;
    s.values.back() = Vec3{0.0, 0.0, 0.0};
    s.valid.back() = 0;
    GyroFitOptions options;
    options.axis = 2;
    const GyroFitResult f = fitGyroSpeedSteps(r, streams::kLsmGyr, options);
    EXPECT_EQ(f.axis, 2);
    EXPECT_FALSE(f.axisDetected);
    EXPECT_TRUE(f.gainKnown[2]);
    EXPECT_NEAR(f.calibration.gain.z, 1.0 / 0.004, 20.0);  // a poorly excited axis, but forced
    EXPECT_EQ(f.samples, r.size() - 2);
}

TEST(GyroFit, RejectsUnusableInput) {
    const SpeedStepSpec spec;
    const Recording good = simulateSpeedSteps(spec);

    EXPECT_THROW(fitGyroSpeedSteps(good, streams::kBnoGyr), InputError);  // no such stream

    Recording noJig = good;
    noJig.jig.reset();
    try {
        fitGyroSpeedSteps(noJig, streams::kLsmGyr);
        FAIL() << "no error without a jig";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("simulated-speed-steps"), std::string::npos) << e.what();
    }

    Recording waitsOnly = good;
    for (auto& c : waitsOnly.jig->commands) {
        c = core::motion::JigCommand::wait(1000);
    }
    waitsOnly.jig->replyTimes.clear();
    EXPECT_THROW(fitGyroSpeedSteps(waitsOnly, streams::kLsmGyr), InputError);

    Recording badUnit = good;
    badUnit.streams[streams::kLsmGyr].unit = "g";
    EXPECT_THROW(fitGyroSpeedSteps(badUnit, streams::kLsmGyr), InputError);

    Recording nan = good;
    nan.streams[streams::kLsmGyr].values[10].y = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(fitGyroSpeedSteps(nan, streams::kLsmGyr), InputError);

    Recording shortRun = good;
    shortRun.jig->commands.resize(1);
    shortRun.jig->replyTimes.resize(2);
    const size_t keep = 1500;
    shortRun.time.resize(keep);
    shortRun.streams[streams::kLsmGyr].values.resize(keep);
    EXPECT_THROW(fitGyroSpeedSteps(shortRun, streams::kLsmGyr), InputError);  // one window only

    GyroFitOptions badAxis;
    badAxis.axis = 3;
    EXPECT_THROW(fitGyroSpeedSteps(good, streams::kLsmGyr, badAxis), InputError);

    Recording mismatch = good;
    mismatch.time.pop_back();
    EXPECT_THROW(fitGyroSpeedSteps(mismatch, streams::kLsmGyr), InputError);
}

}  // namespace
}  // namespace rimu::engine
