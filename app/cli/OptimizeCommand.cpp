// SPDX-License-Identifier: Apache-2.0
// `rimu optimize FILE... --filter NAME --method grid|ga|nlopt ...` (product.md): tunes one filter's parameters on
// training recordings with the jig evaluation as the cost (mean KTE of the three axes by default), optionally
// reports the result on validation recordings, and writes {"best": {"params", "cost"}, "curve", "evaluations",
// "seconds", ...}. Ctrl-C stops the search and keeps the best point found so far.
#include "cli/CliSupport.hpp"
#include "cli/Command.hpp"
#include "cli/Interrupt.hpp"
#include "engine/Errors.hpp"
#include "engine/opt/GeneticAlgorithm.hpp"
#include "engine/opt/GridSearch.hpp"
#include "engine/opt/NloptMinimize.hpp"
#include "engine/opt/OptimizationDefaults.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonObject>
#include <QThread>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

namespace rimu::cli {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }

/// "NAME:LO:HI" → one dimension of a search box.
void addBoxParameter(const QString& spec, engine::ParameterSpace& space) {
    const QStringList parts = spec.split(QLatin1Char(':'));
    bool okLo = false;
    bool okHi = false;
    const double lo = parts.size() == 3 ? parts[1].toDouble(&okLo) : 0.0;
    const double hi = parts.size() == 3 ? parts[2].toDouble(&okHi) : 0.0;
    if (!okLo || !okHi) {
        throw engine::InputError(tr("--param: '%1' is not NAME:LOWER:UPPER").arg(spec).toStdString());
    }
    space.names.push_back(parts[0].toStdString());
    space.lower.push_back(lo);
    space.upper.push_back(hi);
}

/// Search boxes of the multi-parameter filters when no --param is given.
engine::ParameterSpace defaultBox(const std::string& filter) {
    if (std::optional<engine::ParameterSpace> box = engine::defaultMultiParameterBox(filter)) {
        return *box;
    }
    throw engine::InputError(
        tr("--param is required for filter '%1' with this method").arg(QString::fromStdString(filter)).toStdString());
}

QJsonObject paramsJson(const std::vector<std::string>& names, const std::vector<double>& values) {
    QJsonObject o;
    for (size_t k = 0; k < names.size() && k < values.size(); ++k) {
        o.insert(QString::fromStdString(names[k]), values[k]);
    }
    return o;
}

int parseInt(const QCommandLineParser& parser, const QCommandLineOption& option, int lo) {
    bool ok = false;
    const int v = parser.value(option).toInt(&ok);
    if (!ok || v < lo) {
        throw engine::InputError(tr("--%1: '%2' is not an integer ≥ %3")
                                     .arg(option.names().constFirst(), parser.value(option))
                                     .arg(lo)
                                     .toStdString());
    }
    return v;
}

}  // namespace

