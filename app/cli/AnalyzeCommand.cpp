// SPDX-License-Identifier: Apache-2.0
// `rimu analyze static|longterm|disturbance FILE... [--profile dissertation|default] [--scenario N] [--mag-cal FILE]
// [--filters LIST] [--set NAME=VALUE]... [--params slow|mid] [--json OUT|-]` plus the options of each analysis: the
// quasi-static test, the long-term stability and the magnetic-disturbance analyses of reference-method.md §5.6/§9.
#include "cli/CliSupport.hpp"
#include "cli/Command.hpp"
#include "engine/Errors.hpp"
#include "engine/eval/StaticAnalyses.hpp"
#include "engine/io/Import.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace rimu::cli {
namespace {

using engine::DissertationParameterSet;
using engine::ParameterSet;

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }
QString q(const std::string& s) { return QString::fromStdString(s); }

QJsonObject axes(const engine::Vec3& v) {
    return QJsonObject{{QStringLiteral("yaw"), number(v.x)},
                       {QStringLiteral("roll"), number(v.y)},
                       {QStringLiteral("pitch"), number(v.z)}};
}

QString num(double v, int width, int decimals) {
    return std::isfinite(v) ? QString::number(v, 'f', decimals).rightJustified(width)
                            : QStringLiteral("–").rightJustified(width);
}

double parseSeconds(const QCommandLineParser& parser, const QCommandLineOption& option, bool allowNegative = false) {
    bool ok = false;
    const double v = parser.value(option).toDouble(&ok);
    if (!ok || !std::isfinite(v) || (!allowNegative && !(v > 0.0))) {
        throw engine::InputError(
            tr("--%1: '%2' is not a %3 number")
                .arg(option.names().constFirst(), parser.value(option), allowNegative ? tr("finite") : tr("positive"))
                .toStdString());
    }
    return v;
}

engine::TimeWindow parseWindow(const QCommandLineParser& parser, const QCommandLineOption& option) {
    const QStringList parts = parser.value(option).split(QLatin1Char(':'));
    bool okA = false;
    bool okB = false;
    const double a = parts.size() == 2 ? parts[0].toDouble(&okA) : 0.0;
    const double b = parts.size() == 2 ? parts[1].toDouble(&okB) : 0.0;
    if (!okA || !okB || !std::isfinite(a) || !std::isfinite(b) || !(b > a) || a < 0.0) {
        throw engine::InputError(tr("--%1: '%2' is not BEGIN:END in seconds with 0 ≤ BEGIN < END")
                                     .arg(option.names().constFirst(), parser.value(option))
                                     .toStdString());
    }
    return engine::TimeWindow{a, b};
}

void printNotes(const std::string& path, const std::vector<std::string>& notes, Io& io) {
    io.out << "  " << q(path) << "\n";
    for (const std::string& n : notes) {
        io.out << "    " << q(n) << "\n";
    }
}

QJsonObject staticJson(const engine::StaticTestResult& r) {
    QJsonObject o;
    o.insert(QStringLiteral("recording"), q(r.path));
    o.insert(QStringLiteral("step_source"), q(r.stepSource));
    o.insert(QStringLiteral("notes"), strings(r.notes));
    QJsonArray steps;
    for (const engine::StaticStep& s : r.steps) {
        steps.append(QJsonObject{{QStringLiteral("nominal_deg"), s.nominalDeg},
                                 {QStringLiteral("start_s"), s.startSeconds},
                                 {QStringLiteral("end_s"), s.endSeconds},
                                 {QStringLiteral("samples"), static_cast<qint64>(s.last - s.first + 1)}});
    }
    o.insert(QStringLiteral("steps"), steps);
    QJsonObject filters;
    for (const engine::StaticFilterResult& f : r.filters) {
        QJsonArray perStep;
        for (double v : f.stepMeanErrorDeg) {
            perStep.append(number(v));
        }
        filters.insert(q(f.filter), QJsonObject{{QStringLiteral("params"), paramsJson(f.params)},
                                                {QStringLiteral("kte_deg"), number(f.kteDeg)},
                                                {QStringLiteral("rmse_deg"), number(f.rmseDeg)},
                                                {QStringLiteral("std_deg"), number(f.stdDeg)},
                                                {QStringLiteral("mean_error_deg"), number(f.meanErrorDeg)},
                                                {QStringLiteral("max_abs_error_deg"), number(f.maxAbsErrorDeg)},
                                                {QStringLiteral("samples"), static_cast<qint64>(f.samples)},
                                                {QStringLiteral("step_mean_error_deg"), perStep}});
    }
    o.insert(QStringLiteral("filters"), filters);
    return o;
}

