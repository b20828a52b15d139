// SPDX-License-Identifier: Apache-2.0
#include "engine/eval/StaticAnalyses.hpp"

#include "bench/OrientationFilter.hpp"
#include "engine/Errors.hpp"
#include "engine/ParallelFor.hpp"
#include "engine/eval/ScenarioInputs.hpp"
#include "engine/io/Import.hpp"

#include "rimu/core/fusion/FilterCommon.hpp"
#include "rimu/core/fusion/Madgwick.hpp"
#include "rimu/core/fusion/Mekf.hpp"
#include "rimu/core/fusion/SensorScenario.hpp"
#include "rimu/core/math/AngleMath.hpp"
#include "rimu/core/metrics/ErrorMetrics.hpp"
#include "rimu/core/metrics/MovingWindow.hpp"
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
constexpr double kDeg = 180.0 / kPi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// codeCompare_v2.m hard-codes Mahony's Kp in the call (its `Kp` variable, 1.720 for the mid range, is unused).
constexpr double kHardCodedMahonyKp = 2.630;
/// Samples 1-based 100:400 (bias, bw, fn, mn) and 500:700 (q0) of codeCompare_v2.m, 0-based.
constexpr pipeline::SampleWindow kDissertationBias{99, 399};
constexpr pipeline::SampleWindow kDissertationQ0{499, 699};

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }
QString q(const std::string& s) { return QString::fromStdString(s); }

[[noreturn]] void failFile(const std::string& path, const QString& message) {
    throw InputError(tr("%1: %2").arg(q(path), message).toStdString());
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string windowText(pipeline::SampleWindow w, double rateHz) {
    return tr("samples %1–%2 (%3–%4 s)")
        .arg(w.first + 1)
        .arg(w.last + 1)
        .arg(static_cast<double>(w.first) / rateHz, 0, 'f', 2)
        .arg(static_cast<double>(w.last + 1) / rateHz, 0, 'f', 2)
        .toStdString();
}

using pipeline::isDissertationFilter;

/// First index with time[i] ≥ t.
size_t indexAtOrAfter(const std::vector<double>& time, double t) {
    return static_cast<size_t>(std::lower_bound(time.begin(), time.end(), t) - time.begin());
}

/// Evenly spaced indices 0, s, 2s, … with at most `points` entries.
std::vector<size_t> displayIndices(size_t n, size_t points) {
    std::vector<size_t> idx;
    if (n == 0) {
        return idx;
    }
    const size_t stride = std::max<size_t>(1, (n + std::max<size_t>(points, 1) - 1) / std::max<size_t>(points, 1));
    for (size_t k = 0; k < n; k += stride) {
        idx.push_back(k);
    }
    return idx;
}

/// Runs task(i) for i < count, in parallel unless the series are so long that the filters' outputs would not fit in
/// memory side by side (a 16 h run holds ≈ 0.7 GB per filter while it is analysed).
/// Samples above which a series is "long": its filters are analysed one after the other (see forEachFilter).
constexpr size_t kLongSeries = 2000000;

template <typename Task>
void forEachFilter(size_t count, size_t samples, Task task) {
    if (samples > kLongSeries) {
        for (size_t i = 0; i < count; ++i) {
            task(i);
        }
    } else {
        parallelFor(count, task);
    }
}

/// Pearson correlation over the samples where both are finite; NaN when either is flat or fewer than 2 pairs.
double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    double sa = 0.0;
    double sb = 0.0;
    size_t m = 0;
    for (size_t k = 0; k < a.size() && k < b.size(); ++k) {
        if (std::isfinite(a[k]) && std::isfinite(b[k])) {
            sa += a[k];
            sb += b[k];
            ++m;
        }
    }
    if (m < 2) {
        return kNaN;
    }
    const double ma = sa / static_cast<double>(m);
    const double mb = sb / static_cast<double>(m);
    double cab = 0.0;
    double caa = 0.0;
    double cbb = 0.0;
    for (size_t k = 0; k < a.size() && k < b.size(); ++k) {
        if (std::isfinite(a[k]) && std::isfinite(b[k])) {
            cab += (a[k] - ma) * (b[k] - mb);
            caa += (a[k] - ma) * (a[k] - ma);
            cbb += (b[k] - mb) * (b[k] - mb);
        }
    }
    // A series constant up to rounding (e.g. the roll of a pure yaw rotation, ~1e-15°) has no trend to correlate.
    constexpr double kFlat = 1e-9;
    const double n = static_cast<double>(m);
    if (!(std::sqrt(caa / n) > kFlat) || !(std::sqrt(cbb / n) > kFlat)) {
        return kNaN;
    }
    return cab / std::sqrt(caa * cbb);
}

/// Long-window trend of a series mapped back to its samples: movmedian over the finite samples (compacted), NaN at
/// the others.
std::vector<double> compactedMedian(const std::vector<double>& x, size_t window, std::vector<double>* residual) {
    std::vector<size_t> idx;
    idx.reserve(x.size());
    for (size_t k = 0; k < x.size(); ++k) {
        if (std::isfinite(x[k])) {
            idx.push_back(k);
        }
    }
    std::vector<double> xc(idx.size());
    for (size_t j = 0; j < idx.size(); ++j) {
        xc[j] = x[idx[j]];
    }
    std::vector<double> med = movingMedianShrink(xc, window);
    if (residual != nullptr) {
        residual->resize(idx.size());
        for (size_t j = 0; j < idx.size(); ++j) {
            (*residual)[j] = xc[j] - med[j];
        }
    }
    std::vector<double> out(x.size(), kNaN);
    for (size_t j = 0; j < idx.size(); ++j) {
        out[idx[j]] = med[j];
    }
    return out;
}

double variance(const std::vector<double>& v) {
    if (v.empty() || v.size() > std::numeric_limits<uint32_t>::max()) {
        return kNaN;
    }
    return core::metrics::errorStats(v.data(), static_cast<uint32_t>(v.size())).variance;
}

/// Mean of the finite x[w].
double finiteMean(const std::vector<double>& x, pipeline::SampleWindow w) {
    double s = 0.0;
    size_t m = 0;
    for (size_t k = w.first; k <= w.last && k < x.size(); ++k) {
        if (std::isfinite(x[k])) {
            s += x[k];
            ++m;
        }
    }
    return m > 0 ? s / static_cast<double>(m) : kNaN;
}

double axis(const Vec3& v, size_t a) { return a == 0 ? v.x : (a == 1 ? v.y : v.z); }
void setAxis(Vec3& v, size_t a, double value) {
    if (a == 0) {
        v.x = value;
    } else if (a == 1) {
        v.y = value;
    } else {
        v.z = value;
    }
}

