// SPDX-License-Identifier: Apache-2.0
// The constant IMU-to-jig offset (Alignment.hpp): the fixed point on hand-made poses, the static windows of a jig
// reference, the estimate on synthetic jig runs with a known injected misalignment (both profiles, an exact and a
// filtered estimator, a yaw-only run where one rotation is not observable), its JSON read back by
// loadAlignmentPolynomials, and the evaluation with the offset removed.
#include "OffsetSim.hpp"
#include "engine/Errors.hpp"
#include "engine/calib/Alignment.hpp"
#include "engine/io/Import.hpp"

#include "rimu/core/math/QuaternionAverage.hpp"

#include <QFile>
#include <QJsonDocument>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace rimu::engine;
using rimu::test::angleBetweenDeg;
using rimu::test::kDeg;
using rimu::test::zxyDeg;

/// A JigEvaluation of `rec` with no alignment file picked up (an all-zero polynomial set).
struct Prepared {
    QTemporaryDir dir;
    Recording rec;
    std::unique_ptr<JigEvaluation> ev;
    std::string zeroSet;

    Prepared(const rimu::test::OffsetRunSpec& spec, EvalProfile profile, const std::string& alignment = {}) {
        rec = rimu::test::offsetJigRun(spec, dir.filePath(QStringLiteral("offset_run.mat")).toStdString());
        zeroSet = dir.filePath(QStringLiteral("zero.csv")).toStdString();
        QFile f(QString::fromStdString(zeroSet));
        EXPECT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("name,p1,p2,p3,p4,p5\n");
        for (const char* n :
             {"pol_yaw", "pol_roll", "pol_pitch", "pitch_pol_yaw", "pitch_pol_roll", "pitch_pol_pitch"}) {
            f.write(QByteArray(n) + ",0,0,0,0,0\n");
        }
        f.close();
        JigEvalOptions o;
        o.profile = profile;
        o.scenario = 1;  // BNO055 only: no LIS3MDL calibration needed
        o.alignmentPath = alignment.empty() ? zeroSet : alignment;
        ev = std::make_unique<JigEvaluation>(rec, o);
    }
};

TEST(ConstantOffset, FixedPointRecoversTheOffsetFromExactPoses) {
    const Quat m = zxyDeg(-4.0, 2.5, 1.0);
    std::vector<Vec3> jig;
    std::vector<Quat> rel;
    std::vector<rimu::engine::pipeline::SampleWindow> windows;
    const double poses[][2] = {{30, 0}, {30, -20}, {-75, 10}, {140, -35}};
    for (const auto& p : poses) {
        const Vec3 e{p[0] * kDeg, 0.0, p[1] * kDeg};
        const Quat j = rimu::core::eulerToQuat(e, rimu::core::EulerSequence::Zxy);
        windows.push_back({jig.size(), jig.size() + 9});
        for (int k = 0; k < 10; ++k) {
            jig.push_back(e);
            rel.push_back(m.conjugate() * j * m);  // what the pipeline sees after q0 removal
        }
    }
    const ConstantOffsetFit f = estimateConstantOffset(rel, jig, windows, OffsetOptions{});
    EXPECT_TRUE(f.converged);
    EXPECT_LT(angleBetweenDeg(f.offset, m), 1e-9);
    EXPECT_NEAR(f.eulerDeg.x, -4.0, 1e-9);
    EXPECT_NEAR(f.eulerDeg.y, 2.5, 1e-9);
    EXPECT_NEAR(f.eulerDeg.z, 1.0, 1e-9);
    EXPECT_LT(f.residualAfterAngleDeg, 1e-9);
    EXPECT_GT(f.residualBeforeAngleDeg, 1.0);
    EXPECT_LT(f.spreadDeg.x, 1e-9);
    EXPECT_TRUE(f.yawTurned);
    EXPECT_TRUE(f.pitchTurned);
    EXPECT_EQ(f.windows.size(), 4u);

    // The naive average of q_jig⁻¹ ⊗ (q0* ⊗ q) would not be the offset: the q0 window carries it along.
    rimu::core::QuaternionAverager<double> naive;
    for (size_t k = 0; k < rel.size(); ++k) {
        naive.add(rimu::core::eulerToQuat(jig[k], rimu::core::EulerSequence::Zxy).conjugate() * rel[k]);
    }
    EXPECT_GT(angleBetweenDeg(naive.mean(), m), 1.0);

    EXPECT_THROW(estimateConstantOffset(rel, std::vector<Vec3>(3), windows, OffsetOptions{}), InputError);
    EXPECT_THROW(estimateConstantOffset(rel, jig, {{35, 45}}, OffsetOptions{}), InputError);
}