QJsonObject longTermJson(const engine::LongTermResult& r) {
    QJsonObject o;
    o.insert(QStringLiteral("recording"), q(r.path));
    o.insert(QStringLiteral("duration_s"), r.durationSeconds);
    o.insert(QStringLiteral("notes"), strings(r.notes));
    o.insert(QStringLiteral("windows"),
             QJsonObject{{QStringLiteral("short_samples"), static_cast<qint64>(r.windows.shortSamples)},
                         {QStringLiteral("long_samples"), static_cast<qint64>(r.windows.longSamples)},
                         {QStringLiteral("drift_first_s"), QJsonArray{r.windows.first.begin, r.windows.first.end}},
                         {QStringLiteral("drift_second_s"), QJsonArray{r.windows.second.begin, r.windows.second.end}},
                         {QStringLiteral("proportional"), r.windows.proportional}});
    if (r.temperature) {
        o.insert(QStringLiteral("temperature"),
                 QJsonObject{{QStringLiteral("min_degc"), number(r.temperature->minC)},
                             {QStringLiteral("max_degc"), number(r.temperature->maxC)},
                             {QStringLiteral("mean_degc"), number(r.temperature->meanC)},
                             {QStringLiteral("drift_first_mean_degc"), number(r.temperature->firstWindowC)},
                             {QStringLiteral("drift_second_mean_degc"), number(r.temperature->secondWindowC)}});
    } else {
        o.insert(QStringLiteral("temperature"), QJsonValue(QJsonValue::Null));
    }
    QJsonObject filters;
    for (const engine::LongTermFilterResult& f : r.filters) {
        filters.insert(q(f.filter),
                       QJsonObject{{QStringLiteral("params"), paramsJson(f.params)},
                                   {QStringLiteral("noise_energy_deg2"),
                                    QJsonObject{{QStringLiteral("short"), axes(f.series.noiseEnergyShortDeg2)},
                                                {QStringLiteral("long"), axes(f.series.noiseEnergyLongDeg2)}}},
                                   {QStringLiteral("drift_deg"), axes(f.series.driftDeg)},
                                   {QStringLiteral("temperature_correlation"), axes(f.series.temperatureCorrelation)},
                                   {QStringLiteral("samples"), static_cast<qint64>(f.series.samples)},
                                   {QStringLiteral("removed_samples"), static_cast<qint64>(f.series.removedSamples)}});
    }
    o.insert(QStringLiteral("filters"), filters);
    return o;
}

QJsonObject disturbanceJson(const engine::DisturbanceResult& r) {
    QJsonObject o;
    o.insert(QStringLiteral("recording"), q(r.path));
    o.insert(QStringLiteral("notes"), strings(r.notes));
    o.insert(QStringLiteral("rest_window_samples"),
             QJsonArray{static_cast<qint64>(r.restWindow.first), static_cast<qint64>(r.restWindow.last)});
    o.insert(QStringLiteral("search_from_s"), r.searchFromSeconds);
    QJsonObject sets;
    for (const engine::DisturbanceSetResult& s : r.sets) {
        QJsonObject filters;
        for (const engine::DisturbanceFilterResult& f : s.filters) {
            QJsonObject peak = axes(f.peakDeg);
            peak.insert(QStringLiteral("total"), number(f.peakTotalDeg));
            QJsonObject at = axes(f.peakTimeSeconds);
            at.insert(QStringLiteral("total"), number(f.peakTotalTimeSeconds));
            filters.insert(q(f.filter), QJsonObject{{QStringLiteral("params"), paramsJson(f.params)},
                                                    {QStringLiteral("peak_deviation_deg"), peak},
                                                    {QStringLiteral("peak_time_s"), at}});
        }
        sets.insert(QLatin1String(engine::parameterSetName(s.set)), QJsonObject{{QStringLiteral("filters"), filters}});
    }
    o.insert(QStringLiteral("parameter_sets"), sets);
    return o;
}

}  // namespace

