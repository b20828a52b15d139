// SPDX-License-Identifier: Apache-2.0
#include "engine/report/ReportRender.hpp"

#include "engine/Errors.hpp"

#include "rimu/core/math/AngleMath.hpp"

#include <QApplication>
#include <QBuffer>
#include <QFileInfo>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QPixmap>
#include <QSaveFile>
#include <QTextDocument>
#include <QUrl>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rimu::engine {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }
QString q(const std::string& s) { return QString::fromStdString(s); }

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kAxisNames[] = {QT_TRANSLATE_NOOP("rimu", "yaw"), QT_TRANSLATE_NOOP("rimu", "roll"),
                                  QT_TRANSLATE_NOOP("rimu", "pitch")};
const QColor kAxisColors[] = {QColor(0, 90, 181), QColor(220, 50, 32), QColor(0, 150, 60)};

double axisOf(const Vec3& v, size_t a) { return a == 0 ? v.x : (a == 1 ? v.y : v.z); }

/// A plot with `rows` stacked axis rects under a title; the first rect is the default one, so the legend stays.
std::vector<QCPAxisRect*> layoutRows(QCustomPlot& plot, const QString& title, int rows) {
    plot.setAutoAddPlottableToLegend(false);
    std::vector<QCPAxisRect*> rects{plot.axisRect()};
    for (int r = 1; r < rows; ++r) {
        auto* rect = new QCPAxisRect(&plot);
        plot.plotLayout()->addElement(r, 0, rect);
        rects.push_back(rect);
    }
    plot.plotLayout()->insertRow(0);
    plot.plotLayout()->addElement(0, 0,
                                  new QCPTextElement(&plot, title, QFont(QStringLiteral("sans"), 11, QFont::Bold)));
    return rects;
}

ReportFigure toFigure(QCustomPlot& plot, const QString& name, const QString& caption, int height) {
    const QPixmap pixmap = plot.toPixmap(kReportFigureWidth, height, 1.0);
    ReportFigure fig;
    fig.name = name;
    fig.caption = caption;
    QBuffer buffer(&fig.png);
    buffer.open(QIODevice::WriteOnly);
    pixmap.save(&buffer, "PNG");
    fig.width = pixmap.width();
    fig.height = pixmap.height();
    return fig;
}

QVector<double> toQVector(const std::vector<double>& v) { return QVector<double>(v.begin(), v.end()); }

/// Sets the graph's data with a gap (a NaN point) wherever an angle wraps between ±180°, so that the wrap is not
/// drawn as a vertical line across the plot.
void setAngleData(QCPGraph* graph, const QVector<double>& t, const QVector<double>& deg) {
    QVector<double> keys, values;
    keys.reserve(t.size());
    values.reserve(t.size());
    double last = kNaN;
    for (qsizetype i = 0; i < t.size(); ++i) {
        if (std::isfinite(last) && std::isfinite(deg[i]) && std::abs(deg[i] - last) > 180.0) {
            keys.push_back(t[i]);
            values.push_back(kNaN);
        }
        keys.push_back(t[i]);
        values.push_back(deg[i]);
        if (std::isfinite(deg[i])) {
            last = deg[i];
        }
    }
    graph->setData(keys, values, true);
    // Adaptive sampling merges the points of a pixel column and with them the gaps.
    graph->setAdaptiveSampling(false);
}

