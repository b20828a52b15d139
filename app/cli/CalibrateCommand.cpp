// SPDX-License-Identifier: Apache-2.0
// `rimu calibrate mag|gyro FILE [--sensor lis3mdl|bno055|lsm6ds33] [--json OUT|-]` (product.md): the magnetometer
// ellipsoid calibration (m_cal = Ca·m + Cb on the unit sphere, with residual and sphere coverage) or the gyro bias
// and gain of a jig speed-step run. A human-readable summary goes to stdout (unless the JSON does); the JSON is
// written atomically. Exit status: 0 done, 1 bad input (message on stderr), 2 bad command line.
#include "cli/CliSupport.hpp"
#include "cli/Command.hpp"
#include "engine/Errors.hpp"
#include "engine/calib/CalibrationJson.hpp"
#include "engine/calib/GyroFit.hpp"
#include "engine/calib/MagFit.hpp"
#include "engine/io/Import.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>
#include <exception>
#include <string>

namespace rimu::cli {
namespace {

using engine::Vec3;

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }
QString qs(const std::string& s) { return QString::fromStdString(s); }

constexpr int kInputError = 1;
constexpr int kUsageError = 2;

QString vec(const Vec3& v, int precision) {
    return QStringLiteral("%1 %2 %3")
        .arg(v.x, 11, 'f', precision)
        .arg(v.y, 11, 'f', precision)
        .arg(v.z, 11, 'f', precision);
}

const char* axisName(uint8_t a) { return a == 0 ? "x" : (a == 1 ? "y" : "z"); }

/// Which stream a --sensor value selects; empty with `error` set when the sensor has no such stream.
std::string streamFor(const QString& kind, const QString& sensor, const engine::Recording& recording, QString& error) {
    const bool mag = kind == QLatin1String("mag");
    const engine::CalibrationKind calibration = mag ? engine::CalibrationKind::Mag : engine::CalibrationKind::Gyro;
    if (sensor.isEmpty()) {
        std::string key = engine::findCalibrationStream(recording, calibration, sensor);
        if (key.empty()) {
            error = mag ? tr("%1: no magnetometer stream (lis3mdl, imu or bno055)").arg(qs(recording.path))
                        : tr("%1: no gyroscope stream (lsm6ds33, imu or bno055)").arg(qs(recording.path));
        }
        return key;
    }
    // A named sensor selects its one stream; when the file lacks it, the fit names the missing stream.
    const std::vector<std::string> candidates = engine::calibrationStreamCandidates(calibration, sensor);
    if (!candidates.empty()) {
        return candidates.front();
    }
    if (sensor == QLatin1String("lis3mdl")) {
        error = tr("--sensor lis3mdl: the LIS3MDL is a magnetometer; use lsm6ds33 or bno055 for gyro");
    } else if (sensor == QLatin1String("lsm6ds33")) {
        error = tr("--sensor lsm6ds33: the LSM6DS33 has no magnetometer; use lis3mdl or bno055 for mag");
    } else {
        error = tr("--sensor must be lis3mdl, bno055 or lsm6ds33, not '%1'").arg(sensor);
    }
    return {};
}

void magSummary(QTextStream& out, const engine::MagFitResult& r, const QString& file, const std::string& stream,
                const std::string& unit) {
    out << tr("Magnetometer calibration of %1 (%2), %3 samples from %4")
               .arg(qs(stream), qs(unit))
               .arg(r.samples)
               .arg(file)
        << "\n";
    if (r.skippedInvalid > 0) {
        out << tr("%1 samples flagged invalid were left out").arg(r.skippedInvalid) << "\n";
    }
    out << tr("m_cal = Ca·m + Cb maps the field onto the unit sphere:") << "\n";
    for (uint8_t i = 0; i < 3; ++i) {
        out << (i == 0 ? "  Ca = [" : "       [") << vec(r.calibration.ca.row(i), 6) << " ]\n";
    }
    out << "  Cb = [" << vec(r.calibration.cb, 6) << " ]\n";
    out << tr("Residual (RMS of |m_cal| − 1): %1 (max %2)")
               .arg(r.calibration.residual, 0, 'f', 5)
               .arg(r.residualMax, 0, 'f', 4)
        << "\n";
    out << tr("Sphere coverage: %1 % of %2 equal-area regions; largest gap %3° around (%4, %5, %6)")
               .arg(100.0 * r.coverage.fraction, 0, 'f', 0)
               .arg(r.coverage.regions)
               .arg(r.coverage.largestGapDeg, 0, 'f', 1)
               .arg(r.coverage.largestGapCentre.x, 0, 'f', 2)
               .arg(r.coverage.largestGapCentre.y, 0, 'f', 2)
               .arg(r.coverage.largestGapCentre.z, 0, 'f', 2)
        << "\n";
    out << tr("Field radius (geometric mean of the ellipsoid's semi-axes): %1 %2")
               .arg(r.fieldRadius, 0, 'g', 5)
               .arg(qs(unit))
        << "\n";
    for (const std::string& w : r.warnings) {
        out << tr("Warning: %1").arg(qs(w)) << "\n";
    }
}

void gyroSummary(QTextStream& out, const engine::GyroFitResult& r, const QString& file) {
    out << tr("Gyro calibration of %1 (%2), %3 samples from %4").arg(qs(r.stream), qs(r.unit)).arg(r.samples).arg(file)
        << "\n";
    out << tr("Driven: the %1 motor, seen by the %2 axis (sign %3, %4)")
               .arg(r.motor == core::motion::Motor::Base ? tr("base") : tr("top"))
               .arg(QString::fromLatin1(axisName(r.axis)))
               .arg(r.axisSign > 0 ? QStringLiteral("+1") : QStringLiteral("-1"))
               .arg(r.axisDetected ? tr("detected by the largest variance") : tr("as given"))
        << "\n";
    out << tr("Timing: t_recording = %1·t_jig %2 %3 s (correlation %4)")
               .arg(r.clockRatio, 0, 'f', 6)
               .arg(r.timeOffsetS < 0.0 ? QStringLiteral("-") : QStringLiteral("+"))
               .arg(std::fabs(r.timeOffsetS), 0, 'f', 3)
               .arg(std::fabs(r.correlation), 0, 'f', 4)
        << "\n";
    out << tr("Windows (mean reading, °/s):") << "\n";
    for (const engine::GyroWindow& w : r.windows) {
        const QString what = w.command < 0 ? tr("rest") : tr("cmd %1").arg(w.command + 1);
        out << QStringLiteral("  %1 %2 °/s  %3–%4 s  n %5  %6\n")
                   .arg(what, -8)
                   .arg(w.commandedDps, 6, 'f', 0)
                   .arg(w.start, 7, 'f', 2)
                   .arg(w.end, 7, 'f', 2)
                   .arg(w.samples, 5)
                   .arg(vec(w.mean, 3));
    }
    out << tr("Fit per axis, reading = slope·v + offset (95 % confidence):") << "\n";
    for (uint8_t a = 0; a < 3; ++a) {
        const engine::LineFit& f = r.fits[a];
        out << QStringLiteral("  %1: slope %2 ± %3, offset %4 ± %5 °/s, residual %6 °/s\n")
                   .arg(QString::fromLatin1(axisName(a)))
                   .arg(f.slope, 10, 'f', 6)
                   .arg(f.slopeCi95, 0, 'f', 6)
                   .arg(f.offset, 9, 'f', 4)
                   .arg(f.offsetCi95, 0, 'f', 4)
                   .arg(f.residualStd, 0, 'f', 4);
    }
    out << tr("Gain (1/|slope|) of the %1 axis: %2 ± %3; the other axes are not excited by this run (gain 1)")
               .arg(QString::fromLatin1(axisName(r.axis)))
               .arg(r.calibration.gain[r.axis], 0, 'f', 6)
               .arg(r.gainCi95[r.axis], 0, 'f', 6)
        << "\n";
    out << (r.biasFromRest ? tr("Bias from %1 rest samples, °/s:").arg(r.restSamples)
                           : tr("Bias from the fit's offset (the run has no rest), °/s:"))
        << " " << vec(r.calibration.bias, 4) << "  (± " << vec(r.biasCi95, 4) << ")\n";
    if (std::isfinite(r.rampAccelerationDps2)) {
        out << tr("Jig ramp acceleration: %1 ± %2 °/s² (reading as delivered: %3 ± %4) over %5 ramps")
                   .arg(r.rampAccelerationDps2, 0, 'f', 2)
                   .arg(r.rampAccelerationCi95, 0, 'f', 2)
                   .arg(r.rampAccelerationRawDps2, 0, 'f', 2)
                   .arg(r.rampAccelerationRawCi95, 0, 'f', 2)
                   .arg(r.ramps.size())
            << "\n";
    }
    for (const std::string& w : r.warnings) {
        out << tr("Warning: %1").arg(qs(w)) << "\n";
    }
}

}  // namespace

