// SPDX-License-Identifier: Apache-2.0
#include "engine/calib/Alignment.hpp"

#include "engine/Errors.hpp"
#include "engine/calib/Statistics.hpp"

#include "rimu/core/math/AngleMath.hpp"
#include "rimu/core/math/Euler.hpp"
#include "rimu/core/math/QuaternionAverage.hpp"

#include <QCoreApplication>
#include <QJsonArray>
#include <QString>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace rimu::engine {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix<double, 5, 1> powers(double x) {
    Eigen::Matrix<double, 5, 1> v;
    v << x * x * x * x, x * x * x, x * x, x, 1.0;
    return v;
}

QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); }

QJsonArray numbers(const double* v, size_t n) {
    QJsonArray a;
    for (size_t i = 0; i < n; ++i) {
        a.append(number(v[i]));
    }
    return a;
}

QJsonObject fitJson(const Poly4Fit& f) {
    QJsonObject o;
    o[QStringLiteral("coefficients")] = numbers(f.poly.p.data(), 5);
    o[QStringLiteral("ci95")] = numbers(f.ci95.data(), 5);
    o[QStringLiteral("sse")] = number(f.sse);
    o[QStringLiteral("dfe")] = f.dfe;
    o[QStringLiteral("sse_per_dfe")] = number(f.dfe > 0 ? f.sse / f.dfe : std::nan(""));
    o[QStringLiteral("rmse")] = number(f.rmse);
    o[QStringLiteral("r_squared")] = number(f.rSquared);
    o[QStringLiteral("xlim")] = QJsonArray{number(f.xMin), number(f.xMax)};
    double band = 0.0;
    for (int i = 0; i <= 100; ++i) {
        const double x = f.xMin + (f.xMax - f.xMin) * i / 100.0;
        band = std::max(band, f.predictionHalfWidth(x));
    }
    o[QStringLiteral("prediction_band95_max")] = number(band);
    return o;
}

QJsonObject runJson(const std::string& file, const AlignmentSetFit& s) {
    QJsonObject o;
    o[QStringLiteral("file")] = QString::fromStdString(file);
    o[QStringLiteral("profile")] = QString::fromStdString(s.profile);
    o[QStringLiteral("axis")] = s.axis == 0 ? QStringLiteral("yaw") : QStringLiteral("pitch");
    QJsonArray filters;
    QJsonArray lags;
    for (size_t i = 0; i < s.filters.size(); ++i) {
        filters.append(QString::fromStdString(s.filters[i]));
        lags.append(s.lags[i]);
    }
    o[QStringLiteral("filters")] = filters;
    o[QStringLiteral("lags")] = lags;
    QJsonArray angle;
    QJsonArray err;
    QJsonArray index;
    for (size_t i = 0; i < s.points.angle.size(); ++i) {
        angle.append(number(s.points.angle[i]));
        const Vec3& e = s.points.meanError[i];
        err.append(QJsonArray{number(e.x), number(e.y), number(e.z)});
        index.append(static_cast<qint64>(s.points.index[i]));
    }
    o[QStringLiteral("angle_rad")] = angle;
    o[QStringLiteral("mean_error_rad")] = err;
    o[QStringLiteral("sample_index")] = index;
    QJsonArray notes;
    for (const std::string& n : s.notes) {
        notes.append(QString::fromStdString(n));
    }
    o[QStringLiteral("notes")] = notes;
    return o;
}

}  // namespace

const char* const kAlignmentPolynomialNames[2][3] = {{"pol_yaw", "pol_roll", "pol_pitch"},
                                                     {"pitch_pol_yaw", "pitch_pol_roll", "pitch_pol_pitch"}};

double Poly4Fit::predictionHalfWidth(double x) const {
    if (dfe <= 0 || xtxInv.size() != 5) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    const Eigen::Matrix<double, 5, 1> v = powers(x);
    double q = 0.0;
    for (Eigen::Index r = 0; r < 5; ++r) {
        for (Eigen::Index c = 0; c < 5; ++c) {
            q += v(r) * xtxInv[static_cast<size_t>(r)][static_cast<size_t>(c)] * v(c);
        }
    }
    return studentTQuantile(0.975, dfe) * rmse * std::sqrt(1.0 + q);
}