int runAnalyze(const QStringList& arguments, Io& io) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        tr("Analyses of a resting board (reference-method.md §5.6, §9): static = the quasi-static yaw-step test "
           "(yaw KTE/RMSE/σ against the nominal steps), longterm = noise energy after moving-median detrending, "
           "drift and temperature, disturbance = each filter's peak deviation from its initial orientation."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("ANALYSIS"), tr("static, longterm or disturbance."));
    parser.addPositionalArgument(QStringLiteral("FILE"), tr("Recordings (lab .mat, our exports, CSV)."),
                                 QStringLiteral("FILE..."));
    const QCommandLineOption profileOpt(QStringLiteral("profile"),
                                        tr("dissertation (codeCompare_v2.m's method, default) or default."),
                                        QStringLiteral("NAME"), QStringLiteral("dissertation"));
    const QCommandLineOption scenarioOpt(QStringLiteral("scenario"), tr("Sensor scenario 1..8 (default 8) or iv."),
                                         QStringLiteral("N"), QStringLiteral("8"));
    const QCommandLineOption magCalOpt(QStringLiteral("mag-cal"),
                                       tr("LIS3MDL calibration file (default: looked for next to each recording)."),
                                       QStringLiteral("FILE"));
    const QCommandLineOption filtersOpt(QStringLiteral("filters"), tr("Comma-separated filters (default: all)."),
                                        QStringLiteral("LIST"));
    const QCommandLineOption setOpt(QStringLiteral("set"), tr("Filter parameter, e.g. madgwick.beta=0.1 (repeatable)."),
                                    QStringLiteral("NAME=VALUE"));
    const QCommandLineOption paramsOpt(
        QStringLiteral("params"),
        tr("Parameter set: slow or mid (the dissertation's optima; default mid, disturbance: both)."),
        QStringLiteral("SET"));
    const QCommandLineOption jsonOpt(QStringLiteral("json"), tr("Write the results as JSON to OUT (- for stdout)."),
                                     QStringLiteral("OUT"));
    const QCommandLineOption restOpt(QStringLiteral("rest-seconds"),
                                     tr("default profile: length of the initial rest window, s (default 5)."),
                                     QStringLiteral("S"));
    const QCommandLineOption countOpt(QStringLiteral("count-seconds"),
                                      tr("static, default profile: counted end of each step, s (default 20)."),
                                      QStringLiteral("S"));
    const QCommandLineOption stepOpt(
        QStringLiteral("step-deg"),
        tr("static, default profile without jig commands: nominal angle step between rests, ° (default -10)."),
        QStringLiteral("DEG"));
    const QCommandLineOption firstOpt(
        QStringLiteral("first-deg"),
        tr("static, without jig commands: nominal angle of the first rest, ° (default 0)."), QStringLiteral("DEG"));
    const QCommandLineOption shortOpt(QStringLiteral("short-window"),
                                      tr("longterm: short moving-median window, s (default 30)."), QStringLiteral("S"));
    const QCommandLineOption longOpt(QStringLiteral("long-window"),
                                     tr("longterm: long moving-median window, s (default 900)."), QStringLiteral("S"));
    const QCommandLineOption driftFirstOpt(
        QStringLiteral("drift-first"),
        tr("longterm: first drift window BEGIN:END, s (default hours 5–6, scaled to shorter recordings)."),
        QStringLiteral("A:B"));
    const QCommandLineOption driftSecondOpt(
        QStringLiteral("drift-second"),
        tr("longterm: second drift window BEGIN:END, s (default hours 7.5–8.5, scaled to shorter recordings)."),
        QStringLiteral("A:B"));
    for (const auto* o : {&profileOpt, &scenarioOpt, &magCalOpt, &filtersOpt, &setOpt, &paramsOpt, &jsonOpt, &restOpt,
                          &countOpt, &stepOpt, &firstOpt, &shortOpt, &longOpt, &driftFirstOpt, &driftSecondOpt}) {
        parser.addOption(*o);
    }
    if (const auto exit = parseCommandLine(parser, arguments, QStringLiteral("analyze"), io)) {
        return *exit;
    }
    QStringList positional = parser.positionalArguments();
    if (positional.isEmpty()) {
        io.err << tr("rimu analyze: no analysis given (rimu analyze static|longterm|disturbance FILE...; see --help)")
               << "\n";
        return 2;
    }
    const QString kind = positional.takeFirst();
    if (kind != QLatin1String("static") && kind != QLatin1String("longterm") && kind != QLatin1String("disturbance")) {
        io.err << tr("rimu analyze: unknown analysis '%1' (static, longterm or disturbance)").arg(kind) << "\n";
        return 2;
    }
    if (positional.isEmpty()) {
        io.err << tr("rimu analyze %1: no recording given").arg(kind) << "\n";
        return 2;
    }
    const QString jsonTarget = parser.isSet(jsonOpt) ? parser.value(jsonOpt) : QString();
    if (parser.isSet(jsonOpt) && jsonTarget.isEmpty()) {
        io.err << tr("rimu analyze: --json needs a file name or -") << "\n";
        return 2;
    }
    try {
        // Options of the other analyses are a mistake, not something to ignore silently.
        const std::vector<std::pair<const QCommandLineOption*, QString>> owned = {
            {&countOpt, QStringLiteral("static")},        {&stepOpt, QStringLiteral("static")},
            {&firstOpt, QStringLiteral("static")},        {&shortOpt, QStringLiteral("longterm")},
            {&longOpt, QStringLiteral("longterm")},       {&driftFirstOpt, QStringLiteral("longterm")},
            {&driftSecondOpt, QStringLiteral("longterm")}};
        for (const auto& [opt, owner] : owned) {
            if (parser.isSet(*opt) && owner != kind) {
                throw engine::InputError(
                    tr("--%1 applies to 'rimu analyze %2' only").arg(opt->names().constFirst(), owner).toStdString());
            }
        }
        engine::StaticAnalysisOptions options;
        if (!engine::profileFromName(parser.value(profileOpt).toStdString(), options.profile)) {
            throw engine::InputError(tr("--profile: unknown profile '%1' (dissertation or default)")
                                         .arg(parser.value(profileOpt))
                                         .toStdString());
        }
        if (!engine::scenarioFromName(parser.value(scenarioOpt).toStdString(), options.scenario)) {
            throw engine::InputError(
                tr("--scenario: '%1' is not a scenario (1..8 or iv)").arg(parser.value(scenarioOpt)).toStdString());
        }
        options.magCalibrationPath = parser.value(magCalOpt).toStdString();
        options.filters = parseFilters(parser.value(filtersOpt), engine::JigEvaluation::filterNames());
        options.overrides = parseSets(parser.values(setOpt));
        if (parser.isSet(restOpt)) {
            options.restSeconds = parseSeconds(parser, restOpt);
        }
        std::optional<DissertationParameterSet> set;
        if (parser.isSet(paramsOpt)) {
            DissertationParameterSet s = DissertationParameterSet::Mid;
            if (!engine::parameterSetFromName(parser.value(paramsOpt).toStdString(), s)) {
                throw engine::InputError(tr("--params: '%1' is not a parameter set (slow or mid)")
                                             .arg(parser.value(paramsOpt))
                                             .toStdString());
            }
            set = s;
        }
        const QString profile = QString::fromLatin1(engine::profileName(options.profile));
        QJsonObject root;
        root.insert(QStringLiteral("analysis"), kind);
        root.insert(QStringLiteral("profile"), profile);
        if (options.scenario == engine::kInverseVarianceScenario) {
            root.insert(QStringLiteral("scenario"), QStringLiteral("iv"));
        } else {
            root.insert(QStringLiteral("scenario"), options.scenario);
        }
        QJsonArray recs;
        const bool table = jsonTarget != QLatin1String("-");

        if (kind == QLatin1String("static")) {
            engine::StaticTestParams p;
            if (parser.isSet(countOpt)) {
                p.countSeconds = parseSeconds(parser, countOpt);
            }
            if (parser.isSet(stepOpt)) {
                p.stepDeg = parseSeconds(parser, stepOpt, true);
            }
            if (parser.isSet(firstOpt)) {
                p.firstDeg = parseSeconds(parser, firstOpt, true);
            }
            const DissertationParameterSet s = set.value_or(DissertationParameterSet::Mid);
            root.insert(QStringLiteral("parameter_set"), QLatin1String(engine::parameterSetName(s)));
            if (table) {
                io.out << tr("rimu analyze static: profile %1, scenario %2, parameter set %3")
                              .arg(profile, q(engine::scenarioName(options.scenario)),
                                   QLatin1String(engine::parameterSetName(s)))
                       << "\n";
            }
            for (const QString& f : positional) {
                const engine::StaticTestResult r = engine::analyzeStaticTest(loadNamed(f), options, s, p);
                recs.append(staticJson(r));
                if (table) {
                    printNotes(r.path, r.notes, io);
                    io.out << "    " << tr("%1 steps (%2):").arg(r.steps.size()).arg(q(r.stepSource));
                    for (const engine::StaticStep& st : r.steps) {
                        io.out << " " << QString::number(st.nominalDeg, 'g', 4);
                    }
                    io.out << "°\n\n"
                           << QStringLiteral("%1 %2 %3 %4 %5\n")
                                  .arg(tr("filter"), -10)
                                  .arg(tr("yaw KTE°"), 9)
                                  .arg(tr("RMSE°"), 9)
                                  .arg(tr("σ°"), 9)
                                  .arg(tr("samples"), 9);
                    for (const engine::StaticFilterResult& fr : r.filters) {
                        io.out << QStringLiteral("%1 %2 %3 %4 %5\n")
                                      .arg(q(fr.filter), -10)
                                      .arg(num(fr.kteDeg, 9, 4), num(fr.rmseDeg, 9, 4), num(fr.stdDeg, 9, 4))
                                      .arg(static_cast<qint64>(fr.samples), 9);
                    }
                    io.out << "\n";
                }
            }
        } else if (kind == QLatin1String("longterm")) {
            engine::LongTermParams p;
            if (parser.isSet(shortOpt)) {
                p.shortWindowSeconds = parseSeconds(parser, shortOpt);
            }
            if (parser.isSet(longOpt)) {
                p.longWindowSeconds = parseSeconds(parser, longOpt);
            }
            if (parser.isSet(driftFirstOpt)) {
                p.driftFirst = parseWindow(parser, driftFirstOpt);
            }
            if (parser.isSet(driftSecondOpt)) {
                p.driftSecond = parseWindow(parser, driftSecondOpt);
            }
            const DissertationParameterSet s = set.value_or(DissertationParameterSet::Mid);
            root.insert(QStringLiteral("parameter_set"), QLatin1String(engine::parameterSetName(s)));
            if (table) {
                io.out << tr("rimu analyze longterm: profile %1, scenario %2, parameter set %3")
                              .arg(profile, q(engine::scenarioName(options.scenario)),
                                   QLatin1String(engine::parameterSetName(s)))
                       << "\n";
            }
            for (const QString& f : positional) {
                const engine::LongTermResult r = engine::analyzeLongTerm(loadNamed(f), options, s, p);
                recs.append(longTermJson(r));
                if (!table) {
                    continue;
                }
                printNotes(r.path, r.notes, io);
                if (r.temperature) {
                    io.out << "    "
                           << tr("temperature %1 … %2 °C (mean %3 °C)")
                                  .arg(r.temperature->minC, 0, 'f', 2)
                                  .arg(r.temperature->maxC, 0, 'f', 2)
                                  .arg(r.temperature->meanC, 0, 'f', 2)
                           << "\n";
                }
                io.out << "\n"
                       << QStringLiteral("%1 %2 %3 %4 %5 %6\n")
                              .arg(tr("filter"), -10)
                              .arg(tr("axis"), -6)
                              .arg(tr("noise short °²"), 15)
                              .arg(tr("noise long °²"), 15)
                              .arg(tr("drift °"), 10)
                              .arg(tr("r(temp)"), 8);
                const char* names[] = {QT_TRANSLATE_NOOP("rimu", "yaw"), QT_TRANSLATE_NOOP("rimu", "roll"),
                                       QT_TRANSLATE_NOOP("rimu", "pitch")};
                for (const engine::LongTermFilterResult& fr : r.filters) {
                    const engine::Vec3 vs[] = {fr.series.noiseEnergyShortDeg2, fr.series.noiseEnergyLongDeg2,
                                               fr.series.driftDeg, fr.series.temperatureCorrelation};
                    for (uint8_t a = 0; a < 3; ++a) {
                        io.out << QStringLiteral("%1 %2 %3 %4 %5 %6\n")
                                      .arg(a == 0 ? q(fr.filter) : QString(), -10)
                                      .arg(tr(names[a]), -6)
                                      .arg(num(vs[0][a], 15, 6), num(vs[1][a], 15, 6), num(vs[2][a], 10, 4),
                                           num(vs[3][a], 8, 3));
                    }
                }
                io.out << "\n";
            }
        } else {
            std::vector<DissertationParameterSet> sets;
            if (set) {
                sets.push_back(*set);
            }
            if (table) {
                io.out << tr("rimu analyze disturbance: profile %1, scenario %2")
                              .arg(profile, q(engine::scenarioName(options.scenario)))
                       << "\n";
            }
            for (const QString& f : positional) {
                const engine::DisturbanceResult r = engine::analyzeDisturbance(loadNamed(f), options, sets);
                recs.append(disturbanceJson(r));
                if (!table) {
                    continue;
                }
                printNotes(r.path, r.notes, io);
                io.out << "\n"
                       << QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
                              .arg(tr("set"), -5)
                              .arg(tr("filter"), -10)
                              .arg(tr("peak yaw°"), 10)
                              .arg(tr("roll°"), 8)
                              .arg(tr("pitch°"), 8)
                              .arg(tr("total°"), 8)
                              .arg(tr("at s"), 9);
                for (const engine::DisturbanceSetResult& s : r.sets) {
                    for (const engine::DisturbanceFilterResult& fr : s.filters) {
                        io.out << QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
                                      .arg(QLatin1String(engine::parameterSetName(s.set)), -5)
                                      .arg(q(fr.filter), -10)
                                      .arg(num(fr.peakDeg.x, 10, 3), num(fr.peakDeg.y, 8, 3), num(fr.peakDeg.z, 8, 3),
                                           num(fr.peakTotalDeg, 8, 3), num(fr.peakTotalTimeSeconds, 9, 2));
                    }
                }
                io.out << "\n";
            }
        }
        io.out.flush();
        if (jsonTarget.isEmpty()) {
            return 0;
        }
        root.insert(QStringLiteral("recordings"), recs);
        return writeJson(QJsonDocument(root), jsonTarget, io) ? 0 : 1;
    } catch (const engine::InputError& e) {
        io.err << "rimu analyze: " << QString::fromStdString(e.what()) << "\n";
        return 1;
    }
}

}  // namespace rimu::cli
