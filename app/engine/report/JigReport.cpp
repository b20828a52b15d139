// SPDX-License-Identifier: Apache-2.0
#include "engine/report/JigReport.hpp"

#include "engine/Errors.hpp"
#include "engine/ParallelFor.hpp"

#include <QCoreApplication>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

namespace rimu::engine {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }
QString q(const std::string& s) { return QString::fromStdString(s); }
QString esc(const QString& s) { return s.toHtmlEscaped(); }
QString num(double v, int decimals = 4) {
    return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("–");
}

constexpr double kRadToDeg = 57.295779513082320876798;

std::array<AxisBoxStats, 3> boxStats(const FilterEvaluation& e) {
    std::array<std::vector<double>, 3> axes;
    for (size_t i = 0; i < e.errorsDeg.size(); ++i) {
        if (i < e.counted.size() && e.counted[i] == 0) {
            continue;
        }
        axes[0].push_back(e.errorsDeg[i].x);
        axes[1].push_back(e.errorsDeg[i].y);
        axes[2].push_back(e.errorsDeg[i].z);
    }
    std::array<AxisBoxStats, 3> out{};
    for (size_t a = 0; a < 3; ++a) {
        std::vector<double> scratch(axes[a].size());
        const auto n = static_cast<uint32_t>(axes[a].size());
        out[a] = core::metrics::boxPlotStats(axes[a].data(), n, scratch.data());
    }
    return out;
}

QString axisCells(const Vec3& v, double mean) {
    return QStringLiteral(
               "<td align=\"right\">%1</td><td align=\"right\">%2</td><td align=\"right\">%3</td>"
               "<td align=\"right\">%4</td>")
        .arg(num(v.x), num(v.y), num(v.z), num(mean));
}

}  // namespace

JigReport buildJigReport(const std::vector<JigReportInput>& inputs, const std::vector<std::string>& filters) {
    if (inputs.empty()) {
        throw InputError(tr("report: no jig run given").toStdString());
    }
    const std::vector<std::string>& known = JigEvaluation::filterNames();
    JigReport report;
    report.filters = filters.empty() ? known : filters;
    for (const std::string& f : report.filters) {
        if (std::find(known.begin(), known.end(), f) == known.end()) {
            throw InputError(tr("report: unknown filter '%1'").arg(q(f)).toStdString());
        }
    }
    const JigEvalOptions& options = inputs.front().evaluation->options();
    report.profile = options.profile;
    report.scenario = options.scenario;
    for (const JigReportInput& in : inputs) {
        ReportRecording r;
        r.path = in.path;
        r.notes = in.evaluation->notes();
        r.fixes = in.evaluation->fixes();
        r.time = in.recording->time;
        r.time.resize(in.evaluation->size(), std::numeric_limits<double>::quiet_NaN());
        for (const Vec3& e : in.evaluation->jigEuler()) {
            r.jigEulerDeg.push_back(e * kRadToDeg);
        }
        r.filters.resize(report.filters.size());
        report.recordings.push_back(std::move(r));
    }
    const size_t nf = report.filters.size();
    parallelFor(inputs.size() * nf, [&](size_t i) {
        ReportFilterResult& out = report.recordings[i / nf].filters[i % nf];
        out.evaluation = inputs[i / nf].evaluation->evaluate(report.filters[i % nf], {}, true);
        out.box = boxStats(out.evaluation);
    });
    double bestKte = std::numeric_limits<double>::infinity();
    for (size_t f = 0; f < nf; ++f) {
        double kte = 0.0;
        for (const ReportRecording& r : report.recordings) {
            kte += r.filters[f].evaluation.metrics.meanKte;
        }
        if (kte < bestKte) {
            bestKte = kte;
            report.best = f;
        }
    }
    return report;
}

QString jigReportHtml(const JigReport& report, const ReportHeader& header, const std::vector<ReportFigure>& figures,
                      FigureEmbedding embedding) {
    return reportPage(header.title, reportHeaderHtml(header) + jigReportBody(report, figures, embedding));
}