Poly4Fit fitPoly4(const std::vector<double>& x, const std::vector<double>& y) {
    if (x.size() != y.size()) {
        throw InputError(tr("poly4 fit: the abscissae and ordinates differ in length").toStdString());
    }
    const size_t n = x.size();
    if (n < 6) {
        throw InputError(tr("poly4 fit: at least 6 points are needed (%1 given)").arg(n).toStdString());
    }
    Eigen::MatrixXd a(static_cast<Eigen::Index>(n), 5);
    Eigen::VectorXd b(static_cast<Eigen::Index>(n));
    for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
            throw InputError(tr("poly4 fit: point %1 is not finite").arg(i + 1).toStdString());
        }
        a.row(static_cast<Eigen::Index>(i)) = powers(x[i]).transpose();
        b(static_cast<Eigen::Index>(i)) = y[i];
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
    if (qr.rank() < 5) {
        throw InputError(tr("poly4 fit: fewer than 5 distinct abscissae").toStdString());
    }
    const Eigen::VectorXd p = qr.solve(b);
    Poly4Fit f;
    for (Eigen::Index c = 0; c < 5; ++c) {
        f.poly.p[static_cast<size_t>(c)] = p(c);
    }
    const Eigen::VectorXd res = b - a * p;
    f.sse = res.squaredNorm();
    f.dfe = static_cast<int>(n) - 5;
    f.rmse = std::sqrt(f.sse / f.dfe);
    const double mean = b.mean();
    const double sst = (b.array() - mean).square().sum();
    f.rSquared = sst > 0.0 ? 1.0 - f.sse / sst : 1.0;
    f.xMin = *std::min_element(x.begin(), x.end());
    f.xMax = *std::max_element(x.begin(), x.end());
    // (XᵀX)⁻¹ = R⁻¹R⁻ᵀ permuted; computed from XᵀX directly is adequate for 5 columns of |x| ≤ π.
    const Eigen::MatrixXd inv = (a.transpose() * a).inverse();
    f.xtxInv.assign(5, std::vector<double>(5, 0.0));
    const double t = studentTQuantile(0.975, f.dfe);
    for (Eigen::Index r = 0; r < 5; ++r) {
        for (Eigen::Index c = 0; c < 5; ++c) {
            f.xtxInv[static_cast<size_t>(r)][static_cast<size_t>(c)] = inv(r, c);
        }
        f.ci95[static_cast<size_t>(r)] = t * f.rmse * std::sqrt(inv(r, r));
    }
    return f;
}

AlignmentPoints alignmentPoints(const std::vector<double>& replyTimes, const std::vector<double>& imuTime,
                                const std::vector<Vec3>& jigEuler, const std::vector<std::vector<Vec3>>& errorsRad,
                                uint8_t axis) {
    const size_t n = imuTime.size();
    if (jigEuler.size() != n) {
        throw InputError(tr("alignment: %1 jig angles for %2 IMU samples").arg(jigEuler.size()).arg(n).toStdString());
    }
    if (errorsRad.empty()) {
        throw InputError(tr("alignment: no estimator errors").toStdString());
    }
    for (const auto& e : errorsRad) {
        if (e.size() != n) {
            throw InputError(
                tr("alignment: %1 estimator errors for %2 IMU samples").arg(e.size()).arg(n).toStdString());
        }
    }
    AlignmentPoints out;
    const size_t count = replyTimes.size() / 2;
    for (size_t i = 1; i <= count; ++i) {
        const double tr2 = replyTimes[2 * i - 1];  // MATLAB t_rec(2i)
        size_t best = 0;
        double bestD = std::numeric_limits<double>::infinity();
        for (size_t k = 0; k < n; ++k) {
            const double d = std::fabs(tr2 - imuTime[k]);
            if (d < bestD) {  // first minimum, as MATLAB's min
                bestD = d;
                best = k;
            }
        }
        if (best < 200) {
            throw InputError(tr("alignment: reply %1 (t_rec(%2) = %3 s) is less than 2 s into the recording; the "
                                "rest window before it does not exist")
                                 .arg(i)
                                 .arg(2 * i)
                                 .arg(tr2, 0, 'f', 3)
                                 .toStdString());
        }
        double ang = 0.0;
        Vec3 err{0.0, 0.0, 0.0};
        for (size_t k = best - 200; k <= best - 100; ++k) {
            ang += jigEuler[k][axis];
        }
        ang /= 101.0;
        for (const auto& e : errorsRad) {
            Vec3 m{0.0, 0.0, 0.0};
            for (size_t k = best - 200; k <= best - 100; ++k) {
                m = m + e[k];
            }
            err = err + m * (1.0 / 101.0);
        }
        out.index.push_back(best);
        out.angle.push_back(ang);
        out.meanError.push_back(err * (1.0 / static_cast<double>(errorsRad.size())));
    }
    return out;
}

