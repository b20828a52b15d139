// SPDX-License-Identifier: Apache-2.0
// Each step of the jig evaluation against an independent small computation.
#include "engine/eval/JigPipeline.hpp"

#include "rimu/core/math/Euler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace rimu::engine::pipeline {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::vector<double> randomSeries(size_t n, uint32_t seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> d(0.0, 1.0);
    std::vector<double> v(n);
    for (double& x : v) {
        x = d(rng);
    }
    return v;
}

// ---------------------------------------------------------------------------------------------------------------
// xcorr

TEST(CrossCorrelation, EqualsTheDirectSumForEveryLag) {
    const std::vector<double> x = randomSeries(37, 1);
    const std::vector<double> y = randomSeries(37, 2);
    const std::vector<double> c = crossCorrelation(x, y);
    ASSERT_EQ(c.size(), 2 * x.size() - 1);
    const auto n = static_cast<int>(x.size());
    for (int m = -(n - 1); m <= n - 1; ++m) {
        double direct = 0.0;
        for (int k = 0; k < n; ++k) {
            if (k + m >= 0 && k + m < n) {
                direct += x[static_cast<size_t>(k + m)] * y[static_cast<size_t>(k)];
            }
        }
        EXPECT_NEAR(c[static_cast<size_t>(m + n - 1)], direct, 1e-12) << "lag " << m;
    }
}

TEST(CrossCorrelation, LagOfAShiftedSignal) {
    // x(n) = y(n − D): the estimate runs D samples behind the reference, so the peak is at m = +D.
    const std::vector<double> y = randomSeries(500, 3);
    for (int d : {-40, -7, 0, 5, 33}) {
        std::vector<double> x(y.size(), 0.0);
        for (size_t k = 0; k < y.size(); ++k) {
            const auto src = static_cast<std::ptrdiff_t>(k) - d;
            if (src >= 0 && src < static_cast<std::ptrdiff_t>(y.size())) {
                x[k] = y[static_cast<size_t>(src)];
            }
        }
        EXPECT_EQ(xcorrLag(x, y), d);
    }
}

TEST(CrossCorrelation, AllZeroReferenceGivesTheFirstLag) {
    // MATLAB: max of an all-zero c is its first element, lag −(N−1) (the degenerate pitch/gyro runs).
    const std::vector<double> x = randomSeries(120, 4);
    const std::vector<double> y(120, 0.0);
    EXPECT_EQ(xcorrLag(x, y), -119);
}

// ---------------------------------------------------------------------------------------------------------------
// Shift

TEST(ShiftByLag, NegativeLagPadsZerosInFrontAndDropsTheTail) {
    std::vector<Vec3> e;
    for (int k = 0; k < 6; ++k) {
        e.push_back(Vec3{double(k + 1), 10.0 * (k + 1), 0.5});
    }
    std::vector<uint8_t> filled;
    const std::vector<Vec3> s = shiftByLag(e, -2, &filled);
    // [zeros(2,3); e(1:end-2,:)]
    EXPECT_EQ(s[0], (Vec3{0.0, 0.0, 0.0}));
    EXPECT_EQ(s[1], (Vec3{0.0, 0.0, 0.0}));
    EXPECT_EQ(s[2], e[0]);
    EXPECT_EQ(s[5], e[3]);
    EXPECT_EQ(filled, (std::vector<uint8_t>{0, 0, 1, 1, 1, 1}));
    const std::vector<Vec3> p = shiftByLag(e, 3, &filled);
    EXPECT_EQ(p[0], e[3]);
    EXPECT_EQ(p[2], e[5]);
    EXPECT_EQ(p[3], (Vec3{0.0, 0.0, 0.0}));
    EXPECT_EQ(filled, (std::vector<uint8_t>{1, 1, 1, 0, 0, 0}));
}

// ---------------------------------------------------------------------------------------------------------------
// Time handling

TEST(JigTime, DissertationUsesRatioTwoForEverySample) {
    // t_rec (placeholder removed) = [S N1 N2 E]; t_expect = [0 5 7 9]
    const std::vector<double> replies{0.03, 5.05, 7.2, 9.3};
    const std::vector<double> expected{0.0, 5.0, 7.0, 9.0};
    EXPECT_DOUBLE_EQ(dissertationTimeRatio(replies, expected), 5.05 / 5.0);
    const std::vector<double> t{0.0, 2.0, 6.0, 8.5};
    const std::vector<double> j = dissertationJigTime(t, replies, expected);
    for (size_t i = 0; i < t.size(); ++i) {
        EXPECT_DOUBLE_EQ(j[i], (t[i] - 0.03) * (5.05 / 5.0)) << i;  // never ratio(3) or later
    }
}

