// SPDX-License-Identifier: Apache-2.0
#include "engine/eval/JigEvaluation.hpp"

#include "bench/OrientationFilter.hpp"
#include "engine/Errors.hpp"
#include "engine/eval/ScenarioInputs.hpp"
#include "engine/io/Import.hpp"

#include "rimu/core/fusion/FilterCommon.hpp"
#include "rimu/core/fusion/Madgwick.hpp"
#include "rimu/core/fusion/Mekf.hpp"
#include "rimu/core/fusion/SensorScenario.hpp"
#include "rimu/core/math/AngleMath.hpp"
#include "rimu/core/motion/ReferenceKinematics.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QString>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rimu::engine {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// compare_orientation_v2's static window 200:350 (1-based, inclusive).
constexpr size_t kStaticFirst = 199;
constexpr size_t kStaticLast = 349;

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }
QString q(const std::string& s) { return QString::fromStdString(s); }

/// The dissertation's parameter sets (compare_orientation_v2.m, slow range; reference-method.md §11).
const ParameterSet& dissertationParameters() {
    static const ParameterSet p = {
        {"madgwick.beta", 0.21},
        {"madgwick.copied_c_bug", 0.0},
        {"mahony.kp", 2.63},
        {"mahony.ki", 0.0},
        {"cf.crossover", 0.977},
        {"cf.acc_lpc", 0.2},
        {"cf.mag_lpc", 0.2},
        {"mekf.r_acc", 0.048178218974686},
        {"mekf.r_mag", 0.109923250960862},
        {"mekf.p0_att", 0.005811115831348},
        {"mekf.p0_bias", 0.007798193953625},
        {"mekf.ng", 0.006819123339871},
        {"mekf.ngb", 1.007453221846325e-06},
        {"mekf.faithful", 1.0},
    };
    return p;
}

using pipeline::isDissertationFilter;

std::string windowText(pipeline::SampleWindow w) {
    return tr("samples %1–%2").arg(w.first + 1).arg(w.last + 1).toStdString();
}

}  // namespace

const char* profileName(EvalProfile profile) { return profile == EvalProfile::Default ? "default" : "dissertation"; }

bool profileFromName(const std::string& name, EvalProfile& profile) {
    if (name == "dissertation") {
        profile = EvalProfile::Dissertation;
        return true;
    }
    if (name == "default") {
        profile = EvalProfile::Default;
        return true;
    }
    return false;
}

const char* timeModelName(JigTimeModel model) {
    switch (model) {
        case JigTimeModel::PerCommand:
            return "per-command";
        case JigTimeModel::LinearFit:
            return "linear-fit";
        case JigTimeModel::Ratio2:
            break;
    }
    return "ratio2";
}

bool scenarioFromName(const std::string& name, uint8_t& scenario) {
    if (name == "iv" || name == "inverse-variance") {
        scenario = kInverseVarianceScenario;
        return true;
    }
    if (name.size() == 1 && name[0] >= '1' && name[0] <= '8') {
        scenario = static_cast<uint8_t>(name[0] - '0');
        return true;
    }
    return false;
}

std::string scenarioName(uint8_t scenario) {
    return scenario == kInverseVarianceScenario ? "iv" : std::to_string(scenario);
}

AlignmentPolynomials dissertationAlignmentPolynomials() {
    AlignmentPolynomials a;
    a.yawSetYaw.p = {4.0003483e-05, 6.2042256e-03, 1.2209077e-03, -5.6147219e-02, 9.5370896e-02};
    a.yawSetRoll.p = {-5.0953863e-04, -3.7367674e-03, 7.8090555e-03, 3.3667803e-02, -3.8155458e-03};
    a.yawSetPitch.p = {1.1280978e-03, -1.4323033e-03, -1.8458023e-02, 1.3582468e-02, 4.7064448e-03};
    a.pitchSetYaw.p = {8.9187282e-04, -2.1668362e-03, -1.6723095e-02, 1.4735533e-02, -8.0915697e-02};
    a.pitchSetRoll.p = {-4.2042299e-04, -1.2311378e-03, 4.6622934e-03, 1.0941009e-02, 1.1076790e-02};
    a.pitchSetPitch.p = {-1.3599306e-04, -1.0445434e-04, -1.6700401e-03, 5.0522329e-04, -2.1635359e-03};
    a.source = "reference-hardware.md §3.5 (published values)";
    return a;
}

