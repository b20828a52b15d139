// SPDX-License-Identifier: Apache-2.0
// `rimu report`: the report's content against an independent computation and against `rimu bench --json`, the
// embedded figures, the PDF, and bad inputs (non-zero exit, no output file).
#include "../io/IoTestSupport.hpp"
#include "ReportTestSupport.hpp"
#include "engine/io/Import.hpp"
#include "engine/report/JigReport.hpp"
#include "engine/report/ReportRender.hpp"

#include <QApplication>
#include <QColor>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace rimu::engine {
namespace {

using test::dataUriImages;
using test::env;
QString runPath() { return env("RIMU_REPORT_DIR") + QStringLiteral("/synthetic_run.mat"); }

class ReportTest : public test::ReportToolTest {
protected:
    static QString outDir() { return ReportToolTest::outDir(QStringLiteral("out")); }
    static int rimu(const QStringList& args, QString* err = nullptr) {
        return ReportToolTest::rimu(args, nullptr, err);
    }
};

/// The number of primary hues (the dominant channel of clearly coloured pixels: red, green or blue) in `image`. A
/// blank page, or axes and text alone (black and grey), have none; the report's plots draw each axis in its own
/// colour.
int primaryHues(const QImage& image) {
    bool seen[3] = {false, false, false};
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            const int ch[3] = {c.red(), c.green(), c.blue()};
            const int hi = std::max({ch[0], ch[1], ch[2]});
            const int lo = std::min({ch[0], ch[1], ch[2]});
            if (hi - lo > 25) {
                seen[std::max_element(ch, ch + 3) - ch] = true;
            }
        }
    }
    return int(seen[0]) + int(seen[1]) + int(seen[2]);
}

/// The numbers of the row of `filter` in the table of class `table`: yaw, roll, pitch, mean.
std::vector<double> tableRow(const QString& html, const QString& table, const QString& filter) {
    const qsizetype start = html.indexOf(QStringLiteral("<table class=\"%1\">").arg(table));
    const qsizetype end = html.indexOf(QStringLiteral("</table>"), start);
    const QString t = html.mid(start, end - start);
    const QRegularExpression re(QStringLiteral("<tr><td>%1</td><td>[^<]*</td>((?:<td align=\"right\">[^<]*</td>){4})")
                                    .arg(QRegularExpression::escape(filter)));
    const auto m = re.match(t);
    std::vector<double> out;
    if (start < 0 || !m.hasMatch()) {
        return out;
    }
    const QRegularExpression cell(QStringLiteral("<td align=\"right\">([^<]*)</td>"));
    for (auto it = cell.globalMatch(m.captured(1)); it.hasNext();) {
        out.push_back(it.next().captured(1).toDouble());
    }
    return out;
}