ReportFigure eulerFigure(const JigReport& report, const ReportRecording& r, size_t index) {
    const FilterEvaluation& e = r.filters[report.best].evaluation;
    QCustomPlot plot;
    const QString filter = q(report.filters[report.best]);
    const auto rects = layoutRows(
        plot, tr("%1: Euler angles of %2 and the jig reference").arg(QFileInfo(q(r.path)).fileName(), filter), 3);
    const QVector<double> t = toQVector(r.time);
    for (size_t a = 0; a < 3; ++a) {
        QVector<double> jig(t.size()), est(t.size());
        for (qsizetype i = 0; i < t.size(); ++i) {
            const auto k = static_cast<size_t>(i);
            jig[i] = axisOf(r.jigEulerDeg[k], a);
            // The estimate as scored (aligned, lag-shifted): e = angdiff(jig, estimate).
            const bool counted = k < e.errorsDeg.size() && (k >= e.counted.size() || e.counted[k] != 0);
            est[i] = counted ? std::remainder(jig[i] - axisOf(e.errorsDeg[k], a), 360.0) : kNaN;
        }
        QCPAxisRect* rect = rects[a];
        QCPGraph* gj = plot.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        setAngleData(gj, t, jig);
        gj->setPen(QPen(Qt::black, 1.5));
        gj->setName(tr("jig"));
        QCPGraph* ge = plot.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        setAngleData(ge, t, est);
        ge->setPen(QPen(kAxisColors[a], 1.0));
        ge->setName(filter);
        if (a == 0) {
            gj->addToLegend();
            ge->addToLegend();
        }
        rect->axis(QCPAxis::atLeft)->setLabel(tr("%1 (°)").arg(tr(kAxisNames[a])));
        rect->axis(QCPAxis::atBottom)->setLabel(a == 2 ? tr("time (s)") : QString());
        rect->axis(QCPAxis::atBottom)->rescale();
        rect->axis(QCPAxis::atLeft)->rescale();
        rect->axis(QCPAxis::atLeft)->scaleRange(1.06);
    }
    plot.legend->setVisible(true);
    return toFigure(plot, QStringLiteral("euler-%1.png").arg(index),
                    tr("Euler angles (ZXY) of the best filter, %1, against the jig reference.").arg(filter),
                    2 * kReportFigureHeight);
}

ReportFigure errorFigure(const JigReport& report, const ReportRecording& r, size_t index, size_t f) {
    const FilterEvaluation& e = r.filters[f].evaluation;
    QCustomPlot plot;
    const QString filter = q(report.filters[f]);
    layoutRows(plot, tr("%1: errors of %2").arg(QFileInfo(q(r.path)).fileName(), filter), 1);
    const QVector<double> t = toQVector(r.time);
    for (size_t a = 0; a < 3; ++a) {
        QVector<double> err(t.size());
        for (qsizetype i = 0; i < t.size(); ++i) {
            const auto k = static_cast<size_t>(i);
            const bool counted = k < e.errorsDeg.size() && (k >= e.counted.size() || e.counted[k] != 0);
            err[i] = counted ? axisOf(e.errorsDeg[k], a) : kNaN;
        }
        QCPGraph* g = plot.addGraph();
        g->setData(t, err, true);
        g->setPen(QPen(kAxisColors[a], 1.0));
        g->setName(tr(kAxisNames[a]));
        g->addToLegend();
    }
    plot.xAxis->setLabel(tr("time (s)"));
    plot.yAxis->setLabel(tr("error (°)"));
    plot.rescaleAxes();
    plot.legend->setVisible(true);
    return toFigure(plot, QStringLiteral("errors-%1-%2.png").arg(index).arg(q(report.filters[f])),
                    tr("Errors (jig − estimate, wrapped) of %1 against time.").arg(filter), kReportFigureHeight);
}