ProfileFixes ProfileFixes::forProfile(EvalProfile profile) {
    ProfileFixes f;
    if (profile == EvalProfile::Default) {
        f.timeModel = JigTimeModel::PerCommand;
        f.bothLagSigns = f.estimateImuClock = f.excludeInvalid = f.correctedMekf = f.restWindow = f.robustLag =
            f.alignmentFromFileOnly = true;
    }
    return f;
}

const std::vector<std::string>& JigEvaluation::filterNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v{"bno"};
        for (const std::string& n : bench::filterNames()) {
            v.push_back(n);
        }
        return v;
    }();
    return names;
}

void JigEvaluation::fail(const std::string& message) const {
    throw InputError(tr("%1: %2").arg(q(m_path), q(message)).toStdString());
}

JigEvaluation::JigEvaluation(const Recording& recording, const JigEvalOptions& options)
    : m_options(options),
      m_fix(options.fixes ? *options.fixes : ProfileFixes::forProfile(options.profile)),
      m_path(recording.path) {
    if (options.scenario > 8) {
        fail(tr("scenario %1 does not exist (1–8 or iv)").arg(options.scenario).toStdString());
    }
    if (recording.kind != RecordingKind::JigRun || !recording.jig) {
        fail(tr("not a jig run (no jig command list): KTE/RMSE against the jig need one").toStdString());
    }
    if (recording.rateHz > 0.0) {
        m_rateHz = recording.rateHz;
    }
    prepareSensors(recording);
    prepareJig(recording);
}