const std::vector<std::string>& alignmentFilters() {
    static const std::vector<std::string> names{"bno", "madgwick", "mahony", "cf", "mekf"};
    return names;
}

AlignmentSetFit fitAlignmentSet(const Recording& recording, const JigEvaluation& evaluation, uint8_t axis) {
    if (!recording.jig || recording.jig->replyTimes.empty()) {
        throw InputError(
            tr("%1: no jig reply times ('t_rec')").arg(QString::fromStdString(recording.path)).toStdString());
    }
    AlignmentSetFit out;
    out.axis = axis;
    out.profile = profileName(evaluation.options().profile);
    out.notes = evaluation.notes();
    out.notes.insert(out.notes.end(), evaluation.fixes().begin(), evaluation.fixes().end());
    std::vector<std::vector<Vec3>> errors;
    for (const std::string& f : alignmentFilters()) {
        const FilterEvaluation r = evaluation.evaluate(f, {}, true);
        std::vector<Vec3> rad(r.errorsDeg.size());
        for (size_t k = 0; k < rad.size(); ++k) {
            rad[k] = r.errorsDeg[k] * (kPi / 180.0);
        }
        errors.push_back(std::move(rad));
        out.filters.push_back(f);
        out.lags.push_back(r.lag);
        // HEAD's xcorr of an all-zero jig yaw gives −(N−1): the estimate is all padding, the "errors" are the jig.
        if (evaluation.size() > 1 && static_cast<size_t>(std::abs(r.lag)) + 1 >= evaluation.size()) {
            throw InputError(tr("%1: the lag of '%2' degenerated to %3 samples (the jig yaw never moves, so the "
                                "dissertation profile's xcorr fails); evaluate this run with the default profile")
                                 .arg(QString::fromStdString(recording.path), QString::fromStdString(f))
                                 .arg(r.lag)
                                 .toStdString());
        }
    }
    try {
        out.points = alignmentPoints(recording.jig->replyTimes, recording.time, evaluation.jigEuler(), errors, axis);
        for (uint8_t a = 0; a < 3; ++a) {
            std::vector<double> y(out.points.meanError.size());
            for (size_t i = 0; i < y.size(); ++i) {
                y[i] = out.points.meanError[i][a];
            }
            out.fits[a] = fitPoly4(out.points.angle, y);
        }
    } catch (const InputError& e) {
        throw InputError(QStringLiteral("%1: %2")
                             .arg(QString::fromStdString(recording.path), QString::fromUtf8(e.what()))
                             .toStdString());
    }
    return out;
}

QJsonObject alignmentToJson(const AlignmentSetFit& yawSet, const AlignmentSetFit& pitchSet, const std::string& yawFile,
                            const std::string& pitchFile) {
    QJsonObject json;
    for (size_t a = 0; a < 3; ++a) {
        json[QLatin1String(kAlignmentPolynomialNames[0][a])] = fitJson(yawSet.fits[a]);
        json[QLatin1String(kAlignmentPolynomialNames[1][a])] = fitJson(pitchSet.fits[a]);
    }
    json[QStringLiteral("yaw_run")] = runJson(yawFile, yawSet);
    json[QStringLiteral("pitch_run")] = runJson(pitchFile, pitchSet);
    json[QStringLiteral("interval")] =
        tr("ci95: 95 % coefficient intervals (MATLAB confint, Student t with dfe = n − 5); prediction_band95_max: "
           "largest half-width over xlim of MATLAB's default predint band (new observation, non-simultaneous)");
    return json;
}

AlignmentPolynomials toAlignmentPolynomials(const AlignmentSetFit& yawSet, const AlignmentSetFit& pitchSet) {
    AlignmentPolynomials p;
    p.yawSetYaw = yawSet.fits[0].poly;
    p.yawSetRoll = yawSet.fits[1].poly;
    p.yawSetPitch = yawSet.fits[2].poly;
    p.pitchSetYaw = pitchSet.fits[0].poly;
    p.pitchSetRoll = pitchSet.fits[1].poly;
    p.pitchSetPitch = pitchSet.fits[2].poly;
    p.source = "fit";
    return p;
}

