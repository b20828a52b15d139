// SPDX-License-Identifier: Apache-2.0
#include "cli/CliSupport.hpp"

#include "engine/Errors.hpp"
#include "engine/io/Import.hpp"

#include <QCoreApplication>
#include <QSaveFile>

#include <algorithm>
#include <cmath>

namespace rimu::cli {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }
QString q(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

std::optional<int> parseCommandLine(QCommandLineParser& parser, const QStringList& arguments, const QString& command,
                                    Io& io) {
    if (!parser.parse(arguments)) {
        io.err << "rimu " << command << ": " << parser.errorText() << "\n";
        return 2;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        io.out << parser.helpText();
        return 0;
    }
    return std::nullopt;
}

engine::Recording loadNamed(const QString& file) {
    engine::Recording r = engine::loadRecording(file.toStdString());
    r.path = file.toStdString();
    return r;
}

engine::ParameterSet parseSets(const QStringList& sets) {
    engine::ParameterSet out;
    for (const QString& s : sets) {
        const qsizetype eq = s.indexOf(QLatin1Char('='));
        bool ok = false;
        const double v = eq > 0 ? s.mid(eq + 1).toDouble(&ok) : 0.0;
        if (eq <= 0 || !ok || !std::isfinite(v)) {
            throw engine::InputError(
                tr("--set: '%1' is not NAME=VALUE with a finite number (e.g. madgwick.beta=0.1)").arg(s).toStdString());
        }
        out[s.left(eq).trimmed().toStdString()] = v;
    }
    return out;
}

QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); }

QJsonObject paramsJson(const engine::ParameterSet& p) {
    QJsonObject o;
    for (const auto& [name, value] : p) {
        o.insert(q(name), number(value));
    }
    return o;
}

QJsonArray strings(const std::vector<std::string>& list) {
    QJsonArray a;
    for (const std::string& s : list) {
        a.append(q(s));
    }
    return a;
}

EvalOptionSet::EvalOptionSet()
    : profile(QStringLiteral("profile"), tr("Evaluation profile: dissertation (the 2018 pipeline) or default."),
              QStringLiteral("NAME"), QStringLiteral("dissertation")),
      scenario(QStringLiteral("scenario"), tr("Sensor scenario 1..8 (default 8) or iv (inverse-variance)."),
               QStringLiteral("N"), QStringLiteral("8")),
      magCal(QStringLiteral("mag-cal"), tr("LIS3MDL calibration file (default: looked for next to each recording)."),
             QStringLiteral("FILE")),
      alignment(QStringLiteral("alignment"),
                tr("Alignment file: polynomials (alignment_polynomials.csv or the JSON of rimu align) and/or a "
                   "constant offset (the JSON of rimu align --offset). Default: alignment_polynomials.csv next to "
                   "each recording."),
                QStringLiteral("FILE")) {}

void EvalOptionSet::addTo(QCommandLineParser& parser) const {
    parser.addOption(profile);
    parser.addOption(scenario);
    parser.addOption(magCal);
    parser.addOption(alignment);
}

engine::JigEvalOptions EvalOptionSet::read(const QCommandLineParser& parser) const {
    engine::JigEvalOptions o;
    const std::string p = parser.value(profile).toStdString();
    if (!engine::profileFromName(p, o.profile)) {
        throw engine::InputError(
            tr("--profile: unknown profile '%1' (dissertation or default)").arg(parser.value(profile)).toStdString());
    }
    const std::string s = parser.value(scenario).toStdString();
    if (!engine::scenarioFromName(s, o.scenario)) {
        throw engine::InputError(
            tr("--scenario: '%1' is not a scenario (1..8 or iv)").arg(parser.value(scenario)).toStdString());
    }
    o.magCalibrationPath = parser.value(magCal).toStdString();
    o.alignmentPath = parser.value(alignment).toStdString();
    return o;
}

std::vector<PreparedRecording> prepareJigRuns(const QStringList& files, const engine::JigEvalOptions& options) {
    std::vector<PreparedRecording> out;
    out.reserve(static_cast<size_t>(files.size()));
    for (const QString& f : files) {
        const engine::Recording rec = engine::loadRecording(f.toStdString());
        if (rec.kind != engine::RecordingKind::JigRun) {
            throw engine::InputError(tr("%1: not a jig run (no jig command list)").arg(f).toStdString());
        }
        out.push_back(PreparedRecording{f, std::make_unique<engine::JigEvaluation>(rec, options)});
    }
    return out;
}

std::vector<std::string> parseFilters(const QString& list, const std::vector<std::string>& known) {
    std::vector<std::string> out;
    if (list.trimmed().isEmpty()) {
        return known;
    }
    for (const QString& part : list.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const std::string name = part.trimmed().toLower().toStdString();
        if (std::find(known.begin(), known.end(), name) == known.end()) {
            QStringList names;
            for (const std::string& k : known) {
                names << q(k);
            }
            throw engine::InputError(tr("--filters: unknown filter '%1' (known: %2)")
                                         .arg(part.trimmed(), names.join(QStringLiteral(", ")))
                                         .toStdString());
        }
        if (std::find(out.begin(), out.end(), name) == out.end()) {
            out.push_back(name);
        }
    }
    return out;
}

bool writeBytes(const QByteArray& bytes, const QString& target, Io& io) {
    if (target == QLatin1String("-")) {
        io.out << QString::fromUtf8(bytes);
        io.out.flush();
        return true;
    }
    QSaveFile file(target);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        io.err << tr("rimu: cannot write %1: %2").arg(target, file.errorString()) << "\n";
        return false;
    }
    return true;
}

bool writeJson(const QJsonDocument& doc, const QString& target, Io& io) {
    return writeBytes(doc.toJson(QJsonDocument::Indented), target, io);
}

}  // namespace rimu::cli
