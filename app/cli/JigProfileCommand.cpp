// SPDX-License-Identifier: Apache-2.0
// `rimu jig check|preview|template` (product.md): validation of a motion profile (JSON or JavaScript) against every
// limit of the jig, its duration, per-command table and angle/speed curve from core's planner, and template
// profiles written as JSON. Exit status: 0 done (valid), 1 invalid profile or bad input, 2 bad command line.
//
//   rimu jig check PROFILE [--time-limit S]
//   rimu jig preview PROFILE [--rate HZ] [--model firmware|reference] [--csv OUT|-] [--json OUT|-] [--time-limit S]
//   rimu jig template NAME [--seed N] [--count N] [--duration S] [--out FILE] | rimu jig template --list
#include "cli/CliSupport.hpp"
#include "cli/Command.hpp"
#include "devices/profile/MotionProfile.hpp"
#include "devices/profile/ProfileJson.hpp"
#include "devices/profile/ProfilePreview.hpp"
#include "devices/profile/ProfileScript.hpp"
#include "devices/profile/ProfileTemplates.hpp"
#include "engine/Errors.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>

#include <cmath>

namespace rimu::cli {
namespace {

namespace dv = rimu::devices;

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }

constexpr int kInvalid = 1;
constexpr int kUsageError = 2;

QString usage() {
    return tr(
        "Usage: rimu jig check PROFILE [--time-limit S]\n"
        "       rimu jig preview PROFILE [--rate HZ] [--model firmware|reference] [--csv OUT|-] [--json OUT|-]\n"
        "       rimu jig template NAME [--seed N] [--count N] [--duration S] [--out FILE] | --list");
}

QCommandLineOption timeLimitOption() {
    return QCommandLineOption(QStringLiteral("time-limit"), tr("Time limit of a profile script, s (default 2)."),
                              QStringLiteral("S"), QStringLiteral("2"));
}

/// Parses `arguments` (argv[0] = the sub-command); prints the error or the help. Returns -1 to go on, or the exit
/// status.
int parse(QCommandLineParser& parser, const QStringList& arguments, const QString& name, Io& io) {
    parser.addHelpOption();
    return parseCommandLine(parser, arguments, QStringLiteral("jig ") + name, io).value_or(-1);
}

double positiveNumber(const QCommandLineParser& parser, const QString& option) {
    bool ok = false;
    const double v = parser.value(option).toDouble(&ok);
    if (!ok || !std::isfinite(v) || v <= 0.0) {
        throw engine::InputError(
            tr("--%1: '%2' is not a positive number").arg(option, parser.value(option)).toStdString());
    }
    return v;
}

/// Loads a profile; a script's print() lines go to stderr.
dv::MotionProfile load(const QString& path, const QCommandLineParser& parser, Io& io) {
    dv::ScriptOptions options;
    options.timeLimitS = positiveNumber(parser, QStringLiteral("time-limit"));
    if (QFileInfo(path).suffix().compare(QLatin1String("js"), Qt::CaseInsensitive) != 0) {
        return dv::loadProfileJson(path);
    }
    QStringList log;
    try {
        dv::MotionProfile p = dv::loadProfileScript(path, options, &log);
        for (const QString& line : log) {
            io.err << path << ": print: " << line << "\n";
        }
        return p;
    } catch (const engine::InputError&) {
        for (const QString& line : log) {
            io.err << path << ": print: " << line << "\n";
        }
        throw;
    }
}

/// Prints every issue to stderr; returns true when the profile has errors (and then prints the count).
bool report(const QString& path, const std::vector<dv::ProfileIssue>& issues, Io& io) {
    for (const dv::ProfileIssue& i : issues) {
        io.err << i.toString(path) << "\n";
    }
    if (!dv::hasErrors(issues)) {
        return false;
    }
    io.err << tr("%1: invalid: %2 errors, %3 warnings")
                  .arg(path)
                  .arg(dv::countIssues(issues, dv::IssueSeverity::Error))
                  .arg(dv::countIssues(issues, dv::IssueSeverity::Warning))
           << "\n";
    return true;
}

int runCheck(const QStringList& arguments, Io& io) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        tr("Validates a jig profile (JSON or .js script) against every limit of the jig."));
    parser.addPositionalArgument(QStringLiteral("profile"), tr("Profile file (.json or .js)"));
    parser.addOption(timeLimitOption());
    if (const int rc = parse(parser, arguments, QStringLiteral("check"), io); rc >= 0) {
        return rc;
    }
    if (parser.positionalArguments().size() != 1) {
        io.err << usage() << "\n";
        return kUsageError;
    }
    const QString path = parser.positionalArguments().at(0);
    try {
        const dv::MotionProfile profile = load(path, parser, io);
        const std::vector<dv::ProfileIssue> issues = dv::validateProfile(profile);
        if (report(path, issues, io)) {
            return kInvalid;
        }
        dv::PreviewOptions options;
        options.curve = false;
        const dv::ProfilePreview preview = dv::previewProfile(profile, options);
        const int warnings = dv::countIssues(issues, dv::IssueSeverity::Warning);
        io.out << tr("%1: valid, %2 commands, %3 s")
                      .arg(path)
                      .arg(profile.commands.size())
                      .arg(preview.durationS, 0, 'f', 3);
        if (warnings > 0) {
            io.out << tr(", %1 warnings").arg(warnings);
        }
        io.out << "\n";
        return 0;
    } catch (const engine::InputError& e) {
        io.err << "rimu jig check: " << QString::fromStdString(e.what()) << "\n";
        return kInvalid;
    }
}