void JigEvaluation::prepareSensors(const Recording& rec) {
    const size_t n = rec.size();
    const uint8_t scenario = m_options.scenario;
    const pipeline::ScenarioUse use = pipeline::scenarioUse(scenario);
    const std::vector<pipeline::ScenarioStream> used = pipeline::scenarioStreams(rec, scenario);
    if (!m_fix.restWindow && n <= kStaticLast) {
        fail(tr("%1 samples: the dissertation's static window 200:350 needs at least 350").arg(n).toStdString());
    }
    if (n < 2) {
        fail(tr("too few samples to evaluate (%1)").arg(n).toStdString());
    }
    m_valid.assign(n, 1);
    for (const auto& [key, s] : used) {
        if (!s->valid.empty()) {
            for (size_t k = 0; k < n; ++k) {
                m_valid[k] = static_cast<uint8_t>(m_valid[k] & s->valid[k]);
            }
        }
    }

    // The static window: fixed in the dissertation, found from the sensors in the default profile.
    m_rest = pipeline::SampleWindow{kStaticFirst, kStaticLast};
    if (m_fix.restWindow) {
        // The LSM6DS33 is the quieter of the two at rest; the BNO055 magnetometer has no hard-iron offset to hide
        // the rotation (the raw LIS3MDL has).
        const Stream3* g = rec.stream(streams::kLsmGyr) ? rec.stream(streams::kLsmGyr) : rec.stream(streams::kBnoGyr);
        const Stream3* a = rec.stream(streams::kLsmAcc) ? rec.stream(streams::kLsmAcc) : rec.stream(streams::kBnoAcc);
        const Stream3* m = rec.stream(streams::kBnoMag);
        std::optional<pipeline::SampleWindow> w;
        if (g != nullptr && a != nullptr) {
            w = pipeline::detectRestWindow(g->values, a->values, m != nullptr ? m->values : std::vector<Vec3>{},
                                           m_valid, m_rateHz);
        }
        if (w) {
            m_rest = *w;
            m_fixes.push_back(tr("initial orientation q0, gyro bias and static references from the detected rest "
                                 "window (%1) instead of the fixed samples 200–350, and every filter started from "
                                 "the rest orientation instead of hard-coded quaternions")
                                  .arg(q(windowText(m_rest)))
                                  .toStdString());
        } else if (n > kStaticLast) {
            m_notes.push_back(
                tr("no rest window detected: q0 and the static references use samples 200–350").toStdString());
        } else {
            fail(tr("no rest window detected and fewer than 350 samples: no static reference").toStdString());
        }
    }

    // 2. LIS ellipsoid calibration: the file given, or the lab's next to the recording.
    std::optional<MagCalibration> lisCal;
    if (use.lisMag) {
        std::string calPath = m_options.magCalibrationPath;
        if (calPath.empty()) {
            const QDir dir = QFileInfo(q(rec.path)).absoluteDir();
            if (rec.labScaling == LabScaling::JigRun || rec.labScaling == LabScaling::None) {
                for (const char* name : {"LIS_cal_mat.mat", "cal_LIS_cal_mat.csv"}) {
                    if (dir.exists(QLatin1String(name))) {
                        calPath = dir.filePath(QLatin1String(name)).toStdString();
                        break;
                    }
                }
            }
        }
        if (calPath.empty()) {
            fail(tr("scenario %1 uses the LIS3MDL, but no calibration was found (LIS_cal_mat.mat or "
                    "cal_LIS_cal_mat.csv next to the recording); give one with --mag-cal FILE")
                     .arg(q(scenarioName(scenario)))
                     .toStdString());
        }
        lisCal = loadMagCalibration(calPath);
        m_notes.push_back(tr("LIS3MDL calibration: %1").arg(q(calPath)).toStdString());
    }
    // 1, 3, 4: gyro bias and gain, the scenario's combination, the static references.
    m_in = pipeline::combineScenarioSensors(rec, scenario, m_rest, m_valid, lisCal ? &*lisCal : nullptr,
                                            !m_fix.excludeInvalid);
    if (scenario == kInverseVarianceScenario) {
        m_notes.push_back(tr("inverse-variance weights learned over the static window (%1)")
                              .arg(q(windowText(m_rest)))
                              .toStdString());
    }
    if (rec.bnoQuat.size() == n) {
        m_bno = rec.bnoQuat;
        for (size_t k = 0; k < n; ++k) {
            if (m_fix.excludeInvalid && m_valid[k] == 0) {
                const double nan = std::numeric_limits<double>::quiet_NaN();
                m_bno[k] = Quat{nan, nan, nan, nan};
            }
        }
    }
    if (m_fix.excludeInvalid) {
        size_t invalid = 0;
        for (uint8_t v : m_valid) {
            invalid += v == 0 ? 1U : 0U;
        }
        m_fixes.push_back(tr("invalid samples (%1 here) are left out of the filters and, with the samples a lag "
                             "shift leaves empty, out of KTE/RMSE (the dissertation counted them as zero estimates)")
                              .arg(invalid)
                              .toStdString());
    }
    if (m_fix.correctedMekf) {
        m_fixes.push_back(tr("corrected MEKF (C of the current quaternion, S = H·P·Hᵀ + R, gyro bias feedback, "
                             "normalised references)")
                              .toStdString());
    }
}

