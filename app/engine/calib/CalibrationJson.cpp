// SPDX-License-Identifier: Apache-2.0
#include "engine/calib/CalibrationJson.hpp"

#include <QJsonArray>
#include <QJsonValue>

#include <cmath>

namespace rimu::engine {
namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

/// A number for JSON: NaN and infinities become null (JSON has no NaN).
QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); }

QJsonArray array(const Vec3& v) { return QJsonArray{number(v.x), number(v.y), number(v.z)}; }

QJsonArray strings(const std::vector<std::string>& list) {
    QJsonArray a;
    for (const std::string& s : list) {
        a.append(qs(s));
    }
    return a;
}

const char* axisName(uint8_t a) { return a == 0 ? "x" : (a == 1 ? "y" : "z"); }

}  // namespace

std::vector<std::string> calibrationStreamCandidates(CalibrationKind kind, const QString& sensor) {
    const bool mag = kind == CalibrationKind::Mag;
    if (sensor.isEmpty()) {
        return {mag ? streams::kLisMag : streams::kLsmGyr, mag ? streams::kImuMag : streams::kImuGyr,
                mag ? streams::kBnoMag : streams::kBnoGyr};
    }
    if (sensor == QLatin1String("lis3mdl")) {
        return mag ? std::vector<std::string>{streams::kLisMag} : std::vector<std::string>{};
    }
    if (sensor == QLatin1String("lsm6ds33")) {
        return mag ? std::vector<std::string>{} : std::vector<std::string>{streams::kLsmGyr};
    }
    if (sensor == QLatin1String("bno055")) {
        return {mag ? streams::kBnoMag : streams::kBnoGyr};
    }
    return {};
}

std::string findCalibrationStream(const Recording& recording, CalibrationKind kind, const QString& sensor) {
    for (const std::string& key : calibrationStreamCandidates(kind, sensor)) {
        if (recording.stream(key) != nullptr) {
            return key;
        }
    }
    return {};
}

QString calibrationSensorOf(const std::string& stream) { return qs(stream.substr(0, stream.find('.'))); }

QJsonObject magCalibrationJson(const MagFitResult& r, const QString& file, const std::string& stream,
                               const std::string& unit) {
    QJsonArray ca;
    for (uint8_t i = 0; i < 3; ++i) {
        ca.append(QJsonArray{r.calibration.ca(i, 0), r.calibration.ca(i, 1), r.calibration.ca(i, 2)});
    }
    QJsonArray quadric;
    for (double c : r.quadric) {
        quadric.append(c);
    }
    QJsonObject o;
    o[QStringLiteral("kind")] = QStringLiteral("mag");
    o[QStringLiteral("file")] = file;
    o[QStringLiteral("sensor")] = calibrationSensorOf(stream);
    o[QStringLiteral("stream")] = qs(stream);
    o[QStringLiteral("unit")] = qs(unit);
    o[QStringLiteral("Ca")] = ca;
    o[QStringLiteral("Cb")] = array(r.calibration.cb);
    o[QStringLiteral("residual")] = r.calibration.residual;
    o[QStringLiteral("residual_max")] = r.residualMax;
    o[QStringLiteral("samples")] = static_cast<qint64>(r.samples);
    o[QStringLiteral("skipped_invalid")] = static_cast<qint64>(r.skippedInvalid);
    o[QStringLiteral("coverage")] = r.coverage.fraction;
    o[QStringLiteral("coverage_regions")] = static_cast<qint64>(r.coverage.regions);
    o[QStringLiteral("coverage_regions_hit")] = static_cast<qint64>(r.coverage.regionsHit);
    o[QStringLiteral("largest_gap_deg")] = r.coverage.largestGapDeg;
    o[QStringLiteral("largest_gap_direction")] = array(r.coverage.largestGapCentre);
    o[QStringLiteral("field_radius")] = r.fieldRadius;
    o[QStringLiteral("quadric")] = quadric;
    o[QStringLiteral("warnings")] = strings(r.warnings);
    return o;
}

