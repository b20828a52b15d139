// SPDX-License-Identifier: Apache-2.0
// `rimu align YAW_RUN PITCH_RUN [--json OUT|-] [--sync FILE]` (product.md): the misalignment polynomials of
// `yaw_compensation.m` / `pitch_compensation.m` (reference-method.md §5.7) with their 95 % coefficient intervals, and
// optionally the time-synchronisation report of a jig run. `rimu align --sync FILE` prints the report alone.
// `rimu align --offset RUN [--filter NAME]` estimates the constant rotation between the IMU and the jig's top plate
// from the static windows of a jig run (Markley averaging, calib/Alignment.hpp) instead of the polynomials.
// The JSON has the shape `loadAlignmentPolynomials` reads ({"pol_yaw": {"coefficients": [p1..p5], ...}, ...}, or
// {"offset": {"quaternion": [w, x, y, z], ...}}), so it can be given to `rimu bench --alignment`.
// Exit status: 0 done, 1 bad input, 2 bad command line.
#include "cli/CliSupport.hpp"
#include "cli/Command.hpp"
#include "engine/Errors.hpp"
#include "engine/calib/Alignment.hpp"
#include "engine/calib/TimeSync.hpp"
#include "engine/io/Import.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryFile>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <string>

namespace rimu::cli {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }
QString qs(const std::string& s) { return QString::fromStdString(s); }

constexpr int kInputError = 1;
constexpr int kUsageError = 2;

const auto& kSetNames = engine::kAlignmentPolynomialNames;

QJsonObject syncJson(const QString& file, const engine::TimeSyncReport& r) {
    QJsonObject o;
    o[QStringLiteral("file")] = file;
    o[QStringLiteral("expected_total_s")] = number(r.expectedTotal);
    o[QStringLiteral("measured_total_s")] = number(r.measuredTotal);
    o[QStringLiteral("ratio2")] = number(r.ratio2);
    o[QStringLiteral("rate")] = number(r.rate);
    o[QStringLiteral("offset_s")] = number(r.offset);
    o[QStringLiteral("residual_std_s")] = number(r.residualStd);
    o[QStringLiteral("duration_diff_mean_s")] = number(r.durationDiffMean);
    o[QStringLiteral("duration_diff_std_s")] = number(r.durationDiffStd);
    o[QStringLiteral("lag_s")] = r.lagSeconds ? number(*r.lagSeconds) : QJsonValue(QJsonValue::Null);
    QJsonArray cmds;
    for (const engine::CommandTiming& c : r.commands) {
        QJsonObject j;
        j[QStringLiteral("expected_start_s")] = number(c.expectedStart);
        j[QStringLiteral("expected_duration_s")] = number(c.expectedDuration);
        j[QStringLiteral("reply_start_s")] = number(c.replyStart);
        j[QStringLiteral("reply_duration_s")] = number(c.replyDuration);
        j[QStringLiteral("scale")] = number(c.scale);
        j[QStringLiteral("residual_s")] = number(c.residual);
        cmds.append(j);
    }
    o[QStringLiteral("commands")] = cmds;
    return o;
}

void fitSummary(QTextStream& out, const char* name, const engine::Poly4Fit& f) {
    out << "  " << QString::fromLatin1(name).leftJustified(16);
    for (size_t c = 0; c < 5; ++c) {
        out << QStringLiteral(" %1±%2").arg(f.poly.p[c], 11, 'e', 3).arg(f.ci95[c], 0, 'e', 1);
    }
    out << tr("  sse %1 dfe %2 xlim [%3, %4]")
               .arg(f.sse, 0, 'e', 3)
               .arg(f.dfe)
               .arg(f.xMin, 0, 'f', 4)
               .arg(f.xMax, 0, 'f', 4)
        << "\n";
}