ReportFigure boxFigure(const JigReport& report, const ReportRecording& r, size_t index) {
    QCustomPlot plot;
    const auto rects = layoutRows(plot, tr("%1: box plots of the errors").arg(QFileInfo(q(r.path)).fileName()), 3);
    QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
    for (size_t f = 0; f < report.filters.size(); ++f) {
        ticker->addTick(static_cast<double>(f), q(report.filters[f]));
    }
    for (size_t a = 0; a < 3; ++a) {
        QCPAxisRect* rect = rects[a];
        auto* box = new QCPStatisticalBox(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        box->setBrush(QColor(kAxisColors[a].red(), kAxisColors[a].green(), kAxisColors[a].blue(), 60));
        for (size_t f = 0; f < report.filters.size(); ++f) {
            const AxisBoxStats& b = r.filters[f].box[a];
            const FilterEvaluation& e = r.filters[f].evaluation;
            QVector<double> outliers;
            for (size_t k = 0; k < e.errorsDeg.size(); ++k) {
                const double v = axisOf(e.errorsDeg[k], a);
                if ((k >= e.counted.size() || e.counted[k] != 0) && (v < b.lowerLimit || v > b.upperLimit)) {
                    outliers.push_back(v);
                }
            }
            box->addData(static_cast<double>(f), b.lowerWhisker, b.q1, b.median, b.q3, b.upperWhisker, outliers);
        }
        rect->axis(QCPAxis::atBottom)->setTicker(ticker);
        rect->axis(QCPAxis::atBottom)->setRange(-0.6, static_cast<double>(report.filters.size()) - 0.4);
        rect->axis(QCPAxis::atLeft)->setLabel(tr("%1 error (°)").arg(tr(kAxisNames[a])));
        box->rescaleValueAxis();
    }
    return toFigure(plot, QStringLiteral("box-%1.png").arg(index),
                    tr("Box plots of the errors per filter (yaw, roll, pitch)."), 2 * kReportFigureHeight);
}

/// Distinct line colours for up to eight series (scenarios or filters), then repeated.
QColor seriesColor(size_t i) {
    static const QColor colors[] = {QColor(0, 90, 181),  QColor(220, 50, 32),  QColor(0, 150, 60),
                                    QColor(230, 159, 0), QColor(86, 180, 233), QColor(204, 121, 167),
                                    QColor(0, 0, 0),     QColor(120, 94, 240)};
    return colors[i % 8];
}

std::vector<ReportFigure> studyFigures(const ParameterStudy& st) {
    std::vector<ReportFigure> out;
    const char* filters[] = {"madgwick", "mahony", "cf"};
    for (size_t c = 0; c < 3; ++c) {
        QCustomPlot plot;
        QString parameter;
        layoutRows(plot, tr("Parameter study: %1, mean KTE against the parameter").arg(QLatin1String(filters[c])), 1);
        for (const StudyScenario& sc : st.scenarios) {
            if (sc.cells.size() != 3) {
                continue;
            }
            const StudyCell& cell = sc.cells[c];
            parameter = q(cell.parameter);
            QCPGraph* g = plot.addGraph();
            g->setData(toQVector(cell.values), toQVector(cell.costs), true);
            g->setPen(QPen(seriesColor(sc.scenario - 1U), 1.2));
            g->setName(tr("scenario %1").arg(sc.scenario));
            g->addToLegend();
        }
        plot.xAxis->setLabel(parameter);
        plot.yAxis->setLabel(tr("mean KTE (°)"));
        plot.rescaleAxes();
        plot.legend->setVisible(true);
        out.push_back(
            toFigure(plot, QStringLiteral("%1%2.png").arg(QLatin1String(kStudyFigurePrefix), QLatin1String(filters[c])),
                     tr("Cost (mean KTE of the three axes) against %1 for the scenarios 1–8.").arg(parameter),
                     kReportFigureHeight));
    }
    return out;
}

ReportFigure staticFigure(const StaticTestResult& r, size_t index) {
    QCustomPlot plot;
    layoutRows(plot, tr("%1: yaw error in the counted samples").arg(QFileInfo(q(r.path)).fileName()), 1);
    const QVector<double> t = toQVector(r.time);
    for (size_t f = 0; f < r.filters.size(); ++f) {
        QVector<double> err(t.size(), kNaN);
        for (qsizetype i = 0; i < t.size(); ++i) {
            const auto k = static_cast<size_t>(i);
            const double ref = k < r.referenceDeg.size() ? r.referenceDeg[k] : kNaN;
            const double yaw = k < r.filters[f].yawDeg.size() ? r.filters[f].yawDeg[k] : kNaN;
            if (std::isfinite(ref) && std::isfinite(yaw)) {
                const double d2r = 3.14159265358979323846 / 180.0;
                err[i] = core::angleDifference(ref * d2r, yaw * d2r) / d2r;
            }
        }
        QCPGraph* g = plot.addGraph();
        g->setData(t, err, true);
        g->setPen(QPen(seriesColor(f), 1.0));
        g->setName(q(r.filters[f].filter));
        g->addToLegend();
    }
    plot.xAxis->setLabel(tr("time (s)"));
    plot.yAxis->setLabel(tr("yaw error (°)"));
    plot.rescaleAxes();
    plot.legend->setVisible(true);
    return toFigure(plot, QStringLiteral("%1%2.png").arg(QLatin1String(kStaticFigurePrefix)).arg(index),
                    tr("Yaw error (nominal − estimate, wrapped) of each filter in the counted part of every step."),
                    kReportFigureHeight);
}

ReportFigure longTermFigure(const LongTermResult& r, size_t index) {
    QCustomPlot plot;
    const bool temperature = !r.displayTemperature.empty();
    const auto rects = layoutRows(
        plot, tr("%1: Euler angles (10 s moving average)").arg(QFileInfo(q(r.path)).fileName()), temperature ? 4 : 3);
    const bool hours = r.durationSeconds > 7200.0;
    QVector<double> t = toQVector(r.displayTime);
    if (hours) {
        for (double& x : t) {
            x /= 3600.0;
        }
    }
    for (size_t a = 0; a < 3; ++a) {
        QCPAxisRect* rect = rects[a];
        for (size_t f = 0; f < r.filters.size(); ++f) {
            QVector<double> v(t.size());
            for (qsizetype i = 0; i < t.size(); ++i) {
                v[i] = axisOf(r.filters[f].displayDeg[static_cast<size_t>(i)], a);
            }
            QCPGraph* g = plot.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            g->setData(t, v, true);
            g->setPen(QPen(seriesColor(f), 1.0));
            g->setName(q(r.filters[f].filter));
            if (a == 0) {
                g->addToLegend();
            }
        }
        rect->axis(QCPAxis::atLeft)->setLabel(tr("%1 (°)").arg(tr(kAxisNames[a])));
        rect->axis(QCPAxis::atBottom)->rescale();
        rect->axis(QCPAxis::atLeft)->rescale();
        rect->axis(QCPAxis::atLeft)->scaleRange(1.1);
    }
    if (temperature) {
        QCPAxisRect* rect = rects[3];
        QCPGraph* g = plot.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        g->setData(t, toQVector(r.displayTemperature), true);
        g->setPen(QPen(Qt::darkRed, 1.2));
        rect->axis(QCPAxis::atLeft)->setLabel(tr("temperature (°C)"));
        rect->axis(QCPAxis::atBottom)->rescale();
        rect->axis(QCPAxis::atLeft)->rescale();
        rect->axis(QCPAxis::atLeft)->scaleRange(1.1);
    }
    rects.back()->axis(QCPAxis::atBottom)->setLabel(hours ? tr("time (h)") : tr("time (s)"));
    plot.legend->setVisible(true);
    return toFigure(plot, QStringLiteral("%1%2.png").arg(QLatin1String(kLongTermFigurePrefix)).arg(index),
                    tr("Euler angles of each filter relative to q0, smoothed by a 10 s moving average for display."),
                    2 * kReportFigureHeight);
}

ReportFigure disturbanceFigure(const DisturbanceResult& r, size_t index) {
    QCustomPlot plot;
    const int rows = static_cast<int>(std::max<size_t>(1, r.sets.size()));
    const auto rects =
        layoutRows(plot, tr("%1: deviation from the initial orientation").arg(QFileInfo(q(r.path)).fileName()), rows);
    const QVector<double> t = toQVector(r.displayTime);
    for (size_t s = 0; s < r.sets.size(); ++s) {
        QCPAxisRect* rect = rects[s];
        for (size_t f = 0; f < r.sets[s].filters.size(); ++f) {
            QCPGraph* g = plot.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            g->setData(t, toQVector(r.sets[s].filters[f].displayTotalDeg), true);
            g->setPen(QPen(seriesColor(f), 1.0));
            g->setName(q(r.sets[s].filters[f].filter));
            if (s == 0) {
                g->addToLegend();
            }
        }
        rect->axis(QCPAxis::atLeft)
            ->setLabel(tr("%1 set: rotation (°)").arg(QLatin1String(parameterSetName(r.sets[s].set))));
        rect->axis(QCPAxis::atBottom)->rescale();
        rect->axis(QCPAxis::atLeft)->rescale();
        rect->axis(QCPAxis::atLeft)->scaleRange(1.1);
    }
    rects.back()->axis(QCPAxis::atBottom)->setLabel(tr("time (s)"));
    plot.legend->setVisible(true);
    return toFigure(plot, QStringLiteral("%1%2.png").arg(QLatin1String(kDisturbanceFigurePrefix)).arg(index),
                    tr("Total rotation of each filter's estimate away from its initial orientation q0."),
                    rows > 1 ? 2 * kReportFigureHeight : kReportFigureHeight);
}

[[noreturn]] void cannotWrite(const QString& path, const QString& why) {
    throw InputError(tr("cannot write %1: %2").arg(path, why).toStdString());
}

void writeFile(const QString& path, const QString& htmlDataUri, const QString& htmlNamed,
               const std::vector<ReportFigure>& figures) {
    ReportFormat format = ReportFormat::Html;
    if (!reportFormatFromPath(path, format)) {
        throw InputError(
            tr("--out %1: unknown report format (the name must end in .html, .htm or .pdf)").arg(path).toStdString());
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        cannotWrite(path, file.errorString());
    }
    if (format == ReportFormat::Html) {
        const QByteArray bytes = htmlDataUri.toUtf8();
        if (file.write(bytes) != bytes.size()) {
            cannotWrite(path, file.errorString());
        }
    } else {
        QTextDocument doc;
        for (const ReportFigure& fig : figures) {
            doc.addResource(QTextDocument::ImageResource, QUrl(fig.name), QImage::fromData(fig.png, "PNG"));
        }
        doc.setHtml(htmlNamed);
        {
            QPdfWriter writer(&file);
            writer.setPageSize(QPageSize(QPageSize::A4));
            writer.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
            // Lay out at screen resolution so that the figures' pixel widths fit the page as in a browser.
            writer.setResolution(96);
            writer.setTitle(tr("RIMU Workbench report"));
            writer.setCreator(QStringLiteral("rimu ") + QCoreApplication::applicationVersion());
            doc.print(&writer);
        }
    }
    if (!file.commit()) {
        cannotWrite(path, file.errorString());
    }
}

}  // namespace

