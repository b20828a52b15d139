// SPDX-License-Identifier: Apache-2.0
#include "engine/eval/ScenarioInputs.hpp"

#include "bench/OrientationFilter.hpp"
#include "engine/Errors.hpp"
#include "engine/eval/JigEvaluation.hpp"

#include "rimu/core/fusion/Mekf.hpp"
#include "rimu/core/fusion/SensorScenario.hpp"

#include <QCoreApplication>
#include <QString>

#include <cmath>
#include <limits>

namespace rimu::engine::pipeline {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kStandardGravity = 9.80665;  // m/s² per g, for filters whose thresholds are in m/s²

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }
QString q(const std::string& s) { return QString::fromStdString(s); }

std::vector<Vec3> valuesOf(const Recording& rec, const char* key) {
    const Stream3* s = rec.stream(key);
    return s != nullptr ? s->values : std::vector<Vec3>{};
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// First sample whose acc or mag (or, by the rules, gyro) makes the MATLAB wrappers' normalisation NaN; the NaN
/// then propagates through every later sample of Madgwick, Mahony and the MEKF.
size_t firstMatlabNan(const ScenarioInputs& in, const FilterRunRules& rules) {
    for (size_t k = 0; k < in.acc.size(); ++k) {
        if (core::fusion::isMissing(in.acc[k]) || core::fusion::isMissing(in.mag[k]) ||
            (rules.nanGyroStartsMatlabNan && !finite(in.gyrDps[k]))) {
            return k;
        }
    }
    return in.acc.size();
}

}  // namespace

bool isDissertationFilter(const std::string& name) {
    return name == "madgwick" || name == "mahony" || name == "cf" || name == "mekf";
}

ScenarioUse scenarioUse(uint8_t scenario) {
    ScenarioUse u;
    switch (scenario) {
        case 1:
            u.bnoAcc = u.bnoGyr = u.bnoMag = true;
            break;
        case 2:
            u.lsmAcc = u.lsmGyr = u.lisMag = true;
            break;
        case 3:
            u.bnoAcc = u.bnoGyr = u.lisMag = true;
            break;
        case 4:
            u.lsmAcc = u.bnoGyr = u.lisMag = true;
            break;
        case 5:
            u.bnoAcc = u.lsmGyr = u.lisMag = true;
            break;
        case 6:
            u.lsmAcc = u.bnoAcc = u.lsmGyr = u.bnoGyr = u.bnoMag = true;
            break;
        case 7:
            u.lsmAcc = u.bnoAcc = u.lsmGyr = u.bnoGyr = u.lisMag = true;
            break;
        default:  // 8 and the inverse-variance combination read every sensor
            u.lsmAcc = u.bnoAcc = u.lsmGyr = u.bnoGyr = u.lisMag = u.bnoMag = true;
            break;
    }
    return u;
}

Vec3 windowMean(const std::vector<Vec3>& v, SampleWindow w) {
    Vec3 s{0.0, 0.0, 0.0};
    for (size_t k = w.first; k <= w.last && k < v.size(); ++k) {
        s += v[k];
    }
    return s / static_cast<double>(w.size());
}

std::vector<ScenarioStream> scenarioStreams(const Recording& rec, uint8_t scenario) {
    const ScenarioUse use = scenarioUse(scenario);
    struct Need {
        bool used;
        const char* key;
        const char* variable;
    };
    const Need needs[] = {{use.lsmGyr, streams::kLsmGyr, "giro_imu"}, {use.bnoGyr, streams::kBnoGyr, "giro_bno"},
                          {use.lsmAcc, streams::kLsmAcc, "acc_imu"},  {use.bnoAcc, streams::kBnoAcc, "acc_bno"},
                          {use.lisMag, streams::kLisMag, "mag_imu"},  {use.bnoMag, streams::kBnoMag, "mag_bno"}};
    std::vector<ScenarioStream> used;
    for (const Need& need : needs) {
        if (!need.used) {
            continue;
        }
        const Stream3* s = rec.stream(need.key);
        if (s == nullptr) {
            throw InputError(
                tr("%1: %2")
                    .arg(q(rec.path), tr("scenario %1 needs the %2 stream (variable '%3'), which the recording does "
                                         "not have")
                                          .arg(q(scenarioName(scenario)), q(need.key), q(need.variable)))
                    .toStdString());
        }
        used.push_back(ScenarioStream{need.key, s});
    }
    return used;
}

