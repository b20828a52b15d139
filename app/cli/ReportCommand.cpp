// SPDX-License-Identifier: Apache-2.0
// `rimu report FILE... --out REPORT.html|.pdf [--profile ...] [--scenario ...] [--filters LIST] [--mag-cal FILE]
// [--alignment FILE] [--study [--study-grid FROM:STEP:TO]] [--static FILE]... [--longterm FILE]...
// [--disturbance FILE]... [--analysis-mag-cal FILE]` (issue 3, "Reports"): the filters' scores on jig runs as a report
// in the dissertation's layout (inputs, parameters, KTE/RMSE/σ tables, box-plot statistics, plots), optionally the
// per-scenario best parameters (Table 5) and the quasi-static, long-term and disturbance analyses; or the BROAD errors
// for recordings with an optical reference. The evaluation is JigEvaluation's / evaluateBroad's, as in `rimu bench`,
// and the analyses are `rimu analyze`'s.
#include "cli/CliSupport.hpp"
#include "cli/Command.hpp"
#include "engine/Errors.hpp"
#include "engine/eval/BroadEvaluation.hpp"
#include "engine/eval/JigEvaluation.hpp"
#include "engine/eval/StaticAnalyses.hpp"
#include "engine/io/Import.hpp"
#include "engine/opt/GridSearch.hpp"
#include "engine/report/AnalysisReport.hpp"
#include "engine/report/JigReport.hpp"
#include "engine/report/ReportRender.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDateTime>
#include <QElapsedTimer>

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rimu::cli {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }
QString q(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

int runReport(const QStringList& arguments, Io& io) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        tr("Writes a report of orientation filters on recordings: inputs, parameters, KTE/RMSE/σ tables, box-plot "
           "statistics and plots (jig runs), or the BROAD errors (recordings with an optical reference)."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"), tr("Recordings (lab .mat, BROAD .mat, CSV)."),
                                 QStringLiteral("FILE..."));
    const EvalOptionSet evalOptions;
    evalOptions.addTo(parser);
    const QCommandLineOption filtersOption(
        QStringLiteral("filters"), tr("Comma-separated filters to report (default: all)."), QStringLiteral("LIST"));
    const QCommandLineOption outOption(QStringLiteral("out"), tr("Report file: .html (self-contained) or .pdf."),
                                       QStringLiteral("REPORT"));
    const QCommandLineOption studyOption(
        QStringLiteral("study"),
        tr("Add the per-scenario best parameters (scenarios 1–8 × madgwick/mahony/cf over the dissertation's grid, "
           "about 7200 evaluations per recording) and the cost-vs-parameter curves."));
    const QCommandLineOption studyGridOption(
        QStringLiteral("study-grid"),
        tr("Grid of the study, FROM:STEP:TO of i (default 0.01:0.01:3; CF crossover = i/3 − 0.001)."),
        QStringLiteral("SPEC"));
    const QCommandLineOption staticOption(QStringLiteral("static"),
                                          tr("Add the quasi-static test of this recording (repeatable)."),
                                          QStringLiteral("FILE"));
    const QCommandLineOption longTermOption(QStringLiteral("longterm"),
                                            tr("Add the long-term stability analysis of this recording (repeatable)."),
                                            QStringLiteral("FILE"));
    const QCommandLineOption disturbanceOption(
        QStringLiteral("disturbance"), tr("Add the magnetic-disturbance analysis of this recording (repeatable)."),
        QStringLiteral("FILE"));
    const QCommandLineOption analysisMagCalOption(
        QStringLiteral("analysis-mag-cal"),
        tr("LIS3MDL calibration for the --static/--longterm/--disturbance recordings (default: next to each)."),
        QStringLiteral("FILE"));
    parser.addOption(filtersOption);
    parser.addOption(outOption);
    for (const auto* o :
         {&studyOption, &studyGridOption, &staticOption, &longTermOption, &disturbanceOption, &analysisMagCalOption}) {
        parser.addOption(*o);
    }
    if (const auto exit = parseCommandLine(parser, arguments, QStringLiteral("report"), io)) {
        return *exit;
    }
    const QStringList files = parser.positionalArguments();
    const QStringList staticFiles = parser.values(staticOption);
    const QStringList longTermFiles = parser.values(longTermOption);
    const QStringList disturbanceFiles = parser.values(disturbanceOption);
    const bool analyses = !staticFiles.isEmpty() || !longTermFiles.isEmpty() || !disturbanceFiles.isEmpty();
    if (files.isEmpty() && !analyses) {
        io.err << tr("rimu report: no recording given (rimu report FILE... --out REPORT.html|.pdf)") << "\n";
        return 2;
    }
    const QString out = parser.value(outOption);
    engine::ReportFormat format = engine::ReportFormat::Html;
    if (out.isEmpty() || !engine::reportFormatFromPath(out, format)) {
        io.err << tr("rimu report: --out needs a file name ending in .html, .htm or .pdf") << "\n";
        return 2;
    }
    if (qobject_cast<QApplication*>(QCoreApplication::instance()) == nullptr) {
        io.err << tr("rimu report: internal error: rendering needs a QApplication") << "\n";
        return 1;
    }
    try {
        QElapsedTimer timer;
        timer.start();
        const engine::JigEvalOptions options = evalOptions.read(parser);
        // Empty: every filter that applies to each recording's kind (the jig and BROAD lists differ).
        const QString filterText = parser.value(filtersOption);
        const std::vector<std::string> filters = filterText.trimmed().isEmpty()
                                                     ? std::vector<std::string>{}
                                                     : parseFilters(filterText, engine::JigEvaluation::filterNames());
        std::vector<engine::Recording> recordings;
        size_t jig = 0;
        size_t broad = 0;
        for (const QString& f : files) {
            recordings.push_back(engine::loadRecording(f.toStdString()));
            const engine::Recording& r = recordings.back();
            if (r.kind == engine::RecordingKind::JigRun) {
                ++jig;
            } else if (engine::isBroadStyle(r)) {
                ++broad;
            } else {
                throw engine::InputError(tr("%1: neither a jig run (no jig command list) nor a recording with an "
                                            "optical reference: nothing to score the filters against")
                                             .arg(f)
                                             .toStdString());
            }
        }
        if (jig > 0 && broad > 0) {
            throw engine::InputError(
                tr("jig runs and BROAD-style recordings cannot be in one report; make one report each").toStdString());
        }
        engine::ReportHeader header;
        header.version = QCoreApplication::applicationVersion();
        header.date = QDateTime::currentDateTime().toString(Qt::ISODate);
        header.files = files;
        header.files << staticFiles << longTermFiles << disturbanceFiles;
        if (broad > 0 && (analyses || parser.isSet(studyOption))) {
            throw engine::InputError(tr("--study, --static, --longterm and --disturbance apply to jig reports, not to "
                                        "BROAD-style recordings")
                                         .toStdString());
        }
        if (parser.isSet(studyGridOption) && !parser.isSet(studyOption)) {
            throw engine::InputError(tr("--study-grid needs --study").toStdString());
        }
        if (broad > 0) {
            if (parser.isSet(evalOptions.profile) || parser.isSet(evalOptions.scenario) ||
                parser.isSet(evalOptions.magCal) || parser.isSet(evalOptions.alignment)) {
                throw engine::InputError(tr("--profile, --scenario, --mag-cal and --alignment apply to jig runs, not "
                                            "to BROAD-style recordings")
                                             .toStdString());
            }
            header.title = tr("RIMU Workbench report: BROAD errors");
            const engine::BroadReport report = engine::evaluateBroad(recordings, engine::broadFilterSpecs(filters, {}));
            engine::writeBroadReport(out, report, header);
        } else {
            engine::ReportExtras extras;
            if (parser.isSet(studyOption)) {
                if (recordings.empty()) {
                    throw engine::InputError(tr("--study needs jig runs (rimu report FILE... --study)").toStdString());
                }
                const std::vector<double> grid =
                    parser.isSet(studyGridOption)
                        ? engine::parseColonSpec(parser.value(studyGridOption).toStdString(), "--study-grid")
                        : engine::dissertationGridValues();
                std::vector<const engine::Recording*> ptrs;
                for (const engine::Recording& r : recordings) {
                    ptrs.push_back(&r);
                }
                extras.study = engine::runParameterStudy(ptrs, options, grid, 0, [&](int done, int total) {
                    io.err << tr("rimu report: parameter study, scenario %1 of %2 done").arg(done).arg(total) << "\n";
                    io.err.flush();
                });
            }
            engine::StaticAnalysisOptions analysis;
            analysis.profile = options.profile;
            analysis.scenario = options.scenario;
            analysis.magCalibrationPath = parser.value(analysisMagCalOption).toStdString();
            analysis.filters = filters;
            for (const QString& f : staticFiles) {
                extras.staticTests.push_back(engine::analyzeStaticTest(loadNamed(f), analysis));
            }
            for (const QString& f : longTermFiles) {
                extras.longTerm.push_back(engine::analyzeLongTerm(loadNamed(f), analysis));
            }
            for (const QString& f : disturbanceFiles) {
                extras.disturbance.push_back(engine::analyzeDisturbance(loadNamed(f), analysis));
            }
            std::vector<std::unique_ptr<engine::JigEvaluation>> evals;
            std::vector<engine::JigReportInput> inputs;
            for (size_t i = 0; i < recordings.size(); ++i) {
                evals.push_back(std::make_unique<engine::JigEvaluation>(recordings[i], options));
                inputs.push_back(engine::JigReportInput{files[static_cast<qsizetype>(i)].toStdString(), &recordings[i],
                                                        evals.back().get()});
            }
            const QString profile = QString::fromLatin1(engine::profileName(options.profile));
            const QString scenario = q(engine::scenarioName(options.scenario));
            header.title =
                inputs.empty()
                    ? tr("RIMU Workbench report: analyses of a resting board (%1 profile, scenario %2)")
                          .arg(profile, scenario)
                    : tr("RIMU Workbench report: orientation filters on the test jig (%1 profile, scenario %2)")
                          .arg(profile, scenario);
            std::optional<engine::JigReport> report;
            std::vector<engine::ReportFigure> figures;
            if (!inputs.empty()) {
                report = engine::buildJigReport(inputs, filters);
                figures = engine::renderJigFigures(*report);
            }
            const std::vector<engine::ReportFigure> extraFigures = engine::renderExtraFigures(extras);
            engine::writeReport(out, report ? &*report : nullptr, extras, header, figures, extraFigures);
        }
        io.out << tr("rimu report: wrote %1 (%2 s)")
                      .arg(out, QString::number(static_cast<double>(timer.elapsed()) / 1000.0, 'f', 2))
               << "\n";
        io.out.flush();
        return 0;
    } catch (const engine::InputError& e) {
        io.err << "rimu report: " << QString::fromStdString(e.what()) << "\n";
        return 1;
    }
}

}  // namespace rimu::cli