std::vector<ReportFigure> renderJigFigures(const JigReport& report) {
    std::vector<ReportFigure> out;
    for (size_t r = 0; r < report.recordings.size(); ++r) {
        const ReportRecording& rec = report.recordings[r];
        out.push_back(eulerFigure(report, rec, r));
        for (size_t f = 0; f < report.filters.size(); ++f) {
            out.push_back(errorFigure(report, rec, r, f));
        }
        out.push_back(boxFigure(report, rec, r));
    }
    return out;
}

std::vector<ReportFigure> renderExtraFigures(const ReportExtras& extras) {
    std::vector<ReportFigure> out;
    if (extras.study) {
        for (ReportFigure& f : studyFigures(*extras.study)) {
            out.push_back(std::move(f));
        }
    }
    for (size_t i = 0; i < extras.staticTests.size(); ++i) {
        out.push_back(staticFigure(extras.staticTests[i], i));
    }
    for (size_t i = 0; i < extras.longTerm.size(); ++i) {
        out.push_back(longTermFigure(extras.longTerm[i], i));
    }
    for (size_t i = 0; i < extras.disturbance.size(); ++i) {
        out.push_back(disturbanceFigure(extras.disturbance[i], i));
    }
    return out;
}

void writeReport(const QString& path, const JigReport* jig, const ReportExtras& extras, const ReportHeader& header,
                 const std::vector<ReportFigure>& jigFigures, const std::vector<ReportFigure>& extraFigures) {
    ReportFormat format = ReportFormat::Html;
    const bool pdf = reportFormatFromPath(path, format) && format == ReportFormat::Pdf;
    const QString html = reportHtml(jig, extras, header, jigFigures, extraFigures,
                                    pdf ? FigureEmbedding::Name : FigureEmbedding::DataUri);
    std::vector<ReportFigure> all = jigFigures;
    all.insert(all.end(), extraFigures.begin(), extraFigures.end());
    writeFile(path, html, html, all);
}

bool reportFormatFromPath(const QString& path, ReportFormat& format) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("html") || suffix == QLatin1String("htm")) {
        format = ReportFormat::Html;
        return true;
    }
    if (suffix == QLatin1String("pdf")) {
        format = ReportFormat::Pdf;
        return true;
    }
    return false;
}

void writeJigReport(const QString& path, const JigReport& report, const ReportHeader& header,
                    const std::vector<ReportFigure>& figures) {
    ReportFormat format = ReportFormat::Html;
    const bool pdf = reportFormatFromPath(path, format) && format == ReportFormat::Pdf;
    // Only the variant written is built (the data URIs of a large report are several MB).
    const QString html = jigReportHtml(report, header, figures, pdf ? FigureEmbedding::Name : FigureEmbedding::DataUri);
    writeFile(path, html, html, figures);
}

void writeBroadReport(const QString& path, const BroadReport& report, const ReportHeader& header) {
    const QString html = broadReportHtml(report, header);
    writeFile(path, html, html, {});
}

std::unique_ptr<QCoreApplication> createRenderingApplication(int& argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
        !qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    return std::make_unique<QApplication>(argc, argv);
}

}  // namespace rimu::engine