void JigEvaluation::prepareJig(const Recording& rec) {
    const JigData& jig = *rec.jig;
    const size_t nCmd = jig.commands.size();
    if (nCmd == 0) {
        fail(tr("the jig command list is empty").toStdString());
    }
    if (jig.replyTimes.size() != nCmd + 1) {
        fail(tr("the jig reply times ('t_rec') are missing or incomplete: %1 values for %2 commands, expected one per "
                "command plus 'E'")
                 .arg(jig.replyTimes.size())
                 .arg(nCmd)
                 .toStdString());
    }
    if (nCmd > 0xFFFFU) {
        fail(tr("too many jig commands (%1)").arg(nCmd).toStdString());
    }
    const auto count = static_cast<uint16_t>(nCmd);
    std::vector<double> t;
    std::vector<double> base;
    std::vector<double> top;
    if (!jig.storedTime.empty()) {
        t = jig.storedTime;
        base = jig.storedBase;
        top = jig.storedTop;
    } else {
        const uint32_t m = core::motion::referenceSampleCount<double>(jig.commands.data(), count);
        std::vector<core::motion::ReferenceSample<double>> ref(m);
        core::motion::reconstructReference<double>(jig.commands.data(), count, ref.data(), m);
        t.resize(m);
        base.resize(m);
        top.resize(m);
        for (uint32_t i = 0; i < m; ++i) {
            t[i] = ref[i].time;
            base[i] = ref[i].base;
            top[i] = ref[i].top;
        }
        m_notes.push_back(tr("jig reference reconstructed from the command list (none stored)").toStdString());
    }
    // t_expect = [com_data(1,:), t(end)]
    std::vector<core::motion::ReferenceSample<double>> starts(nCmd);
    core::motion::referenceCommandStarts<double>(jig.commands.data(), count, starts.data(), count);
    std::vector<double> expected(nCmd + 1);
    for (size_t k = 0; k < nCmd; ++k) {
        expected[k] = starts[k].time;
    }
    expected[nCmd] = t.back();
    std::vector<double> tJig;
    switch (m_fix.timeModel) {
        case JigTimeModel::Ratio2:
            tJig = pipeline::dissertationJigTime(t, jig.replyTimes, expected);
            m_notes.push_back(tr("jig time stretched by ratio(2) = %1 (HEAD's effective time scale)")
                                  .arg(pipeline::dissertationTimeRatio(jig.replyTimes, expected), 0, 'f', 6)
                                  .toStdString());
            break;
        case JigTimeModel::PerCommand:
            tJig = pipeline::perCommandJigTime(t, jig.replyTimes, expected);
            m_fixes.push_back(tr("per-command time rescaling from the jig's 'S'/'N'/'E' replies (the dissertation "
                                 "stretched every time by ratio(2) only)")
                                  .toStdString());
            break;
        case JigTimeModel::LinearFit: {
            double rate = 1.0;
            tJig = pipeline::linearFitJigTime(t, jig.replyTimes, expected, &rate);
            m_fixes.push_back(tr("jig time on a clock rate of %1 fitted to all 'S'/'N'/'E' replies (the "
                                 "dissertation stretched every time by ratio(2))")
                                  .arg(rate, 0, 'f', 6)
                                  .toStdString());
            break;
        }
    }
    std::vector<double> imuTime = rec.time;
    if (m_fix.estimateImuClock) {
        const std::vector<double> jigRate = pipeline::jigRateMagnitude(t, base, top);
        std::vector<double> gyroRate(m_in.gyrDps.size());
        for (size_t k = 0; k < gyroRate.size(); ++k) {
            gyroRate[k] = (m_in.gyrDps[k] - m_in.bwDps).norm();
        }
        constexpr double lo = 0.99;
        constexpr double hi = 1.01;
        const pipeline::ClockEstimate clock = pipeline::estimateClockScale(tJig, jigRate, rec.time, gyroRate, lo, hi);
        if (clock.scale - lo < 1e-4 || hi - clock.scale < 1e-4 || !(clock.peak > 0.0)) {
            // Nothing to lock on (e.g. long constant-speed phases): the stamps are used as they are.
            m_notes.push_back(tr("IMU sample clock not estimated (no clear optimum within ±1 %); IMU times used as "
                                 "stamped")
                                  .toStdString());
        } else {
            m_clockScale = clock.scale;
            for (double& x : imuTime) {
                x *= clock.scale;
            }
            m_fixes.push_back(tr("IMU sample clock estimated from |ω| of the gyroscope against the jig: IMU time × "
                                 "%1 (the dissertation took exactly 100 Hz)")
                                  .arg(clock.scale, 0, 'f', 5)
                                  .toStdString());
        }
    }
    for (size_t i = 0; i < t.size(); ++i) {
        base[i] = core::wrapTo180(base[i]);
        top[i] = core::wrapTo180(top[i]);
    }
    const std::vector<size_t> idx = pipeline::nearestIndices(tJig, imuTime);
    m_jigEuler.resize(idx.size());
    for (size_t k = 0; k < idx.size(); ++k) {
        m_jigEuler[k] = pipeline::jigEuler(base[idx[k]], top[idx[k]]);
    }

    // Alignment polynomials.
    std::string alignPath = m_options.alignmentPath;
    if (alignPath.empty()) {
        const QDir dir = QFileInfo(q(rec.path)).absoluteDir();
        if (dir.exists(QStringLiteral("alignment_polynomials.csv"))) {
            alignPath = dir.filePath(QStringLiteral("alignment_polynomials.csv")).toStdString();
        }
    }
    if (!alignPath.empty()) {
        m_alignment = loadAlignmentPolynomials(alignPath);
        m_hasAlignment = true;
        const Poly4* sets[] = {&m_alignment.yawSetYaw,   &m_alignment.yawSetRoll,   &m_alignment.yawSetPitch,
                               &m_alignment.pitchSetYaw, &m_alignment.pitchSetRoll, &m_alignment.pitchSetPitch};
        const bool offsetOnly =
            m_alignment.constantOffset && std::all_of(std::begin(sets), std::end(sets), [](const Poly4* p) {
                return std::all_of(p->p.begin(), p->p.end(), [](double c) { return c == 0.0; });
            });
        if (!offsetOnly) {
            m_notes.push_back(tr("alignment polynomials: %1").arg(q(alignPath)).toStdString());
        }
        if (m_alignment.constantOffset) {
            m_offsetInverse = m_alignment.constantOffset->conjugate();
            m_notes.push_back(tr("constant IMU-to-jig offset of %1 (%2°) removed from every estimate")
                                  .arg(q(alignPath))
                                  .arg(m_alignment.constantOffset->angle() * 180.0 / kPi, 0, 'f', 3)
                                  .toStdString());
        }
    } else if (!m_fix.alignmentFromFileOnly) {
        m_alignment = dissertationAlignmentPolynomials();
        m_hasAlignment = true;
        m_notes.push_back(tr("alignment polynomials: the published values of reference-hardware.md §3.5 (no "
                             "alignment_polynomials.csv found)")
                              .toStdString());
    } else {
        m_fixes.push_back(
            tr("no alignment polynomials applied (none given; the dissertation used its own fits)").toStdString());
    }

    if (m_fix.robustLag) {
        // invalid samples are NaN in the estimates the lag search sees
        m_circularLag.emplace(m_jigEuler, static_cast<int>(std::lround(m_fix.maxLagSeconds * m_rateHz)),
                              m_fix.excludeInvalid ? m_valid : std::vector<uint8_t>{});
    } else {
        std::vector<double> yaw(m_jigEuler.size());
        for (size_t k = 0; k < yaw.size(); ++k) {
            yaw[k] = m_jigEuler[k].x;
        }
        m_yawCorrelator.emplace(yaw);
    }
    if (m_fix.robustLag) {
        m_fixes.push_back(tr("lag from the normalised circular cross-correlation of yaw and pitch within ±%1 s (the "
                             "dissertation's xcorr of the raw wrapped yaw picks wrong peaks on periodic profiles and "
                             "fails when the yaw never moves)")
                              .arg(m_fix.maxLagSeconds)
                              .toStdString());
    }
    if (m_fix.bothLagSigns) {
        m_fixes.push_back(
            tr("lag applied whatever its sign (the dissertation applied negative lags only)").toStdString());
    } else {
        m_notes.push_back(
            tr("lag from the cross-correlation of the raw yaw; applied only when negative").toStdString());
    }
    m_notes.push_back(tr("static window: %1").arg(q(windowText(m_rest))).toStdString());
}