QString jigReportBody(const JigReport& report, const std::vector<ReportFigure>& figures, FigureEmbedding embedding) {
    QString s;

    s += QStringLiteral("<h2>%1</h2>\n<table>\n").arg(esc(tr("Inputs")));
    s += QStringLiteral("<tr><th align=\"left\">%1</th><td>%2</td></tr>\n")
             .arg(esc(tr("Profile")), esc(QString::fromLatin1(profileName(report.profile))));
    s += QStringLiteral("<tr><th align=\"left\">%1</th><td>%2</td></tr>\n")
             .arg(esc(tr("Scenario")), esc(q(scenarioName(report.scenario))));
    s += QStringLiteral("</table>\n");
    for (const ReportRecording& r : report.recordings) {
        s += QStringLiteral("<h3>%1</h3>\n<ul>\n").arg(esc(q(r.path)));
        s += QStringLiteral("<li>%1</li>\n").arg(esc(tr("%1 IMU samples").arg(r.jigEulerDeg.size())));
        for (const std::string& n : r.notes) {
            s += QStringLiteral("<li>%1</li>\n").arg(esc(q(n)));
        }
        if (r.fixes.empty()) {
            s += QStringLiteral("<li>%1</li>\n").arg(esc(tr("No fixes: the dissertation's pipeline with its quirks.")));
        }
        for (const std::string& fx : r.fixes) {
            s += QStringLiteral("<li>%1</li>\n").arg(esc(tr("Fix: %1").arg(q(fx))));
        }
        s += QStringLiteral("</ul>\n");
    }

    s += QStringLiteral("<h2>%1</h2>\n<table>\n<tr><th>%2</th><th>%3</th></tr>\n")
             .arg(esc(tr("Filter parameters")), esc(tr("filter")), esc(tr("parameters")));
    for (size_t f = 0; f < report.filters.size(); ++f) {
        QStringList ps;
        for (const auto& [name, value] : report.recordings.front().filters[f].evaluation.params) {
            ps << QStringLiteral("%1 = %2").arg(q(name), QString::number(value, 'g', 8));
        }
        s += QStringLiteral("<tr><td>%1</td><td>%2</td></tr>\n")
                 .arg(esc(q(report.filters[f])), esc(ps.isEmpty() ? tr("none") : ps.join(QStringLiteral(", "))));
    }
    s += QStringLiteral("</table>\n");

    // One table per metric; rows filter × recording (the dissertation's table layout).
    struct Metric {
        const char* title;
        const char* key;
    };
    const Metric metrics[] = {{QT_TRANSLATE_NOOP("rimu", "KTE (°)"), "kte"},
                              {QT_TRANSLATE_NOOP("rimu", "RMSE (°)"), "rmse"},
                              {QT_TRANSLATE_NOOP("rimu", "Standard deviation σ (°)"), "std"}};
    for (const Metric& m : metrics) {
        s += QStringLiteral(
                 "<h2>%1</h2>\n<table class=\"metric-%2\">\n"
                 "<tr><th>%3</th><th>%4</th><th>%5</th><th>%6</th><th>%7</th><th>%8</th><th>%9</th></tr>\n")
                 .arg(esc(tr(m.title)), QString::fromLatin1(m.key), esc(tr("filter")), esc(tr("recording")),
                      esc(tr("yaw")), esc(tr("roll")), esc(tr("pitch")), esc(tr("mean")), esc(tr("lag")));
        for (size_t f = 0; f < report.filters.size(); ++f) {
            for (const ReportRecording& r : report.recordings) {
                const FilterEvaluation& e = r.filters[f].evaluation;
                const pipeline::AxisMetrics& am = e.metrics;
                QString cells;
                if (std::string(m.key) == "kte") {
                    cells = axisCells(am.kte, am.meanKte);
                } else if (std::string(m.key) == "rmse") {
                    cells = axisCells(am.rmse, am.meanRmse);
                } else {
                    cells = axisCells(am.stdDev, (am.stdDev.x + am.stdDev.y + am.stdDev.z) / 3.0);
                }
                s += QStringLiteral("<tr><td>%1</td><td>%2</td>%3<td align=\"right\">%4%5</td></tr>\n")
                         .arg(esc(q(report.filters[f])), esc(q(r.path)), cells, QString::number(e.lag),
                              e.lagApplied ? QString() : QStringLiteral("*"));
            }
            if (report.recordings.size() > 1) {
                // The mean over the recordings, as `rimu bench` reports it.
                const auto n = static_cast<double>(report.recordings.size());
                Vec3 v{0.0, 0.0, 0.0};
                double mean = 0.0;
                for (const ReportRecording& r : report.recordings) {
                    const pipeline::AxisMetrics& am = r.filters[f].evaluation.metrics;
                    const std::string key(m.key);
                    const Vec3 x = key == "kte" ? am.kte : (key == "rmse" ? am.rmse : am.stdDev);
                    v += x / n;
                    mean += (key == "kte" ? am.meanKte : (key == "rmse" ? am.meanRmse : (x.x + x.y + x.z) / 3.0)) / n;
                }
                s += QStringLiteral("<tr><td>%1</td><td>%2</td>%3<td></td></tr>\n")
                         .arg(esc(q(report.filters[f])), esc(tr("mean over the recordings")), axisCells(v, mean));
            }
        }
        s += QStringLiteral("</table>\n");
    }
    s += QStringLiteral("<p>%1</p>\n")
             .arg(esc(tr("Lag in IMU samples; * found but not applied (the dissertation applies negative lags "
                         "only). Best filter (smallest mean KTE): %1.")
                          .arg(q(report.filters[report.best]))));

    s += QStringLiteral("<h2>%1</h2>\n").arg(esc(tr("Box-plot statistics of the errors (°)")));
    s += QStringLiteral("<p>%1</p>\n")
             .arg(esc(tr("Over the counted samples; whiskers at the most extreme values within 1.5 IQR of the "
                         "quartiles (MATLAB boxplot); outliers beyond them.")));
    const char* axisNames[] = {QT_TRANSLATE_NOOP("rimu", "yaw"), QT_TRANSLATE_NOOP("rimu", "roll"),
                               QT_TRANSLATE_NOOP("rimu", "pitch")};
    s += QStringLiteral("<table class=\"box\">\n<tr>");
    for (const QString& h : {tr("filter"), tr("recording"), tr("axis"), tr("lower whisker"), tr("Q1"), tr("median"),
                             tr("Q3"), tr("upper whisker"), tr("outliers")}) {
        s += QStringLiteral("<th>%1</th>").arg(esc(h));
    }
    s += QStringLiteral("</tr>\n");
    for (size_t f = 0; f < report.filters.size(); ++f) {
        for (const ReportRecording& r : report.recordings) {
            for (size_t a = 0; a < 3; ++a) {
                const AxisBoxStats& b = r.filters[f].box[a];
                s += QStringLiteral(
                         "<tr><td>%1</td><td>%2</td><td>%3</td><td align=\"right\">%4</td>"
                         "<td align=\"right\">%5</td><td align=\"right\">%6</td><td align=\"right\">%7</td>"
                         "<td align=\"right\">%8</td><td align=\"right\">%9</td></tr>\n")
                         .arg(esc(q(report.filters[f])), esc(q(r.path)), esc(tr(axisNames[a])), num(b.lowerWhisker),
                              num(b.q1), num(b.median), num(b.q3), num(b.upperWhisker),
                              QString::number(b.lowOutliers + b.highOutliers));
            }
        }
    }
    s += QStringLiteral("</table>\n");

    if (!figures.empty()) {
        s += QStringLiteral("<h2>%1</h2>\n").arg(esc(tr("Figures")));
    }
    for (const ReportFigure& fig : figures) {
        s += figureHtml(fig, embedding);
    }
    return s;
}