TEST_F(ReportTest, ContentMatchesAnIndependentComputation) {
    const Recording rec = loadRecording(runPath().toStdString());
    JigEvalOptions options;
    const JigEvaluation ev(rec, options);
    const JigReport report = buildJigReport({JigReportInput{"run", &rec, &ev}}, {"bno", "madgwick"});
    ASSERT_EQ(report.recordings.size(), 1U);
    ASSERT_EQ(report.recordings[0].filters.size(), 2U);
    for (size_t f = 0; f < 2; ++f) {
        const ReportFilterResult& r = report.recordings[0].filters[f];
        const FilterEvaluation plain = ev.evaluate(report.filters[f]);
        EXPECT_DOUBLE_EQ(r.evaluation.metrics.meanKte, plain.metrics.meanKte);
        // KTE per axis from the counted errors, straight from §5.5: √(mean(|e|)² + var(e)), var with N − 1.
        double kteSum = 0.0;
        for (int a = 0; a < 3; ++a) {
            double sum = 0.0, sumAbs = 0.0;
            size_t m = 0;
            for (size_t k = 0; k < r.evaluation.errorsDeg.size(); ++k) {
                if (r.evaluation.counted[k] != 0) {
                    const double v = a == 0 ? r.evaluation.errorsDeg[k].x
                                            : (a == 1 ? r.evaluation.errorsDeg[k].y : r.evaluation.errorsDeg[k].z);
                    sum += v;
                    sumAbs += std::fabs(v);
                    ++m;
                }
            }
            ASSERT_GT(m, 1U);
            const double mean = sum / static_cast<double>(m);
            double d2 = 0.0;
            for (size_t k = 0; k < r.evaluation.errorsDeg.size(); ++k) {
                if (r.evaluation.counted[k] != 0) {
                    const double v = a == 0 ? r.evaluation.errorsDeg[k].x
                                            : (a == 1 ? r.evaluation.errorsDeg[k].y : r.evaluation.errorsDeg[k].z);
                    d2 += (v - mean) * (v - mean);
                }
            }
            const double meanAbs = sumAbs / static_cast<double>(m);
            const double kte = std::sqrt(meanAbs * meanAbs + d2 / static_cast<double>(m - 1));
            const double reported = a == 0 ? r.evaluation.metrics.kte.x
                                           : (a == 1 ? r.evaluation.metrics.kte.y : r.evaluation.metrics.kte.z);
            EXPECT_NEAR(reported, kte, 1e-9 * (1.0 + kte)) << report.filters[f] << " axis " << a;
            kteSum += kte;
        }
        EXPECT_NEAR(r.evaluation.metrics.meanKte, kteSum / 3.0, 1e-9 * (1.0 + kteSum));
        // Median and quartile count of the counted yaw errors, by sorting.
        std::vector<double> yaw;
        for (size_t k = 0; k < r.evaluation.errorsDeg.size(); ++k) {
            if (r.evaluation.counted[k] != 0) {
                yaw.push_back(r.evaluation.errorsDeg[k].x);
            }
        }
        ASSERT_GT(yaw.size(), 100U);
        std::sort(yaw.begin(), yaw.end());
        const size_t n = yaw.size();
        const double median = n % 2 == 1 ? yaw[n / 2] : 0.5 * (yaw[n / 2 - 1] + yaw[n / 2]);
        EXPECT_NEAR(r.box[0].median, median, 1e-12);
        EXPECT_EQ(r.box[0].count, n);
        // Q1 is a 25 % quantile (ties allowed): at most a quarter below it, at least a quarter at or below it.
        const double below =
            static_cast<double>(std::count_if(yaw.begin(), yaw.end(), [&](double v) { return v < r.box[0].q1; }));
        const double atOrBelow =
            static_cast<double>(std::count_if(yaw.begin(), yaw.end(), [&](double v) { return v <= r.box[0].q1; }));
        EXPECT_LE(below / static_cast<double>(n), 0.25 + 1e-3);
        EXPECT_GE(atOrBelow / static_cast<double>(n), 0.25 - 1e-3);
        EXPECT_LE(r.box[0].lowerWhisker, r.box[0].q1);
        EXPECT_GE(r.box[0].upperWhisker, r.box[0].q3);
    }
    const double k0 = report.recordings[0].filters[0].evaluation.metrics.meanKte;
    const double k1 = report.recordings[0].filters[1].evaluation.metrics.meanKte;
    EXPECT_EQ(report.best, k0 <= k1 ? 0U : 1U);

    const std::vector<ReportFigure> figures = renderJigFigures(report);
    ASSERT_EQ(figures.size(), 4U);  // Euler angles, errors of each filter, box plots
    const QString html = jigReportHtml(
        report, ReportHeader{QStringLiteral("T"), QStringLiteral("9.9"), QStringLiteral("2026-01-01"), {}}, figures,
        FigureEmbedding::DataUri);
    const std::vector<QImage> images = dataUriImages(html);
    ASSERT_EQ(images.size(), 4U);
    const int heights[] = {2 * kReportFigureHeight, kReportFigureHeight, kReportFigureHeight, 2 * kReportFigureHeight};
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(images[i].width(), kReportFigureWidth) << i;
        EXPECT_EQ(images[i].height(), heights[i]) << i;
        // Not a blank image: the plot drew lines (or boxes) in more than one colour.
        EXPECT_FALSE(images[i].isNull());
        EXPECT_GE(primaryHues(images[i]), 2) << i;
    }
    EXPECT_TRUE(html.contains(QStringLiteral("rimu 9.9")));
    EXPECT_TRUE(html.contains(QStringLiteral("madgwick.beta = ")));
}