TEST(JigTime, PerCommandMapsEachCommandOntoItsReplies) {
    const std::vector<double> replies{0.03, 5.05, 7.2, 9.3};
    const std::vector<double> expected{0.0, 5.0, 7.0, 9.0};
    const std::vector<double> t{0.0, 2.5, 5.0, 6.0, 8.0, 9.0};
    const std::vector<double> j = perCommandJigTime(t, replies, expected);
    EXPECT_NEAR(j[0], 0.0, 1e-15);
    EXPECT_NEAR(j[1], 2.5 * 5.02 / 5.0, 1e-12);
    EXPECT_NEAR(j[2], 5.02, 1e-12);
    EXPECT_NEAR(j[3], 5.02 + 1.0 * 2.15 / 2.0, 1e-12);
    EXPECT_NEAR(j[4], 7.17 + 1.0 * 2.1 / 2.0, 1e-12);
    EXPECT_NEAR(j[5], 9.27, 1e-12);
}

TEST(JigTime, LinearFitRecoversAClockRate) {
    std::vector<double> expected{0.0, 5.0, 7.0, 9.0, 15.0};
    std::vector<double> replies;
    for (double e : expected) {
        replies.push_back(0.1 + 1.002 * e);
    }
    double rate = 0.0;
    const std::vector<double> j = linearFitJigTime({0.0, 10.0}, replies, expected, &rate);
    EXPECT_NEAR(rate, 1.002, 1e-12);
    EXPECT_NEAR(j[0], 0.0, 1e-12);
    EXPECT_NEAR(j[1], 10.02, 1e-12);
}

TEST(MatchJigImu, NearestWithTheFirstOnATie) {
    const std::vector<double> ref{0.0, 1.0, 2.0, 3.0, 4.0};
    const std::vector<double> query{-1.0, 0.4, 0.5, 0.6, 2.5, 3.99, 9.0};
    const std::vector<size_t> idx = nearestIndices(ref, query);
    EXPECT_EQ(idx, (std::vector<size_t>{0, 0, 0, 1, 2, 4, 4}));
    // The same rule on a reference that is not sorted (brute force path), and on random data against a brute force.
    EXPECT_EQ(nearestIndices({3.0, 0.0, 1.0}, {0.5, 2.0, 2.9}), (std::vector<size_t>{1, 0, 0}));
    std::vector<double> r = randomSeries(300, 5);
    std::sort(r.begin(), r.end());
    const std::vector<double> qy = randomSeries(200, 6);
    const std::vector<size_t> fast = nearestIndices(r, qy);
    for (size_t i = 0; i < qy.size(); ++i) {
        size_t best = 0;
        for (size_t j = 1; j < r.size(); ++j) {
            if (std::fabs(r[j] - qy[i]) < std::fabs(r[best] - qy[i])) {
                best = j;
            }
        }
        EXPECT_EQ(fast[i], best) << i;
    }
}

TEST(JigEuler, YawIsBaseRollZeroPitchMinusTop) {
    const Vec3 e = jigEuler(30.0, 20.0);
    EXPECT_NEAR(e.x, 30.0 * kDeg, 1e-12);
    EXPECT_NEAR(e.y, 0.0, 1e-12);
    EXPECT_NEAR(e.z, -20.0 * kDeg, 1e-12);
    const Vec3 w = jigEuler(-170.0, -100.0);  // angle2quat/quat2angle wraps the pitch to ±π
    const Quat a = core::eulerToQuat(w, core::EulerSequence::Zxy);
    const Quat b = core::eulerToQuat(Vec3{-170.0 * kDeg, 0.0, 100.0 * kDeg}, core::EulerSequence::Zxy);
    EXPECT_NEAR(std::fabs(a.dot(b)), 1.0, 1e-12);
}

TEST(JigRate, MagnitudeOfBothMotors) {
    std::vector<double> t, b, p;
    for (int i = 0; i < 50; ++i) {
        t.push_back(i / 360.0);
        b.push_back(30.0 * t.back());
        p.push_back(-40.0 * t.back());
    }
    const std::vector<double> w = jigRateMagnitude(t, b, p);
    ASSERT_EQ(w.size(), t.size());
    for (double x : w) {
        EXPECT_NEAR(x, 50.0, 1e-9);
    }
}