QString motorCell(const dv::PreviewMotor& m) {
    if (m.wait) {
        return tr("wait %1 ms").arg(m.steps).leftJustified(24);
    }
    QString s =
        QStringLiteral("%1%2 °/s × %3").arg(m.speed > 0 ? QStringLiteral("+") : QString()).arg(m.speed).arg(m.steps);
    if (m.cruiseDps != m.speed) {
        s += tr(" (peak %1)").arg(std::abs(int(m.cruiseDps)));
    }
    return s.leftJustified(24);
}

void printTable(const QString& path, const dv::MotionProfile& profile, const dv::ProfilePreview& p, Io& io) {
    io.out << tr("%1%2: %3 commands, %4 s (firmware schedule), %5 s nominal, %6 s reference (reconstructCinematic)")
                  .arg(path, profile.name.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(profile.name))
                  .arg(p.commands.size())
                  .arg(p.durationS, 0, 'f', 3)
                  .arg(p.nominalDurationS, 0, 'f', 3)
                  .arg(p.referenceDurationS, 0, 'f', 3)
           << "\n";
    io.out << tr("  end: base %1°, top %2°; largest base excursion %3°")
                  .arg(p.endBaseDeg, 0, 'f', 4)
                  .arg(p.endTopDeg, 0, 'f', 4)
                  .arg(p.maxBaseExcursionDeg, 0, 'f', 4)
           << "\n";
    io.out << QStringLiteral("%1 %2 %3  %4 %5 %6 %7")
                  .arg(tr("#"), 5)
                  .arg(tr("start s"), 9)
                  .arg(tr("dur s"), 8)
                  .arg(tr("base").leftJustified(24))
                  .arg(tr("base end°"), 10)
                  .arg(QStringLiteral("  ") + tr("top").leftJustified(24))
                  .arg(tr("top end°"), 10)
           << "\n";
    for (const dv::PreviewCommand& c : p.commands) {
        io.out << QStringLiteral("%1 %2 %3  %4 %5   %6 %7")
                      .arg(c.index, 5)
                      .arg(c.startS, 9, 'f', 3)
                      .arg(c.durationS, 8, 'f', 3)
                      .arg(motorCell(c.base))
                      .arg(c.base.endDeg, 10, 'f', 4)
                      .arg(motorCell(c.top))
                      .arg(c.top.endDeg, 10, 'f', 4)
               << "\n";
    }
}

int runPreview(const QStringList& arguments, Io& io) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        tr("Duration, per-command table and angle/speed curve of a jig profile, from "
           "core's planner (firmware step schedule) or the MATLAB reference."));
    parser.addPositionalArgument(QStringLiteral("profile"), tr("Profile file (.json or .js)"));
    const QCommandLineOption rateOption(QStringLiteral("rate"), tr("Curve sample rate, Hz (default 100)."),
                                        QStringLiteral("HZ"), QStringLiteral("100"));
    const QCommandLineOption modelOption(QStringLiteral("model"),
                                         tr("Curve model: firmware (step schedule, default) or reference "
                                            "(reconstructCinematic)."),
                                         QStringLiteral("NAME"), QStringLiteral("firmware"));
    const QCommandLineOption csvOption(QStringLiteral("csv"), tr("Write the curve as CSV to OUT (- = stdout)."),
                                       QStringLiteral("OUT"));
    const QCommandLineOption jsonOption(QStringLiteral("json"),
                                        tr("Write durations, table and curve as JSON to OUT (- = stdout)."),
                                        QStringLiteral("OUT"));
    parser.addOptions({rateOption, modelOption, csvOption, jsonOption, timeLimitOption()});
    if (const int rc = parse(parser, arguments, QStringLiteral("preview"), io); rc >= 0) {
        return rc;
    }
    if (parser.positionalArguments().size() != 1) {
        io.err << usage() << "\n";
        return kUsageError;
    }
    const bool csvStdout = parser.isSet(csvOption) && parser.value(csvOption) == QLatin1String("-");
    const bool jsonStdout = parser.isSet(jsonOption) && parser.value(jsonOption) == QLatin1String("-");
    if (csvStdout && jsonStdout) {
        io.err << tr("rimu jig preview: --csv - and --json - cannot both go to stdout") << "\n";
        return kUsageError;
    }
    dv::PreviewOptions options;
    const QString model = parser.value(modelOption);
    if (model == QLatin1String("firmware")) {
        options.model = dv::PreviewModel::Firmware;
    } else if (model == QLatin1String("reference")) {
        options.model = dv::PreviewModel::Reference;
    } else {
        io.err << tr("rimu jig preview: --model: unknown model '%1' (firmware or reference)").arg(model) << "\n";
        return kUsageError;
    }
    const QString path = parser.positionalArguments().at(0);
    try {
        options.rateHz = positiveNumber(parser, QStringLiteral("rate"));
        const dv::MotionProfile profile = load(path, parser, io);
        if (report(path, dv::validateProfile(profile), io)) {
            return kInvalid;
        }
        options.curve = parser.isSet(csvOption) || parser.isSet(jsonOption);
        const dv::ProfilePreview preview = dv::previewProfile(profile, options);
        if (!csvStdout && !jsonStdout) {
            printTable(path, profile, preview, io);
        }
        if (parser.isSet(csvOption) && !writeBytes(dv::previewCurveCsv(preview), parser.value(csvOption), io)) {
            return kInvalid;
        }
        if (parser.isSet(jsonOption)) {
            QJsonObject json = dv::previewToJson(preview);
            json[QStringLiteral("profile")] = path;
            json[QStringLiteral("name")] = profile.name;
            if (!writeJson(QJsonDocument(json), parser.value(jsonOption), io)) {
                return kInvalid;
            }
        }
        return 0;
    } catch (const engine::InputError& e) {
        io.err << "rimu jig preview: " << QString::fromStdString(e.what()) << "\n";
        return kInvalid;
    }
}