ParameterSet JigEvaluation::defaultParameters(const std::string& filter) const {
    if (filter == "bno") {
        return {};
    }
    auto f = bench::createFilter(filter);
    if (!f) {
        fail(tr("unknown filter '%1'").arg(q(filter)).toStdString());
    }
    ParameterSet p;
    const ParameterSet& diss = dissertationParameters();
    for (const bench::ParameterInfo& info : f->parameters()) {
        const auto it = diss.find(info.name);
        p[info.name] = it != diss.end() ? it->second : info.defaultValue;
    }
    if (filter == "mekf") {
        p["mekf.faithful"] = m_fix.correctedMekf ? 0.0 : 1.0;
    }
    return p;
}

Quat JigEvaluation::initialQuaternion(const std::string& filter, core::EarthFrame frame) const {
    if (!m_fix.restWindow) {
        // reference-hardware.md §3.4, in the NWU-like frame of these filters
        if (filter == "madgwick") {
            return Quat{-0.8009, 0.0005, -0.0177, 0.5985};
        }
        if (filter == "mahony") {
            return Quat{-0.8059, -0.0012, -0.0189, 0.5918};
        }
        if (filter == "cf") {
            return Quat{-0.8010, 0.0010, -0.0172, 0.5984};
        }
    }
    const Quat nwu = core::fusion::initialQuaternionFromAccMag(m_in.fn, m_in.mn);
    return core::fusion::frameChange<double>(core::EarthFrame::Nwu, frame) * nwu;
}

