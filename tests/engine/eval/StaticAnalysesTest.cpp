// SPDX-License-Identifier: Apache-2.0
// The static analyses (reference-method.md §5.6, §9) on synthetic recordings with known answers: the moving median
// against a naive one, the quasi-static test in both profiles (fixed windows, jig commands, detected rests), the
// long-term noise energy/drift/temperature, the magnetic-disturbance peaks, and bad inputs.
#include "StaticTestSupport.hpp"
#include "engine/Errors.hpp"
#include "engine/eval/StaticAnalyses.hpp"

#include "rimu/core/math/AngleMath.hpp"
#include "rimu/core/metrics/ErrorMetrics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace rimu::engine {
namespace {

using test::BoardSpec;
using test::Rest;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// MATLAB movmedian(x, k) by sorting each shrunken centred window.
std::vector<double> naiveMovingMedian(const std::vector<double>& x, size_t k) {
    const size_t before = k / 2;
    const size_t after = (k - 1) / 2;
    std::vector<double> out(x.size());
    for (size_t i = 0; i < x.size(); ++i) {
        const size_t lo = i >= before ? i - before : 0;
        const size_t hi = std::min(x.size() - 1, i + after);
        std::vector<double> w(x.begin() + static_cast<std::ptrdiff_t>(lo),
                              x.begin() + static_cast<std::ptrdiff_t>(hi) + 1);
        if (std::any_of(w.begin(), w.end(), [](double v) { return std::isnan(v); })) {
            out[i] = kNaN;
            continue;
        }
        std::sort(w.begin(), w.end());
        const size_t m = w.size();
        out[i] = m % 2 == 1 ? w[m / 2] : 0.5 * (w[m / 2 - 1] + w[m / 2]);
    }
    return out;
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

StaticAnalysisOptions withCalibration(EvalProfile profile) {
    StaticAnalysisOptions o;
    o.profile = profile;
    o.magCalibration = test::unitCalibration();
    return o;
}

const StaticFilterResult& filterResult(const StaticTestResult& r, const std::string& name) {
    for (const StaticFilterResult& f : r.filters) {
        if (f.filter == name) {
            return f;
        }
    }
    throw std::runtime_error("no filter " + name);
}

/// Checks every filter against the exact answer through the seminorm bounds: the BNO055 quaternion is the truth, so
/// its yaw errors are exactly the injected ones (`expected`); another filter's errors are the BNO's plus its tracking
/// error d = yaw_truth − yaw_filter, and KTE, RMSE and σ are seminorms of the errors (KTE = ‖(mean|e|, σ(e))‖₂), so
/// each differs from the exact value by at most the same statistic of d. d itself must be small (< 0.3°): the filters
/// follow a resting board.
void checkAgainstTruth(const StaticTestResult& r, const test::ExpectedStats& expected, double bnoTolerance) {
    const StaticFilterResult& bno = filterResult(r, "bno");
    EXPECT_NEAR(bno.kteDeg, expected.kte, bnoTolerance);
    EXPECT_NEAR(bno.rmseDeg, expected.rmse, bnoTolerance);
    EXPECT_NEAR(bno.stdDeg, expected.std, bnoTolerance);
    for (const StaticFilterResult& f : r.filters) {
        if (f.filter == "bno") {
            continue;
        }
        std::vector<double> d;
        for (const StaticStep& s : r.steps) {
            for (size_t k = s.first; k <= s.last; ++k) {
                d.push_back(core::angleDifference(bno.yawDeg[k] * test::kD2r, f.yawDeg[k] * test::kD2r) / test::kD2r);
            }
        }
        ASSERT_EQ(f.samples, d.size()) << f.filter;
        const auto st = core::metrics::errorStats(d.data(), static_cast<uint32_t>(d.size()));
        EXPECT_LT(st.kte, 0.3) << f.filter << " does not track the resting board";
        EXPECT_LE(std::fabs(f.kteDeg - bno.kteDeg), st.kte + 1e-9) << f.filter;
        EXPECT_LE(std::fabs(f.rmseDeg - bno.rmseDeg), st.rmse + 1e-9) << f.filter;
        EXPECT_LE(std::fabs(f.stdDeg - bno.stdDeg), st.stdDev + 1e-9) << f.filter;
    }
}

// ---------------------------------------------------------------------------------------------------------------
// Moving statistics

TEST(MovingMedianShrink, MatlabKnownAnswers) {
    const std::vector<double> x{5, 1, 4, 2, 3};
    EXPECT_EQ(movingMedianShrink(x, 3), (std::vector<double>{3, 4, 2, 3, 2.5}));  // movmedian(x, 3)
    EXPECT_EQ(movingMedianShrink(x, 4), (std::vector<double>{3, 4, 3, 2.5, 3}));  // even: 2 before, 1 after
    EXPECT_EQ(movingMedianShrink(x, 1), x);
    EXPECT_EQ(movingMedianShrink(x, 100), std::vector<double>(5, 3.0));  // every window is the whole array
    const std::vector<double> withNan = movingMedianShrink({1, 2, kNaN, 4, 5, 6, 7}, 3);
    EXPECT_EQ(withNan[0], 1.5);
    EXPECT_TRUE(std::isnan(withNan[1]) && std::isnan(withNan[2]) && std::isnan(withNan[3]));
    EXPECT_EQ(withNan[4], 5.0);
    EXPECT_THROW(movingMedianShrink(x, 0), InputError);
}

TEST(MovingMedianShrink, MatchesANaiveMedianOnRandomInputs) {
    std::mt19937_64 rng(42);
    std::uniform_int_distribution<int> small(-5, 5);  // many ties
    std::normal_distribution<double> normal;
    for (size_t n = 1; n <= 40; ++n) {
        for (size_t k = 1; k <= 2 * n + 3; ++k) {
            std::vector<double> x(n);
            for (double& v : x) {
                v = (k % 2 == 0) ? static_cast<double>(small(rng)) : normal(rng);
            }
            const std::vector<double> fast = movingMedianShrink(x, k);
            const std::vector<double> slow = naiveMovingMedian(x, k);
            for (size_t i = 0; i < n; ++i) {
                ASSERT_NEAR(fast[i], slow[i], 1e-12) << "n " << n << " k " << k << " i " << i;
            }
        }
    }
}

TEST(MovingMedianShrink, FifteenMinuteWindowOnALongSeriesIsFast) {
    // 600 000 samples with a 90 000-sample window (15 min at 100 Hz): an O(n·w) median would take minutes.
    const size_t n = 600000;
    const size_t k = 90000;
    std::vector<double> x(n);
    std::mt19937_64 rng(1);
    std::normal_distribution<double> normal;
    for (size_t i = 0; i < n; ++i) {
        x[i] = normal(rng) + 1e-5 * static_cast<double>(i);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<double> m = movingMedianShrink(x, k);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(seconds, 20.0);
    for (size_t i : {size_t{0}, size_t{12345}, size_t{300000}, n - 1}) {
        const size_t lo = i >= k / 2 ? i - k / 2 : 0;
        const size_t hi = std::min(n - 1, i + (k - 1) / 2);
        std::vector<double> w(x.begin() + static_cast<std::ptrdiff_t>(lo),
                              x.begin() + static_cast<std::ptrdiff_t>(hi) + 1);
        std::sort(w.begin(), w.end());
        const double med = w.size() % 2 == 1 ? w[w.size() / 2] : 0.5 * (w[w.size() / 2 - 1] + w[w.size() / 2]);
        EXPECT_NEAR(m[i], med, 1e-12) << i;
    }
}

TEST(MovingMeanOmitNan, MatchesANaiveMean) {
    std::mt19937_64 rng(3);
    std::normal_distribution<double> normal;
    for (size_t n = 1; n <= 25; ++n) {
        for (size_t k = 1; k <= n + 3; ++k) {
            std::vector<double> x(n);
            for (size_t i = 0; i < n; ++i) {
                x[i] = i % 4 == 3 ? kNaN : normal(rng);
            }
            const std::vector<double> m = movingMeanOmitNan(x, k);
            for (size_t i = 0; i < n; ++i) {
                const size_t lo = i >= k / 2 ? i - k / 2 : 0;
                const size_t hi = std::min(n - 1, i + (k - 1) / 2);
                double s = 0.0;
                size_t c = 0;
                for (size_t j = lo; j <= hi; ++j) {
                    if (!std::isnan(x[j])) {
                        s += x[j];
                        ++c;
                    }
                }
                if (c == 0) {
                    EXPECT_TRUE(std::isnan(m[i]));
                } else {
                    EXPECT_NEAR(m[i], s / static_cast<double>(c), 1e-12);
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------------------------
// Quasi-static test

TEST(StaticTest, DissertationWindowsAreRefAtFs) {
    const std::vector<StaticStep> s = dissertationStaticSteps(100.0);
    ASSERT_EQ(s.size(), 10U);
    EXPECT_EQ(s[0].first, 999U);  // ref(10*fs:30*fs): 1-based 1000…3000
    EXPECT_EQ(s[0].last, 2999U);
    EXPECT_EQ(s[3].first, 12499U);
    EXPECT_EQ(s[9].first, 37899U);
    EXPECT_EQ(s[9].last, 39899U);
    for (size_t i = 0; i < 10; ++i) {
        EXPECT_EQ(s[i].nominalDeg, -10.0 * static_cast<double>(i));
    }
}

/// The dissertation's schedule: rests covering its windows with 2 s margins, turns of 2 s in between; the board
/// stops 1° short of every nominal angle after the first (yaw −10i + 1), so the errors are 0 on the first window and
/// −1° on the nine others.
std::vector<Rest> dissertationSchedule() {
    const double ends[] = {33, 73, 113, 148, 193, 233, 273, 318, 358, 405};
    std::vector<Rest> rests;
    double from = 0.0;
    for (size_t i = 0; i < 10; ++i) {
        rests.push_back(Rest{from, ends[i], -10.0 * static_cast<double>(i) + (i > 0 ? 1.0 : 0.0)});
        from = ends[i] + 2.0;
    }
    return rests;
}

TEST(StaticTest, DissertationProfileOnTheFixedWindows) {
    const std::vector<Rest> rests = dissertationSchedule();
    const Recording rec = test::boardRecording(
        test::yawTrajectory(
            test::quasiStaticStart(), [&](double t) { return test::scheduleYaw(rests, t); }, 405.0, 100.0),
        BoardSpec{});
    const StaticTestResult r = analyzeStaticTest(rec, withCalibration(EvalProfile::Dissertation));
    EXPECT_EQ(r.stepSource, "fixed windows");
    ASSERT_EQ(r.steps.size(), 10U);
    ASSERT_EQ(r.filters.size(), JigEvaluation::filterNames().size());
    EXPECT_EQ(filterResult(r, "bno").samples, 10U * 2001U);
    std::vector<double> errors(10, -1.0);
    errors[0] = 0.0;
    checkAgainstTruth(r, test::expectedStats(errors, 2001), 1e-9);
    // The mid-range set with codeCompare_v2's hard-coded Kp and CF low-pass.
    EXPECT_EQ(filterResult(r, "mahony").params.at("mahony.kp"), 2.63);
    EXPECT_EQ(filterResult(r, "madgwick").params.at("madgwick.beta"), 0.10);
    EXPECT_EQ(filterResult(r, "cf").params.at("cf.acc_lpc"), 0.5);
    EXPECT_EQ(filterResult(r, "mekf").params.at("mekf.faithful"), 1.0);
    EXPECT_NEAR(filterResult(r, "bno").stepMeanErrorDeg[0], 0.0, 1e-9);
    EXPECT_NEAR(filterResult(r, "bno").stepMeanErrorDeg[5], -1.0, 1e-9);
}

TEST(StaticTest, DefaultProfileDetectsTheRests) {
    // Ten 12 s rests with 2 s turns, 1° short of the nominal −10i after the first; the last 5 s of each count.
    std::vector<Rest> rests;
    for (int i = 0; i < 10; ++i) {
        rests.push_back(Rest{i == 0 ? 0.0 : 14.0 * i, 14.0 * i + 12.0, -10.0 * i + (i > 0 ? 1.0 : 0.0)});
    }
    const Recording rec = test::boardRecording(
        test::yawTrajectory(
            test::quasiStaticStart(), [&](double t) { return test::scheduleYaw(rests, t); }, 138.0, 100.0),
        BoardSpec{});
    StaticTestParams p;
    p.countSeconds = 5.0;
    StaticAnalysisOptions o = withCalibration(EvalProfile::Default);
    o.filters = {"bno", "madgwick", "mahony", "cf", "mekf"};
    const StaticTestResult r = analyzeStaticTest(rec, o, DissertationParameterSet::Mid, p);
    EXPECT_EQ(r.stepSource, "rest detection");
    ASSERT_EQ(r.steps.size(), 10U);
    for (size_t i = 0; i < 10; ++i) {
        EXPECT_EQ(r.steps[i].nominalDeg, -10.0 * static_cast<double>(i));
        // counted: the last 5 s before the 0.5 s guard (the rest ends when the next turn starts)
        EXPECT_NEAR(r.steps[i].endSeconds, rests[i].to - 0.5, 0.3) << i;
        EXPECT_NEAR(r.steps[i].endSeconds - r.steps[i].startSeconds, 5.0, 0.02) << i;
    }
    EXPECT_EQ(filterResult(r, "mahony").params.at("mahony.kp"), 1.72);  // the hard-coded Kp is a dissertation quirk
    EXPECT_EQ(filterResult(r, "mekf").params.at("mekf.faithful"), 0.0);
    std::vector<double> errors(10, -1.0);
    errors[0] = 0.0;
    // per-step counts may differ by one sample: the exact answer holds to ~1e-4
    checkAgainstTruth(r, test::expectedStats(errors, 500), 2e-3);
}

TEST(StaticTest, DefaultProfileTakesTheStepsFromTheJigCommands) {
    // 9 base moves of −10° (89 microsteps = 10.0125°), 8 s rests; the board turns 1.02× the jig (a scale error).
    const Recording rec = test::jigStepRun(9, -10.0, 8000, 1.02, 3.0, BoardSpec{});
    StaticTestParams p;
    p.countSeconds = 5.0;
    StaticAnalysisOptions o = withCalibration(EvalProfile::Default);
    o.filters = {"bno", "madgwick", "mahony", "cf"};
    const StaticTestResult r = analyzeStaticTest(rec, o, DissertationParameterSet::Slow, p);
    EXPECT_EQ(r.stepSource, "jig commands");
    ASSERT_EQ(r.steps.size(), 10U);
    std::vector<double> errors;
    for (size_t i = 0; i < 10; ++i) {
        const double nominal = -static_cast<double>(i) * 89.0 * 0.1125;
        EXPECT_NEAR(r.steps[i].nominalDeg, nominal, 1e-9);
        errors.push_back(nominal - 1.02 * nominal);  // angdiff(nominal, 1.02·nominal)
    }
    checkAgainstTruth(r, test::expectedStats(errors, 500), 2e-3);
    EXPECT_NEAR(filterResult(r, "bno").kteDeg, 1.069, 2e-3);  // √(0.9011² + 0.3308)
}

TEST(StaticTest, BadInputsNameTheFile) {
    const std::vector<Rest> rests = dissertationSchedule();
    const auto truth = [&](double seconds) {
        return test::yawTrajectory(
            test::quasiStaticStart(), [&](double t) { return test::scheduleYaw(rests, t); }, seconds, 100.0);
    };
    // too short for the fixed windows (399 s) and for codeCompare_v2's 500:700
    const Recording shortRun = test::boardRecording(truth(200.0), BoardSpec{});
    std::string e = errorOf([&] { analyzeStaticTest(shortRun, withCalibration(EvalProfile::Dissertation)); });
    EXPECT_NE(e.find("synthetic_board.mat"), std::string::npos) << e;
    EXPECT_NE(e.find("399"), std::string::npos) << e;
    const Recording tiny = test::boardRecording(truth(3.0), BoardSpec{});
    e = errorOf([&] { analyzeStaticTest(tiny, withCalibration(EvalProfile::Dissertation)); });
    EXPECT_NE(e.find("700"), std::string::npos) << e;

    // a jig run without commands
    Recording noCommands = test::jigStepRun(2, -10.0, 6000, 1.0, 1.0, BoardSpec{});
    noCommands.jig->commands.clear();
    e = errorOf([&] { analyzeStaticTest(noCommands, withCalibration(EvalProfile::Default)); });
    EXPECT_NE(e.find("synthetic_jig_steps.mat"), std::string::npos) << e;
    EXPECT_NE(e.find("command list is empty"), std::string::npos) << e;

    // never at rest
    const Recording spinning =
        test::boardRecording(test::yawTrajectory(
                                 test::quasiStaticStart(), [](double t) { return 20.0 * t; }, 30.0, 100.0),
                             BoardSpec{});
    e = errorOf([&] { analyzeStaticTest(spinning, withCalibration(EvalProfile::Default)); });
    EXPECT_NE(e.find("no rest window"), std::string::npos) << e;
    // turning slowly enough (20 °/s) for the field direction to look steady: the BNO055 rate rules the rest out
    const Recording turning =
        test::boardRecording(test::yawTrajectory(
                                 test::quasiStaticStart(), [](double t) { return 20.0 * t; }, 30.0, 100.0),
                             BoardSpec{});
    e = errorOf([&] { analyzeStaticTest(turning, withCalibration(EvalProfile::Default)); });
    EXPECT_NE(e.find("turns at 20."), std::string::npos) << e;

    // NaN in the bias window; NaN elsewhere is left out (default) and said
    Recording nan = test::boardRecording(truth(405.0), BoardSpec{});
    nan.streams[streams::kLsmGyr].values[150] = Vec3{kNaN, 0.0, 0.0};
    e = errorOf([&] { analyzeStaticTest(nan, withCalibration(EvalProfile::Dissertation)); });
    EXPECT_NE(e.find("non-finite"), std::string::npos) << e;
    EXPECT_NE(e.find("151"), std::string::npos) << e;  // 1-based sample number
    Recording nanLater = test::boardRecording(truth(405.0), BoardSpec{});
    for (size_t k = 20000; k < 20010; ++k) {
        nanLater.streams[streams::kBnoMag].values[k] = Vec3{kNaN, kNaN, kNaN};
    }
    StaticAnalysisOptions o = withCalibration(EvalProfile::Default);
    o.filters = {"madgwick"};
    StaticTestParams p;
    const StaticTestResult r = analyzeStaticTest(nanLater, o, DissertationParameterSet::Mid, p);
    EXPECT_TRUE(std::isfinite(r.filters[0].kteDeg));
    EXPECT_TRUE(std::any_of(r.notes.begin(), r.notes.end(), [](const std::string& n) {
        return n.find("10 invalid or non-finite") != std::string::npos;
    }));

    // options naming what does not exist
    StaticAnalysisOptions bad = withCalibration(EvalProfile::Dissertation);
    bad.filters = {"nope"};
    EXPECT_NE(errorOf([&] { analyzeStaticTest(shortRun, bad); }).find("unknown filter 'nope'"), std::string::npos);
    bad.filters = {"madgwick"};
    bad.overrides = {{"madgwick.gamma", 1.0}};
    EXPECT_NE(errorOf([&] { analyzeStaticTest(shortRun, bad); }).find("madgwick.gamma"), std::string::npos);
    bad.overrides = {{"mahony.kp", 1.0}};
    EXPECT_NE(errorOf([&] { analyzeStaticTest(shortRun, bad); }).find("no filter 'mahony'"), std::string::npos);
    bad.overrides = {{"madgwick.beta", -1.0}};
    EXPECT_NE(
        errorOf([&] { analyzeStaticTest(test::boardRecording(truth(405.0), BoardSpec{}), bad); }).find("out of range"),
        std::string::npos);
    // a scenario with the LIS3MDL and no calibration
    StaticAnalysisOptions noCal;
    noCal.profile = EvalProfile::Default;
    EXPECT_NE(errorOf([&] { analyzeStaticTest(shortRun, noCal); }).find("Open_space_cal_mat.mat"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------------------------
// Long-term stability

TEST(LongTerm, SeriesNoiseEnergyAndDriftHaveTheInjectedValues) {
    // 200 s at 100 Hz: yaw = ramp (0.01 °/s) + white noise σ 0.2°, roll = noise σ 0.1°, pitch = 3° + noise σ 0.05°;
    // temperature follows the ramp. Windows: 1 s and 10 s medians, drift 120–140 s minus 50–70 s.
    const size_t n = 20000;
    std::vector<double> time(n);
    std::vector<Vec3> e(n);
    std::vector<double> temp(n);
    std::mt19937_64 rng(5);
    std::normal_distribution<double> normal;
    for (size_t k = 0; k < n; ++k) {
        const double t = static_cast<double>(k) / 100.0;
        time[k] = t;
        e[k] = Vec3{0.01 * t + 0.2 * normal(rng), 0.1 * normal(rng), 3.0 + 0.05 * normal(rng)};
        temp[k] = 25.0 + 0.02 * t;
    }
    // a few invalid samples are left out
    e[777] = Vec3{kNaN, kNaN, kNaN};
    e[15000].x = kNaN;
    LongTermParams p;
    p.shortWindowSeconds = 1.0;
    p.longWindowSeconds = 10.0;
    p.driftFirst = TimeWindow{50.0, 70.0};
    p.driftSecond = TimeWindow{120.0, 140.0};
    std::vector<std::string> notes;
    const LongTermWindows w = resolveLongTermWindows(time, 100.0, p, &notes);
    EXPECT_EQ(w.shortSamples, 100U);
    EXPECT_EQ(w.longSamples, 1000U);
    EXPECT_EQ(w.firstSamples.first, 5000U);
    EXPECT_EQ(w.firstSamples.last, 6999U);
    EXPECT_FALSE(w.proportional);
    const LongTermSeriesResult r = analyzeLongTermSeries(e, temp, w);
    EXPECT_EQ(r.removedSamples, 2U);
    EXPECT_EQ(r.samples, n - 2);
    // var(x − median) of white noise is σ²(1 + O(1/k)); the variance estimate of 20 000 samples is within ±3 % (3σ)
    const double sigma2[] = {0.04, 0.01, 0.0025};
    for (uint8_t a = 0; a < 3; ++a) {
        EXPECT_NEAR(r.noiseEnergyShortDeg2[a], sigma2[a], 0.05 * sigma2[a]) << int(a);
        EXPECT_NEAR(r.noiseEnergyLongDeg2[a], sigma2[a], 0.05 * sigma2[a]) << int(a);
    }
    // drift = 0.01 °/s × 70 s; the noise of a 2000-sample mean difference is 0.2·√(2/2000) = 0.0063° (σ)
    EXPECT_NEAR(r.driftDeg.x, 0.7, 0.03);
    EXPECT_NEAR(r.driftDeg.y, 0.0, 0.015);
    EXPECT_NEAR(r.driftDeg.z, 0.0, 0.01);
    EXPECT_GT(r.temperatureCorrelation.x, 0.99);  // the yaw trend follows the temperature ramp
}

TEST(LongTerm, WindowsOfAShortRecordingAreProportional) {
    std::vector<double> time(16000);
    for (size_t k = 0; k < time.size(); ++k) {
        time[k] = static_cast<double>(k) / 100.0;
    }
    std::vector<std::string> notes;
    const LongTermWindows w = resolveLongTermWindows(time, 100.0, LongTermParams{}, &notes);
    EXPECT_TRUE(w.proportional);
    // 160 s instead of 16 h: 5/16 … 6/16 and 7.5/16 … 8.5/16 of it
    EXPECT_NEAR(w.first.begin, 50.0, 1e-9);
    EXPECT_NEAR(w.first.end, 60.0, 1e-9);
    EXPECT_NEAR(w.second.begin, 75.0, 1e-9);
    EXPECT_NEAR(w.second.end, 85.0, 1e-9);
    EXPECT_EQ(w.longSamples, 90000U);
    EXPECT_EQ(notes.size(), 2U);  // scaled windows; median window longer than the recording
    LongTermParams p;
    p.driftSecond = TimeWindow{150.0, 170.0};
    const std::string e = errorOf([&] { resolveLongTermWindows(time, 100.0, p, nullptr); });
    EXPECT_NE(e.find("--drift-second"), std::string::npos) << e;
    p.driftSecond.reset();
    p.shortWindowSeconds = 0.001;
    EXPECT_NE(errorOf([&] { resolveLongTermWindows(time, 100.0, p, nullptr); }).find("--short-window"),
              std::string::npos);
}

TEST(LongTerm, FiltersOnAStaticRunWithInjectedDrift) {
    // A board turning 0.01 °/s (1° between the drift windows' centres), the temperature rising with it, and the
    // BNO055 quaternion carrying white yaw noise of σ 0.1°.
    BoardSpec spec;
    spec.temperatureC = [](double t) { return 20.0 + 0.05 * t; };
    spec.bnoYawNoiseDeg = 0.1;
    const Recording rec =
        test::boardRecording(test::yawTrajectory(
                                 test::quasiStaticStart(), [](double t) { return 0.01 * t; }, 200.0, 100.0),
                             spec);
    LongTermParams p;
    p.shortWindowSeconds = 2.0;
    p.longWindowSeconds = 20.0;
    p.driftFirst = TimeWindow{40.0, 60.0};
    p.driftSecond = TimeWindow{140.0, 160.0};
    for (EvalProfile profile : {EvalProfile::Default, EvalProfile::Dissertation}) {
        StaticAnalysisOptions o = withCalibration(profile);
        o.filters = {"bno", "madgwick", "mahony", "mekf"};
        const LongTermResult r = analyzeLongTerm(rec, o, DissertationParameterSet::Slow, p);
        ASSERT_TRUE(r.temperature);
        EXPECT_NEAR(r.temperature->minC, 20.0, 1e-12);
        EXPECT_NEAR(r.temperature->maxC, 20.0 + 0.05 * 199.99, 1e-9);
        EXPECT_NEAR(r.temperature->firstWindowC, 20.0 + 0.05 * 49.995, 1e-9);
        EXPECT_NEAR(r.durationSeconds, 200.0, 1e-9);
        ASSERT_EQ(r.filters.size(), 4U);
        const LongTermFilterResult& bno = r.filters[0];
        // white yaw noise: noise energy ≈ σ² = 0.01 (median removal and the ramp's shrunken edges add < 2 %)
        EXPECT_NEAR(bno.series.noiseEnergyShortDeg2.x, 0.01, 0.0005);
        EXPECT_NEAR(bno.series.noiseEnergyLongDeg2.x, 0.01, 0.0005);
        EXPECT_LT(bno.series.noiseEnergyShortDeg2.y, 1e-8);
        EXPECT_NEAR(bno.series.driftDeg.x, 1.0, 0.01);
        EXPECT_GT(bno.series.temperatureCorrelation.x, 0.99);
        for (const LongTermFilterResult& f : r.filters) {
            EXPECT_NEAR(f.series.driftDeg.x, 1.0, 0.1) << f.filter;
            EXPECT_NEAR(f.series.driftDeg.y, 0.0, 0.1) << f.filter;
            EXPECT_NEAR(f.series.driftDeg.z, 0.0, 0.1) << f.filter;
            for (uint8_t a = 0; a < 3; ++a) {
                EXPECT_TRUE(std::isfinite(f.series.noiseEnergyShortDeg2[a]) && f.series.noiseEnergyShortDeg2[a] >= 0.0);
                EXPECT_LT(f.series.noiseEnergyLongDeg2[a], 0.05) << f.filter;
            }
            EXPECT_GT(f.series.temperatureCorrelation.x, 0.95) << f.filter;
            EXPECT_EQ(f.displayDeg.size(), r.displayTime.size());
        }
        EXPECT_LE(r.displayTime.size(), 4000U);
        EXPECT_EQ(r.displayTemperature.size(), r.displayTime.size());
    }
}

TEST(LongTerm, NoiseEnergyOfANoiseFreeRampIsTheShrunkenEdges) {
    // The exact answer on a noise-free ramp x_i = s·i: the median of a window of a linear series is the mean of its
    // ends, so the residual is s·(i − (lo + hi)/2): zero inside for an odd window, non-zero only where the window
    // shrinks at the ends.
    const size_t n = 5000;
    const size_t k = 801;
    const double s = 1e-3;
    std::vector<Vec3> e(n);
    std::vector<double> time(n);
    std::vector<double> expected(n);
    for (size_t i = 0; i < n; ++i) {
        time[i] = static_cast<double>(i) / 100.0;
        e[i] = Vec3{s * static_cast<double>(i), 0.0, 0.0};
        const double lo = static_cast<double>(i >= k / 2 ? i - k / 2 : 0);
        const double hi = static_cast<double>(std::min(n - 1, i + (k - 1) / 2));
        expected[i] = s * (static_cast<double>(i) - 0.5 * (lo + hi));
    }
    LongTermParams p;
    p.shortWindowSeconds = 8.01;
    p.longWindowSeconds = 8.01;
    p.driftFirst = TimeWindow{0.0, 10.0};
    p.driftSecond = TimeWindow{40.0, 50.0};
    const LongTermWindows w = resolveLongTermWindows(time, 100.0, p, nullptr);
    ASSERT_EQ(w.shortSamples, k);
    const LongTermSeriesResult r = analyzeLongTermSeries(e, {}, w);
    const double var = core::metrics::errorStats(expected.data(), static_cast<uint32_t>(n)).variance;
    EXPECT_GT(var, 0.0);
    EXPECT_NEAR(r.noiseEnergyShortDeg2.x, var, 1e-12);
    EXPECT_NEAR(r.driftDeg.x, s * 4000.0, 1e-9);
    EXPECT_TRUE(std::isnan(r.temperatureCorrelation.x));
}

// ---------------------------------------------------------------------------------------------------------------
// Magnetic disturbance

TEST(Disturbance, PeakDeviationFollowsTheInjectedFieldRotation) {
    // The field both magnetometers see turns 15° about the vertical (2 s ramps) from 20 s to 42 s.
    BoardSpec spec;
    spec.fieldRotationDeg = [](double t) {
        if (t < 20.0 || t > 42.0) {
            return 0.0;
        }
        if (t < 22.0) {
            return 15.0 * 0.5 * (1.0 - std::cos(test::kPi * (t - 20.0) / 2.0));
        }
        if (t < 40.0) {
            return 15.0;
        }
        return 15.0 * 0.5 * (1.0 + std::cos(test::kPi * (t - 40.0) / 2.0));
    };
    const Recording rec = test::boardRecording(test::yawTrajectory(
                                                   test::magneticTestStart(), [](double) { return 0.0; }, 60.0, 100.0),
                                               spec);
    for (EvalProfile profile : {EvalProfile::Default, EvalProfile::Dissertation}) {
        StaticAnalysisOptions o = withCalibration(profile);
        o.filters = {"bno", "madgwick", "mahony", "cf", "mekf"};
        const DisturbanceResult r = analyzeDisturbance(rec, o);
        ASSERT_EQ(r.sets.size(), 2U);
        EXPECT_EQ(r.sets[0].set, DissertationParameterSet::Slow);
        EXPECT_EQ(r.sets[1].set, DissertationParameterSet::Mid);
        EXPECT_EQ(r.sets[0].filters[1].params.at("madgwick.beta"), 0.21);
        EXPECT_EQ(r.sets[1].filters[1].params.at("madgwick.beta"), 0.10);
        for (const std::string& n : r.notes) {
            EXPECT_EQ(n.find("start-up transient"), std::string::npos) << n;  // the constants fit this board
        }
        for (const DisturbanceSetResult& s : r.sets) {
            const DisturbanceFilterResult& bno = s.filters[0];
            EXPECT_LT(bno.peakTotalDeg, 1e-6);  // the truth does not move
            for (const DisturbanceFilterResult& f : s.filters) {
                if (f.filter == "bno") {
                    continue;
                }
                EXPECT_LE(f.peakDeg.x, 20.0) << f.filter;
                EXPECT_GT(f.peakDeg.x, 1.0) << f.filter << " did not see the disturbance";
                if (f.filter == "mekf") {
                    continue;  // its convergence depends on its genes; only plausibility here
                }
                // the filters that trust the magnetometer follow the field: the heading turns by 15°; the
                // inclination only sees the transient coupling of the magnetometer correction (Madgwick's gradient
                // and Mahony's m × w act on all three axes)
                EXPECT_NEAR(f.peakDeg.x, 15.0, 1.0) << f.filter << " " << parameterSetName(s.set);
                EXPECT_LT(f.peakDeg.y, 3.0) << f.filter;
                EXPECT_LT(f.peakDeg.z, 3.0) << f.filter;
                EXPECT_NEAR(f.peakTotalDeg, 15.0, 1.0) << f.filter;
                EXPECT_GT(f.peakTotalTimeSeconds, 22.0) << f.filter;
                EXPECT_LT(f.peakTotalTimeSeconds, 42.5) << f.filter;
                EXPECT_EQ(f.displayTotalDeg.size(), r.displayTime.size());
            }
        }
    }
    // one set only, with an override
    StaticAnalysisOptions o = withCalibration(EvalProfile::Default);
    o.filters = {"madgwick"};
    o.overrides = {{"madgwick.beta", 0.5}};
    const DisturbanceResult one = analyzeDisturbance(rec, o, {DissertationParameterSet::Mid});
    ASSERT_EQ(one.sets.size(), 1U);
    EXPECT_EQ(one.sets[0].filters[0].params.at("madgwick.beta"), 0.5);
}

TEST(Disturbance, DissertationStartUpTransientIsReported) {
    // A board resting 90° away from the mag-test block's hard-coded orientation: the filters start far off.
    const Recording rec =
        test::boardRecording(test::yawTrajectory(
                                 test::magneticTestStart() * Quat::fromAxisAngle(Vec3{0, 0, 1}, test::kPi / 2),
                                 [](double) { return 0.0; }, 20.0, 100.0),
                             BoardSpec{});
    StaticAnalysisOptions o = withCalibration(EvalProfile::Dissertation);
    o.filters = {"madgwick"};
    const DisturbanceResult r = analyzeDisturbance(rec, o, {DissertationParameterSet::Slow});
    EXPECT_TRUE(std::any_of(r.notes.begin(), r.notes.end(),
                            [](const std::string& n) { return n.find("start-up transient") != std::string::npos; }));
    EXPECT_GT(r.sets[0].filters[0].peakTotalDeg, 45.0);  // max over every sample, as the script computes it
}

TEST(Disturbance, WithoutABnoQuaternionBnoIsLeftOutUnlessAskedFor) {
    Recording rec = test::boardRecording(test::yawTrajectory(
                                             test::magneticTestStart(), [](double) { return 0.0; }, 12.0, 100.0),
                                         BoardSpec{});
    rec.bnoQuat.clear();
    StaticAnalysisOptions o = withCalibration(EvalProfile::Default);
    const DisturbanceResult r = analyzeDisturbance(rec, o, {DissertationParameterSet::Slow});
    ASSERT_EQ(r.sets[0].filters.size(), JigEvaluation::filterNames().size() - 1);
    for (const DisturbanceFilterResult& f : r.sets[0].filters) {
        EXPECT_NE(f.filter, "bno");
        EXPECT_LT(f.peakTotalDeg, 3.0) << f.filter;  // at rest, undisturbed
    }
    EXPECT_TRUE(std::any_of(r.notes.begin(), r.notes.end(),
                            [](const std::string& n) { return n.find("bno left out") != std::string::npos; }));
    o.filters = {"bno"};
    const std::string e = errorOf([&] { analyzeDisturbance(rec, o); });
    EXPECT_NE(e.find("no BNO055 quaternion"), std::string::npos) << e;
    EXPECT_NE(e.find("synthetic_board.mat"), std::string::npos) << e;
}

}  // namespace
}  // namespace rimu::engine