QJsonObject gyroCalibrationJson(const GyroFitResult& r, const QString& file) {
    QJsonObject o;
    o[QStringLiteral("kind")] = QStringLiteral("gyro");
    o[QStringLiteral("file")] = file;
    o[QStringLiteral("sensor")] = calibrationSensorOf(r.stream);
    o[QStringLiteral("stream")] = qs(r.stream);
    o[QStringLiteral("unit")] = qs(r.unit);
    o[QStringLiteral("bias")] = array(r.calibration.bias);
    o[QStringLiteral("bias_ci95")] = array(r.biasCi95);
    o[QStringLiteral("bias_source")] = r.biasFromRest ? QStringLiteral("rest") : QStringLiteral("fit_offset");
    o[QStringLiteral("rest_samples")] = static_cast<qint64>(r.restSamples);
    o[QStringLiteral("gain")] = array(r.calibration.gain);
    o[QStringLiteral("gain_ci95")] = array(r.gainCi95);
    o[QStringLiteral("gain_measured")] = QJsonArray{r.gainKnown[0], r.gainKnown[1], r.gainKnown[2]};
    o[QStringLiteral("axis")] = QString::fromLatin1(axisName(r.axis));
    o[QStringLiteral("axis_sign")] = r.axisSign;
    o[QStringLiteral("axis_detected")] = r.axisDetected;
    o[QStringLiteral("motor")] = r.motor == core::motion::Motor::Base ? QStringLiteral("base") : QStringLiteral("top");
    QJsonArray fits;
    for (uint8_t a = 0; a < 3; ++a) {
        const LineFit& f = r.fits[a];
        fits.append(QJsonObject{{QStringLiteral("axis"), QString::fromLatin1(axisName(a))},
                                {QStringLiteral("slope"), number(f.slope)},
                                {QStringLiteral("slope_ci95"), number(f.slopeCi95)},
                                {QStringLiteral("offset"), number(f.offset)},
                                {QStringLiteral("offset_ci95"), number(f.offsetCi95)},
                                {QStringLiteral("residual_std"), number(f.residualStd)},
                                {QStringLiteral("r_squared"), number(f.rSquared)},
                                {QStringLiteral("points"), static_cast<qint64>(f.points)}});
    }
    o[QStringLiteral("fits")] = fits;
    QJsonArray windows;
    for (const GyroWindow& w : r.windows) {
        windows.append(QJsonObject{{QStringLiteral("command"), w.command},
                                   {QStringLiteral("rest"), w.rest},
                                   {QStringLiteral("commanded_dps"), w.commandedDps},
                                   {QStringLiteral("start_s"), w.start},
                                   {QStringLiteral("end_s"), w.end},
                                   {QStringLiteral("samples"), static_cast<qint64>(w.samples)},
                                   {QStringLiteral("mean"), array(w.mean)},
                                   {QStringLiteral("std"), array(w.stdDev)}});
    }
    o[QStringLiteral("windows")] = windows;
    o[QStringLiteral("ramp_acceleration_dps2")] = number(r.rampAccelerationDps2);
    o[QStringLiteral("ramp_acceleration_ci95")] = number(r.rampAccelerationCi95);
    o[QStringLiteral("ramp_acceleration_raw_dps2")] = number(r.rampAccelerationRawDps2);
    o[QStringLiteral("ramp_acceleration_raw_ci95")] = number(r.rampAccelerationRawCi95);
    QJsonArray ramps;
    for (const GyroRamp& p : r.ramps) {
        ramps.append(QJsonObject{{QStringLiteral("command"), p.command},
                                 {QStringLiteral("accelerating"), p.accelerating},
                                 {QStringLiteral("start_s"), p.start},
                                 {QStringLiteral("end_s"), p.end},
                                 {QStringLiteral("samples"), static_cast<qint64>(p.samples)},
                                 {QStringLiteral("slope_dps2"), number(p.slopeDps2)}});
    }
    o[QStringLiteral("ramps")] = ramps;
    o[QStringLiteral("time_offset_s")] = r.timeOffsetS;
    o[QStringLiteral("clock_ratio")] = r.clockRatio;
    o[QStringLiteral("correlation")] = r.correlation;
    o[QStringLiteral("samples")] = static_cast<qint64>(r.samples);
    o[QStringLiteral("warnings")] = strings(r.warnings);
    return o;
}

}  // namespace rimu::engine
