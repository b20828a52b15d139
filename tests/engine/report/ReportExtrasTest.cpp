// SPDX-License-Identifier: Apache-2.0
// `rimu report --study --static --longterm --disturbance`: the per-scenario best parameters against an independent
// grid of evaluations, the sections' numbers against `rimu analyze --json`, the figures, and bad inputs.
#include "ReportTestSupport.hpp"
#include "engine/io/Import.hpp"
#include "engine/opt/GridSearch.hpp"
#include "engine/report/AnalysisReport.hpp"
#include "engine/report/ParameterStudy.hpp"
#include "engine/report/ReportRender.hpp"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace rimu::engine {
namespace {

using test::dataUriImages;
using test::env;
QString jigRun() { return env("RIMU_REPORT_DIR") + QStringLiteral("/synthetic_run.mat"); }
QString staticDir() { return env("RIMU_REPORT_DIR") + QStringLiteral("/static"); }
QString staticFile(const char* name) { return staticDir() + QLatin1Char('/') + QLatin1String(name); }

class ReportExtrasTest : public test::ReportToolTest {
protected:
    static QString outDir() { return ReportToolTest::outDir(QStringLiteral("extras_out")); }
};

/// The cells of the first row of table `cls` whose first cell is `first`.
QStringList tableRow(const QString& html, const QString& cls, const QString& first) {
    const qsizetype start = html.indexOf(QStringLiteral("<table class=\"%1\">").arg(cls));
    if (start < 0) {
        return {};
    }
    const qsizetype end = html.indexOf(QStringLiteral("</table>"), start);
    const QString t = html.mid(start, end - start);
    const QRegularExpression row(QStringLiteral("<tr><td>%1</td>(.*)</tr>").arg(QRegularExpression::escape(first)));
    const auto m = row.match(t);
    if (!m.hasMatch()) {
        return {};
    }
    QStringList cells;
    const QRegularExpression cell(QStringLiteral("<td[^>]*>([^<]*)</td>"));
    for (auto it = cell.globalMatch(m.captured(1)); it.hasNext();) {
        cells << it.next().captured(1);
    }
    return cells;
}

TEST_F(ReportExtrasTest, StudyFindsTheGridMinimumOfEachScenario) {
    const Recording rec = loadRecording(jigRun().toStdString());
    JigEvalOptions options;
    const std::vector<double> grid{0.5, 1.0, 1.5, 2.0, 2.5};
    const ParameterStudy st = runParameterStudy({&rec}, options, grid, 2);
    ASSERT_EQ(st.scenarios.size(), 8U);
    EXPECT_EQ(st.evaluations, 8 * 3 * 5 + 8 * 3);  // the grid, then each best again for its RMSE
    for (const StudyScenario& sc : st.scenarios) {
        ASSERT_TRUE(sc.skipped.empty()) << sc.skipped;
        ASSERT_EQ(sc.cells.size(), 3U);
    }
    // Scenarios 2 and 8, every filter: the best is the first minimum of independently evaluated costs.
    for (uint8_t s : {uint8_t{2}, uint8_t{8}}) {
        JigEvalOptions o = options;
        o.scenario = s;
        const JigEvaluation ev(rec, o);
        const StudyScenario& sc = st.scenarios[s - 1U];
        for (const StudyCell& c : sc.cells) {
            double bestCost = std::numeric_limits<double>::infinity();
            double best = 0.0;
            double bestI = 0.0;
            ASSERT_EQ(c.costs.size(), grid.size());
            for (size_t k = 0; k < grid.size(); ++k) {
                const double v = c.filter == "cf" ? grid[k] / 3.0 - 0.001 : grid[k];
                const double cost = ev.evaluate(c.filter, {{c.parameter, v}}).metrics.meanKte;
                EXPECT_DOUBLE_EQ(c.costs[k], cost) << c.filter << " " << k;
                EXPECT_DOUBLE_EQ(c.values[k], v);
                if (cost < bestCost) {
                    bestCost = cost;
                    best = v;
                    bestI = grid[k];
                }
            }
            EXPECT_DOUBLE_EQ(c.best, best) << c.filter;
            EXPECT_DOUBLE_EQ(c.kteDeg, bestCost) << c.filter;
            EXPECT_DOUBLE_EQ(c.rmseDeg, ev.evaluate(c.filter, {{c.parameter, best}}).metrics.meanRmse) << c.filter;
            EXPECT_DOUBLE_EQ(c.bestRecorded, c.filter == "cf" ? bestI / 3.0 - 0.01 : bestI) << c.filter;
        }
    }
    ReportExtras extras;
    extras.study = st;
    const std::vector<ReportFigure> figures = renderExtraFigures(extras);
    ASSERT_EQ(figures.size(), 3U);  // one cost curve figure per filter
    EXPECT_EQ(figures[0].name, QStringLiteral("study-madgwick.png"));
    const QString html = reportHtml(nullptr, extras, ReportHeader{QStringLiteral("T"), QStringLiteral("1"), {}, {}}, {},
                                    figures, FigureEmbedding::DataUri);
    const QStringList row8 = tableRow(html, QStringLiteral("study"), QStringLiteral("8"));
    ASSERT_EQ(row8.size(), 10);
    EXPECT_NEAR(row8[1].toDouble(), st.scenarios[7].cells[0].kteDeg, 0.51e-4);
    EXPECT_NEAR(row8[6].toDouble(), st.scenarios[7].cells[2].best, 0.51e-4);
    EXPECT_EQ(dataUriImages(html).size(), 3U);
}

TEST_F(ReportExtrasTest, ReportSectionsHaveTheNumbersOfAnalyze) {
    const QString cal = staticFile("unit_cal.csv");
    const QString html = outDir() + QStringLiteral("/extras.html");
    QFile::remove(html);
    QString out;
    QString err;
    ASSERT_EQ(rimu({QStringLiteral("report"), jigRun(), QStringLiteral("--filters"), QStringLiteral("bno,madgwick"),
                    QStringLiteral("--profile"), QStringLiteral("default"), QStringLiteral("--study"),
                    QStringLiteral("--study-grid"), QStringLiteral("1:1:3"), QStringLiteral("--static"),
                    staticFile("static_rests.mat"), QStringLiteral("--longterm"), staticFile("longterm.mat"),
                    QStringLiteral("--disturbance"), staticFile("disturbance.mat"),
                    QStringLiteral("--analysis-mag-cal"), cal, QStringLiteral("--out"), html},
                   &out, &err),
              0)
        << err.toStdString();
    EXPECT_TRUE(err.contains(QStringLiteral("scenario 8 of 8"))) << err.toStdString();
    QFile hf(html);
    ASSERT_TRUE(hf.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(hf.readAll());
    for (const char* section : {"Per-scenario best parameters", "Quasi-static test", "Long-term stability",
                                "Magnetic disturbance", "metric-kte"}) {
        EXPECT_TRUE(text.contains(QLatin1String(section))) << section;
    }
    // jig part: Euler, 2 × errors, box plots; extras: 3 study curves, static, long-term, disturbance
    EXPECT_EQ(dataUriImages(text).size(), 4U + 3U + 3U);

    // the static section against `rimu analyze static` with the same options (the report's defaults)
    ASSERT_EQ(rimu({QStringLiteral("analyze"), QStringLiteral("static"), staticFile("static_rests.mat"),
                    QStringLiteral("--profile"), QStringLiteral("default"), QStringLiteral("--mag-cal"), cal,
                    QStringLiteral("--filters"), QStringLiteral("bno,madgwick"), QStringLiteral("--json"),
                    QStringLiteral("-")},
                   &out, &err),
              0)
        << err.toStdString();
    const QJsonObject sj = QJsonDocument::fromJson(out.toUtf8())
                               .object()
                               .value(QStringLiteral("recordings"))
                               .toArray()
                               .at(0)
                               .toObject()
                               .value(QStringLiteral("filters"))
                               .toObject();
    for (const QString& f : {QStringLiteral("bno"), QStringLiteral("madgwick")}) {
        const QStringList row = tableRow(text, QStringLiteral("static"), f);
        ASSERT_GE(row.size(), 3) << f.toStdString();
        EXPECT_NEAR(row[0].toDouble(), sj.value(f).toObject().value(QStringLiteral("kte_deg")).toDouble(), 0.51e-4);
        EXPECT_NEAR(row[1].toDouble(), sj.value(f).toObject().value(QStringLiteral("rmse_deg")).toDouble(), 0.51e-4);
        EXPECT_NEAR(row[2].toDouble(), sj.value(f).toObject().value(QStringLiteral("std_deg")).toDouble(), 0.51e-4);
    }
    // the disturbance section against `rimu analyze disturbance`
    ASSERT_EQ(rimu({QStringLiteral("analyze"), QStringLiteral("disturbance"), staticFile("disturbance.mat"),
                    QStringLiteral("--profile"), QStringLiteral("default"), QStringLiteral("--mag-cal"), cal,
                    QStringLiteral("--filters"), QStringLiteral("bno,madgwick"), QStringLiteral("--json"),
                    QStringLiteral("-")},
                   &out, &err),
              0)
        << err.toStdString();
    const double peak = QJsonDocument::fromJson(out.toUtf8())
                            .object()
                            .value(QStringLiteral("recordings"))
                            .toArray()
                            .at(0)
                            .toObject()
                            .value(QStringLiteral("parameter_sets"))
                            .toObject()
                            .value(QStringLiteral("slow"))
                            .toObject()
                            .value(QStringLiteral("filters"))
                            .toObject()
                            .value(QStringLiteral("madgwick"))
                            .toObject()
                            .value(QStringLiteral("peak_deviation_deg"))
                            .toObject()
                            .value(QStringLiteral("total"))
                            .toDouble();
    const QStringList drow = tableRow(text, QStringLiteral("disturbance"), QStringLiteral("slow"));
    ASSERT_GE(drow.size(), 6);
    EXPECT_EQ(drow[0], QStringLiteral("bno"));  // first filter of the slow set
    EXPECT_TRUE(text.contains(QStringLiteral("<td>slow</td><td>madgwick</td>")));
    const QRegularExpression madgwickRow(
        QStringLiteral("<tr><td>slow</td><td>madgwick</td>(?:<td align=\"right\">[^<]*</td>){3}<td align=\"right\">"
                       "([^<]*)</td>"));
    const auto m = madgwickRow.match(text);
    ASSERT_TRUE(m.hasMatch());
    EXPECT_NEAR(m.captured(1).toDouble(), peak, 0.51e-3);
    EXPECT_GT(peak, 10.0);  // the field turned 15°
}

TEST_F(ReportExtrasTest, AnalysesOnlyAndBadInputs) {
    const QString html = outDir() + QStringLiteral("/static_only.html");
    QFile::remove(html);
    QString err;
    ASSERT_EQ(rimu({QStringLiteral("report"), QStringLiteral("--static"), staticFile("static_rests.mat"),
                    QStringLiteral("--profile"), QStringLiteral("default"), QStringLiteral("--filters"),
                    QStringLiteral("madgwick"), QStringLiteral("--analysis-mag-cal"), staticFile("unit_cal.csv"),
                    QStringLiteral("--out"), html},
                   nullptr, &err),
              0)
        << err.toStdString();
    QFile hf(html);
    ASSERT_TRUE(hf.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(hf.readAll());
    EXPECT_TRUE(text.contains(QStringLiteral("analyses of a resting board")));
    EXPECT_FALSE(text.contains(QStringLiteral("metric-kte")));
    EXPECT_EQ(dataUriImages(text).size(), 1U);

    const QString bad = outDir() + QStringLiteral("/bad.html");
    QFile::remove(bad);
    EXPECT_NE(rimu({QStringLiteral("report"), QStringLiteral("--static"), staticFile("static_rests.mat"),
                    QStringLiteral("--study"), QStringLiteral("--analysis-mag-cal"), staticFile("unit_cal.csv"),
                    QStringLiteral("--out"), bad},
                   nullptr, &err),
              0);
    EXPECT_TRUE(err.contains(QStringLiteral("--study"))) << err.toStdString();
    EXPECT_NE(rimu({QStringLiteral("report"), jigRun(), QStringLiteral("--study-grid"), QStringLiteral("1:1:3"),
                    QStringLiteral("--out"), bad},
                   nullptr, &err),
              0);
    EXPECT_TRUE(err.contains(QStringLiteral("--study-grid"))) << err.toStdString();
    // the static test of a recording too short for the dissertation's windows names the file
    EXPECT_NE(rimu({QStringLiteral("report"), jigRun(), QStringLiteral("--static"), staticFile("disturbance.mat"),
                    QStringLiteral("--analysis-mag-cal"), staticFile("unit_cal.csv"), QStringLiteral("--out"), bad},
                   nullptr, &err),
              0);
    EXPECT_TRUE(err.contains(QStringLiteral("disturbance.mat"))) << err.toStdString();
    EXPECT_FALSE(QFile::exists(bad));
}

}  // namespace
}  // namespace rimu::engine