int runCalibrate(const QStringList& arguments, Io& io) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        tr("Magnetometer ellipsoid calibration (mag) or gyro bias and gain from a jig speed-step run (gyro)."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("kind"), tr("mag or gyro"));
    parser.addPositionalArgument(QStringLiteral("file"), tr("Recording (lab .mat, BROAD .mat, CSV)"));
    const QCommandLineOption sensorOption(QStringLiteral("sensor"), tr("lis3mdl, bno055 or lsm6ds33."),
                                          QStringLiteral("SENSOR"));
    const QCommandLineOption jsonOption(QStringLiteral("json"), tr("Write the result as JSON to OUT (- = stdout)."),
                                        QStringLiteral("OUT"));
    const QCommandLineOption regionsOption(QStringLiteral("regions"),
                                           tr("mag: equal-area regions of the sphere coverage (default 100)."),
                                           QStringLiteral("N"), QStringLiteral("100"));
    const QCommandLineOption marginOption(QStringLiteral("margin"),
                                          tr("gyro: seconds trimmed from both ends of every window (default 0.5)."),
                                          QStringLiteral("S"), QStringLiteral("0.5"));
    const QCommandLineOption axisOption(QStringLiteral("axis"),
                                        tr("gyro: the axis that sees the motor, x, y or z (default: detected)."),
                                        QStringLiteral("AXIS"));
    parser.addOptions({sensorOption, jsonOption, regionsOption, marginOption, axisOption});
    if (const auto exit = parseCommandLine(parser, arguments, QStringLiteral("calibrate"), io)) {
        return *exit;
    }
    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 2 ||
        (positional.at(0) != QLatin1String("mag") && positional.at(0) != QLatin1String("gyro"))) {
        io.err << tr("Usage: rimu calibrate mag|gyro FILE [--sensor lis3mdl|bno055|lsm6ds33] [--json OUT|-]") << "\n";
        return kUsageError;
    }
    const QString& kind = positional.at(0);
    const QString& file = positional.at(1);
    bool ok = false;
    const uint32_t regions = parser.value(regionsOption).toUInt(&ok);
    if (!ok || regions < 1 || regions > 100000) {
        io.err << tr("rimu calibrate: --regions needs an integer from 1 to 100000, not '%1'")
                      .arg(parser.value(regionsOption))
               << "\n";
        return kUsageError;
    }
    engine::GyroFitOptions gyroOptions;
    gyroOptions.marginS = parser.value(marginOption).toDouble(&ok);
    if (!ok || !(gyroOptions.marginS >= 0.0) || gyroOptions.marginS > 60.0) {
        io.err << tr("rimu calibrate: --margin needs seconds from 0 to 60, not '%1'").arg(parser.value(marginOption))
               << "\n";
        return kUsageError;
    }
    if (parser.isSet(axisOption)) {
        const QString axis = parser.value(axisOption).toLower();
        if (axis != QLatin1String("x") && axis != QLatin1String("y") && axis != QLatin1String("z")) {
            io.err << tr("rimu calibrate: --axis must be x, y or z, not '%1'").arg(parser.value(axisOption)) << "\n";
            return kUsageError;
        }
        gyroOptions.axis = static_cast<uint8_t>(axis.at(0).toLatin1() - 'x');
    }
    const QString sensor = parser.value(sensorOption).toLower();
    if (!sensor.isEmpty() && sensor != QLatin1String("lis3mdl") && sensor != QLatin1String("bno055") &&
        sensor != QLatin1String("lsm6ds33")) {
        io.err << tr("rimu calibrate: --sensor must be lis3mdl, bno055 or lsm6ds33, not '%1'").arg(sensor) << "\n";
        return kUsageError;
    }
    const bool jsonToStdout = parser.isSet(jsonOption) && parser.value(jsonOption) == QLatin1String("-");

    try {
        const engine::Recording recording = engine::loadRecording(file.toStdString());
        QString error;
        const std::string stream = streamFor(kind, sensor, recording, error);
        if (stream.empty()) {
            io.err << "rimu calibrate: " << error << "\n";
            return kInputError;
        }
        QJsonObject json;
        if (kind == QLatin1String("mag")) {
            engine::MagFitOptions options;
            options.coverageRegions = regions;
            const engine::MagFitResult result = engine::fitMagCalibration(recording, stream, options);
            const std::string unit = recording.stream(stream)->unit;
            json = engine::magCalibrationJson(result, file, stream, unit);
            if (!jsonToStdout) {
                magSummary(io.out, result, file, stream, unit);
            }
        } else {
            const engine::GyroFitResult result = engine::fitGyroSpeedSteps(recording, stream, gyroOptions);
            json = engine::gyroCalibrationJson(result, file);
            if (!jsonToStdout) {
                gyroSummary(io.out, result, file);
            }
        }
        io.out.flush();
        if (parser.isSet(jsonOption) && !writeJson(QJsonDocument(json), parser.value(jsonOption), io)) {
            return kInputError;
        }
    } catch (const engine::InputError& e) {
        io.err << "rimu calibrate: " << QString::fromUtf8(e.what()) << "\n";
        return kInputError;
    } catch (const std::exception& e) {
        // Not expected (the engine reports bad input as InputError), but never a crash.
        io.err << tr("rimu calibrate: failed: %1").arg(QString::fromUtf8(e.what())) << "\n";
        return kInputError;
    }
    return 0;
}

}  // namespace rimu::cli