// ---------------------------------------------------------------------------------------------------------------
// Constant offset

namespace {

Vec3 toDeg(const Vec3& rad) { return rad * (180.0 / kPi); }

QJsonObject axesJson(const Vec3& v) {
    QJsonObject o;
    o[QStringLiteral("yaw")] = number(v.x);
    o[QStringLiteral("roll")] = number(v.y);
    o[QStringLiteral("pitch")] = number(v.z);
    return o;
}

/// Markley average of the window's finite samples.
Quat windowAverage(const std::vector<Quat>& q, const pipeline::SampleWindow& w, uint32_t& count) {
    core::QuaternionAverager<double> avg;
    for (size_t k = w.first; k <= w.last && k < q.size(); ++k) {
        if (q[k].allFinite() && q[k].squaredNorm() > 0.0) {
            avg.add(q[k].normalized());
        }
    }
    count = avg.count();
    return avg.mean();
}

/// RMS per axis of the wrapped 'ZXY' errors and RMS of the rotation angle between `estimate` and the jig.
void residual(const std::vector<Quat>& estimate, const std::vector<Vec3>& jigEuler,
              const std::vector<pipeline::SampleWindow>& windows, Vec3& axesDeg, double& angleDeg) {
    Vec3 sum{0.0, 0.0, 0.0};
    double angles = 0.0;
    size_t n = 0;
    for (const pipeline::SampleWindow& w : windows) {
        for (size_t k = w.first; k <= w.last; ++k) {
            if (!estimate[k].allFinite()) {
                continue;
            }
            const Quat e = estimate[k].normalized();
            const Vec3 euler = core::quatToEuler(e, core::EulerSequence::Zxy);
            const Quat jig = core::eulerToQuat(jigEuler[k], core::EulerSequence::Zxy);
            for (uint8_t a = 0; a < 3; ++a) {
                const double d = core::angleDifference(jigEuler[k][a], euler[a]);
                sum[a] += d * d;
            }
            const double angle = (jig.conjugate() * e).angle();
            angles += angle * angle;
            ++n;
        }
    }
    const double count = static_cast<double>(std::max<size_t>(n, 1));
    axesDeg = toDeg(Vec3{std::sqrt(sum.x / count), std::sqrt(sum.y / count), std::sqrt(sum.z / count)});
    angleDeg = std::sqrt(angles / count) * 180.0 / kPi;
}

}  // namespace

std::vector<pipeline::SampleWindow> jigRestWindows(const std::vector<Vec3>& jigEuler, double rateHz, double trimSeconds,
                                                   double minSeconds) {
    std::vector<pipeline::SampleWindow> out;
    const auto trim = static_cast<size_t>(std::max(0.0, std::ceil(trimSeconds * rateHz)));
    const auto minimum = static_cast<size_t>(std::max(1.0, std::ceil(minSeconds * rateHz)));
    size_t start = 0;
    for (size_t k = 1; k <= jigEuler.size(); ++k) {
        const bool still = k < jigEuler.size() && jigEuler[k].x == jigEuler[k - 1].x &&
                           jigEuler[k].y == jigEuler[k - 1].y && jigEuler[k].z == jigEuler[k - 1].z;
        if (still) {
            continue;
        }
        // a rest is [start, k − 1]
        const size_t length = k - start;
        if (length >= 2 * trim + minimum) {
            out.push_back(pipeline::SampleWindow{start + trim, k - 1 - trim});
        }
        start = k;
    }
    return out;
}