pipeline::FilterRunRules JigEvaluation::runRules() const {
    pipeline::FilterRunRules r;
    r.rateHz = m_rateHz;
    r.matlabQuirks = !m_fix.excludeInvalid;
    return r;
}

std::vector<Quat> JigEvaluation::runFilter(const std::string& filter, const ParameterSet& params) const {
    if (filter == "bno") {
        if (m_bno.empty()) {
            fail(tr("no BNO055 quaternion ('Q') in the recording").toStdString());
        }
        return m_bno;
    }
    if (filter == "mekf") {
        // The rest orientation is the identity in the reference frame of the static means.
        const Quat qInit = m_fix.restWindow ? Quat::identity() : Quat{-1.0, -0.0002, 0.0001, 0.0020};
        return pipeline::runMekf(m_in, m_valid, params, qInit, runRules());
    }
    auto f = bench::createFilter(filter);
    for (const auto& [name, value] : params) {
        if (!f->setParameter(name, value)) {
            fail(tr("parameter %1 = %2 is out of range").arg(q(name)).arg(value).toStdString());
        }
    }
    f->reset(initialQuaternion(filter, f->frame()));
    return pipeline::runRegistryFilter(*f, filter, m_in, m_valid, runRules());
}

FilterEvaluation JigEvaluation::score(const std::vector<Quat>& qs, bool isBno, bool keepErrors) const {
    const size_t n = size();
    if (qs.size() != n) {
        fail(tr("an orientation series of %1 samples for a recording of %2").arg(qs.size()).arg(n).toStdString());
    }
    // A constant offset turns the IMU's orientation into the top plate's: q ⊗ q_off⁻¹ (calib/Alignment.hpp).
    std::vector<Quat> plate;
    if (m_offsetInverse) {
        plate.reserve(n);
        for (const Quat& x : qs) {
            plate.push_back(x * *m_offsetInverse);
        }
    }
    const std::vector<Quat>& est = m_offsetInverse ? plate : qs;
    const Quat q0 = pipeline::restAverage(est, m_rest.first, m_rest.last);
    std::vector<Vec3> e = pipeline::relativeEuler(est, q0, isBno);
    if (m_hasAlignment) {
        pipeline::applyAlignment(e, m_jigEuler, m_alignment);
    }
    FilterEvaluation r;
    if (m_fix.robustLag) {
        std::vector<Vec3> forLag = e;
        if (m_fix.excludeInvalid) {
            const double nan = std::numeric_limits<double>::quiet_NaN();
            for (size_t k = 0; k < n; ++k) {
                if (m_valid[k] == 0) {
                    forLag[k] = Vec3{nan, nan, nan};
                }
            }
        }
        r.lag = m_circularLag->lag(forLag);
    }
    // jigTimeAlign: NaN → 0 before the xcorr and the shift
    for (Vec3& v : e) {
        for (uint8_t a = 0; a < 3; ++a) {
            if (std::isnan(v[a])) {
                v[a] = 0.0;
            }
        }
    }
    if (!m_fix.robustLag) {
        std::vector<double> x(n);
        for (size_t k = 0; k < n; ++k) {
            x[k] = e[k].x;
        }
        r.lag = m_yawCorrelator->firstMaxLag(x);  // xcorr(e(:,1), e_jig(:,1)), first maximum
    }
    r.lagApplied = m_fix.bothLagSigns ? r.lag != 0 : r.lag < 0;
    std::vector<uint8_t> filled(n, 1);
    if (r.lagApplied) {
        e = pipeline::shiftByLag(e, r.lag, &filled);
    }
    std::vector<Vec3> err = pipeline::angleErrorsDeg(m_jigEuler, e);
    std::vector<uint8_t> counted;
    if (m_fix.excludeInvalid) {
        counted.assign(n, 0);
        const int lag = r.lagApplied ? r.lag : 0;
        for (size_t k = 0; k < n; ++k) {
            const auto src = static_cast<std::ptrdiff_t>(k) + lag;
            counted[k] = static_cast<uint8_t>(filled[k] != 0 && src >= 0 && src < static_cast<std::ptrdiff_t>(n) &&
                                              m_valid[static_cast<size_t>(src)] != 0);
        }
    }
    r.metrics = pipeline::axisMetrics(err, counted);
    if (keepErrors) {
        r.errorsDeg = std::move(err);
        r.counted = counted.empty() ? std::vector<uint8_t>(n, 1) : std::move(counted);
    }
    return r;
}