ScenarioInputs combineScenarioSensors(const Recording& rec, uint8_t scenario, SampleWindow window,
                                      const std::vector<uint8_t>& valid, const MagCalibration* lisCal,
                                      bool literalAverage) {
    const size_t n = rec.size();
    const ScenarioUse use = scenarioUse(scenario);
    ScenarioInputs out;

    // 1. LSM gyro: (ω − mean over the static window)·1.1692104.
    std::vector<Vec3> lsmGyr = valuesOf(rec, streams::kLsmGyr);
    if (!lsmGyr.empty()) {
        const Vec3 bias = windowMean(lsmGyr, window);
        for (Vec3& w : lsmGyr) {
            w = (w - bias) * kLsmGyroGain;
        }
    }
    // 2. LIS ellipsoid calibration.
    std::vector<Vec3> lis = valuesOf(rec, streams::kLisMag);
    if (use.lisMag && lisCal != nullptr) {
        for (Vec3& m : lis) {
            m = lisCal->apply(m);
        }
    }
    const std::vector<Vec3> lsmAcc = valuesOf(rec, streams::kLsmAcc);
    const std::vector<Vec3> bnoAcc = valuesOf(rec, streams::kBnoAcc);
    const std::vector<Vec3> bnoMag = valuesOf(rec, streams::kBnoMag);
    const std::vector<Vec3> bnoGyr = valuesOf(rec, streams::kBnoGyr);
    const Stream3* accStream = rec.stream(use.lsmAcc ? streams::kLsmAcc : streams::kBnoAcc);
    out.accInG = accStream != nullptr && accStream->unit == "g";

    // 3. Sensor combination (gyros in rad/s for the core, back to °/s for the pipeline).
    const double toRad = kPi / 180.0;
    auto sampleAt = [&](size_t k) {
        core::fusion::RedundantSample<double> s;
        const Vec3 zero{0.0, 0.0, 0.0};
        s.lsmGyr = lsmGyr.empty() ? zero : lsmGyr[k] * toRad;
        s.bnoGyr = bnoGyr.empty() ? zero : bnoGyr[k] * toRad;
        s.lsmAcc = lsmAcc.empty() ? zero : lsmAcc[k];
        s.bnoAcc = bnoAcc.empty() ? zero : bnoAcc[k];
        s.lisMag = lis.empty() ? zero : lis[k];
        s.bnoMag = bnoMag.empty() ? zero : bnoMag[k];
        return s;
    };
    out.gyrDps.resize(n);
    out.acc.resize(n);
    out.mag.resize(n);
    if (scenario == kInverseVarianceScenario) {
        core::fusion::RestNoiseEstimator<double> est;
        for (size_t k = window.first; k <= window.last; ++k) {
            if (valid[k] != 0) {
                est.add(sampleAt(k));
            }
        }
        const auto weights = est.weights();
        for (size_t k = 0; k < n; ++k) {
            const auto in = core::fusion::combineInverseVariance(sampleAt(k), weights);
            out.gyrDps[k] = in.gyr / toRad;
            out.acc[k] = in.acc;
            out.mag[k] = in.mag;
        }
    } else {
        core::fusion::SensorScenario sc = core::fusion::SensorScenario::MeanMeanMean;
        core::fusion::scenarioFromNumber(scenario, sc);
        for (size_t k = 0; k < n; ++k) {
            if (literalAverage) {
                // (a + b)/2 literally, also where a sensor reads zero (a resting BNO gyro, the invalid last sample)
                out.gyrDps[k] =
                    use.lsmGyr && use.bnoGyr ? (lsmGyr[k] + bnoGyr[k]) / 2.0 : (use.lsmGyr ? lsmGyr[k] : bnoGyr[k]);
                out.acc[k] =
                    use.lsmAcc && use.bnoAcc ? (lsmAcc[k] + bnoAcc[k]) / 2.0 : (use.lsmAcc ? lsmAcc[k] : bnoAcc[k]);
                out.mag[k] = use.lisMag && use.bnoMag ? (lis[k] + bnoMag[k]) / 2.0 : (use.lisMag ? lis[k] : bnoMag[k]);
            } else {
                const auto in = core::fusion::combineScenario(sc, sampleAt(k));
                out.gyrDps[k] = in.gyr / toRad;
                out.acc[k] = in.acc;
                out.mag[k] = in.mag;
            }
        }
    }
    // 4. Static references: gyro bias (°/s), gravity and field in the sensor frame (not normalised).
    out.bwDps = windowMean(out.gyrDps, window);
    out.fn = windowMean(out.acc, window);
    out.mn = windowMean(out.mag, window);
    return out;
}