QString figureHtml(const ReportFigure& fig, FigureEmbedding embedding) {
    const QString src = embedding == FigureEmbedding::DataUri
                            ? QStringLiteral("data:image/png;base64,") + QString::fromLatin1(fig.png.toBase64())
                            : fig.name;
    // Shown at most 680 px wide: the text width of an A4 page with 15 mm margins at 96 dpi (the PDF's layout).
    const int shownWidth = std::min(fig.width, 680);
    const int shownHeight = fig.width > 0 ? fig.height * shownWidth / fig.width : fig.height;
    return QStringLiteral("<p><img src=\"%1\" width=\"%2\" height=\"%3\" alt=\"%4\"><br>%5</p>\n")
        .arg(src, QString::number(shownWidth), QString::number(shownHeight), esc(fig.name), esc(fig.caption));
}

QString reportHeaderHtml(const ReportHeader& h) {
    QString s;
    s += QStringLiteral("<h1>%1</h1>\n").arg(esc(h.title));
    s += QStringLiteral("<p>%1</p>\n").arg(esc(tr("Generated by rimu %1 on %2.").arg(h.version, h.date)));
    return s;
}

QString reportPage(const QString& title, const QString& body) {
    return QStringLiteral(
               "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>%1</title>\n"
               "<style>body{font-family:sans-serif;} table{border-collapse:collapse;margin-bottom:1em;} "
               "td,th{border:1px solid #999;padding:2px 6px;} th{background:#eee;}</style>\n"
               "</head><body>\n%2</body></html>\n")
        .arg(esc(title), body);
}

