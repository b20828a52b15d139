// SPDX-License-Identifier: Apache-2.0
#include "engine/report/AnalysisReport.hpp"

#include <QCoreApplication>

#include <cmath>

namespace rimu::engine {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }
QString q(const std::string& s) { return QString::fromStdString(s); }
QString esc(const QString& s) { return s.toHtmlEscaped(); }
QString num(double v, int decimals = 4) {
    return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("–");
}
QString cell(const QString& v) { return QStringLiteral("<td align=\"right\">%1</td>").arg(v); }
QString headerRow(const QStringList& names) {
    QString s = QStringLiteral("<tr>");
    for (const QString& n : names) {
        s += QStringLiteral("<th>%1</th>").arg(esc(n));
    }
    return s + QStringLiteral("</tr>\n");
}

QString figures(const std::vector<ReportFigure>& all, const QString& prefix, FigureEmbedding embedding) {
    QString s;
    for (const ReportFigure& f : all) {
        if (f.name.startsWith(prefix)) {
            s += figureHtml(f, embedding);
        }
    }
    return s;
}

QString notesList(const std::vector<std::string>& notes) {
    QString s = QStringLiteral("<ul>\n");
    for (const std::string& n : notes) {
        s += QStringLiteral("<li>%1</li>\n").arg(esc(q(n)));
    }
    return s + QStringLiteral("</ul>\n");
}

QString paramsText(const ParameterSet& p) {
    QStringList ps;
    for (const auto& [name, value] : p) {
        ps << QStringLiteral("%1 = %2").arg(q(name), QString::number(value, 'g', 8));
    }
    return ps.isEmpty() ? tr("none") : ps.join(QStringLiteral(", "));
}

QString studyHtml(const ParameterStudy& st) {
    QString s = QStringLiteral("<h2>%1</h2>\n").arg(esc(tr("Per-scenario best parameters")));
    s += QStringLiteral("<p>%1</p>\n")
             .arg(esc(tr("Exhaustive grid over i = %1 … %2 (%3 values): Madgwick β = i, Mahony Kp = i, CF crossover = "
                         "i/3 − 0.001 (BruteFit.m records i/3 − 0.01). Cost: mean KTE of the three axes, averaged over "
                         "%4 recording(s); %5 profile; %6 evaluations in %7 s.")
                          .arg(num(st.grid.front(), 3), num(st.grid.back(), 3))
                          .arg(st.grid.size())
                          .arg(st.recordings.size())
                          .arg(QString::fromLatin1(profileName(st.profile)))
                          .arg(st.evaluations)
                          .arg(st.seconds, 0, 'f', 1)));
    s += QStringLiteral("<table class=\"study\">\n");
    s += headerRow({tr("scenario"), tr("Madgwick β"), tr("KTE (°)"), tr("RMSE (°)"), tr("Mahony Kp"), tr("KTE (°)"),
                    tr("RMSE (°)"), tr("CF crossover (used)"), tr("recorded"), tr("KTE (°)"), tr("RMSE (°)")});
    for (const StudyScenario& sc : st.scenarios) {
        s += QStringLiteral("<tr><td>%1</td>").arg(sc.scenario);
        if (sc.cells.size() != 3) {
            s += QStringLiteral("<td colspan=\"10\">%1</td></tr>\n")
                     .arg(esc(tr("not evaluated: %1").arg(q(sc.skipped))));
            continue;
        }
        for (const StudyCell& c : sc.cells) {
            s += cell(num(c.best, c.filter == "cf" ? 4 : 2));
            if (c.filter == "cf") {
                s += cell(num(c.bestRecorded, 4));
            }
            s += cell(num(c.kteDeg)) + cell(num(c.rmseDeg));
        }
        s += QStringLiteral("</tr>\n");
    }
    return s + QStringLiteral("</table>\n");
}