void setSummary(QTextStream& out, const QString& file, const engine::AlignmentSetFit& s, size_t set) {
    out << tr("%1 (%2 profile, x = jig %3, %4 points), coefficients p1 (x⁴) … p5 with 95 % intervals, rad:")
               .arg(file, qs(s.profile), s.axis == 0 ? QStringLiteral("yaw") : QStringLiteral("pitch"))
               .arg(s.points.angle.size())
        << "\n";
    for (size_t a = 0; a < 3; ++a) {
        fitSummary(out, kSetNames[set][a], s.fits[a]);
    }
    QStringList lags;
    for (size_t i = 0; i < s.filters.size(); ++i) {
        lags << QStringLiteral("%1 %2").arg(qs(s.filters[i])).arg(s.lags[i]);
    }
    out << tr("  lags (samples): %1").arg(lags.join(QStringLiteral(", "))) << "\n";
}

void offsetSummary(QTextStream& out, const QString& file, const engine::ConstantOffsetFit& f) {
    const engine::Quat& m = f.offset;
    out << tr("Constant offset of %1 (%2 profile, filter %3, %4 static windows, lag %5 samples%6):")
               .arg(file, qs(f.profile), qs(f.filter))
               .arg(f.windows.size())
               .arg(f.lag)
               .arg(f.lagApplied || f.lag == 0 ? QString() : tr(", not applied"))
        << "\n"
        << tr("  q_off = [%1, %2, %3, %4]: 'ZXY' yaw %5°, roll %6°, pitch %7° (%8° in all)")
               .arg(m.w, 0, 'f', 9)
               .arg(m.x, 0, 'f', 9)
               .arg(m.y, 0, 'f', 9)
               .arg(m.z, 0, 'f', 9)
               .arg(f.eulerDeg.x, 0, 'f', 4)
               .arg(f.eulerDeg.y, 0, 'f', 4)
               .arg(f.eulerDeg.z, 0, 'f', 4)
               .arg(f.angleDeg, 0, 'f', 4)
        << "\n"
        << tr("  spread over the windows (σ): yaw %1°, roll %2°, pitch %3°")
               .arg(f.spreadDeg.x, 0, 'f', 4)
               .arg(f.spreadDeg.y, 0, 'f', 4)
               .arg(f.spreadDeg.z, 0, 'f', 4)
        << "\n"
        << tr("  residual against the jig (RMS over the window samples): before yaw %1°, roll %2°, pitch %3° (%4° "
              "in all); after yaw %5°, roll %6°, pitch %7° (%8°)")
               .arg(f.residualBeforeDeg.x, 0, 'f', 4)
               .arg(f.residualBeforeDeg.y, 0, 'f', 4)
               .arg(f.residualBeforeDeg.z, 0, 'f', 4)
               .arg(f.residualBeforeAngleDeg, 0, 'f', 4)
               .arg(f.residualAfterDeg.x, 0, 'f', 4)
               .arg(f.residualAfterDeg.y, 0, 'f', 4)
               .arg(f.residualAfterDeg.z, 0, 'f', 4)
               .arg(f.residualAfterAngleDeg, 0, 'f', 4)
        << "\n";
    for (const engine::Vec3& a : f.unobservableAxes) {
        out << tr("  the jig never turned about the IMU axis [%1, %2, %3]: the rotation about it is not observable "
                  "(left at zero)")
                   .arg(a.x, 0, 'f', 3)
                   .arg(a.y, 0, 'f', 3)
                   .arg(a.z, 0, 'f', 3)
            << "\n";
    }
    if (!f.converged) {
        out << tr("  the iteration did not converge in %1 steps").arg(f.iterations) << "\n";
    }
}

void syncSummary(QTextStream& out, const QString& file, const engine::TimeSyncReport& r) {
    out << tr("Time sync of %1 (%2 commands):").arg(file).arg(r.commands.size()) << "\n"
        << tr("  'E' − 'S' measured %1 s, reconstructed %2 s")
               .arg(r.measuredTotal, 0, 'f', 3)
               .arg(r.expectedTotal, 0, 'f', 3)
        << "\n"
        << tr("  ratio(2) %1, fitted clock rate %2, offset %3 ms, reply residual σ %4 ms")
               .arg(r.ratio2, 0, 'f', 6)
               .arg(r.rate, 0, 'f', 6)
               .arg(r.offset * 1e3, 0, 'f', 1)
               .arg(r.residualStd * 1e3, 0, 'f', 1)
        << "\n"
        << tr("  reply − nominal duration per command: mean %1 ms, σ %2 ms")
               .arg(r.durationDiffMean * 1e3, 0, 'f', 1)
               .arg(r.durationDiffStd * 1e3, 0, 'f', 1)
        << "\n";
    if (r.lagSeconds) {
        out << tr("  lag %1 s").arg(*r.lagSeconds, 0, 'f', 2) << "\n";
    }
}