QString broadReportHtml(const BroadReport& report, const ReportHeader& header) {
    QString s = reportHeaderHtml(header);
    s += QStringLiteral("<h2>%1</h2>\n<ul>\n").arg(esc(tr("Inputs")));
    for (const std::string& r : report.recordings) {
        s += QStringLiteral("<li>%1</li>\n").arg(esc(q(r)));
    }
    s += QStringLiteral(
             "</ul>\n<h2>%1</h2>\n<table class=\"broad\">\n<tr><th>%2</th><th>%3</th><th>%4</th><th>%5</th>"
             "<th>%6</th><th>%7</th></tr>\n")
             .arg(esc(tr("BROAD errors (°)")), esc(tr("filter")), esc(tr("trial")), esc(tr("total RMSE")),
                  esc(tr("heading RMSE")), esc(tr("inclination RMSE")), esc(tr("parameters")));
    for (const BroadFilterResult& f : report.filters) {
        QStringList ps;
        for (const auto& [name, value] : f.params) {
            ps << QStringLiteral("%1 = %2").arg(q(name), QString::number(value, 'g', 8));
        }
        s += QStringLiteral(
                 "<tr><td>%1</td><td>%2</td><td align=\"right\">%3</td><td align=\"right\">%4</td>"
                 "<td align=\"right\">%5</td><td>%6</td></tr>\n")
                 .arg(esc(q(f.name)), esc(tr("all")), num(f.totalRmseDeg, 3), num(f.headingRmseDeg, 3),
                      num(f.inclinationRmseDeg, 3), esc(ps.join(QStringLiteral(", "))));
        for (const BroadTrialResult& t : f.trials) {
            s += QStringLiteral(
                     "<tr><td>%1</td><td>%2</td><td align=\"right\">%3</td><td align=\"right\">%4</td>"
                     "<td align=\"right\">%5</td><td></td></tr>\n")
                     .arg(esc(q(f.name)), esc(q(t.trial)), num(t.totalRmseDeg, 3), num(t.headingRmseDeg, 3),
                          num(t.inclinationRmseDeg, 3));
        }
    }
    s += QStringLiteral("</table>\n");
    return reportPage(header.title, s);
}

}  // namespace rimu::engine