QString staticHtml(const StaticTestResult& r) {
    QString s = QStringLiteral("<h3>%1</h3>\n").arg(esc(q(r.path)));
    std::vector<std::string> notes = r.notes;
    notes.insert(notes.begin(), tr("profile %1, scenario %2, parameter set %3; steps from %4")
                                    .arg(QString::fromLatin1(profileName(r.profile)), q(scenarioName(r.scenario)),
                                         QLatin1String(parameterSetName(r.parameterSet)), q(r.stepSource))
                                    .toStdString());
    s += notesList(notes);
    s += QStringLiteral("<table class=\"static-steps\">\n") +
         headerRow({tr("step"), tr("nominal yaw (°)"), tr("counted from (s)"), tr("to (s)"), tr("samples")});
    for (size_t i = 0; i < r.steps.size(); ++i) {
        const StaticStep& st = r.steps[i];
        s += QStringLiteral("<tr><td>%1</td>%2%3%4%5</tr>\n")
                 .arg(i + 1)
                 .arg(cell(num(st.nominalDeg, 2)), cell(num(st.startSeconds, 2)), cell(num(st.endSeconds, 2)),
                      cell(QString::number(st.last - st.first + 1)));
    }
    s += QStringLiteral("</table>\n<table class=\"static\">\n") +
         headerRow({tr("filter"), tr("yaw KTE (°)"), tr("RMSE (°)"), tr("σ (°)"), tr("mean error (°)"),
                    tr("max |error| (°)"), tr("samples"), tr("parameters")});
    for (const StaticFilterResult& f : r.filters) {
        s += QStringLiteral("<tr><td>%1</td>%2%3%4%5%6%7<td>%8</td></tr>\n")
                 .arg(esc(q(f.filter)))
                 .arg(cell(num(f.kteDeg)), cell(num(f.rmseDeg)), cell(num(f.stdDeg)), cell(num(f.meanErrorDeg)),
                      cell(num(f.maxAbsErrorDeg)), cell(QString::number(f.samples)), esc(paramsText(f.params)));
    }
    return s + QStringLiteral("</table>\n");
}

QString longTermHtml(const LongTermResult& r) {
    QString s = QStringLiteral("<h3>%1</h3>\n").arg(esc(q(r.path)));
    std::vector<std::string> notes = r.notes;
    notes.insert(notes.begin(), tr("profile %1, scenario %2, parameter set %3; %4 h")
                                    .arg(QString::fromLatin1(profileName(r.profile)), q(scenarioName(r.scenario)),
                                         QLatin1String(parameterSetName(r.parameterSet)))
                                    .arg(r.durationSeconds / 3600.0, 0, 'f', 3)
                                    .toStdString());
    if (r.temperature) {
        notes.push_back(tr("temperature %1 … %2 °C, mean %3 °C; %4 °C in the first drift window, %5 °C in the second")
                            .arg(num(r.temperature->minC, 2), num(r.temperature->maxC, 2), num(r.temperature->meanC, 2),
                                 num(r.temperature->firstWindowC, 2), num(r.temperature->secondWindowC, 2))
                            .toStdString());
    }
    s += notesList(notes);
    const double fs = r.windows.rateHz;
    const QString shortLabel = tr("noise energy, %1 s median (°²)")
                                   .arg(fs > 0.0 ? static_cast<double>(r.windows.shortSamples) / fs : 0.0, 0, 'g', 4);
    const QString longLabel = tr("noise energy, %1 s median (°²)")
                                  .arg(fs > 0.0 ? static_cast<double>(r.windows.longSamples) / fs : 0.0, 0, 'g', 4);
    s += QStringLiteral("<table class=\"longterm\">\n") +
         headerRow({tr("filter"), tr("axis"), shortLabel, longLabel, tr("drift (°)"), tr("r(temperature)")});
    const char* names[] = {QT_TRANSLATE_NOOP("rimu", "yaw"), QT_TRANSLATE_NOOP("rimu", "roll"),
                           QT_TRANSLATE_NOOP("rimu", "pitch")};
    for (const LongTermFilterResult& f : r.filters) {
        for (uint8_t a = 0; a < 3; ++a) {
            s += QStringLiteral("<tr><td>%1</td><td>%2</td>%3%4%5%6</tr>\n")
                     .arg(esc(q(f.filter)), esc(tr(names[a])))
                     .arg(cell(num(f.series.noiseEnergyShortDeg2[a], 6)), cell(num(f.series.noiseEnergyLongDeg2[a], 6)),
                          cell(num(f.series.driftDeg[a])), cell(num(f.series.temperatureCorrelation[a], 3)));
        }
    }
    return s + QStringLiteral("</table>\n");
}