TEST_F(ReportTest, HtmlReportHasTheNumbersOfBench) {
    const QString json = outDir() + QStringLiteral("/bench.json");
    const QString html = outDir() + QStringLiteral("/report.html");
    QFile::remove(html);
    ASSERT_EQ(
        rimu({QStringLiteral("bench"), runPath(), QStringLiteral("--profile"), QStringLiteral("default"),
              QStringLiteral("--filters"), QStringLiteral("bno,madgwick,mahony"), QStringLiteral("--json"), json}),
        0);
    QString err;
    ASSERT_EQ(rimu({QStringLiteral("report"), runPath(), QStringLiteral("--profile"), QStringLiteral("default"),
                    QStringLiteral("--filters"), QStringLiteral("bno,madgwick,mahony"), QStringLiteral("--out"), html},
                   &err),
              0)
        << err.toStdString();
    QFile jf(json);
    ASSERT_TRUE(jf.open(QIODevice::ReadOnly));
    const QJsonObject filters =
        QJsonDocument::fromJson(jf.readAll()).object().value(QStringLiteral("filters")).toObject();
    QFile hf(html);
    ASSERT_TRUE(hf.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(hf.readAll());
    for (const QString& filter : {QStringLiteral("bno"), QStringLiteral("madgwick"), QStringLiteral("mahony")}) {
        for (const auto& [table, key] : {std::pair{QStringLiteral("metric-kte"), QStringLiteral("kte_deg")},
                                         std::pair{QStringLiteral("metric-rmse"), QStringLiteral("rmse_deg")}}) {
            const std::vector<double> row = tableRow(text, table, filter);
            ASSERT_EQ(row.size(), 4U) << filter.toStdString() << " " << table.toStdString();
            const QJsonObject o = filters.value(filter).toObject().value(key).toObject();
            const char* axes[] = {"yaw", "roll", "pitch", "mean"};
            for (size_t a = 0; a < 4; ++a) {
                EXPECT_NEAR(row[a], o.value(QLatin1String(axes[a])).toDouble(), 0.51e-4)
                    << filter.toStdString() << " " << key.toStdString() << " " << axes[a];
            }
        }
    }
    EXPECT_TRUE(text.contains(QStringLiteral("Fix: ")));  // the default profile's fixes are listed
    const std::vector<QImage> images = dataUriImages(text);
    ASSERT_EQ(images.size(), 5U);  // Euler, 3 × errors, box plots
    for (const QImage& im : images) {
        EXPECT_EQ(im.width(), kReportFigureWidth);
    }
}

TEST_F(ReportTest, PdfReport) {
    const QString pdf = outDir() + QStringLiteral("/report.pdf");
    QFile::remove(pdf);
    QString err;
    ASSERT_EQ(rimu({QStringLiteral("report"), runPath(), QStringLiteral("--filters"), QStringLiteral("madgwick,cf"),
                    QStringLiteral("--out"), pdf},
                   &err),
              0)
        << err.toStdString();
    QFile f(pdf);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    EXPECT_TRUE(bytes.startsWith("%PDF"));
    EXPECT_GT(bytes.size(), 30000);  // text, tables and four embedded figures
    EXPECT_TRUE(bytes.contains("/Image"));
}

TEST_F(ReportTest, BroadReportHasTheNumbersOfBench) {
    const rimu::test::ScratchDir dir;
    const rimu::test::SyntheticTrial trial = rimu::test::makeSyntheticTrial(20.0);
    const std::string mat = dir.file("01_synthetic_trial.mat");
    rimu::test::writeMat(mat, rimu::test::broadVars(trial, trial.truth));
    const QString json = QString::fromStdString(dir.file("bench.json"));
    const QString html = QString::fromStdString(dir.file("report.html"));
    const QString file = QString::fromStdString(mat);
    QString err;
    ASSERT_EQ(rimu({QStringLiteral("bench"), file, QStringLiteral("--filters"), QStringLiteral("madgwick,vqf"),
                    QStringLiteral("--json"), json},
                   &err),
              0)
        << err.toStdString();
    ASSERT_EQ(rimu({QStringLiteral("report"), file, QStringLiteral("--filters"), QStringLiteral("madgwick,vqf"),
                    QStringLiteral("--out"), html},
                   &err),
              0)
        << err.toStdString();
    QFile jf(json);
    ASSERT_TRUE(jf.open(QIODevice::ReadOnly));
    const QJsonObject filters =
        QJsonDocument::fromJson(jf.readAll()).object().value(QStringLiteral("filters")).toObject();
    QFile hf(html);
    ASSERT_TRUE(hf.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(hf.readAll());
    for (const QString& filter : {QStringLiteral("madgwick"), QStringLiteral("vqf")}) {
        const QRegularExpression re(
            QStringLiteral("<tr><td>%1</td><td>all</td><td align=\"right\">([^<]*)</td><td align=\"right\">([^<]*)"
                           "</td><td align=\"right\">([^<]*)</td>")
                .arg(filter));
        const auto m = re.match(text);
        ASSERT_TRUE(m.hasMatch()) << filter.toStdString();
        const QJsonObject o = filters.value(filter).toObject();
        EXPECT_NEAR(m.captured(1).toDouble(), o.value(QStringLiteral("total_rmse_deg")).toDouble(), 0.51e-3);
        EXPECT_NEAR(m.captured(2).toDouble(), o.value(QStringLiteral("heading_rmse_deg")).toDouble(), 0.51e-3);
        EXPECT_NEAR(m.captured(3).toDouble(), o.value(QStringLiteral("inclination_rmse_deg")).toDouble(), 0.51e-3);
        EXPECT_TRUE(text.contains(QStringLiteral("<tr><td>%1</td><td>01_synthetic_trial</td>").arg(filter)));
    }
}

TEST_F(ReportTest, BadInputsFailWithoutOutput) {
    const QString bad = outDir() + QStringLiteral("/report.docx");
    QString err;
    EXPECT_NE(rimu({QStringLiteral("report"), runPath(), QStringLiteral("--out"), bad}, &err), 0);
    EXPECT_TRUE(err.contains(QStringLiteral(".pdf"))) << err.toStdString();
    EXPECT_FALSE(QFile::exists(bad));

    const QString html = outDir() + QStringLiteral("/absent.html");
    QFile::remove(html);
    EXPECT_NE(
        rimu({QStringLiteral("report"), outDir() + QStringLiteral("/absent.mat"), QStringLiteral("--out"), html}, &err),
        0);
    EXPECT_TRUE(err.contains(QStringLiteral("absent.mat"))) << err.toStdString();
    EXPECT_FALSE(QFile::exists(html));

    EXPECT_NE(rimu({QStringLiteral("report"), runPath(), QStringLiteral("--filters"), QStringLiteral("nope"),
                    QStringLiteral("--out"), html},
                   &err),
              0);
    EXPECT_TRUE(err.contains(QStringLiteral("nope"))) << err.toStdString();
    EXPECT_FALSE(QFile::exists(html));
    EXPECT_EQ(QDir(outDir()).entryList(QDir::Files).filter(QStringLiteral(".html.")).size(), 0);  // no temp files
}

}  // namespace
}  // namespace rimu::engine