int runOptimize(const QStringList& arguments, Io& io) {
    QCommandLineParser parser;
    parser.setApplicationDescription(tr("Tunes a filter's parameters on jig recordings (cost: mean KTE of the axes)."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"), tr("Training recordings."), QStringLiteral("FILE..."));
    const QCommandLineOption filterOpt(QStringLiteral("filter"), tr("Filter to tune (required)."),
                                       QStringLiteral("NAME"));
    const QCommandLineOption methodOpt(QStringLiteral("method"), tr("grid, ga or nlopt (default: grid, ga for mekf)."),
                                       QStringLiteral("METHOD"));
    const QCommandLineOption gridOpt(
        QStringLiteral("grid"), tr("Grid FROM:STEP:TO (default 0.01:0.01:3; for cf the crossover is i/3 − 0.001)."),
        QStringLiteral("SPEC"));
    const QCommandLineOption paramOpt(QStringLiteral("param"),
                                      tr("Grid: the parameter NAME; ga/nlopt: NAME:LOWER:UPPER, repeatable."),
                                      QStringLiteral("PARAM"));
    const QCommandLineOption seedOpt(QStringLiteral("seed"), tr("Random seed (ga, nlopt)."), QStringLiteral("N"),
                                     QStringLiteral("1"));
    const QCommandLineOption popOpt(QStringLiteral("population"), tr("GA population (default 40)."),
                                    QStringLiteral("N"), QStringLiteral("40"));
    const QCommandLineOption genOpt(QStringLiteral("generations"), tr("GA generations (default 20)."),
                                    QStringLiteral("N"), QStringLiteral("20"));
    const QCommandLineOption faithfulOpt(QStringLiteral("faithful-ga"),
                                         tr("Keep the 2018 GA's mutation below the lower bound."));
    const QCommandLineOption evalsOpt(QStringLiteral("max-evaluations"), tr("NLopt evaluation budget (default 500)."),
                                      QStringLiteral("N"), QStringLiteral("500"));
    const QCommandLineOption threadsOpt(QStringLiteral("threads"), tr("Worker threads (default: all cores)."),
                                        QStringLiteral("N"), QString::number(QThread::idealThreadCount()));
    const QCommandLineOption costOpt(QStringLiteral("cost"), tr("kte (default) or rmse."), QStringLiteral("NAME"),
                                     QStringLiteral("kte"));
    const QCommandLineOption validateOpt(QStringLiteral("validate"), tr("Validation recording, repeatable."),
                                         QStringLiteral("FILE"));
    const QCommandLineOption jsonOpt(QStringLiteral("json"), tr("Write the result as JSON to OUT (- for stdout)."),
                                     QStringLiteral("OUT"));
    const EvalOptionSet evalOpts;
    for (const auto* o : {&filterOpt, &methodOpt, &gridOpt, &paramOpt, &seedOpt, &popOpt, &genOpt, &faithfulOpt,
                          &evalsOpt, &threadsOpt, &costOpt, &validateOpt, &jsonOpt}) {
        parser.addOption(*o);
    }
    evalOpts.addTo(parser);
    if (const auto exit = parseCommandLine(parser, arguments, QStringLiteral("optimize"), io)) {
        return *exit;
    }

    try {
        const QStringList files = parser.positionalArguments();
        if (files.isEmpty()) {
            throw engine::InputError(tr("no training recording given").toStdString());
        }
        const std::string filter = parser.value(filterOpt).toStdString();
        if (filter.empty()) {
            throw engine::InputError(tr("--filter is required").toStdString());
        }
        const QString cost = parser.value(costOpt);
        if (cost != QLatin1String("kte") && cost != QLatin1String("rmse")) {
            throw engine::InputError(tr("--cost: '%1' is neither kte nor rmse").arg(cost).toStdString());
        }
        QString method = parser.value(methodOpt);
        if (method.isEmpty()) {
            method = filter == "mekf" ? QStringLiteral("ga") : QStringLiteral("grid");
        }
        const int threads = parseInt(parser, threadsOpt, 1);
        const engine::JigEvalOptions options = evalOpts.read(parser);
        const std::vector<PreparedRecording> train = prepareJigRuns(files, options);
        const std::vector<PreparedRecording> validate = prepareJigRuns(parser.values(validateOpt), options);
        if (std::find(engine::JigEvaluation::filterNames().begin(), engine::JigEvaluation::filterNames().end(),
                      filter) == engine::JigEvaluation::filterNames().end() ||
            filter == "bno") {
            throw engine::InputError(
                tr("--filter: '%1' is not a tunable filter").arg(QString::fromStdString(filter)).toStdString());
        }

        // The search space in the filter's parameter names; a value transform maps a grid value to the parameter
        // (only the CF's dissertation grid uses one: crossover = i/3 − 0.001).
        std::vector<std::string> names;
        std::function<double(double)> transform = [](double v) { return v; };
        engine::OptimizationResult result;
        const engine::JigCost jigCost = cost == QLatin1String("kte") ? engine::JigCost::Kte : engine::JigCost::Rmse;
        const auto evaluations = [](const std::vector<PreparedRecording>& set) {
            std::vector<const engine::JigEvaluation*> runs;
            for (const PreparedRecording& r : set) {
                runs.push_back(r.evaluation.get());
            }
            return runs;
        };
        const std::vector<const engine::JigEvaluation*> trainRuns = evaluations(train);
        const std::vector<const engine::JigEvaluation*> validateRuns = evaluations(validate);
        const auto costOf = [&](const std::vector<const engine::JigEvaluation*>& set, const std::vector<double>& x) {
            engine::ParameterSet overrides;
            for (size_t k = 0; k < names.size(); ++k) {
                overrides[names[k]] = names.size() == 1 ? transform(x[k]) : x[k];
            }
            return engine::meanJigCost(set, filter, overrides, jigCost);  // NaN out of range: a divergent individual
        };
        const engine::CostFunction trainCost = [&](const std::vector<double>& x) { return costOf(trainRuns, x); };
        int lastReported = -1;
        const engine::ProgressCallback progress = [&](const engine::OptimizationProgress& p) {
            const int percent = p.total > 0 ? 100 * p.evaluations / p.total : 0;
            if (percent / 10 != lastReported / 10) {
                lastReported = percent;
                io.err << tr("rimu optimize: %1 of %2 evaluations, best %3")
                              .arg(p.evaluations)
                              .arg(p.total)
                              .arg(p.bestCost)
                       << "\n";
                io.err.flush();
            }
        };
        std::optional<InterruptGuard> interrupt;  // Ctrl-C cancels; the best so far is still reported
        interrupt.emplace();

        if (method == QLatin1String("grid")) {
            const std::string name =
                parser.isSet(paramOpt) ? parser.value(paramOpt).toStdString() : engine::defaultGridParameter(filter);
            if (name.empty()) {
                throw engine::InputError(tr("--param NAME is required for a grid over filter '%1'")
                                             .arg(QString::fromStdString(filter))
                                             .toStdString());
            }
            names = {name};
            std::vector<double> values;
            if (parser.isSet(gridOpt)) {
                values = engine::parseColonSpec(parser.value(gridOpt).toStdString());
            } else {
                values = engine::dissertationGridValues();
                if (name == "cf.crossover") {
                    transform = [](double i) { return engine::dissertationCfCrossover(i); };
                }
            }
            result = engine::gridSearch({engine::GridAxis{name, values}}, trainCost, threads, progress,
                                        InterruptGuard::flag());
            for (auto& point : result.curve) {  // report the parameter the filter ran with
                point.first[0] = transform(point.first[0]);
            }
            if (!result.best.empty()) {
                result.best[0] = transform(result.best[0]);
            }
            transform = [](double v) { return v; };
        } else if (method == QLatin1String("ga") || method == QLatin1String("nlopt")) {
            engine::ParameterSpace space;
            for (const QString& spec : parser.values(paramOpt)) {
                addBoxParameter(spec, space);
            }
            if (space.names.empty()) {
                space = defaultBox(filter);
            }
            names = space.names;
            if (method == QLatin1String("ga")) {
                engine::GaOptions ga;
                ga.population = parseInt(parser, popOpt, 2);
                ga.generations = parseInt(parser, genOpt, 0);
                ga.seed = static_cast<std::uint32_t>(parseInt(parser, seedOpt, 0));
                ga.faithful = parser.isSet(faithfulOpt);
                ga.threads = threads;
                result = engine::geneticAlgorithm(space, trainCost, ga, progress, InterruptGuard::flag());
            } else {
                engine::NloptOptions nl;
                nl.maxEvaluations = parseInt(parser, evalsOpt, 1);
                nl.seed = static_cast<std::uint32_t>(parseInt(parser, seedOpt, 0));
                nl.logScale = std::all_of(space.lower.begin(), space.lower.end(), [](double v) { return v > 0.0; });
                result = engine::nloptMinimize(space, trainCost, nl, progress, InterruptGuard::flag());
            }
        } else {
            throw engine::InputError(tr("--method: '%1' is not grid, ga or nlopt").arg(method).toStdString());
        }
        interrupt.reset();

        QJsonObject doc;
        doc.insert(QStringLiteral("filter"), QString::fromStdString(filter));
        doc.insert(QStringLiteral("method"), method);
        doc.insert(QStringLiteral("profile"), QString::fromLatin1(engine::profileName(options.profile)));
        doc.insert(QStringLiteral("scenario"), QString::fromStdString(engine::scenarioName(options.scenario)));
        doc.insert(QStringLiteral("cost_metric"),
                   cost == QLatin1String("kte") ? QStringLiteral("mean_kte_deg") : QStringLiteral("mean_rmse_deg"));
        doc.insert(QStringLiteral("recordings"), QJsonArray::fromStringList(files));
        doc.insert(QStringLiteral("best"), QJsonObject{{QStringLiteral("params"), paramsJson(names, result.best)},
                                                       {QStringLiteral("cost"), result.bestCost}});
        QJsonArray curve;
        for (const auto& [x, c] : result.curve) {
            curve.append(QJsonObject{{QStringLiteral("params"), paramsJson(names, x)},
                                     {QStringLiteral("cost"), std::isfinite(c) ? QJsonValue(c) : QJsonValue()}});
        }
        doc.insert(QStringLiteral("curve"), curve);
        doc.insert(QStringLiteral("evaluations"), result.evaluations);
        doc.insert(QStringLiteral("seconds"), result.seconds);
        doc.insert(QStringLiteral("cancelled"), result.cancelled);
        doc.insert(QStringLiteral("stop_reason"), QString::fromStdString(result.stopReason));
        double validationCost = std::numeric_limits<double>::quiet_NaN();
        if (!validate.empty() && !result.best.empty()) {
            validationCost = costOf(validateRuns, result.best);
            doc.insert(
                QStringLiteral("validation"),
                QJsonObject{{QStringLiteral("recordings"), QJsonArray::fromStringList(parser.values(validateOpt))},
                            {QStringLiteral("cost"), validationCost}});
        }

        io.out << tr("%1 on %2 recording(s), %3, %4 evaluations in %5 s (%6 /s)%7")
                      .arg(QString::fromStdString(filter))
                      .arg(files.size())
                      .arg(method)
                      .arg(result.evaluations)
                      .arg(result.seconds, 0, 'f', 2)
                      .arg(result.seconds > 0 ? result.evaluations / result.seconds : 0.0, 0, 'f', 1)
                      .arg(result.cancelled ? tr(" — cancelled") : QString())
               << "\n";
        for (size_t k = 0; k < names.size() && k < result.best.size(); ++k) {
            io.out << "  " << QString::fromStdString(names[k]) << " = " << QString::number(result.best[k], 'g', 10)
                   << "\n";
        }
        io.out << tr("  training cost %1 °").arg(result.bestCost, 0, 'f', 6) << "\n";
        if (std::isfinite(validationCost)) {
            io.out << tr("  validation cost %1 °").arg(validationCost, 0, 'f', 6) << "\n";
        }
        io.out.flush();
        if (parser.isSet(jsonOpt) && !writeJson(QJsonDocument(doc), parser.value(jsonOpt), io)) {
            return 1;
        }
        return result.cancelled ? 130 : 0;
    } catch (const engine::InputError& e) {
        io.err << "rimu optimize: " << QString::fromStdString(e.what()) << "\n";
        return 1;
    }
}

}  // namespace rimu::cli