int runTemplate(const QStringList& arguments, Io& io) {
    QCommandLineParser parser;
    parser.setApplicationDescription(tr("Writes a template profile as JSON."));
    parser.addPositionalArgument(QStringLiteral("name"), tr("Template name (see --list)"));
    const QCommandLineOption listOption(QStringLiteral("list"), tr("List the templates."));
    const QCommandLineOption seedOption(QStringLiteral("seed"), tr("Seed of a random template (default 1)."),
                                        QStringLiteral("N"), QStringLiteral("1"));
    const QCommandLineOption countOption(QStringLiteral("count"),
                                         tr("Moves of a random template, or steps of an alignment template."),
                                         QStringLiteral("N"));
    const QCommandLineOption durationOption(
        QStringLiteral("duration"), tr("Duration of the static template, s (default 60)."), QStringLiteral("S"));
    const QCommandLineOption outOption(QStringLiteral("out"), tr("Write to FILE instead of stdout."),
                                       QStringLiteral("FILE"));
    parser.addOptions({listOption, seedOption, countOption, durationOption, outOption});
    if (const int rc = parse(parser, arguments, QStringLiteral("template"), io); rc >= 0) {
        return rc;
    }
    if (parser.isSet(listOption)) {
        for (const QString& name : dv::templateNames()) {
            io.out << name.leftJustified(12) << dv::templateDescription(name) << "\n";
        }
        return 0;
    }
    if (parser.positionalArguments().size() != 1) {
        io.err << usage() << "\n";
        return kUsageError;
    }
    try {
        dv::TemplateParams params;
        bool ok = false;
        params.seed = parser.value(seedOption).toULongLong(&ok);
        if (!ok) {
            throw engine::InputError(
                tr("--seed: '%1' is not a whole number ≥ 0").arg(parser.value(seedOption)).toStdString());
        }
        if (parser.isSet(countOption)) {
            params.count = parser.value(countOption).toInt(&ok);
            if (!ok || params.count < 1) {
                throw engine::InputError(
                    tr("--count: '%1' is not a whole number ≥ 1").arg(parser.value(countOption)).toStdString());
            }
        }
        if (parser.isSet(durationOption)) {
            params.durationS = positiveNumber(parser, QStringLiteral("duration"));
        }
        const dv::MotionProfile profile = dv::makeTemplate(parser.positionalArguments().at(0), params);
        if (parser.isSet(outOption)) {
            dv::saveProfileJson(profile, parser.value(outOption));
        } else {
            io.out << QString::fromUtf8(dv::profileToJson(profile));
        }
        return 0;
    } catch (const engine::InputError& e) {
        io.err << "rimu jig template: " << QString::fromStdString(e.what()) << "\n";
        return kInvalid;
    }
}

}  // namespace

int runJig(const QStringList& arguments, Io& io) {
    const QString sub = arguments.size() > 1 ? arguments.at(1) : QString();
    if (sub == QLatin1String("check")) {
        return runCheck(arguments.mid(1), io);
    }
    if (sub == QLatin1String("preview")) {
        return runPreview(arguments.mid(1), io);
    }
    if (sub == QLatin1String("template")) {
        return runTemplate(arguments.mid(1), io);
    }
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
        io.out << usage() << "\n";
        return 0;
    }
    io.err << (sub.isEmpty() ? tr("rimu jig: missing sub-command") : tr("rimu jig: unknown sub-command '%1'").arg(sub))
           << "\n"
           << usage() << "\n";
    return kUsageError;
}

}  // namespace rimu::cli
