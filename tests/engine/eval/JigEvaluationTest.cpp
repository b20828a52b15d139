// SPDX-License-Identifier: Apache-2.0
// The profiles end to end on synthetic jig runs whose answers are known: a BNO quaternion that is the truth shifted
// by a few samples, ideal sensors, a stretched IMU clock.
#include "EvalTestSupport.hpp"
#include "engine/Errors.hpp"
#include "engine/eval/JigEvaluation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace rimu::engine {
namespace {

struct Files {
    std::string cal;
    std::string zeroAlign;
};

Files writeInputs(const std::string& name) {
    const auto dir = test::scratchDir(name);
    test::writeUnitCalibration(dir / "cal.csv");
    test::writeZeroAlignment(dir / "align.csv");
    return {(dir / "cal.csv").string(), (dir / "align.csv").string()};
}

JigEvalOptions options(EvalProfile profile, const Files& f) {
    JigEvalOptions o;
    o.profile = profile;
    o.magCalibrationPath = f.cal;
    o.alignmentPath = f.zeroAlign;
    return o;
}

bool hasFix(const JigEvaluation& ev, const std::string& word) {
    return std::any_of(ev.fixes().begin(), ev.fixes().end(),
                       [&](const std::string& s) { return s.find(word) != std::string::npos; });
}

TEST(JigEvaluation, DissertationAppliesOnlyNegativeLags) {
    const Files f = writeInputs("lags");
    test::SyntheticRunSpec leads;
    leads.bnoDelay = -9;  // the estimate leads the jig: xcorr lag −9, shifted later
    const JigEvaluation a(test::syntheticJigRun(leads), options(EvalProfile::Dissertation, f));
    const FilterEvaluation ra = a.evaluate("bno");
    EXPECT_EQ(ra.lag, -9);
    EXPECT_TRUE(ra.lagApplied);
    EXPECT_LT(ra.metrics.meanKte, 1e-6);  // the shifted truth is the jig; the padded samples are at rest
    EXPECT_EQ(ra.metrics.samples, a.size());

    test::SyntheticRunSpec lags;
    lags.bnoDelay = 9;
    const JigEvaluation b(test::syntheticJigRun(lags), options(EvalProfile::Dissertation, f));
    const FilterEvaluation rb = b.evaluate("bno");
    EXPECT_EQ(rb.lag, 9);
    EXPECT_FALSE(rb.lagApplied);  // the `elseif(e_bno>0)` bug: positive lags are never applied
    EXPECT_GT(rb.metrics.meanKte, 0.2);

    const JigEvaluation c(test::syntheticJigRun(lags), options(EvalProfile::Default, f));
    const FilterEvaluation rc = c.evaluate("bno", {}, true);
    EXPECT_EQ(rc.lag, 9);
    EXPECT_TRUE(rc.lagApplied);
    // not exactly zero: the estimated IMU clock (1 here) is resolved to about 1e-4
    EXPECT_LT(rc.metrics.meanKte, 0.1);
    // the 9 samples without an estimate after the shift are not counted
    EXPECT_EQ(rc.metrics.samples, c.size() - 9);
    EXPECT_EQ(std::count(rc.counted.end() - 9, rc.counted.end(), uint8_t{0}), 9);
    EXPECT_TRUE(hasFix(c, "whatever its sign"));
}

TEST(JigEvaluation, DefaultProfileFindsAStretchedImuClock) {
    const Files f = writeInputs("clock");
    test::SyntheticRunSpec s;
    s.clockScale = 1.003;  // the IMU's k/100 stamps run 0.3 % slow
    const Recording rec = test::syntheticJigRun(s);
    const JigEvaluation def(rec, options(EvalProfile::Default, f));
    EXPECT_TRUE(hasFix(def, "IMU sample clock"));
    // resolved to below one sample (10 ms) over the 17 s of motion: 6e-4
    EXPECT_NEAR(def.imuClockScale(), 1.003, 5e-4);
    const FilterEvaluation good = def.evaluate("bno");
    EXPECT_LT(good.metrics.meanKte, 0.1);
    ProfileFixes noClock = ProfileFixes::forProfile(EvalProfile::Default);
    noClock.estimateImuClock = false;
    JigEvalOptions o = options(EvalProfile::Default, f);
    o.fixes = noClock;
    const FilterEvaluation bad = JigEvaluation(rec, o).evaluate("bno");
    EXPECT_GT(bad.metrics.meanKte, 1.5 * good.metrics.meanKte);
}

TEST(JigEvaluation, FiltersOnIdealSensorsScoreWell) {
    const Files f = writeInputs("ideal");
    test::SyntheticRunSpec s;
    const JigEvaluation ev(test::syntheticJigRun(s), options(EvalProfile::Default, f));
    for (const std::string& name : JigEvaluation::filterNames()) {
        const FilterEvaluation r = ev.evaluate(name);
        EXPECT_LT(r.metrics.meanKte, 1.0) << name;  // 0.06 (bno) … 0.65 (cf) with the sensor noise
        if (name == "bno") {
            // the BNO055 quaternion is the truth, shifted: after the lag it scores as well as the clock resolves
            EXPECT_LT(r.metrics.meanKte, 0.1) << name;
        }
        EXPECT_LE(std::abs(r.lag), 10) << name;
        EXPECT_EQ(r.filter, name);
    }
    // the dissertation's parameters are the profile's defaults
    EXPECT_DOUBLE_EQ(ev.defaultParameters("madgwick").at("madgwick.beta"), 0.21);
    EXPECT_DOUBLE_EQ(ev.defaultParameters("mekf").at("mekf.faithful"), 0.0);
    const JigEvaluation diss(test::syntheticJigRun(s), options(EvalProfile::Dissertation, f));
    EXPECT_DOUBLE_EQ(diss.defaultParameters("mekf").at("mekf.faithful"), 1.0);
    EXPECT_DOUBLE_EQ(diss.defaultParameters("cf").at("cf.crossover"), 0.977);
    EXPECT_TRUE(diss.fixes().empty());
}

TEST(JigEvaluation, ScenariosAndInverseVariance) {
    const Files f = writeInputs("scenarios");
    test::SyntheticRunSpec s;
    const Recording rec = test::syntheticJigRun(s);
    for (uint8_t sc : {uint8_t{1}, uint8_t{2}, uint8_t{4}, uint8_t{6}, kInverseVarianceScenario}) {
        JigEvalOptions o = options(EvalProfile::Default, f);
        o.scenario = sc;
        const JigEvaluation ev(rec, o);
        EXPECT_LT(ev.evaluate("mahony").metrics.meanKte, 1.0) << int(sc);
    }
    // Scenario 1 feeds the BNO gyro; scenario 2 the LSM gyro with its bias removed and the 1.1692104 gain.
    JigEvalOptions o1 = options(EvalProfile::Dissertation, f);
    o1.scenario = 1;
    const JigEvaluation e1(rec, o1);
    EXPECT_EQ(e1.gyroDps()[500], rec.streams.at(streams::kBnoGyr).values[500]);
    JigEvalOptions o2 = o1;
    o2.scenario = 2;
    const JigEvaluation e2(rec, o2);
    const auto& lsm = rec.streams.at(streams::kLsmGyr).values;
    Vec3 bias{0.0, 0.0, 0.0};
    for (size_t k = 199; k <= 349; ++k) {
        bias += lsm[k];
    }
    bias = bias / 151.0;
    const Vec3 expect = (lsm[900] - bias) * 1.1692104;
    EXPECT_NEAR(e2.gyroDps()[900].x, expect.x, 1e-12);
    EXPECT_NEAR(e2.gyroDps()[900].z, expect.z, 1e-12);
}

TEST(JigEvaluation, BadInputsNameTheProblem) {
    const Files f = writeInputs("bad");
    test::SyntheticRunSpec s;
    Recording rec = test::syntheticJigRun(s);
    auto expectError = [](const auto& fn, const std::string& word) {
        try {
            fn();
            ADD_FAILURE() << "no error; expected one mentioning '" << word << "'";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
        }
    };
    const JigEvaluation ev(rec, options(EvalProfile::Dissertation, f));
    expectError([&] { ev.evaluate("nope"); }, "nope");
    expectError([&] { ev.evaluate("madgwick", {{"madgwick.gamma", 1.0}}); }, "madgwick.gamma");
    expectError([&] { ev.evaluate("madgwick", {{"madgwick.beta", -1.0}}); }, "madgwick.beta");
    JigEvalOptions noCal = options(EvalProfile::Dissertation, f);
    noCal.magCalibrationPath.clear();
    expectError([&] { JigEvaluation x(rec, noCal); }, "--mag-cal");
    noCal.scenario = 1;  // the BNO alone needs no LIS calibration
    EXPECT_NO_THROW(JigEvaluation(rec, noCal));
    Recording noReplies = rec;
    noReplies.jig->replyTimes.clear();
    expectError([&] { JigEvaluation x(noReplies, options(EvalProfile::Dissertation, f)); }, "t_rec");
    Recording noBno = rec;
    noBno.streams.erase(streams::kBnoMag);
    expectError([&] { JigEvaluation x(noBno, options(EvalProfile::Dissertation, f)); }, "mag_bno");
    Recording free = rec;
    free.kind = RecordingKind::Free;
    free.jig.reset();
    expectError([&] { JigEvaluation x(free, options(EvalProfile::Dissertation, f)); }, "jig");
    Recording shortRec = rec;
    shortRec.time.resize(300);
    for (auto& [k, st] : shortRec.streams) {
        st.values.resize(300);
    }
    shortRec.bnoQuat.resize(300);
    expectError([&] { JigEvaluation x(shortRec, options(EvalProfile::Dissertation, f)); }, "350");
}

TEST(JigEvaluation, ScenarioNames) {
    uint8_t s = 0;
    EXPECT_TRUE(scenarioFromName("8", s));
    EXPECT_EQ(s, 8);
    EXPECT_TRUE(scenarioFromName("iv", s));
    EXPECT_EQ(s, kInverseVarianceScenario);
    EXPECT_FALSE(scenarioFromName("9", s));
    EXPECT_FALSE(scenarioFromName("0", s));
    EXPECT_EQ(scenarioName(kInverseVarianceScenario), "iv");
    EvalProfile p = EvalProfile::Default;
    EXPECT_TRUE(profileFromName("dissertation", p));
    EXPECT_EQ(p, EvalProfile::Dissertation);
    EXPECT_FALSE(profileFromName("fast", p));
    const std::vector<std::string> names = JigEvaluation::filterNames();
    ASSERT_GE(names.size(), 6u);
    EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 5),
              (std::vector<std::string>{"bno", "madgwick", "mahony", "cf", "mekf"}));
}

}  // namespace
}  // namespace rimu::engine