/// The jig run of `path` prepared with `options` (and the recording kept for its reply times).
struct PreparedRun {
    engine::Recording recording;
    std::unique_ptr<engine::JigEvaluation> evaluation;
};

PreparedRun prepare(const QString& path, const engine::JigEvalOptions& options) {
    PreparedRun r;
    r.recording = engine::loadRecording(path.toStdString());
    if (r.recording.kind != engine::RecordingKind::JigRun || !r.recording.jig) {
        throw engine::InputError(tr("%1: not a jig run (no jig command list)").arg(path).toStdString());
    }
    r.evaluation = std::make_unique<engine::JigEvaluation>(r.recording, options);
    return r;
}

}  // namespace

int runAlign(const QStringList& arguments, Io& io) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        tr("Misalignment polynomials (4th order vs the jig angle) from a yaw and a pitch alignment run, as "
           "yaw_compensation.m and pitch_compensation.m; optionally the time-synchronisation report of a jig run."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("yaw_run"), tr("Yaw alignment run (10° base moves)"));
    parser.addPositionalArgument(QStringLiteral("pitch_run"), tr("Pitch alignment run (10° top moves)"));
    const QCommandLineOption jsonOption(QStringLiteral("json"), tr("Write the result as JSON to OUT (- = stdout)."),
                                        QStringLiteral("OUT"));
    const QCommandLineOption profileOption(QStringLiteral("profile"),
                                           tr("Evaluation profile of the yaw run: dissertation (default) or default."),
                                           QStringLiteral("NAME"), QStringLiteral("dissertation"));
    const QCommandLineOption pitchProfileOption(
        QStringLiteral("pitch-profile"),
        tr("Evaluation profile of the pitch run (default: default; the dissertation's lag degenerates when the jig "
           "yaw never moves)."),
        QStringLiteral("NAME"), QStringLiteral("default"));
    const QCommandLineOption scenarioOption(QStringLiteral("scenario"),
                                            tr("Sensor scenario 1..8 (default 8) or iv (inverse-variance)."),
                                            QStringLiteral("N"), QStringLiteral("8"));
    const QCommandLineOption magCalOption(QStringLiteral("mag-cal"),
                                          tr("LIS3MDL calibration file (default: looked for next to each recording)."),
                                          QStringLiteral("FILE"));
    const QCommandLineOption alignmentOption(
        QStringLiteral("alignment"),
        tr("Alignment polynomials applied before the fit (default: none; a file next to the recording is ignored)."),
        QStringLiteral("FILE"));
    const QCommandLineOption syncOption(QStringLiteral("sync"),
                                        tr("Also report the command timing (replies vs reconstruction) of FILE."),
                                        QStringLiteral("FILE"));
    const QCommandLineOption offsetOption(
        QStringLiteral("offset"),
        tr("Estimate the constant IMU-to-jig rotation from the static windows of RUN instead of the polynomials "
           "(profile: default unless --profile is given)."),
        QStringLiteral("RUN"));
    const QCommandLineOption filterOption(
        QStringLiteral("filter"),
        tr("Estimator of --offset (default: bno when the run has the BNO055 quaternion, else madgwick)."),
        QStringLiteral("NAME"));
    parser.addOptions({jsonOption, profileOption, pitchProfileOption, scenarioOption, magCalOption, alignmentOption,
                       syncOption, offsetOption, filterOption});
    if (const auto exit = parseCommandLine(parser, arguments, QStringLiteral("align"), io)) {
        return *exit;
    }
    const QStringList positional = parser.positionalArguments();
    const bool offsetMode = parser.isSet(offsetOption);
    const bool syncOnly = positional.isEmpty() && parser.isSet(syncOption) && !offsetMode;
    if ((positional.size() != 2 && !syncOnly && !offsetMode) || (offsetMode && !positional.isEmpty())) {
        io.err << tr("Usage: rimu align YAW_RUN PITCH_RUN [--json OUT|-] [--sync FILE] | rimu align --sync FILE | "
                     "rimu align --offset RUN [--filter NAME] [--json OUT|-]")
               << "\n";
        return kUsageError;
    }
    if (offsetMode && parser.isSet(alignmentOption)) {
        io.err << tr("rimu align: --offset estimates the offset of the raw estimates; it takes no --alignment") << "\n";
        return kUsageError;
    }
    if (parser.isSet(filterOption) && !offsetMode) {
        io.err << tr("rimu align: --filter applies to --offset only (the polynomials average the five estimators)")
               << "\n";
        return kUsageError;
    }
    const std::string offsetFilter = parser.value(filterOption).trimmed().toLower().toStdString();
    if (parser.isSet(filterOption)) {
        const auto& names = engine::JigEvaluation::filterNames();
        if (std::find(names.begin(), names.end(), offsetFilter) == names.end()) {
            io.err << tr("rimu align: --filter: unknown filter '%1' (see rimu bench --list-filters)")
                          .arg(parser.value(filterOption))
                   << "\n";
            return kUsageError;
        }
    }
    engine::JigEvalOptions yawOptions;
    engine::JigEvalOptions pitchOptions;
    if (!engine::profileFromName(parser.value(profileOption).toStdString(), yawOptions.profile)) {
        io.err << tr("rimu align: --profile: unknown profile '%1' (dissertation or default)")
                      .arg(parser.value(profileOption))
               << "\n";
        return kUsageError;
    }
    if (!engine::profileFromName(parser.value(pitchProfileOption).toStdString(), pitchOptions.profile)) {
        io.err << tr("rimu align: --pitch-profile: unknown profile '%1' (dissertation or default)")
                      .arg(parser.value(pitchProfileOption))
               << "\n";
        return kUsageError;
    }
    if (offsetMode && !parser.isSet(profileOption)) {
        yawOptions.profile =
            engine::EvalProfile::Default;  // rest detection, robust lag: the dissertation never did this
    }
    uint8_t scenario = 8;
    if (!engine::scenarioFromName(parser.value(scenarioOption).toStdString(), scenario)) {
        io.err << tr("rimu align: --scenario: '%1' is not a scenario (1..8 or iv)").arg(parser.value(scenarioOption))
               << "\n";
        return kUsageError;
    }
    const bool jsonToStdout = parser.isSet(jsonOption) && parser.value(jsonOption) == QLatin1String("-");

    try {
        // Without --alignment the misalignment itself is fitted: an all-zero set keeps the evaluation from picking
        // up alignment_polynomials.csv next to the recording (or the dissertation profile's published fallback).
        QTemporaryFile zeroSet(QDir::tempPath() + QStringLiteral("/rimu-align-none-XXXXXX.json"));
        std::string alignmentPath = parser.value(alignmentOption).toStdString();
        if (alignmentPath.empty()) {
            QJsonObject zero;
            for (const auto& set : kSetNames) {
                for (const char* name : set) {
                    zero[QLatin1String(name)] = QJsonArray{0.0, 0.0, 0.0, 0.0, 0.0};
                }
            }
            const QByteArray bytes = QJsonDocument(zero).toJson();
            if (!zeroSet.open() || zeroSet.write(bytes) != bytes.size() || !zeroSet.flush()) {
                io.err << tr("rimu align: cannot write a temporary file in %1").arg(QDir::tempPath()) << "\n";
                return kInputError;
            }
            alignmentPath = zeroSet.fileName().toStdString();
        }
        for (engine::JigEvalOptions* o : {&yawOptions, &pitchOptions}) {
            o->scenario = scenario;
            o->magCalibrationPath = parser.value(magCalOption).toStdString();
            o->alignmentPath = alignmentPath;
        }
        const auto cleanNotes = [&](engine::AlignmentSetFit& s) {
            std::vector<std::string> kept;
            for (const std::string& n : s.notes) {
                if (n.find(zeroSet.fileName().toStdString()) == std::string::npos || zeroSet.fileName().isEmpty()) {
                    kept.push_back(n);
                }
            }
            if (parser.value(alignmentOption).isEmpty()) {
                kept.push_back(tr("no alignment polynomials applied before the fit").toStdString());
            }
            s.notes = kept;
        };

        QJsonObject json;
        if (offsetMode) {
            const QString file = parser.value(offsetOption);
            const PreparedRun run = prepare(file, yawOptions);
            engine::OffsetOptions offsetOptions;
            offsetOptions.filter = !offsetFilter.empty()           ? offsetFilter
                                   : run.recording.bnoQuat.empty() ? std::string("madgwick")
                                                                   : std::string("bno");
            engine::ConstantOffsetFit fit = engine::fitConstantOffset(run.recording, *run.evaluation, offsetOptions);
            std::vector<std::string> kept;
            for (const std::string& n : fit.notes) {
                if (n.find(zeroSet.fileName().toStdString()) == std::string::npos) {
                    kept.push_back(n);
                }
            }
            fit.notes = kept;
            json = engine::constantOffsetToJson(fit, file.toStdString());
            if (!jsonToStdout) {
                offsetSummary(io.out, file, fit);
            }
        } else if (!syncOnly) {
            const QString& yawFile = positional.at(0);
            const QString& pitchFile = positional.at(1);
            const PreparedRun yawRun = prepare(yawFile, yawOptions);
            engine::AlignmentSetFit yawSet = engine::fitAlignmentSet(yawRun.recording, *yawRun.evaluation, 0);
            cleanNotes(yawSet);
            const PreparedRun pitchRun = prepare(pitchFile, pitchOptions);
            engine::AlignmentSetFit pitchSet = engine::fitAlignmentSet(pitchRun.recording, *pitchRun.evaluation, 2);
            cleanNotes(pitchSet);
            json = engine::alignmentToJson(yawSet, pitchSet, yawFile.toStdString(), pitchFile.toStdString());
            if (!jsonToStdout) {
                setSummary(io.out, yawFile, yawSet, 0);
                setSummary(io.out, pitchFile, pitchSet, 1);
            }
        }
        if (parser.isSet(syncOption)) {
            const QString syncFile = parser.value(syncOption);
            const PreparedRun run = prepare(syncFile, pitchOptions);
            // The lag of the BNO055's own estimate (no filter parameters involved), or Madgwick's without one.
            const std::string filter = run.recording.bnoQuat.empty() ? "madgwick" : "bno";
            const engine::FilterEvaluation e = run.evaluation->evaluate(filter);
            const double rate = run.recording.rateHz > 0.0 ? run.recording.rateHz : 100.0;
            const engine::TimeSyncReport report = engine::timeSyncReport(run.recording, e.lag / rate);
            QJsonObject s = syncJson(syncFile, report);
            s[QStringLiteral("lag_filter")] = qs(filter);
            s[QStringLiteral("lag_profile")] = QString::fromLatin1(engine::profileName(pitchOptions.profile));
            json[QStringLiteral("sync")] = s;
            if (!jsonToStdout) {
                syncSummary(io.out, syncFile, report);
            }
        }
        io.out.flush();
        if (parser.isSet(jsonOption) && !writeJson(QJsonDocument(json), parser.value(jsonOption), io)) {
            return kInputError;
        }
    } catch (const engine::InputError& e) {
        io.err << "rimu align: " << QString::fromUtf8(e.what()) << "\n";
        return kInputError;
    } catch (const std::exception& e) {
        io.err << tr("rimu align: failed: %1").arg(QString::fromUtf8(e.what())) << "\n";
        return kInputError;
    }
    return 0;
}

}  // namespace rimu::cli