ConstantOffsetFit estimateConstantOffset(const std::vector<Quat>& relative, const std::vector<Vec3>& jigEuler,
                                         const std::vector<pipeline::SampleWindow>& windows,
                                         const OffsetOptions& options) {
    if (relative.size() != jigEuler.size()) {
        throw InputError(tr("constant offset: %1 estimates for %2 jig samples")
                             .arg(relative.size())
                             .arg(jigEuler.size())
                             .toStdString());
    }
    // Per window: the average estimate r_i and the jig pose j_i (constant within a window). Each pose counts once,
    // however long the jig rested there.
    std::vector<Quat> r;
    std::vector<Quat> j;
    ConstantOffsetFit fit;
    for (const pipeline::SampleWindow& w : windows) {
        if (w.last >= relative.size() || w.first > w.last) {
            throw InputError(tr("constant offset: window %1–%2 outside the %3 samples")
                                 .arg(w.first + 1)
                                 .arg(w.last + 1)
                                 .arg(relative.size())
                                 .toStdString());
        }
        uint32_t count = 0;
        const Quat avg = windowAverage(relative, w, count);
        if (count == 0) {
            continue;
        }
        r.push_back(avg);
        j.push_back(core::eulerToQuat(jigEuler[w.first], core::EulerSequence::Zxy));
        OffsetWindow ow;
        ow.samples = w;
        ow.jigYawDeg = jigEuler[w.first].x * 180.0 / kPi;
        ow.jigPitchDeg = jigEuler[w.first].z * 180.0 / kPi;
        fit.windows.push_back(ow);
        fit.yawTurned = fit.yawTurned || std::fabs(jigEuler[w.first].x) > 1e-9;
        fit.pitchTurned = fit.pitchTurned || std::fabs(jigEuler[w.first].z) > 1e-9;
    }
    if (r.empty()) {
        throw InputError(tr("constant offset: no static window with a finite estimate").toStdString());
    }
    // Observability. Near the solution an error δ of q_off (a rotation vector in the IMU frame) comes back from one
    // pass scaled by the mean of the jig turns R_i seen in the IMU frame (the rotations of r_i): directions that every
    // R_i leaves in place, the axes the jig never turned about, are neither contracted nor determined, and with real
    // data the pass would integrate the estimator's mean error along them without end. They are the near-null space
    // of N = Σ (R_i − I)ᵀ(R_i − I); updates are projected off them, so they stay at zero.
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    for (const Quat& ri : r) {
        const core::Matrix3<double> d = ri.toDcm();
        Eigen::Matrix3d rot;
        for (uint8_t a = 0; a < 3; ++a) {
            for (uint8_t b = 0; b < 3; ++b) {
                rot(a, b) = d(a, b);
            }
        }
        const Eigen::Matrix3d diff = rot - Eigen::Matrix3d::Identity();
        normal += diff.transpose() * diff;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(normal);
    Eigen::Matrix3d project = Eigen::Matrix3d::Identity();
    const double largest = eig.eigenvalues()(2);
    for (Eigen::Index k = 0; k < 3; ++k) {
        // relative threshold 1e-3: turns of less than about 2° (rms) about the other axes do not determine an axis
        if (!(eig.eigenvalues()(k) > 1e-3 * largest) || !(largest > 1e-12)) {
            const Eigen::Vector3d v = eig.eigenvectors().col(k);
            project -= v * v.transpose();
            fit.unobservableAxes.push_back(Vec3{v(0), v(1), v(2)});
        }
    }
    // The fixed point q_off = avg_i(j_i⁻¹ ⊗ q_off ⊗ r_i), each step projected: the window averages suffice, because a
    // Markley average commutes with multiplying every sample by the same unit quaternion on either side.
    Quat m = Quat::identity();
    for (fit.iterations = 1; fit.iterations <= options.maxIterations; ++fit.iterations) {
        core::QuaternionAverager<double> avg;
        for (size_t i = 0; i < r.size(); ++i) {
            avg.add(j[i].conjugate() * m * r[i]);
        }
        const Vec3 step = (m.conjugate() * avg.mean()).toRotationVector();
        const Eigen::Vector3d projected = project * Eigen::Vector3d(step.x, step.y, step.z);
        m = (m * Quat::fromRotationVector(Vec3{projected(0), projected(1), projected(2)})).normalized();
        if (projected.norm() < options.toleranceRad) {
            fit.converged = true;
            break;
        }
    }
    // Along an unobservable axis a every q_off ⊗ exp(α·a) fits as well; the convention is the smallest rotation of
    // that family (no rotation about a at all): tan(α/2) = −(v·a)/w. The projected steps keep it only to first order.
    if (fit.unobservableAxes.size() >= 3) {
        m = Quat::identity();
    } else {
        for (const Vec3& a : fit.unobservableAxes) {
            const double alpha = -2.0 * std::atan2(m.x * a.x + m.y * a.y + m.z * a.z, m.w);
            m = (m * Quat::fromAxisAngle(a, alpha)).normalized();
        }
    }
    if (m.w < 0.0) {
        m = -m;
    }
    fit.iterations = std::min(fit.iterations, options.maxIterations);
    fit.offset = m;
    fit.eulerDeg = toDeg(core::quatToEuler(m, core::EulerSequence::Zxy));
    fit.angleDeg = m.angle() * 180.0 / kPi;
    std::vector<Vec3> deviation;
    for (size_t i = 0; i < r.size(); ++i) {
        fit.windows[i].offset = j[i].conjugate() * m * r[i];
        deviation.push_back(toDeg(core::quatToEuler(m.conjugate() * fit.windows[i].offset, core::EulerSequence::Zxy)));
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    fit.spreadDeg = Vec3{nan, nan, nan};
    if (deviation.size() > 1) {
        Vec3 mean{0.0, 0.0, 0.0};
        for (const Vec3& d : deviation) {
            mean += d;
        }
        mean = mean / static_cast<double>(deviation.size());
        Vec3 ss{0.0, 0.0, 0.0};
        for (const Vec3& d : deviation) {
            for (uint8_t a = 0; a < 3; ++a) {
                ss[a] += (d[a] - mean[a]) * (d[a] - mean[a]);
            }
        }
        const double dof = static_cast<double>(deviation.size() - 1);
        fit.spreadDeg = Vec3{std::sqrt(ss.x / dof), std::sqrt(ss.y / dof), std::sqrt(ss.z / dof)};
    }
    // The residuals as the pipeline scores: the estimate itself, then the top plate's q_off ⊗ (q0* ⊗ q) ⊗ q_off⁻¹.
    std::vector<Quat> corrected(relative.size());
    for (size_t k = 0; k < relative.size(); ++k) {
        corrected[k] = m * relative[k] * m.conjugate();
    }
    residual(relative, jigEuler, windows, fit.residualBeforeDeg, fit.residualBeforeAngleDeg);
    residual(corrected, jigEuler, windows, fit.residualAfterDeg, fit.residualAfterAngleDeg);
    return fit;
}

ConstantOffsetFit fitConstantOffset(const Recording& recording, const JigEvaluation& evaluation,
                                    const OffsetOptions& options) {
    const QString file = QString::fromStdString(recording.path);
    const std::vector<std::string>& names = JigEvaluation::filterNames();
    if (std::find(names.begin(), names.end(), options.filter) == names.end()) {
        throw InputError(tr("%1: unknown filter '%2'").arg(file, QString::fromStdString(options.filter)).toStdString());
    }
    const std::vector<Quat> q = evaluation.runFilter(options.filter, evaluation.defaultParameters(options.filter));
    const FilterEvaluation scored = evaluation.score(q, options.filter == "bno");
    const size_t n = evaluation.size();
    if (n > 1 && static_cast<size_t>(std::abs(scored.lag)) + 1 >= n) {
        throw InputError(tr("%1: the lag of '%2' degenerated to %3 samples (the jig yaw never moves, so the "
                            "dissertation profile's xcorr fails); use the default profile")
                             .arg(file, QString::fromStdString(options.filter))
                             .arg(scored.lag)
                             .toStdString());
    }
    // The estimate as the pipeline scores it, before the Euler angles: q0* ⊗ q, shifted by the applied lag.
    const pipeline::SampleWindow rest = evaluation.restWindow();
    const Quat q0 = pipeline::restAverage(q, rest.first, rest.last);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<Quat> relative(n, Quat{nan, nan, nan, nan});
    const int lag = scored.lagApplied ? scored.lag : 0;
    for (size_t k = 0; k < n; ++k) {
        const auto src = static_cast<std::ptrdiff_t>(k) + lag;
        if (src >= 0 && src < static_cast<std::ptrdiff_t>(n) && q[static_cast<size_t>(src)].allFinite()) {
            relative[k] = q0.conjugate() * q[static_cast<size_t>(src)];
        }
    }
    const double rate = recording.rateHz > 0.0 ? recording.rateHz : 100.0;
    std::vector<pipeline::SampleWindow> windows;
    for (const pipeline::SampleWindow& w :
         jigRestWindows(evaluation.jigEuler(), rate, options.trimSeconds, options.minSeconds)) {
        if (w.last < rest.first || w.first > rest.last) {  // the q0 window shows q_off by construction
            windows.push_back(w);
        }
    }
    if (windows.empty()) {
        throw InputError(tr("%1: no static window besides the initial rest (the jig must rest at least %2 s after "
                            "a move)")
                             .arg(file)
                             .arg(2.0 * options.trimSeconds + options.minSeconds)
                             .toStdString());
    }
    ConstantOffsetFit fit;
    try {
        fit = estimateConstantOffset(relative, evaluation.jigEuler(), windows, options);
    } catch (const InputError& e) {
        throw InputError(QStringLiteral("%1: %2").arg(file, QString::fromUtf8(e.what())).toStdString());
    }
    fit.filter = options.filter;
    fit.profile = profileName(evaluation.options().profile);
    fit.lag = scored.lag;
    fit.lagApplied = scored.lagApplied;
    fit.notes = evaluation.notes();
    fit.notes.insert(fit.notes.end(), evaluation.fixes().begin(), evaluation.fixes().end());
    return fit;
}

QJsonObject constantOffsetToJson(const ConstantOffsetFit& fit, const std::string& file) {
    QJsonObject o;
    const Quat& m = fit.offset;
    o[QStringLiteral("quaternion")] = QJsonArray{number(m.w), number(m.x), number(m.y), number(m.z)};
    o[QStringLiteral("euler_zxy_deg")] = axesJson(fit.eulerDeg);
    o[QStringLiteral("angle_deg")] = number(fit.angleDeg);
    o[QStringLiteral("spread_deg")] = axesJson(fit.spreadDeg);
    QJsonObject before = axesJson(fit.residualBeforeDeg);
    before[QStringLiteral("angle")] = number(fit.residualBeforeAngleDeg);
    QJsonObject after = axesJson(fit.residualAfterDeg);
    after[QStringLiteral("angle")] = number(fit.residualAfterAngleDeg);
    o[QStringLiteral("residual_before_deg")] = before;
    o[QStringLiteral("residual_after_deg")] = after;
    QJsonArray windows;
    for (const OffsetWindow& w : fit.windows) {
        QJsonObject j;
        j[QStringLiteral("first_sample")] = static_cast<qint64>(w.samples.first + 1);
        j[QStringLiteral("last_sample")] = static_cast<qint64>(w.samples.last + 1);
        j[QStringLiteral("jig_yaw_deg")] = number(w.jigYawDeg);
        j[QStringLiteral("jig_pitch_deg")] = number(w.jigPitchDeg);
        j[QStringLiteral("offset_euler_zxy_deg")] =
            axesJson(toDeg(core::quatToEuler(w.offset, core::EulerSequence::Zxy)));
        windows.append(j);
    }
    o[QStringLiteral("windows")] = windows;
    o[QStringLiteral("file")] = QString::fromStdString(file);
    o[QStringLiteral("filter")] = QString::fromStdString(fit.filter);
    o[QStringLiteral("profile")] = QString::fromStdString(fit.profile);
    o[QStringLiteral("lag")] = fit.lag;
    o[QStringLiteral("lag_applied")] = fit.lagApplied;
    o[QStringLiteral("iterations")] = fit.iterations;
    o[QStringLiteral("converged")] = fit.converged;
    QJsonArray unobservable;
    for (const Vec3& a : fit.unobservableAxes) {
        unobservable.append(QJsonArray{number(a.x), number(a.y), number(a.z)});
    }
    o[QStringLiteral("unobservable_axes")] = unobservable;
    QJsonObject turned;
    turned[QStringLiteral("yaw")] = fit.yawTurned;
    turned[QStringLiteral("pitch")] = fit.pitchTurned;
    o[QStringLiteral("jig_axes_turned")] = turned;
    QJsonArray notes;
    for (const std::string& n : fit.notes) {
        notes.append(QString::fromStdString(n));
    }
    o[QStringLiteral("notes")] = notes;
    o[QStringLiteral("convention")] =
        tr("q_off (w, x, y, z) is the IMU body frame in the jig's top-plate frame: at rest q_jig⁻¹ ⊗ q_imu = q_off. "
           "rimu bench --alignment FILE removes it from every estimate (q ⊗ q_off⁻¹) before the initial orientation. "
           "spread: σ over the static windows; residual: RMS error against the jig over their samples. "
           "unobservable_axes: IMU-frame axes the jig never turned about; the rotation about them is not determined "
           "and stays zero.");
    QJsonObject json;
    json[QStringLiteral("offset")] = o;
    return json;
}

}  // namespace rimu::engine