FilterEvaluation JigEvaluation::evaluate(const std::string& filter, const ParameterSet& overrides,
                                         bool keepErrors) const {
    const std::vector<std::string>& names = filterNames();
    if (std::find(names.begin(), names.end(), filter) == names.end()) {
        fail(tr("unknown filter '%1'").arg(q(filter)).toStdString());
    }
    ParameterSet params = defaultParameters(filter);
    for (const auto& [name, value] : overrides) {
        if (params.find(name) == params.end()) {
            fail(tr("filter '%1' has no parameter '%2'").arg(q(filter), q(name)).toStdString());
        }
        params[name] = value;
    }
    if (filter != "bno" && filter != "mekf") {
        // range check through the registry before the run
        auto f = bench::createFilter(filter);
        for (const auto& [name, value] : params) {
            if (!f->setParameter(name, value)) {
                fail(tr("parameter %1 = %2 is out of range").arg(q(name)).arg(value).toStdString());
            }
        }
    } else if (filter == "mekf") {
        auto f = bench::createFilter("mekf");
        for (const auto& [name, value] : params) {
            if (!f->setParameter(name, value)) {
                fail(tr("parameter %1 = %2 is out of range").arg(q(name)).arg(value).toStdString());
            }
        }
    }
    FilterEvaluation r = score(runFilter(filter, params), filter == "bno", keepErrors);
    r.filter = filter;
    r.params = std::move(params);
    return r;
}

}  // namespace rimu::engine