std::vector<Quat> runMekf(const ScenarioInputs& in, const std::vector<uint8_t>& valid,
                          const std::map<std::string, double>& params, const Quat& qInit, const FilterRunRules& rules) {
    core::fusion::MekfParams<double> p;
    p.rAcc = params.at("mekf.r_acc");
    p.rMag = params.at("mekf.r_mag");
    p.p0Att = params.at("mekf.p0_att");
    p.p0Bias = params.at("mekf.p0_bias");
    p.ng = params.at("mekf.ng");
    p.ngb = params.at("mekf.ngb");
    p.faithful = params.at("mekf.faithful") != 0.0;
    // Gyro_lib_quat(P0, bw·π/180, gyro·π/180/fs, ng, ngb, acc, mag, fn, mn, 1/fs, R, q0): the static means as
    // references, so the reference frame is the sensor frame at rest.
    p.fn = in.fn;
    p.mn = in.mn;
    p.bw = in.bwDps * (kPi / 180.0);
    p.qInit = qInit;
    core::fusion::Mekf<double> f(p);
    const double dt = 1.0 / rules.rateHz;
    const size_t n = in.gyrDps.size();
    std::vector<Quat> out(n);
    for (size_t k = 0; k < n; ++k) {
        const bool skip = !rules.matlabQuirks && valid[k] == 0;
        const Vec3 g = skip ? Vec3{kNaN, kNaN, kNaN} : in.gyrDps[k] * (kPi / 180.0);
        f.update(g, in.acc[k], in.mag[k], dt);
        out[k] = f.quaternion();
    }
    if (rules.matlabQuirks) {
        // NaN rows (from the first zero or non-finite sample on) are replaced by [1 0 0 0] before the conjugation.
        for (size_t k = firstMatlabNan(in, rules); k < n; ++k) {
            out[k] = Quat::identity();
        }
    }
    for (Quat& x : out) {
        x = x.conjugate();
    }
    return out;
}

std::vector<Quat> runRegistryFilter(bench::OrientationFilter& filter, const std::string& name, const ScenarioInputs& in,
                                    const std::vector<uint8_t>& valid, const FilterRunRules& rules) {
    const double dt = 1.0 / rules.rateHz;
    // Filters beyond the dissertation's may use acceleration thresholds in m/s².
    const double accScale = !isDissertationFilter(name) && in.accInG ? kStandardGravity : 1.0;
    const size_t n = in.gyrDps.size();
    std::vector<Quat> out(n);
    for (size_t k = 0; k < n; ++k) {
        const Vec3 d = in.gyrDps[k] - in.bwDps;
        // CF_iNemo: ((ω − off)/180)·π; the x-io wrappers: (ω − off)·(π/180)
        Vec3 g = name == "cf" ? d / 180.0 * kPi : d * (kPi / 180.0);
        if (!rules.matlabQuirks && valid[k] == 0) {
            g = Vec3{kNaN, kNaN, kNaN};
        }
        filter.update(g, in.acc[k] * accScale, in.mag[k], dt);
        out[k] = filter.quaternion();
    }
    if (rules.matlabQuirks && (name == "madgwick" || name == "mahony")) {
        for (size_t k = firstMatlabNan(in, rules); k < n; ++k) {
            out[k] = Quat{kNaN, kNaN, kNaN, kNaN};
        }
    }
    return out;
}

}  // namespace rimu::engine::pipeline