TEST(ConstantOffset, RestWindowsOfAJigReference) {
    // 100 Hz: rest 0–299, a move 300–349, rest 350–419 (0.7 s), a move, rest 440–639
    std::vector<Vec3> jig;
    for (int k = 0; k < 640; ++k) {
        double yaw = 0.0;
        if (k >= 300 && k < 350) {
            yaw = (k - 299) * 0.01;
        } else if (k >= 350 && k < 420) {
            yaw = 0.5;
        } else if (k >= 420 && k < 440) {
            yaw = 0.5 + (k - 419) * 0.01;
        } else if (k >= 440) {
            yaw = 0.7;
        }
        jig.push_back(Vec3{yaw, 0.0, 0.0});
    }
    const auto w = jigRestWindows(jig, 100.0, 0.1, 0.3);
    ASSERT_EQ(w.size(), 3u);
    EXPECT_EQ(w[0].first, 10u);
    EXPECT_EQ(w[0].last, 289u);
    EXPECT_EQ(w[1].first, 359u);  // the move's last sample 349 reaches 0.5 already: the rest starts there
    EXPECT_EQ(w[1].last, 409u);
    EXPECT_EQ(w[2].first, 449u);  // likewise 439
    EXPECT_EQ(w[2].last, 629u);
    // a longer trim drops the 0.7 s rest
    EXPECT_EQ(jigRestWindows(jig, 100.0, 0.25, 0.3).size(), 2u);
}

TEST(ConstantOffset, RecoversAnInjectedMisalignmentFromAJigRun) {
    for (const EvalProfile profile : {EvalProfile::Default, EvalProfile::Dissertation}) {
        rimu::test::OffsetRunSpec spec;
        Prepared p(spec, profile);
        const ConstantOffsetFit f = fitConstantOffset(p.rec, *p.ev, OffsetOptions{});
        SCOPED_TRACE(profileName(profile));
        std::printf("%s profile, bno: offset error %.2e°, %d iterations, residual %.4f° -> %.2e°\n",
                    profileName(profile), angleBetweenDeg(f.offset, spec.mounting), f.iterations,
                    f.residualBeforeAngleDeg, f.residualAfterAngleDeg);
        EXPECT_EQ(f.filter, "bno");
        EXPECT_EQ(f.profile, profileName(profile));
        EXPECT_TRUE(f.converged);
        EXPECT_LT(angleBetweenDeg(f.offset, spec.mounting), 0.05);
        EXPECT_NEAR(f.eulerDeg.x, 2.0, 0.05);
        EXPECT_NEAR(f.eulerDeg.y, -1.5, 0.05);
        EXPECT_NEAR(f.eulerDeg.z, 3.0, 0.05);
        EXPECT_EQ(f.windows.size(), 4u);  // the rests after each move; the q0 rest is not one of them
        EXPECT_TRUE(f.unobservableAxes.empty());
        EXPECT_LT(f.spreadDeg.x + f.spreadDeg.y + f.spreadDeg.z, 0.05);
        EXPECT_GT(f.residualBeforeAngleDeg, 1.0);
        EXPECT_LT(f.residualAfterAngleDeg, 0.05);
    }
}

TEST(ConstantOffset, AFilteredEstimateWithNoisySensors) {
    rimu::test::OffsetRunSpec spec;
    spec.noise = true;
    spec.mounting = zxyDeg(-3.0, 2.0, -2.5);
    Prepared p(spec, EvalProfile::Default);
    OffsetOptions o;
    o.filter = "vqf";
    const ConstantOffsetFit f = fitConstantOffset(p.rec, *p.ev, o);
    std::printf("vqf on noisy sensors: offset error %.4f°, spread %.4f/%.4f/%.4f°, residual %.4f° -> %.4f°\n",
                angleBetweenDeg(f.offset, spec.mounting), f.spreadDeg.x, f.spreadDeg.y, f.spreadDeg.z,
                f.residualBeforeAngleDeg, f.residualAfterAngleDeg);
    EXPECT_EQ(f.filter, "vqf");
    EXPECT_LT(angleBetweenDeg(f.offset, spec.mounting), 0.5);
    EXPECT_LT(f.residualAfterAngleDeg, f.residualBeforeAngleDeg);
}