TEST(ClockScale, FindsAStretchOfTheImuClock) {
    // Jig |ω|: a train of trapezoid pulses at 360 Hz; the IMU samples at stamped k/100 but really at 1.003·k/100.
    std::vector<double> tj, wj;
    for (int i = 0; i < 360 * 60; ++i) {
        const double t = i / 360.0;
        tj.push_back(t);
        const double phase = std::fmod(t + 0.37 * std::floor(t / 7.0), 7.0);
        wj.push_back(phase < 1.0 ? 0.0 : (phase < 3.0 ? 20.0 + 15.0 * std::floor(t / 7.0) : 0.0));
    }
    std::vector<double> ti, wi;
    for (int k = 0; k < 100 * 58; ++k) {
        ti.push_back(k / 100.0);
        const double t = 1.003 * k / 100.0 + 0.2;  // plus a constant lag
        const auto i = static_cast<size_t>(std::lround(t * 360.0));
        wi.push_back(i < wj.size() ? wj[i] : 0.0);
    }
    const ClockEstimate c = estimateClockScale(tj, wj, ti, wi);
    EXPECT_NEAR(c.scale, 1.003, 5e-5);
}

// ---------------------------------------------------------------------------------------------------------------
// Orientation steps

TEST(InitialOrientation, MarkleyAverageIsRemoved) {
    const Quat q0 = core::eulerToQuat(Vec3{-106.0 * kDeg, 2.0 * kDeg, -1.5 * kDeg}, core::EulerSequence::Zxy);
    std::vector<Quat> q;
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0.0, 0.2 * kDeg);
    for (int k = 0; k < 400; ++k) {
        // noisy rest, some samples with the opposite sign (Markley's average does not care)
        const Quat d = core::eulerToQuat(Vec3{n(rng), n(rng), n(rng)}, core::EulerSequence::Zxy);
        const Quat s = q0 * d;
        q.push_back(k % 3 == 0 ? -s : s);
    }
    q.push_back(q0 * core::eulerToQuat(Vec3{40.0 * kDeg, 0.0, -25.0 * kDeg}, core::EulerSequence::Zxy));
    const Quat avg = restAverage(q, 199, 349);
    EXPECT_NEAR(std::fabs(avg.dot(q0)), 1.0, 1e-5);
    const std::vector<Vec3> e = relativeEuler(q, avg);
    EXPECT_NEAR(e.back().x, 40.0 * kDeg, 2e-3);
    EXPECT_NEAR(e.back().y, 0.0, 2e-3);
    EXPECT_NEAR(e.back().z, -25.0 * kDeg, 2e-3);
    // q0* ⊗ q of exactly q0 is the identity
    const std::vector<Vec3> z = relativeEuler({q0}, q0);
    EXPECT_NEAR(z[0].norm(), 0.0, 1e-12);
    const double nan = std::nan("");
    EXPECT_TRUE(std::isnan(relativeEuler({Quat{nan, 0.0, 0.0, 0.0}}, q0)[0].x));
}

TEST(Alignment, AddsThePolynomialsOfTheJigAxis) {
    AlignmentPolynomials p;
    p.yawSetYaw.p = {1.0, 0.0, 0.0, 0.0, 0.5};      // x⁴ + 0.5
    p.yawSetRoll.p = {0.0, 0.0, 0.0, 2.0, 0.0};     // 2x
    p.pitchSetPitch.p = {0.0, 0.0, 1.0, 0.0, 0.0};  // x² of the jig pitch
    std::vector<Vec3> e{Vec3{0.0, 0.0, 0.0}};
    const std::vector<Vec3> jig{Vec3{0.5, 0.0, -0.3}};
    applyAlignment(e, jig, p);
    EXPECT_NEAR(e[0].x, 0.0625 + 0.5, 1e-15);
    EXPECT_NEAR(e[0].y, 1.0, 1e-15);
    EXPECT_NEAR(e[0].z, 0.09, 1e-15);
}

// ---------------------------------------------------------------------------------------------------------------
// Errors and metrics

TEST(Errors, WrappedDifferenceInDegrees) {
    const std::vector<Vec3> jig{Vec3{179.0 * kDeg, 0.0, 0.0}, Vec3{0.0, 0.0, 0.0}};
    const std::vector<Vec3> est{Vec3{-179.0 * kDeg, 0.0, std::nan("")}, Vec3{0.0, 10.0 * kDeg, 0.0}};
    const std::vector<Vec3> e = angleErrorsDeg(jig, est);
    EXPECT_NEAR(e[0].x, -2.0, 1e-9);  // mod(jig − e + π, 2π) − π
    EXPECT_EQ(e[0].z, 0.0);           // NaN → 0
    EXPECT_NEAR(e[1].y, -10.0, 1e-9);
}