QString disturbanceHtml(const DisturbanceResult& r) {
    QString s = QStringLiteral("<h3>%1</h3>\n").arg(esc(q(r.path)));
    std::vector<std::string> notes = r.notes;
    notes.insert(notes.begin(), tr("profile %1, scenario %2")
                                    .arg(QString::fromLatin1(profileName(r.profile)), q(scenarioName(r.scenario)))
                                    .toStdString());
    s += notesList(notes);
    s += QStringLiteral("<table class=\"disturbance\">\n") +
         headerRow({tr("set"), tr("filter"), tr("peak yaw (°)"), tr("roll (°)"), tr("pitch (°)"),
                    tr("total rotation (°)"), tr("at (s)")});
    for (const DisturbanceSetResult& set : r.sets) {
        for (const DisturbanceFilterResult& f : set.filters) {
            s += QStringLiteral("<tr><td>%1</td><td>%2</td>%3%4%5%6%7</tr>\n")
                     .arg(QLatin1String(parameterSetName(set.set)), esc(q(f.filter)))
                     .arg(cell(num(f.peakDeg.x, 3)), cell(num(f.peakDeg.y, 3)), cell(num(f.peakDeg.z, 3)),
                          cell(num(f.peakTotalDeg, 3)), cell(num(f.peakTotalTimeSeconds, 2)));
        }
    }
    return s + QStringLiteral("</table>\n");
}

}  // namespace

QString extrasHtml(const ReportExtras& extras, const std::vector<ReportFigure>& figs, FigureEmbedding embedding) {
    QString s;
    if (extras.study) {
        s += studyHtml(*extras.study);
        s += figures(figs, QLatin1String(kStudyFigurePrefix), embedding);
    }
    if (!extras.staticTests.empty()) {
        s += QStringLiteral("<h2>%1</h2>\n<p>%2</p>\n")
                 .arg(esc(tr("Quasi-static test")),
                      esc(tr("Yaw only: e = angdiff(nominal, yaw) over the counted samples of each step; KTE = "
                             "√(mean|e|² + var e).")));
        for (const StaticTestResult& r : extras.staticTests) {
            s += staticHtml(r);
        }
        s += figures(figs, QLatin1String(kStaticFigurePrefix), embedding);
    }
    if (!extras.longTerm.empty()) {
        s += QStringLiteral("<h2>%1</h2>\n<p>%2</p>\n")
                 .arg(esc(tr("Long-term stability")),
                      esc(tr("Noise energy: variance of each Euler angle after removing its moving median (short and "
                             "long window). Drift: mean over the second window minus the mean over the first.")));
        for (const LongTermResult& r : extras.longTerm) {
            s += longTermHtml(r);
        }
        s += figures(figs, QLatin1String(kLongTermFigurePrefix), embedding);
    }
    if (!extras.disturbance.empty()) {
        s += QStringLiteral("<h2>%1</h2>\n<p>%2</p>\n")
                 .arg(esc(tr("Magnetic disturbance")),
                      esc(tr("Peak deviation of each filter from its initial orientation q0 (the Markley mean over "
                             "the initial rest window), per Euler angle and as the total rotation angle.")));
        for (const DisturbanceResult& r : extras.disturbance) {
            s += disturbanceHtml(r);
        }
        s += figures(figs, QLatin1String(kDisturbanceFigurePrefix), embedding);
    }
    return s;
}

QString reportHtml(const JigReport* jig, const ReportExtras& extras, const ReportHeader& header,
                   const std::vector<ReportFigure>& jigFigures, const std::vector<ReportFigure>& extraFigures,
                   FigureEmbedding embedding) {
    QString body = reportHeaderHtml(header);
    if (jig != nullptr) {
        body += jigReportBody(*jig, jigFigures, embedding);
    }
    body += extrasHtml(extras, extraFigures, embedding);
    return reportPage(header.title, body);
}

}  // namespace rimu::engine
