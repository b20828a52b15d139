// SPDX-License-Identifier: Apache-2.0
// `rimu bench FILE... [--profile dissertation|default] [--scenario 1..8|iv] [--filters LIST] [--set NAME=VALUE]...
// [--json OUT|-] [--list-filters] [--mag-cal FILE] [--alignment FILE]` (product.md): runs filters on recordings and
// reports KTE/RMSE against the jig (jig runs) or the BROAD errors (recordings with an optical reference).
// --alignment takes the polynomials and/or the constant offset of `rimu align` (the offset is removed from every
// estimate before the initial orientation; the notes of the JSON say so).
#include "cli/CliSupport.hpp"
#include "cli/Command.hpp"
#include "engine/Errors.hpp"
#include "engine/ParallelFor.hpp"
#include "engine/eval/BroadEvaluation.hpp"
#include "engine/eval/JigEvaluation.hpp"
#include "engine/io/Import.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace rimu::cli {
namespace {

using engine::FilterEvaluation;
using engine::JigEvaluation;
using engine::ParameterSet;

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }
QString q(const std::string& s) { return QString::fromStdString(s); }

QJsonObject axes(const engine::Vec3& v, double mean) {
    QJsonObject o;
    o.insert(QStringLiteral("yaw"), number(v.x));
    o.insert(QStringLiteral("roll"), number(v.y));
    o.insert(QStringLiteral("pitch"), number(v.z));
    o.insert(QStringLiteral("mean"), number(mean));
    return o;
}

/// Overrides per filter; every `--set` must name a parameter of a filter that runs.
std::map<std::string, ParameterSet> distribute(const ParameterSet& sets, const std::vector<std::string>& filters,
                                               const JigEvaluation& ev) {
    std::map<std::string, ParameterSet> out;
    for (const auto& [name, value] : sets) {
        const std::string prefix = name.substr(0, name.find('.'));
        if (std::find(filters.begin(), filters.end(), prefix) == filters.end()) {
            throw engine::InputError(
                tr("--set %1: no filter '%2' among those run").arg(q(name), q(prefix)).toStdString());
        }
        const ParameterSet defaults = ev.defaultParameters(prefix);
        if (defaults.find(name) == defaults.end()) {
            QStringList known;
            for (const auto& d : defaults) {
                known << q(d.first);
            }
            throw engine::InputError(
                tr("--set %1: filter '%2' has no such parameter (it has: %3)")
                    .arg(q(name), q(prefix), known.isEmpty() ? tr("none") : known.join(QStringLiteral(", ")))
                    .toStdString());
        }
        out[prefix][name] = value;
    }
    return out;
}

