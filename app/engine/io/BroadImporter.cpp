// SPDX-License-Identifier: Apache-2.0
// BROAD trials (reference-method.md §10): imu_gyr/imu_acc/imu_mag (N×3), opt_quat (N×4, NaN where the markers were
// lost), opt_pos (N×3), movement (N×1), sampling_rate (1×1), info (text).
#include "engine/Errors.hpp"
#include "engine/io/Import.hpp"
#include "engine/io/MatVariables.hpp"

#include <QCoreApplication>
#include <QFileInfo>
#include <QString>

#include <cmath>
#include <string>

namespace rimu::engine {
namespace {

using detail::MatFile;
using detail::MatMatrix;

QString q(const std::string& s) { return QString::fromStdString(s); }

[[noreturn]] void fail(const QString& message) { throw InputError(message.toStdString()); }

/// The variable `name` as an N×width matrix in row order (BROAD stores N×width; a width×N transpose is accepted when
/// N ≠ width, since MATLAB users often save column vectors per sample).
std::vector<double> readRows(MatFile& mat, const std::string& name, size_t width, size_t& n) {
    const std::optional<MatMatrix> m = mat.numeric(name);
    if (!m) {
        fail(QCoreApplication::translate("rimu",
                                         "%1: variable %2 is missing (a BROAD trial needs imu_gyr, imu_acc, "
                                         "imu_mag, opt_quat, movement and sampling_rate)")
                 .arg(q(mat.path()), q(name)));
    }
    bool transposed = false;
    if (m->cols == width) {
        n = m->rows;
    } else if (m->rows == width) {
        n = m->cols;
        transposed = true;
    } else {
        fail(QCoreApplication::translate("rimu", "%1: variable %2 must be N×%3, it is %4")
                 .arg(q(mat.path()), q(name))
                 .arg(width)
                 .arg(q(m->shape())));
    }
    std::vector<double> rows(n * width);
    for (size_t k = 0; k < n; ++k) {
        for (size_t c = 0; c < width; ++c) {
            rows[k * width + c] = transposed ? m->at(c, k) : m->at(k, c);
        }
    }
    return rows;
}

void checkLength(const MatFile& mat, const std::string& name, size_t got, size_t want) {
    if (got != want) {
        fail(QCoreApplication::translate("rimu", "%1: variable %2 has %3 samples, imu_gyr has %4")
                 .arg(q(mat.path()), q(name))
                 .arg(got)
                 .arg(want));
    }
}

constexpr size_t kUnknownLength = ~size_t(0);

/// The N×3 variable `name` as a stream; `n` is its expected length, or `kUnknownLength` to take (and return) its own.
Stream3 vectorStream(MatFile& mat, const std::string& name, const char* unit, double rateHz, size_t& n,
                     bool finiteRequired) {
    size_t len = 0;
    const std::vector<double> rows = readRows(mat, name, 3, len);
    if (n == kUnknownLength) {
        if (len == 0) {
            fail(QCoreApplication::translate("rimu", "%1: variable %2 has no samples").arg(q(mat.path()), q(name)));
        }
        n = len;
    }
    checkLength(mat, name, len, n);
    Stream3 s;
    s.unit = unit;
    s.rateHz = rateHz;
    s.values.resize(n);
    bool anyInvalid = false;
    std::vector<uint8_t> valid(n, 1);
    for (size_t k = 0; k < n; ++k) {
        const Vec3 v{rows[3 * k], rows[3 * k + 1], rows[3 * k + 2]};
        if (!v.allFinite()) {
            if (finiteRequired) {
                fail(QCoreApplication::translate("rimu", "%1: variable %2 has a non-finite value in sample %3")
                         .arg(q(mat.path()), q(name))
                         .arg(k + 1));
            }
            valid[k] = 0;
            anyInvalid = true;
        }
        s.values[k] = v;
    }
    if (anyInvalid) {
        s.valid = std::move(valid);
    }
    return s;
}

}  // namespace

Recording importBroadMat(const std::string& path) {
    MatFile mat(path);

    const std::optional<MatMatrix> fs = mat.numeric("sampling_rate");
    if (!fs) {
        fail(QCoreApplication::translate("rimu",
                                         "%1: variable sampling_rate is missing (a BROAD trial needs "
                                         "imu_gyr, imu_acc, imu_mag, opt_quat, movement and sampling_rate)")
                 .arg(q(path)));
    }
    if (fs->size() != 1) {
        fail(QCoreApplication::translate("rimu", "%1: variable sampling_rate must be a scalar, it is %2")
                 .arg(q(path), q(fs->shape())));
    }
    const double rate = fs->data[0];
    // Beyond these bounds the sample times k/rate overflow or lose all resolution: not an IMU's rate.
    if (!std::isfinite(rate) || !(rate >= 1e-3) || !(rate <= 1e6)) {
        fail(QCoreApplication::translate("rimu",
                                         "%1: variable sampling_rate must be a positive rate in Hz (0.001 to 1e6), "
                                         "it is %2")
                 .arg(q(path))
                 .arg(rate));
    }

    // imu_gyr defines the number of samples N; every other per-sample variable must have N as well.
    size_t n = kUnknownLength;
    Recording r;
    r.streams[streams::kImuGyr] = vectorStream(mat, "imu_gyr", "rad/s", rate, n, true);
    r.streams[streams::kImuAcc] = vectorStream(mat, "imu_acc", "m/s^2", rate, n, true);
    r.streams[streams::kImuMag] = vectorStream(mat, "imu_mag", "uT", rate, n, true);
    if (mat.has("opt_pos")) {
        // Lost markers make the position NaN as well; those samples are flagged, not rejected.
        r.streams["optical.pos"] = vectorStream(mat, "opt_pos", "m", rate, n, false);
    }

    size_t len = 0;
    const std::vector<double> quat = readRows(mat, "opt_quat", 4, len);
    checkLength(mat, "opt_quat", len, n);
    r.reference.resize(n);
    for (size_t k = 0; k < n; ++k) {
        // Kept exactly as stored, NaN included: the metrics skip samples without a reference.
        r.reference[k] = Quat{quat[4 * k], quat[4 * k + 1], quat[4 * k + 2], quat[4 * k + 3]};
    }

    const std::vector<double> movement = readRows(mat, "movement", 1, len);
    checkLength(mat, "movement", len, n);
    r.movement.resize(n);
    for (size_t k = 0; k < n; ++k) {
        const double m = movement[k];
        if (m != 0.0 && m != 1.0) {
            fail(QCoreApplication::translate("rimu", "%1: variable movement must hold 0 or 1, sample %2 is %3")
                     .arg(q(path))
                     .arg(k + 1)
                     .arg(m));
        }
        r.movement[k] = m == 1.0 ? 1 : 0;
    }

    r.path = path;
    r.name = QFileInfo(q(path)).completeBaseName().toStdString();
    r.kind = RecordingKind::Optical;
    r.rateHz = rate;
    r.time.resize(n);
    for (size_t k = 0; k < n; ++k) {
        r.time[k] = static_cast<double>(k) / rate;
    }
    r.metadata["format"] = "broad-mat";
    r.metadata["source"] = "BROAD (Laidig et al. 2021, CC BY 4.0)";
    if (mat.has("info")) {
        r.metadata["info"] = *mat.text("info");
    }
    if (const auto err = checkConsistency(r)) {
        fail(QCoreApplication::translate("rimu", "%1: %2").arg(q(path), q(*err)));
    }
    return r;
}

}  // namespace rimu::engine