TEST(ConstantOffset, AYawOnlyRunDeterminesAllButTheRotationAboutTheJigAxis) {
    rimu::test::OffsetRunSpec spec;
    spec.yawOnly = true;
    Prepared p(spec, EvalProfile::Default);
    const ConstantOffsetFit f = fitConstantOffset(p.rec, *p.ev, OffsetOptions{});
    EXPECT_TRUE(f.yawTurned);
    EXPECT_FALSE(f.pitchTurned);
    // the jig's z axis seen from the IMU body is determined ...
    const Vec3 z{0.0, 0.0, 1.0};
    const Vec3 est = f.offset.rotateInverse(z);
    const Vec3 truth = spec.mounting.rotateInverse(z);
    EXPECT_LT(std::acos(std::min(1.0, est.dot(truth))) / kDeg, 0.05);
    // ... the rotation about it is reported as not observable, and left at zero
    ASSERT_EQ(f.unobservableAxes.size(), 1u);
    EXPECT_GT(std::fabs(f.unobservableAxes[0].dot(truth)), std::cos(0.05 * kDeg));
    EXPECT_LT(std::fabs(f.offset.toRotationVector().dot(f.unobservableAxes[0])), 1e-9);
    // ... and it is all a yaw-only run needs
    EXPECT_LT(f.residualAfterAngleDeg, 0.05);
}

TEST(ConstantOffset, JsonRoundTripAndTheEvaluationRemovesIt) {
    rimu::test::OffsetRunSpec spec;
    Prepared p(spec, EvalProfile::Default);
    const ConstantOffsetFit f = fitConstantOffset(p.rec, *p.ev, OffsetOptions{});
    const QString json = p.dir.filePath(QStringLiteral("offset.json"));
    {
        QFile out(json);
        ASSERT_TRUE(out.open(QIODevice::WriteOnly));
        out.write(QJsonDocument(constantOffsetToJson(f, p.rec.path)).toJson());
    }
    const AlignmentPolynomials a = loadAlignmentPolynomials(json.toStdString());
    ASSERT_TRUE(a.constantOffset.has_value());
    EXPECT_LT(angleBetweenDeg(*a.constantOffset, f.offset), 1e-12);
    for (double c : a.yawSetYaw.p) {
        EXPECT_EQ(c, 0.0);
    }
    // the BNO055 is the truth: with the offset removed its error is what remains of the jig reference's sampling
    const FilterEvaluation without = p.ev->evaluate("bno");
    Prepared with(spec, EvalProfile::Default, json.toStdString());
    const FilterEvaluation removed = with.ev->evaluate("bno");
    EXPECT_GT(without.metrics.meanRmse, 1.0);
    EXPECT_LT(removed.metrics.meanRmse, 0.1);
    bool noted = false;
    for (const std::string& n : with.ev->notes()) {
        noted = noted || n.find("constant IMU-to-jig offset") != std::string::npos;
    }
    EXPECT_TRUE(noted);

    // a malformed offset is refused with the file named
    const QString bad = p.dir.filePath(QStringLiteral("bad.json"));
    {
        QFile out(bad);
        ASSERT_TRUE(out.open(QIODevice::WriteOnly));
        out.write(R"({"offset": {"quaternion": [1, 0, 0]}})");
    }
    try {
        loadAlignmentPolynomials(bad.toStdString());
        ADD_FAILURE() << "a 3-element quaternion was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("offset.quaternion"), std::string::npos) << e.what();
    }
}

TEST(ConstantOffset, RunsWithoutStaticWindowsAndUnknownFiltersAreRefused) {
    using rimu::core::motion::JigCommand;
    using rimu::core::motion::MotorCommand;
    rimu::test::OffsetRunSpec spec;
    JigCommand move;
    move.base = MotorCommand::move(90.0, 30.0);
    move.top = MotorCommand::wait(0);
    spec.commands = {JigCommand::wait(5000), move, move};
    spec.tailSeconds = 0.5;
    Prepared p(spec, EvalProfile::Default);
    try {
        fitConstantOffset(p.rec, *p.ev, OffsetOptions{});
        ADD_FAILURE() << "no static window, yet an offset";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("offset_run.mat"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("static window"), std::string::npos) << e.what();
    }
    OffsetOptions o;
    o.filter = "kalman9000";
    rimu::test::OffsetRunSpec good;
    Prepared q(good, EvalProfile::Default);
    EXPECT_THROW(fitConstantOffset(q.rec, *q.ev, o), InputError);
}

}  // namespace