int benchJig(const std::vector<engine::Recording>& recordings, const engine::JigEvalOptions& options,
             const QString& filterList, const ParameterSet& sets, const QString& jsonTarget, Io& io) {
    std::vector<std::unique_ptr<JigEvaluation>> evals;
    evals.reserve(recordings.size());
    for (const engine::Recording& r : recordings) {
        evals.push_back(std::make_unique<JigEvaluation>(r, options));
    }
    const std::vector<std::string> filters = parseFilters(filterList, JigEvaluation::filterNames());
    const std::map<std::string, ParameterSet> overrides = distribute(sets, filters, *evals.front());

    // results[r][f]
    std::vector<std::vector<FilterEvaluation>> results(evals.size(), std::vector<FilterEvaluation>(filters.size()));
    engine::parallelFor(evals.size() * filters.size(), [&](size_t i) {
        const size_t r = i / filters.size();
        const size_t f = i % filters.size();
        const auto it = overrides.find(filters[f]);
        results[r][f] = evals[r]->evaluate(filters[f], it != overrides.end() ? it->second : ParameterSet{});
    });

    // Means over the recordings (a single recording gives its own values).
    struct Summary {
        engine::Vec3 kte{0.0, 0.0, 0.0}, rmse{0.0, 0.0, 0.0}, stdDev{0.0, 0.0, 0.0};
        double meanKte = 0.0, meanRmse = 0.0;
    };
    std::vector<Summary> summary(filters.size());
    const auto nRec = static_cast<double>(evals.size());
    for (size_t f = 0; f < filters.size(); ++f) {
        for (size_t r = 0; r < evals.size(); ++r) {
            const auto& m = results[r][f].metrics;
            summary[f].kte += m.kte / nRec;
            summary[f].rmse += m.rmse / nRec;
            summary[f].stdDev += m.stdDev / nRec;
            summary[f].meanKte += m.meanKte / nRec;
            summary[f].meanRmse += m.meanRmse / nRec;
        }
    }

    const QString profile = QString::fromLatin1(engine::profileName(options.profile));
    if (jsonTarget != QLatin1String("-")) {
        io.out << QCoreApplication::translate("rimu", "rimu bench: profile %1, scenario %2, %n recording(s)", nullptr,
                                              static_cast<int>(evals.size()))
                      .arg(profile, q(engine::scenarioName(options.scenario)))
               << "\n";
        for (size_t r = 0; r < evals.size(); ++r) {
            io.out << "  " << q(recordings[r].path) << "\n";
            for (const std::string& n : evals[r]->notes()) {
                io.out << "    " << q(n) << "\n";
            }
            for (const std::string& fx : evals[r]->fixes()) {
                io.out << "    " << tr("fix: %1").arg(q(fx)) << "\n";
            }
        }
        io.out << "\n"
               << QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
                      .arg(tr("filter"), -10)
                      .arg(tr("KTE yaw°"), 9)
                      .arg(tr("roll°"), 8)
                      .arg(tr("pitch°"), 8)
                      .arg(tr("mean KTE°"), 10)
                      .arg(tr("mean RMSE°"), 11)
                      .arg(tr("lag"), 7);
        for (size_t f = 0; f < filters.size(); ++f) {
            QStringList lags;
            for (size_t r = 0; r < evals.size(); ++r) {
                lags << QString::number(results[r][f].lag) +
                            (results[r][f].lagApplied ? QString() : QStringLiteral("*"));
            }
            io.out << QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
                          .arg(q(filters[f]), -10)
                          .arg(summary[f].kte.x, 9, 'f', 4)
                          .arg(summary[f].kte.y, 8, 'f', 4)
                          .arg(summary[f].kte.z, 8, 'f', 4)
                          .arg(summary[f].meanKte, 10, 'f', 4)
                          .arg(summary[f].meanRmse, 11, 'f', 4)
                          .arg(lags.join(QLatin1Char(',')), 7);
        }
        bool unapplied = false;
        for (const auto& row : results) {
            for (const FilterEvaluation& e : row) {
                unapplied = unapplied || !e.lagApplied;
            }
        }
        if (unapplied) {
            io.out << tr("* lag found but not applied (the dissertation applies negative lags only)") << "\n";
        }
        if (evals.size() > 1) {
            io.out << tr("KTE and RMSE are means over the recordings; lags per recording.") << "\n";
        }
        io.out.flush();
    }
    if (jsonTarget.isEmpty()) {
        return 0;
    }
    QJsonObject root;
    root.insert(QStringLiteral("profile"), profile);
    if (options.scenario == engine::kInverseVarianceScenario) {
        root.insert(QStringLiteral("scenario"), QStringLiteral("iv"));
    } else {
        root.insert(QStringLiteral("scenario"), options.scenario);
    }
    QJsonArray recs;
    QJsonArray inputs;
    for (size_t r = 0; r < evals.size(); ++r) {
        recs.append(q(recordings[r].path));
        QJsonObject in;
        in.insert(QStringLiteral("recording"), q(recordings[r].path));
        QJsonArray fixes;
        for (const std::string& fx : evals[r]->fixes()) {
            fixes.append(q(fx));
        }
        QJsonArray notes;
        for (const std::string& n : evals[r]->notes()) {
            notes.append(q(n));
        }
        in.insert(QStringLiteral("fixes"), fixes);
        in.insert(QStringLiteral("notes"), notes);
        inputs.append(in);
    }
    root.insert(QStringLiteral("recordings"), recs);
    root.insert(QStringLiteral("inputs"), inputs);
    QJsonObject fjson;
    for (size_t f = 0; f < filters.size(); ++f) {
        QJsonObject o;
        o.insert(QStringLiteral("params"), paramsJson(results.front()[f].params));
        o.insert(QStringLiteral("kte_deg"), axes(summary[f].kte, summary[f].meanKte));
        o.insert(QStringLiteral("rmse_deg"), axes(summary[f].rmse, summary[f].meanRmse));
        o.insert(QStringLiteral("std_deg"),
                 axes(summary[f].stdDev, (summary[f].stdDev.x + summary[f].stdDev.y + summary[f].stdDev.z) / 3.0));
        if (evals.size() == 1) {
            o.insert(QStringLiteral("lag_samples"), results.front()[f].lag);
            o.insert(QStringLiteral("lag_applied"), results.front()[f].lagApplied);
            o.insert(QStringLiteral("samples"), static_cast<qint64>(results.front()[f].metrics.samples));
        } else {
            QJsonArray lags;
            QJsonArray applied;
            QJsonObject per;
            for (size_t r = 0; r < evals.size(); ++r) {
                const FilterEvaluation& e = results[r][f];
                lags.append(e.lag);
                applied.append(e.lagApplied);
                QJsonObject one;
                one.insert(QStringLiteral("kte_deg"), axes(e.metrics.kte, e.metrics.meanKte));
                one.insert(QStringLiteral("rmse_deg"), axes(e.metrics.rmse, e.metrics.meanRmse));
                one.insert(QStringLiteral("lag_samples"), e.lag);
                one.insert(QStringLiteral("lag_applied"), e.lagApplied);
                one.insert(QStringLiteral("samples"), static_cast<qint64>(e.metrics.samples));
                per.insert(q(recordings[r].path), one);
            }
            o.insert(QStringLiteral("lag_samples"), lags);
            o.insert(QStringLiteral("lag_applied"), applied);
            o.insert(QStringLiteral("per_recording"), per);
        }
        fjson.insert(q(filters[f]), o);
    }
    root.insert(QStringLiteral("filters"), fjson);
    return writeJson(QJsonDocument(root), jsonTarget, io) ? 0 : 1;
}