/// Counted part of a step [startS, endS): the last `count` s before the guard, at least `settle` s after the start.
std::optional<StaticStep> countedStep(double startS, double endS, double nominalDeg, const std::vector<double>& time,
                                      const StaticTestParams& p) {
    if (!(endS - startS >= p.minStepSeconds)) {
        return std::nullopt;
    }
    const double b = endS - p.guardSeconds;
    const double a = std::max(startS + p.settleSeconds, b - p.countSeconds);
    if (!(b > a)) {
        return std::nullopt;
    }
    const size_t first = indexAtOrAfter(time, a);
    const size_t end = indexAtOrAfter(time, b);
    if (first >= end || first >= time.size()) {
        return std::nullopt;
    }
    StaticStep s;
    s.nominalDeg = nominalDeg;
    s.first = first;
    s.last = end - 1;
    s.startSeconds = time[s.first];
    s.endSeconds = time[s.last];
    return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Parameter sets

const char* parameterSetName(DissertationParameterSet set) {
    return set == DissertationParameterSet::Slow ? "slow" : "mid";
}

bool parameterSetFromName(const std::string& name, DissertationParameterSet& set) {
    if (name == "slow") {
        set = DissertationParameterSet::Slow;
        return true;
    }
    if (name == "mid") {
        set = DissertationParameterSet::Mid;
        return true;
    }
    return false;
}

ParameterSet dissertationParameterSet(DissertationParameterSet set, const std::string& filter) {
    if (filter == "bno") {
        return {};
    }
    const auto f = bench::createFilter(filter);
    if (!f) {
        throw InputError(tr("unknown filter '%1'").arg(q(filter)).toStdString());
    }
    const bool slow = set == DissertationParameterSet::Slow;
    // codeCompare_v2.m: the slow-range block (commented there) and the mid-range block (active).
    const ParameterSet values = {
        {"madgwick.beta", slow ? 0.210 : 0.100},
        {"madgwick.copied_c_bug", 0.0},
        {"mahony.kp", slow ? 2.630 : 1.720},
        {"mahony.ki", 0.0},
        {"cf.crossover", slow ? 0.977 : 0.987},
        {"cf.acc_lpc", 0.5},
        {"cf.mag_lpc", 0.5},
        {"mekf.r_acc", slow ? 0.048178218974686 : 0.0586601347080640},
        {"mekf.r_mag", slow ? 0.109923250960862 : 0.757093853961796},
        {"mekf.p0_att", slow ? 0.005811115831348 : 0.00517511309968247},
        {"mekf.p0_bias", slow ? 0.007798193953625 : 0.00946844040862660},
        {"mekf.ng", slow ? 0.006819123339871 : 0.000956036619570417},
        {"mekf.ngb", slow ? 1.007453221846325e-06 : 1.27615921715542e-06},
        {"mekf.faithful", 1.0},
    };
    ParameterSet p;
    for (const bench::ParameterInfo& info : f->parameters()) {
        const auto it = values.find(info.name);
        p[info.name] = it != values.end() ? it->second : info.defaultValue;
    }
    return p;
}

// ---------------------------------------------------------------------------------------------------------------
// StaticFilterRun

void StaticFilterRun::fail(const std::string& message) const { failFile(m_path, q(message)); }

StaticFilterRun::StaticFilterRun(const Recording& recording, const StaticAnalysisOptions& options, StaticScript script)
    : m_options(options), m_script(script), m_path(recording.path) {
    if (recording.rateHz > 0.0) {
        m_rateHz = recording.rateHz;
    }
    const std::vector<std::string>& known = JigEvaluation::filterNames();
    m_filters = options.filters.empty() ? known : options.filters;
    for (const std::string& f : m_filters) {
        if (std::find(known.begin(), known.end(), f) == known.end()) {
            fail(tr("unknown filter '%1'").arg(q(f)).toStdString());
        }
    }
    for (const auto& [name, value] : options.overrides) {
        const std::string prefix = name.substr(0, name.find('.'));
        if (std::find(m_filters.begin(), m_filters.end(), prefix) == m_filters.end()) {
            fail(tr("parameter %1: no filter '%2' among those run").arg(q(name), q(prefix)).toStdString());
        }
        const ParameterSet defaults = dissertationParameterSet(DissertationParameterSet::Mid, prefix);
        if (defaults.find(name) == defaults.end()) {
            fail(tr("filter '%1' has no parameter '%2'").arg(q(prefix), q(name)).toStdString());
        }
    }
    prepare(recording);
}

void StaticFilterRun::prepare(const Recording& rec) {
    const size_t n = rec.size();
    const uint8_t scenario = m_options.scenario;
    const bool diss = m_options.profile == EvalProfile::Dissertation;
    if (scenario > 8) {
        fail(tr("scenario %1 does not exist (1–8 or iv)").arg(scenario).toStdString());
    }
    if (n < 2) {
        fail(tr("too few samples to analyse (%1)").arg(n).toStdString());
    }
    m_time = rec.time;
    const pipeline::ScenarioUse use = pipeline::scenarioUse(scenario);
    const std::vector<pipeline::ScenarioStream> used = pipeline::scenarioStreams(rec, scenario);
    m_valid.assign(n, 1);
    for (const auto& [key, s] : used) {
        for (size_t k = 0; k < n; ++k) {
            const bool ok = (s->valid.empty() || s->valid[k] != 0) && finite(s->values[k]);
            m_valid[k] = static_cast<uint8_t>(m_valid[k] != 0 && ok);
        }
    }

    // Windows: codeCompare_v2's fixed samples, or the start of the first detected rest.
    if (diss) {
        if (n <= kDissertationQ0.last) {
            fail(tr("%1 samples: the dissertation's windows 100:400 (bias) and 500:700 (q0) need at least 700")
                     .arg(n)
                     .toStdString());
        }
        m_bias = kDissertationBias;
        m_q0 = kDissertationQ0;
        m_notes.push_back(tr("gyro bias and static references over %1, q0 over %2 (codeCompare_v2.m)")
                              .arg(q(windowText(m_bias, m_rateHz)), q(windowText(m_q0, m_rateHz)))
                              .toStdString());
    } else {
        const Stream3* g = rec.stream(streams::kLsmGyr) ? rec.stream(streams::kLsmGyr) : rec.stream(streams::kBnoGyr);
        const Stream3* a = rec.stream(streams::kLsmAcc) ? rec.stream(streams::kLsmAcc) : rec.stream(streams::kBnoAcc);
        const Stream3* m = rec.stream(streams::kBnoMag) ? rec.stream(streams::kBnoMag) : rec.stream(streams::kLisMag);
        std::optional<pipeline::SampleWindow> w;
        if (g != nullptr && a != nullptr) {
            w = pipeline::detectRestWindow(g->values, a->values, m != nullptr ? m->values : std::vector<Vec3>{},
                                           m_valid, m_rateHz);
        }
        if (!w) {
            fail(
                tr("no rest window found (the board must rest for at least 1 s after the first second)").toStdString());
        }
        // The detector takes the typical steady gyro mean for the bias, so a board turning at a constant rate can
        // pass for one at rest; the BNO055 delivers bias-compensated rates (≈ 0 ± 0.02 °/s at rest) to rule it out.
        if (const Stream3* bg = rec.stream(streams::kBnoGyr); bg != nullptr) {
            const Vec3 rate = pipeline::windowMean(bg->values, *w);
            if (rate.norm() > 1.0) {
                fail(tr("no rest window found: the steadiest part (%1) turns at %2 °/s by the BNO055 gyroscope")
                         .arg(q(windowText(*w, m_rateHz)))
                         .arg(rate.norm(), 0, 'f', 2)
                         .toStdString());
            }
        }
        const auto cap = static_cast<size_t>(std::max(1.0, std::round(m_options.restSeconds * m_rateHz)));
        w->last = std::min(w->last, w->first + cap - 1);
        m_bias = m_q0 = *w;
        m_notes.push_back(tr("gyro bias, static references and q0 over the first %1 s of the detected rest: %2")
                              .arg(m_options.restSeconds)
                              .arg(q(windowText(m_bias, m_rateHz)))
                              .toStdString());
    }

    // A NaN in the bias window would spread through the bias into every sample.
    for (const auto& [key, s] : used) {
        for (size_t k = m_bias.first; k <= m_bias.last; ++k) {
            if (!finite(s->values[k])) {
                fail(tr("non-finite %1 value at sample %2, inside the bias window %3")
                         .arg(q(key))
                         .arg(k + 1)
                         .arg(q(windowText(m_bias, m_rateHz)))
                         .toStdString());
            }
        }
    }

    // 2. LIS ellipsoid calibration: given, or the lab's next to the recording.
    std::optional<MagCalibration> lisCal;
    if (use.lisMag) {
        std::string calPath = m_options.magCalibrationPath;
        if (calPath.empty() && !m_options.magCalibration) {
            const QDir dir = QFileInfo(q(rec.path)).absoluteDir();
            const std::vector<const char*> names =
                rec.labScaling == LabScaling::AquireBno4
                    ? std::vector<const char*>{"Open_space_cal_mat.mat"}
                    : std::vector<const char*>{"LIS_cal_mat.mat", "cal_LIS_cal_mat.csv"};
            for (const char* name : names) {
                if (dir.exists(QLatin1String(name))) {
                    calPath = dir.filePath(QLatin1String(name)).toStdString();
                    break;
                }
            }
            if (calPath.empty()) {
                fail(tr("scenario %1 uses the LIS3MDL, but no calibration was found (%2 next to the recording); give "
                        "one with --mag-cal FILE")
                         .arg(q(scenarioName(scenario)), rec.labScaling == LabScaling::AquireBno4
                                                             ? QStringLiteral("Open_space_cal_mat.mat")
                                                             : QStringLiteral("LIS_cal_mat.mat"))
                         .toStdString());
            }
        }
        lisCal = calPath.empty() ? *m_options.magCalibration : loadMagCalibration(calPath);
        m_notes.push_back(tr("LIS3MDL calibration: %1")
                              .arg(calPath.empty() ? q(lisCal->source.empty() ? "given" : lisCal->source) : q(calPath))
                              .toStdString());
    }
    // 1, 3: gyro bias and gain, the scenario's combination (literal averages as codeCompare_v2.m in the
    // dissertation profile).
    m_in = pipeline::combineScenarioSensors(rec, scenario, m_bias, m_valid, lisCal ? &*lisCal : nullptr, diss);
    for (size_t k = 0; k < n; ++k) {
        const bool ok =
            finite(m_in.gyrDps[k]) && !core::fusion::isMissing(m_in.acc[k]) && !core::fusion::isMissing(m_in.mag[k]);
        m_valid[k] = static_cast<uint8_t>(m_valid[k] != 0 && ok);
    }
    // 4. Static references: bw (°/s), fn and mn (not normalised).
    for (size_t k = m_bias.first; k <= m_bias.last; ++k) {
        if (!finite(m_in.gyrDps[k]) || !finite(m_in.acc[k]) || !finite(m_in.mag[k])) {
            fail(tr("non-finite sensor values at sample %1, inside the bias window %2")
                     .arg(k + 1)
                     .arg(q(windowText(m_bias, m_rateHz)))
                     .toStdString());
        }
    }
    if (rec.bnoQuat.size() == n) {
        m_bno = rec.bnoQuat;
        if (!diss) {
            for (size_t k = 0; k < n; ++k) {
                if (m_valid[k] == 0) {
                    m_bno[k] = Quat{kNaN, kNaN, kNaN, kNaN};
                }
            }
        }
    }
    size_t invalid = 0;
    for (uint8_t v : m_valid) {
        invalid += v == 0 ? 1U : 0U;
    }
    if (invalid > 0) {
        m_notes.push_back((diss ? tr("%1 invalid or non-finite samples fed to the filters as recorded (the "
                                     "dissertation's scripts do)")
                                : tr("%1 invalid or non-finite samples left out of the filters and the statistics"))
                              .arg(invalid)
                              .toStdString());
    }
    if (!diss) {
        m_notes.push_back(tr("every filter started from the rest orientation; corrected MEKF").toStdString());
    }
    if (m_bno.empty() && m_options.filters.empty()) {
        m_filters.erase(std::remove(m_filters.begin(), m_filters.end(), std::string("bno")), m_filters.end());
        m_notes.push_back(tr("no BNO055 quaternion in the recording: bno left out").toStdString());
    }
}

ParameterSet StaticFilterRun::parameters(const std::string& filter, DissertationParameterSet set) const {
    ParameterSet p = dissertationParameterSet(set, filter);
    const bool diss = m_options.profile == EvalProfile::Dissertation;
    if (filter == "mahony" && diss) {
        p["mahony.kp"] = kHardCodedMahonyKp;
    }
    if (filter == "mekf") {
        p["mekf.faithful"] = diss ? 1.0 : 0.0;
    }
    const std::string prefix = filter + ".";
    for (const auto& [name, value] : m_options.overrides) {
        if (name.compare(0, prefix.size(), prefix) == 0) {
            p[name] = value;
        }
    }
    return p;
}

Quat StaticFilterRun::initialQuaternion(const std::string& filter, core::EarthFrame frame) const {
    if (m_options.profile == EvalProfile::Dissertation) {
        // reference-hardware.md §3.4 and codeCompare_v2.m's mag-test block, in the frame of these filters
        if (m_script == StaticScript::QuasiStatic) {
            if (filter == "madgwick" || filter == "mahony") {
                return Quat{-0.7887, -0.0261, -0.0199, 0.6139};
            }
            if (filter == "cf") {
                return Quat{-0.7874, -0.0259, -0.0198, 0.6155};
            }
        } else {
            if (filter == "madgwick") {
                return Quat{0.648534959592992, -0.007766459751053, 6.502279072075808e-04, 0.761141240600150};
            }
            if (filter == "mahony") {
                return Quat{-0.648283594023949, 0.007721679923759, -4.512090276622195e-04, -0.761359427942524};
            }
            if (filter == "cf") {
                return Quat{-0.647375632753986, 0.007845585464126, -4.591949391835755e-04, -0.762130273884649};
            }
        }
    }
    const Quat nwu = core::fusion::initialQuaternionFromAccMag(m_in.fn, m_in.mn);
    return core::fusion::frameChange<double>(core::EarthFrame::Nwu, frame) * nwu;
}

pipeline::FilterRunRules StaticFilterRun::runRules() const {
    pipeline::FilterRunRules r;
    r.rateHz = m_rateHz;
    r.matlabQuirks = m_options.profile == EvalProfile::Dissertation;
    r.nanGyroStartsMatlabNan = true;
    return r;
}

std::vector<Quat> StaticFilterRun::run(const std::string& filter, const ParameterSet& params) const {
    if (filter == "bno") {
        if (m_bno.empty()) {
            fail(tr("no BNO055 quaternion ('Q') in the recording").toStdString());
        }
        return m_bno;
    }
    if (filter == "mekf") {
        const auto f = bench::createFilter("mekf");
        for (const auto& [name, value] : params) {
            if (!f->setParameter(name, value)) {
                fail(tr("parameter %1 = %2 is out of range").arg(q(name)).arg(value).toStdString());
            }
        }
        // Gyro_lib_quat(..., [1 0 0 0]): the rest orientation is the identity in both profiles.
        return pipeline::runMekf(m_in, m_valid, params, Quat::identity(), runRules());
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

Quat StaticFilterRun::initialOrientation(const std::vector<Quat>& qs) const {
    return pipeline::restAverage(qs, m_q0.first, m_q0.last);
}

std::vector<Vec3> StaticFilterRun::eulerDeg(const std::vector<Quat>& qs, bool isBno) const {
    std::vector<Vec3> e = pipeline::relativeEuler(qs, initialOrientation(qs), isBno);
    const bool diss = m_options.profile == EvalProfile::Dissertation;
    for (size_t k = 0; k < e.size(); ++k) {
        e[k] = !diss && k < m_valid.size() && m_valid[k] == 0 ? Vec3{kNaN, kNaN, kNaN} : e[k] * kDeg;
    }
    return e;
}

std::vector<double> StaticFilterRun::rotationAngleDeg(const std::vector<Quat>& qs) const {
    const Quat q0c = initialOrientation(qs).conjugate();
    const bool diss = m_options.profile == EvalProfile::Dissertation;
    std::vector<double> out(qs.size(), kNaN);
    for (size_t k = 0; k < qs.size(); ++k) {
        if (!qs[k].allFinite() || !(qs[k].squaredNorm() > 0.0) || (!diss && m_valid[k] == 0)) {
            continue;
        }
        const Quat r = q0c * qs[k];
        const double w = std::min(1.0, std::fabs(r.w) / r.norm());
        out[k] = 2.0 * std::acos(w) * kDeg;
    }
    return out;
}

// ---------------------------------------------------------------------------------------------------------------
// Quasi-static test

std::vector<StaticStep> dissertationStaticSteps(double rateHz) {
    struct Window {
        double a, b, deg;
    };
    static constexpr Window kWindows[] = {{10, 30, 0},     {50, 70, -10},   {90, 110, -20},  {125, 145, -30},
                                          {170, 190, -40}, {210, 230, -50}, {250, 270, -60}, {295, 315, -70},
                                          {335, 355, -80}, {379, 399, -90}};
    std::vector<StaticStep> out;
    for (const Window& w : kWindows) {
        // ref(a*fs:b*fs): 1-based samples a·fs … b·fs
        StaticStep s;
        s.nominalDeg = w.deg;
        s.first = static_cast<size_t>(std::lround(w.a * rateHz)) - 1;
        s.last = static_cast<size_t>(std::lround(w.b * rateHz)) - 1;
        s.startSeconds = static_cast<double>(s.first) / rateHz;
        s.endSeconds = static_cast<double>(s.last) / rateHz;
        out.push_back(s);
    }
    return out;
}

std::vector<StaticStep> staticStepsFromCommands(const JigData& jig, const std::vector<double>& time,
                                                const StaticTestParams& params, std::vector<std::string>* notes) {
    const size_t nCmd = jig.commands.size();
    if (nCmd == 0) {
        throw InputError(tr("the jig command list is empty: no steps").toStdString());
    }
    if (nCmd > 0xFFFFU) {
        throw InputError(tr("too many jig commands (%1)").arg(nCmd).toStdString());
    }
    if (time.empty()) {
        throw InputError(tr("no IMU samples").toStdString());
    }
    const auto count = static_cast<uint16_t>(nCmd);
    std::vector<core::motion::ReferenceSample<double>> starts(nCmd);
    core::motion::referenceCommandStarts<double>(jig.commands.data(), count, starts.data(), count);
    const uint32_t m = core::motion::referenceSampleCount<double>(jig.commands.data(), count);
    std::vector<core::motion::ReferenceSample<double>> ref(m);
    core::motion::reconstructReference<double>(jig.commands.data(), count, ref.data(), m);
    // Command k starts at its 'S'/'N' reply on the IMU's time axis (the IMU starts streaming at "St"; the sub-second
    // offset between the two is far inside the guard and settle margins).
    const bool replies = jig.replyTimes.size() == nCmd + 1;
    std::vector<double> startTime(nCmd + 1);
    for (size_t k = 0; k <= nCmd; ++k) {
        if (replies) {
            startTime[k] = jig.replyTimes[k] - jig.replyTimes[0] + time.front();
        } else {
            startTime[k] = (k < nCmd ? starts[k].time : (m > 0 ? ref.back().time : 0.0)) + time.front();
        }
    }
    if (!replies && notes != nullptr) {
        notes->push_back(tr("no jig reply times: steps placed at the nominal command times").toStdString());
    }
    const double recordingEnd = time.back() + (time.size() > 1 ? time[1] - time[0] : 0.0);
    std::vector<StaticStep> out;
    size_t k = 0;
    while (k < nCmd) {
        const auto isRest = [&](size_t i) { return jig.commands[i].base.isWait() && jig.commands[i].top.isWait(); };
        if (!isRest(k)) {
            ++k;
            continue;
        }
        size_t e = k;
        while (e + 1 < nCmd && isRest(e + 1)) {
            ++e;
        }
        const double a = startTime[k];
        const double b = e + 1 < nCmd ? startTime[e + 1] : std::max(recordingEnd, startTime[nCmd]);
        const double nominal = core::wrapTo180(starts[k].base);
        if (const auto s = countedStep(a, std::min(b, recordingEnd), nominal, time, params)) {
            out.push_back(*s);
        } else if (notes != nullptr) {
            notes->push_back(tr("rest of commands %1–%2 (%3 s at %4°) skipped: shorter than %5 s or outside the "
                                "recording")
                                 .arg(k + 1)
                                 .arg(e + 1)
                                 .arg(b - a, 0, 'f', 2)
                                 .arg(nominal)
                                 .arg(params.minStepSeconds)
                                 .toStdString());
        }
        k = e + 1;
    }
    if (out.empty()) {
        throw InputError(tr("no rest between the jig's moves is long enough to count (at least %1 s)")
                             .arg(params.minStepSeconds)
                             .toStdString());
    }
    return out;
}

std::vector<pipeline::SampleWindow> detectRests(const std::vector<Vec3>& gyroDps, const std::vector<uint8_t>& valid,
                                                double rateHz, const StaticTestParams& params) {
    std::vector<pipeline::SampleWindow> out;
    const size_t n = gyroDps.size();
    if (!(rateHz > 0.0) || n == 0) {
        return out;
    }
    const auto w = static_cast<size_t>(std::max(1.0, std::round(params.restWindowSeconds * rateHz)));
    if (n < w) {
        return out;
    }
    std::vector<Vec3> s(n + 1, Vec3{0.0, 0.0, 0.0});
    std::vector<Vec3> s2(n + 1, Vec3{0.0, 0.0, 0.0});
    std::vector<size_t> bad(n + 1, 0);
    for (size_t k = 0; k < n; ++k) {
        const bool ok = (valid.empty() || valid[k] != 0) && finite(gyroDps[k]);
        const Vec3 x = ok ? gyroDps[k] : Vec3{0.0, 0.0, 0.0};
        s[k + 1] = s[k] + x;
        s2[k + 1] = s2[k] + x.cwiseProduct(x);
        bad[k + 1] = bad[k] + (ok ? 0U : 1U);
    }
    const auto steady = [&](size_t a) {
        const size_t b = a + w;
        if (bad[b] != bad[a]) {
            return false;
        }
        const double m = static_cast<double>(w);
        const Vec3 mean = (s[b] - s[a]) / m;
        if (!(mean.norm() < params.restRateDps)) {
            return false;
        }
        for (uint8_t i = 0; i < 3; ++i) {
            const double var = std::max(0.0, (s2[b][i] - s2[a][i]) / m - mean[i] * mean[i]);
            if (!(std::sqrt(var) < params.restStdDps)) {
                return false;
            }
        }
        return true;
    };
    // Runs of steady windows → sample intervals.
    std::vector<pipeline::SampleWindow> runs;
    const size_t windows = n - w + 1;
    size_t a = 0;
    while (a < windows) {
        if (!steady(a)) {
            ++a;
            continue;
        }
        size_t b = a;
        while (b + 1 < windows && steady(b + 1)) {
            ++b;
        }
        runs.push_back(pipeline::SampleWindow{a, b + w - 1});
        a = b + 1;
    }
    // A pause in the middle of a turn is not a step, nor is a bump between two rests at the same angle: merge rests
    // whose gap turns the board by less than half a step.
    std::vector<pipeline::SampleWindow> merged;
    for (const pipeline::SampleWindow& r : runs) {
        if (!merged.empty()) {
            Vec3 turn{0.0, 0.0, 0.0};
            for (size_t k = merged.back().last + 1; k < r.first; ++k) {
                if (finite(gyroDps[k]) && (valid.empty() || valid[k] != 0)) {
                    turn += gyroDps[k] / rateHz;
                }
            }
            if (turn.norm() < 0.5 * std::fabs(params.stepDeg)) {
                merged.back().last = r.last;
                continue;
            }
        }
        merged.push_back(r);
    }
    const double minSamples = params.minStepSeconds * rateHz;
    for (const pipeline::SampleWindow& r : merged) {
        if (static_cast<double>(r.size()) >= minSamples) {
            out.push_back(r);
        }
    }
    return out;
}

StaticTestResult analyzeStaticTest(const Recording& recording, const StaticAnalysisOptions& options,
                                   DissertationParameterSet set, const StaticTestParams& params) {
    const StaticFilterRun run(recording, options, StaticScript::QuasiStatic);
    StaticTestResult r;
    r.path = recording.path;
    r.profile = options.profile;
    r.scenario = options.scenario;
    r.parameterSet = set;
    r.notes = run.notes();
    r.time = run.time();
    const size_t n = run.size();
    const double fs = run.rateHz();
    if (options.profile == EvalProfile::Dissertation) {
        r.steps = dissertationStaticSteps(fs);
        r.stepSource = "fixed windows";
        if (r.steps.back().last >= n) {
            failFile(recording.path, tr("%1 samples (%2 s): the dissertation's quasi-static windows reach sample %3 "
                                        "(399 s)")
                                         .arg(n)
                                         .arg(static_cast<double>(n) / fs, 0, 'f', 1)
                                         .arg(r.steps.back().last + 1));
        }
        r.notes.push_back(tr("fixed yaw windows 10–30 s (0°), 50–70 s (−10°), …, 379–399 s (−90°), "
                             "ref(a*fs:b*fs) (codeCompare_v2.m)")
                              .toStdString());
        if (set == DissertationParameterSet::Mid) {
            r.notes.push_back(tr("Mahony Kp 2.630 as hard-coded in codeCompare_v2.m (its mid-range Kp 1.720 is unused)")
                                  .toStdString());
        }
    } else if (recording.jig) {
        try {
            r.steps = staticStepsFromCommands(*recording.jig, r.time, params, &r.notes);
        } catch (const InputError& e) {
            failFile(recording.path, q(e.what()));
        }
        r.stepSource = "jig commands";
        r.notes.push_back(tr("steps from the jig command list; nominal yaw = base angle; counted: the last %1 s of "
                             "each step, %2 s before the next move")
                              .arg(params.countSeconds)
                              .arg(params.guardSeconds)
                              .toStdString());
    } else {
        std::vector<Vec3> g = run.gyroDps();
        for (Vec3& x : g) {
            x -= run.gyroBiasDps();
        }
        const std::vector<pipeline::SampleWindow> rests = detectRests(g, run.valid(), fs, params);
        for (size_t i = 0; i < rests.size(); ++i) {
            const double startS = r.time[rests[i].first];
            const double endS = r.time[rests[i].last] + 1.0 / fs;
            const double nominal = params.firstDeg + static_cast<double>(i) * params.stepDeg;
            if (const auto s = countedStep(startS, endS, nominal, r.time, params)) {
                r.steps.push_back(*s);
            }
        }
        if (r.steps.empty()) {
            failFile(recording.path, tr("no rest of at least %1 s found (no jig command list; steps are detected "
                                        "from the gyroscope)")
                                         .arg(params.minStepSeconds));
        }
        r.stepSource = "rest detection";
        r.notes.push_back(tr("%1 steps detected from the gyroscope (no jig command list); nominal yaw of step i = "
                             "%2° + i·(%3°); counted: the last %4 s of each step, %5 s before its end")
                              .arg(r.steps.size())
                              .arg(params.firstDeg)
                              .arg(params.stepDeg)
                              .arg(params.countSeconds)
                              .arg(params.guardSeconds)
                              .toStdString());
    }
    r.referenceDeg.assign(n, kNaN);
    for (const StaticStep& s : r.steps) {
        for (size_t k = s.first; k <= s.last && k < n; ++k) {
            r.referenceDeg[k] = s.nominalDeg;
        }
    }
    r.filters.resize(run.filters().size());
    forEachFilter(run.filters().size(), n, [&](size_t i) {
        StaticFilterResult& out = r.filters[i];
        out.filter = run.filters()[i];
        out.params = run.parameters(out.filter, set);
        const std::vector<Vec3> e = run.eulerDeg(run.run(out.filter, out.params), out.filter == "bno");
        out.yawDeg.resize(n);
        std::vector<double> errors;
        for (size_t k = 0; k < n; ++k) {
            out.yawDeg[k] = e[k].x;
        }
        for (const StaticStep& s : r.steps) {
            double sum = 0.0;
            size_t m = 0;
            for (size_t k = s.first; k <= s.last && k < n; ++k) {
                // angdiff(ref·π/180, yaw) in °, NaNs removed
                const double d = core::angleDifference(s.nominalDeg / kDeg, e[k].x / kDeg) * kDeg;
                if (std::isfinite(d)) {
                    errors.push_back(d);
                    sum += d;
                    ++m;
                }
            }
            out.stepMeanErrorDeg.push_back(m > 0 ? sum / static_cast<double>(m) : kNaN);
        }
        out.samples = errors.size();
        if (errors.empty()) {
            out.kteDeg = out.rmseDeg = out.stdDeg = out.meanErrorDeg = out.maxAbsErrorDeg = kNaN;
            return;
        }
        const auto st = core::metrics::errorStats(errors.data(), static_cast<uint32_t>(errors.size()));
        out.kteDeg = st.kte;
        out.rmseDeg = st.rmse;
        out.stdDeg = st.stdDev;
        out.meanErrorDeg = st.mean;
        out.maxAbsErrorDeg = st.maxAbs;
    });
    for (const StaticFilterResult& f : r.filters) {
        if (f.samples == 0) {
            r.notes.push_back(tr("%1: no finite yaw in the counted samples").arg(q(f.filter)).toStdString());
        }
    }
    return r;
}

// ---------------------------------------------------------------------------------------------------------------
// Long-term stability

std::vector<double> movingMedianShrink(const std::vector<double>& x, size_t window) {
    if (window == 0) {
        throw InputError(tr("moving median: the window must hold at least one sample").toStdString());
    }
    if (x.size() > std::numeric_limits<uint32_t>::max()) {
        throw InputError(tr("moving median: too many samples (%1)").arg(x.size()).toStdString());
    }
    const auto n = static_cast<uint32_t>(x.size());
    const auto k = static_cast<uint32_t>(std::min<size_t>(window, std::numeric_limits<uint32_t>::max()));
    std::vector<double> out(x.size());
    std::vector<double> sorted(x.size());
    std::vector<uint32_t> counts(x.size());
    core::metrics::movingMedian(x.data(), n, k, out.data(), sorted.data(), counts.data());
    return out;
}

std::vector<double> movingMeanOmitNan(const std::vector<double>& x, size_t window) {
    const size_t n = x.size();
    std::vector<double> out(n, kNaN);
    if (window == 0 || n == 0) {
        return out;
    }
    const size_t before = window / 2;
    const size_t after = (window - 1) / 2;
    std::vector<double> sum(n + 1, 0.0);
    std::vector<size_t> cnt(n + 1, 0);
    for (size_t k = 0; k < n; ++k) {
        const bool ok = std::isfinite(x[k]);
        sum[k + 1] = sum[k] + (ok ? x[k] : 0.0);
        cnt[k + 1] = cnt[k] + (ok ? 1U : 0U);
    }
    for (size_t i = 0; i < n; ++i) {
        const size_t lo = i >= before ? i - before : 0;
        const size_t hi = std::min(n, i + after + 1);
        const size_t c = cnt[hi] - cnt[lo];
        if (c > 0) {
            out[i] = (sum[hi] - sum[lo]) / static_cast<double>(c);
        }
    }
    return out;
}

LongTermWindows resolveLongTermWindows(const std::vector<double>& time, double rateHz, const LongTermParams& params,
                                       std::vector<std::string>* notes) {
    LongTermWindows w;
    const size_t n = time.size();
    if (n < 2 || !(rateHz > 0.0)) {
        throw InputError(tr("too few samples for a long-term analysis (%1)").arg(n).toStdString());
    }
    const double duration = time.back() - time.front() + 1.0 / rateHz;
    w.rateHz = rateHz;
    const auto samples = [&](double s, const char* option) {
        const double k = std::round(s * rateHz);
        if (!(k >= 1.0) || !std::isfinite(k)) {
            throw InputError(tr("%1: a window of %2 s holds no sample at %3 Hz")
                                 .arg(QLatin1String(option))
                                 .arg(s)
                                 .arg(rateHz)
                                 .toStdString());
        }
        return static_cast<size_t>(k);
    };
    w.shortSamples = samples(params.shortWindowSeconds, "--short-window");
    w.longSamples = samples(params.longWindowSeconds, "--long-window");
    if (notes != nullptr && (w.longSamples > n || w.shortSamples > n)) {
        notes->push_back(tr("a moving-median window is longer than the recording (%1 s): its median shrinks to the "
                            "recording at both ends")
                             .arg(duration, 0, 'f', 1)
                             .toStdString());
    }
    constexpr double kHour = 3600.0;
    constexpr double kReference = 16.0 * kHour;  // the dissertation's run
    const TimeWindow defFirst{5.0 * kHour, 6.0 * kHour};
    const TimeWindow defSecond{7.5 * kHour, 8.5 * kHour};
    const bool scale = (!params.driftFirst || !params.driftSecond) && duration < defSecond.end;
    const double f = scale ? duration / kReference : 1.0;
    w.first = params.driftFirst ? *params.driftFirst : TimeWindow{defFirst.begin * f, defFirst.end * f};
    w.second = params.driftSecond ? *params.driftSecond : TimeWindow{defSecond.begin * f, defSecond.end * f};
    w.proportional = scale;
    if (scale && notes != nullptr) {
        notes->push_back(tr("the recording (%1 h) is shorter than the dissertation's drift windows (hours 5–6 and "
                            "7.5–8.5 of 16 h): the same fractions of its length are used, %2–%3 s and %4–%5 s")
                             .arg(duration / kHour, 0, 'f', 3)
                             .arg(w.first.begin, 0, 'f', 1)
                             .arg(w.first.end, 0, 'f', 1)
                             .arg(w.second.begin, 0, 'f', 1)
                             .arg(w.second.end, 0, 'f', 1)
                             .toStdString());
    }
    const auto place = [&](const TimeWindow& tw, const char* option) {
        if (!(tw.begin >= 0.0) || !(tw.end > tw.begin) || tw.end > duration + 1e-9) {
            throw InputError(tr("%1: window %2–%3 s is not inside the recording (0–%4 s)")
                                 .arg(QLatin1String(option))
                                 .arg(tw.begin)
                                 .arg(tw.end)
                                 .arg(duration, 0, 'f', 2)
                                 .toStdString());
        }
        const size_t a = indexAtOrAfter(time, time.front() + tw.begin);
        const size_t b = indexAtOrAfter(time, time.front() + tw.end);
        if (a >= b) {
            throw InputError(tr("%1: window %2–%3 s holds no sample")
                                 .arg(QLatin1String(option))
                                 .arg(tw.begin)
                                 .arg(tw.end)
                                 .toStdString());
        }
        return pipeline::SampleWindow{a, b - 1};
    };
    w.firstSamples = place(w.first, "--drift-first");
    w.secondSamples = place(w.second, "--drift-second");
    return w;
}

LongTermSeriesResult analyzeLongTermSeries(const std::vector<Vec3>& eulerDeg, const std::vector<double>& temperatureC,
                                           const LongTermWindows& windows) {
    LongTermSeriesResult r;
    const size_t n = eulerDeg.size();
    r.samples = n;
    std::vector<double> tempTrend;
    if (temperatureC.size() == n) {
        tempTrend = compactedMedian(temperatureC, windows.longSamples, nullptr);
    }
    struct Axis {
        double shortEnergy = kNaN, longEnergy = kNaN, drift = kNaN, correlation = kNaN;
        size_t removed = 0;
    };
    Axis out[3];
    const auto analyseAxis = [&](size_t a) {
        std::vector<double> x(n);
        // unwrapped angle: each step wrapped to ±180°
        double last = kNaN;
        double offset = 0.0;
        for (size_t k = 0; k < n; ++k) {
            const double v = axis(eulerDeg[k], a);
            if (!std::isfinite(v)) {
                x[k] = kNaN;
                ++out[a].removed;
                continue;
            }
            if (std::isfinite(last)) {
                offset += core::wrapTo180(v - last) - (v - last);
            }
            last = v;
            x[k] = v + offset;
        }
        std::vector<double> residual;
        compactedMedian(x, windows.shortSamples, &residual);
        out[a].shortEnergy = variance(residual);
        const std::vector<double> trend = compactedMedian(x, windows.longSamples, &residual);
        out[a].longEnergy = variance(residual);
        out[a].drift = finiteMean(x, windows.secondSamples) - finiteMean(x, windows.firstSamples);
        out[a].correlation = tempTrend.empty() ? kNaN : correlation(trend, tempTrend);
    };
    // The axes of a long recording in parallel (its filters run one after the other, see forEachFilter); short
    // series are analysed inside the parallel loop over the filters.
    if (n > kLongSeries) {
        parallelFor(3, analyseAxis);
    } else {
        for (size_t a = 0; a < 3; ++a) {
            analyseAxis(a);
        }
    }
    for (size_t a = 0; a < 3; ++a) {
        setAxis(r.noiseEnergyShortDeg2, a, out[a].shortEnergy);
        setAxis(r.noiseEnergyLongDeg2, a, out[a].longEnergy);
        setAxis(r.driftDeg, a, out[a].drift);
        setAxis(r.temperatureCorrelation, a, out[a].correlation);
        r.removedSamples = std::max(r.removedSamples, out[a].removed);
        r.samples = std::min(r.samples, n - out[a].removed);
    }
    return r;
}

LongTermResult analyzeLongTerm(const Recording& recording, const StaticAnalysisOptions& options,
                               DissertationParameterSet set, const LongTermParams& params) {
    const StaticFilterRun run(recording, options, StaticScript::QuasiStatic);
    LongTermResult r;
    r.path = recording.path;
    r.profile = options.profile;
    r.scenario = options.scenario;
    r.parameterSet = set;
    r.notes = run.notes();
    const size_t n = run.size();
    const double fs = run.rateHz();
    r.durationSeconds = run.time().back() - run.time().front() + 1.0 / fs;
    try {
        r.windows = resolveLongTermWindows(run.time(), fs, params, &r.notes);
    } catch (const InputError& e) {
        failFile(recording.path, q(e.what()));
    }
    if (options.profile == EvalProfile::Dissertation && set == DissertationParameterSet::Mid) {
        r.notes.push_back(
            tr("Mahony Kp 2.630 as hard-coded in codeCompare_v2.m (its mid-range Kp 1.720 is unused)").toStdString());
    }
    r.notes.push_back(tr("noise energy: variance of each angle minus its moving median of %1 s and of %2 s "
                         "(MATLAB movmedian, shrinking at the ends); drift: mean over %3–%4 s minus mean over %5–%6 s")
                          .arg(static_cast<double>(r.windows.shortSamples) / fs)
                          .arg(static_cast<double>(r.windows.longSamples) / fs)
                          .arg(r.windows.second.begin)
                          .arg(r.windows.second.end)
                          .arg(r.windows.first.begin)
                          .arg(r.windows.first.end)
                          .toStdString());
    const bool hasTemperature = recording.temperature.size() == n;
    const size_t displayWindow = static_cast<size_t>(std::max(1.0, std::round(params.displaySeconds * fs)));
    const std::vector<size_t> idx = displayIndices(n, params.displayPoints);
    for (size_t k : idx) {
        r.displayTime.push_back(run.time()[k]);
    }
    if (hasTemperature) {
        TemperatureSummary t;
        t.minC = std::numeric_limits<double>::infinity();
        t.maxC = -std::numeric_limits<double>::infinity();
        double sum = 0.0;
        size_t m = 0;
        for (double v : recording.temperature) {
            if (std::isfinite(v)) {
                t.minC = std::min(t.minC, v);
                t.maxC = std::max(t.maxC, v);
                sum += v;
                ++m;
            }
        }
        if (m > 0) {
            t.meanC = sum / static_cast<double>(m);
            t.firstWindowC = finiteMean(recording.temperature, r.windows.firstSamples);
            t.secondWindowC = finiteMean(recording.temperature, r.windows.secondSamples);
            r.temperature = t;
            const std::vector<double> disp = movingMeanOmitNan(recording.temperature, displayWindow);
            for (size_t k : idx) {
                r.displayTemperature.push_back(disp[k]);
            }
        } else {
            r.notes.push_back(tr("the temperature has no finite sample").toStdString());
        }
    } else {
        r.notes.push_back(tr("no temperature in the recording (RIMU action 0xAA records it)").toStdString());
    }
    const std::vector<double> noTemperature;
    r.filters.resize(run.filters().size());
    forEachFilter(run.filters().size(), n, [&](size_t i) {
        LongTermFilterResult& out = r.filters[i];
        out.filter = run.filters()[i];
        out.params = run.parameters(out.filter, set);
        const std::vector<Vec3> e = run.eulerDeg(run.run(out.filter, out.params), out.filter == "bno");
        out.series = analyzeLongTermSeries(e, r.temperature ? recording.temperature : noTemperature, r.windows);
        out.displayDeg.assign(idx.size(), Vec3{0.0, 0.0, 0.0});
        std::vector<double> a(n);
        for (size_t ax = 0; ax < 3; ++ax) {
            for (size_t k = 0; k < n; ++k) {
                a[k] = axis(e[k], ax);
            }
            const std::vector<double> m = movingMeanOmitNan(a, displayWindow);
            for (size_t j = 0; j < idx.size(); ++j) {
                setAxis(out.displayDeg[j], ax, m[idx[j]]);
            }
        }
    });
    return r;
}

// ---------------------------------------------------------------------------------------------------------------
// Magnetic disturbance

DisturbanceResult analyzeDisturbance(const Recording& recording, const StaticAnalysisOptions& options,
                                     const std::vector<DissertationParameterSet>& sets,
                                     const DisturbanceParams& params) {
    const StaticFilterRun run(recording, options, StaticScript::MagneticTest);
    DisturbanceResult r;
    r.path = recording.path;
    r.profile = options.profile;
    r.scenario = options.scenario;
    r.notes = run.notes();
    r.restWindow = run.q0Window();
    const size_t n = run.size();
    const bool diss = options.profile == EvalProfile::Dissertation;
    const size_t from = diss ? 0 : r.restWindow.first;
    r.searchFromSeconds = run.time()[from];
    r.notes.push_back(
        diss ? tr("peak deviation: max |e| over every sample, filters started from the mag-test block's "
                  "hard-coded quaternions (codeCompare_v2.m)")
                   .toStdString()
             : tr("peak deviation: largest deviation from q0 from the start of the rest window on").toStdString());
    const std::vector<DissertationParameterSet> use =
        sets.empty()
            ? std::vector<DissertationParameterSet>{DissertationParameterSet::Slow, DissertationParameterSet::Mid}
            : sets;
    const std::vector<size_t> idx = displayIndices(n, params.displayPoints);
    for (size_t k : idx) {
        r.displayTime.push_back(run.time()[k]);
    }
    const size_t nf = run.filters().size();
    r.sets.resize(use.size());
    for (size_t s = 0; s < use.size(); ++s) {
        r.sets[s].set = use[s];
        r.sets[s].filters.resize(nf);
    }
    std::vector<double> transient(use.size() * nf, kNaN);
    forEachFilter(use.size() * nf, n, [&](size_t i) {
        const size_t s = i / nf;
        DisturbanceFilterResult& out = r.sets[s].filters[i % nf];
        out.filter = run.filters()[i % nf];
        out.params = run.parameters(out.filter, use[s]);
        const std::vector<Quat> qs = run.run(out.filter, out.params);
        const std::vector<Vec3> e = run.eulerDeg(qs, out.filter == "bno");
        const std::vector<double> total = run.rotationAngleDeg(qs);
        transient[i] = total.empty() ? kNaN : total.front();
        out.peakDeg = Vec3{kNaN, kNaN, kNaN};
        out.peakTimeSeconds = Vec3{kNaN, kNaN, kNaN};
        out.peakTotalDeg = out.peakTotalTimeSeconds = kNaN;
        for (size_t k = from; k < n; ++k) {
            for (size_t a = 0; a < 3; ++a) {
                const double v = std::fabs(axis(e[k], a));
                // first maximum, as MATLAB max (NaN ignored)
                if (std::isfinite(v) && !(v <= axis(out.peakDeg, a))) {
                    setAxis(out.peakDeg, a, v);
                    setAxis(out.peakTimeSeconds, a, run.time()[k]);
                }
            }
            if (std::isfinite(total[k]) && !(total[k] <= out.peakTotalDeg)) {
                out.peakTotalDeg = total[k];
                out.peakTotalTimeSeconds = run.time()[k];
            }
        }
        for (size_t k : idx) {
            out.displayTotalDeg.push_back(total[k]);
        }
    });
    if (diss) {
        for (size_t i = 0; i < transient.size(); ++i) {
            if (std::isfinite(transient[i]) && transient[i] > 5.0 && run.filters()[i % nf] != "bno") {
                r.notes.push_back(tr("%1 (%2 set) starts %3° away from its rest orientation q0: the start-up transient "
                                     "is part of its peak (the hard-coded initial quaternions fit the dissertation's "
                                     "recording only)")
                                      .arg(q(run.filters()[i % nf]), QLatin1String(parameterSetName(use[i / nf])))
                                      .arg(transient[i], 0, 'f', 1)
                                      .toStdString());
            }
        }
    }
    return r;
}

}  // namespace rimu::engine