TEST(Metrics, KteCountsTheZeroPaddingUnlessMasked) {
    // e = [0 0 3 −4] on yaw: mean|e| = 7/4, var (N−1) of e: mean −1/4, Σ(e − m)² = 1/16·2 + 169/16 + 225/16
    std::vector<Vec3> e{Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{3, 1, 0}, Vec3{-4, 1, 0}};
    const AxisMetrics all = axisMetrics(e);
    const double var = (2.0 / 16.0 + 169.0 / 16.0 + 225.0 / 16.0) / 3.0;
    EXPECT_NEAR(all.kte.x, std::sqrt(49.0 / 16.0 + var), 1e-12);
    EXPECT_NEAR(all.rmse.x, std::sqrt(25.0 / 4.0), 1e-12);
    EXPECT_EQ(all.samples, 4u);
    const AxisMetrics masked = axisMetrics(e, {0, 0, 1, 1});
    EXPECT_NEAR(masked.kte.x, std::sqrt(3.5 * 3.5 + 24.5), 1e-12);  // [3 −4]: mean|e| 3.5, var 24.5
    EXPECT_NEAR(masked.kte.y, 1.0, 1e-12);
    EXPECT_EQ(masked.samples, 2u);
    EXPECT_NEAR(masked.meanKte, (masked.kte.x + masked.kte.y + masked.kte.z) / 3.0, 1e-15);
}

TEST(CircularLag, FindsTheShiftOfAWrappingPeriodicProfile) {
    // A yaw staircase of +10° every 2 s that wraps at ±180°: the raw xcorr is fooled by the wrap, the circular one
    // is not.
    std::vector<Vec3> jig;
    for (int k = 0; k < 100 * 80; ++k) {
        const double steps = std::floor(k / 200.0) + std::min(1.0, std::fmod(k, 200.0) / 50.0);
        double yaw = std::fmod(steps * 10.0 + 180.0, 360.0) - 180.0;
        jig.push_back(Vec3{yaw * kDeg, 0.0, 0.0});
    }
    for (int d : {-57, 12}) {
        std::vector<Vec3> est(jig.size(), Vec3{0.0, 0.0, 0.0});
        for (size_t k = 0; k < jig.size(); ++k) {
            const auto src = static_cast<std::ptrdiff_t>(k) - d;
            est[k] = src >= 0 && src < static_cast<std::ptrdiff_t>(jig.size()) ? jig[static_cast<size_t>(src)]
                                                                               : Vec3{std::nan(""), 0.0, 0.0};
        }
        EXPECT_EQ(circularLag(est, jig, 300), d);
    }
}

// ---------------------------------------------------------------------------------------------------------------
// Rest detection

TEST(RestWindow, FirstSteadyStretchNotAConstantRotation) {
    std::mt19937 rng(9);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<Vec3> g, a, m;
    // 0–0.8 s start-up noise (skipped), 0.8–4 s rest, 4–6 s constant 20 °/s yaw, 6–9 s rest
    for (int k = 0; k < 900; ++k) {
        const double t = k / 100.0;
        const bool turning = t >= 4.0 && t < 6.0;
        const double yaw = t < 4.0 ? 0.0 : (t < 6.0 ? 20.0 * (t - 4.0) : 40.0) * kDeg;
        g.push_back(Vec3{2.0 + 0.3 * n(rng), -5.0 + 0.3 * n(rng), -4.0 + (turning ? 20.0 : 0.0) + 0.3 * n(rng)});
        a.push_back(Vec3{0.01 * n(rng), 0.01 * n(rng), 1.0});
        m.push_back(Vec3{std::cos(yaw), -std::sin(yaw), -0.6} + Vec3{0.005 * n(rng), 0.005 * n(rng), 0.0});
    }
    const auto w = detectRestWindow(g, a, m, {}, 100.0);
    ASSERT_TRUE(w.has_value());
    EXPECT_GE(w->first, 100u);  // not before skipSeconds
    EXPECT_LE(w->last, 400u);   // ends before the rotation
    EXPECT_GE(w->size(), 200u);
    // Without the first rest, the constant rotation (steady gyro and gravity) is still not a rest.
    std::vector<Vec3> g2(g.begin() + 400, g.end()), a2(a.begin() + 400, a.end()), m2(m.begin() + 400, m.end());
    const auto w2 = detectRestWindow(g2, a2, {}, {}, 100.0);
    ASSERT_TRUE(w2.has_value());
    EXPECT_GE(w2->first, 200u);  // after the turn (samples 0–200 of the cut series)
}

}  // namespace
}  // namespace rimu::engine::pipeline