int benchBroad(const std::vector<engine::Recording>& recordings, const QString& filterList, const ParameterSet& sets,
               const QString& jsonTarget, Io& io) {
    std::vector<std::string> names;
    if (!filterList.trimmed().isEmpty()) {
        for (const QString& part : filterList.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            names.push_back(part.trimmed().toLower().toStdString());
        }
    }
    const engine::BroadReport report = engine::evaluateBroad(recordings, engine::broadFilterSpecs(names, sets));
    if (jsonTarget != QLatin1String("-")) {
        int width = 10;
        for (const engine::Recording& r : recordings) {
            width = std::max(width, static_cast<int>(r.name.size()) + 3);
        }
        io.out << QCoreApplication::translate("rimu",
                                              "rimu bench: BROAD errors over %n trial(s) (movement = 1, optical "
                                              "reference)",
                                              nullptr, static_cast<int>(recordings.size()))
               << "\n\n"
               << QStringLiteral("%1 %2 %3 %4\n")
                      .arg(tr("filter"), -width)
                      .arg(tr("total RMSE°"), 12)
                      .arg(tr("heading°"), 10)
                      .arg(tr("inclination°"), 13);
        for (const engine::BroadFilterResult& f : report.filters) {
            io.out << QStringLiteral("%1 %2 %3 %4\n")
                          .arg(q(f.name), -width)
                          .arg(f.totalRmseDeg, 12, 'f', 3)
                          .arg(f.headingRmseDeg, 10, 'f', 3)
                          .arg(f.inclinationRmseDeg, 13, 'f', 3);
            for (const engine::BroadTrialResult& t : f.trials) {
                io.out << QStringLiteral("  %1 %2 %3 %4\n")
                              .arg(q(t.trial), -(width - 2))
                              .arg(t.totalRmseDeg, 12, 'f', 3)
                              .arg(t.headingRmseDeg, 10, 'f', 3)
                              .arg(t.inclinationRmseDeg, 13, 'f', 3);
            }
        }
        io.out.flush();
    }
    if (jsonTarget.isEmpty()) {
        return 0;
    }
    return writeJson(QJsonDocument(engine::broadReportToJson(report)), jsonTarget, io) ? 0 : 1;
}

}  // namespace

int runBench(const QStringList& arguments, Io& io) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        tr("Runs orientation filters on recordings: KTE/RMSE against the jig for jig runs (dissertation or default "
           "profile), the BROAD errors for recordings with an optical reference."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"), tr("Recordings (lab .mat, BROAD .mat, CSV)."),
                                 QStringLiteral("FILE..."));
    const EvalOptionSet evalOptions;
    evalOptions.addTo(parser);
    const QCommandLineOption filtersOption(QStringLiteral("filters"),
                                           tr("Comma-separated filters to run (default: all, see --list-filters)."),
                                           QStringLiteral("LIST"));
    const QCommandLineOption setOption(QStringLiteral("set"),
                                       tr("Filter parameter, e.g. madgwick.beta=0.1 (repeatable)."),
                                       QStringLiteral("NAME=VALUE"));
    const QCommandLineOption jsonOption(QStringLiteral("json"), tr("Write the results as JSON to OUT (- for stdout)."),
                                        QStringLiteral("OUT"));
    const QCommandLineOption listOption(QStringLiteral("list-filters"),
                                        tr("Print the filter names, one per line, and exit."));
    parser.addOption(filtersOption);
    parser.addOption(setOption);
    parser.addOption(jsonOption);
    parser.addOption(listOption);
    if (const auto exit = parseCommandLine(parser, arguments, QStringLiteral("bench"), io)) {
        return *exit;
    }
    if (parser.isSet(listOption)) {
        for (const std::string& n : JigEvaluation::filterNames()) {
            io.out << q(n) << "\n";
        }
        io.out.flush();
        return 0;
    }
    const QStringList files = parser.positionalArguments();
    if (files.isEmpty()) {
        io.err << tr("rimu bench: no recording given (rimu bench FILE... ; see --help)") << "\n";
        return 2;
    }
    const QString jsonTarget = parser.isSet(jsonOption) ? parser.value(jsonOption) : QString();
    if (parser.isSet(jsonOption) && jsonTarget.isEmpty()) {
        io.err << tr("rimu bench: --json needs a file name or -") << "\n";
        return 2;
    }
    try {
        const engine::JigEvalOptions options = evalOptions.read(parser);
        const ParameterSet sets = parseSets(parser.values(setOption));
        std::vector<engine::Recording> recordings;
        for (const QString& f : files) {
            recordings.push_back(engine::loadRecording(f.toStdString()));
        }
        size_t jig = 0;
        size_t broad = 0;
        for (const engine::Recording& r : recordings) {
            if (r.kind == engine::RecordingKind::JigRun) {
                ++jig;
            } else if (engine::isBroadStyle(r)) {
                ++broad;
            } else {
                throw engine::InputError(tr("%1: neither a jig run (no jig command list) nor a recording with an "
                                            "optical reference: nothing to score the filters against")
                                             .arg(q(r.path))
                                             .toStdString());
            }
        }
        if (jig > 0 && broad > 0) {
            throw engine::InputError(
                tr("jig runs and BROAD-style recordings cannot be benchmarked together; run them separately")
                    .toStdString());
        }
        if (broad > 0) {
            if (parser.isSet(evalOptions.profile) || parser.isSet(evalOptions.scenario) ||
                parser.isSet(evalOptions.magCal) || parser.isSet(evalOptions.alignment)) {
                throw engine::InputError(tr("--profile, --scenario, --mag-cal and --alignment apply to jig runs, not "
                                            "to BROAD-style recordings")
                                             .toStdString());
            }
            return benchBroad(recordings, parser.value(filtersOption), sets, jsonTarget, io);
        }
        return benchJig(recordings, options, parser.value(filtersOption), sets, jsonTarget, io);
    } catch (const engine::InputError& e) {
        io.err << "rimu bench: " << QString::fromStdString(e.what()) << "\n";
        return 1;
    }
}

}  // namespace rimu::cli
