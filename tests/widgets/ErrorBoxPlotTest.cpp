// SPDX-License-Identifier: Apache-2.0
// ErrorBoxPlot: the boxes shown are the core's box-plot statistics (checked against hand-computed MATLAB prctile
// values too), outliers beyond 1.5 IQR are drawn, empty categories keep their place, the axis names the unit.
#include "widgets/charts/ErrorBoxPlot.hpp"

#include <QBarCategoryAxis>
#include <QBoxPlotSeries>
#include <QBoxSet>
#include <QChart>
#include <QScatterSeries>
#include <QValueAxis>
#include <QtTest>

#include <cmath>
#include <vector>

using rimu::widgets::ErrorBoxPlot;

class ErrorBoxPlotTest : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void boxesAreTheCoreStatistics() {
        ErrorBoxPlot plot;
        const std::vector<double> a{8, 3, 1, 100, 5, 2, 7, 4, 6};  // shuffled 1…8 and one outlier
        const std::vector<double> b{0.5, -0.25, 0.75, 0.1, NAN, 0.3, -0.9, 0.2};
        plot.setData({QStringLiteral("Madgwick"), QStringLiteral("VQF")}, {a, b}, QStringLiteral("°"));
        QCOMPARE(plot.series()->count(), 2);

        // Hand-computed (MATLAB prctile on 1…8, 100): q1 = 2.75, median 5, q3 = 7.25; limits −4 and 14; whiskers 1
        // and 8; 100 is an outlier.
        QBoxSet* setA = plot.series()->boxSets().at(0);
        QCOMPARE(setA->at(QBoxSet::LowerQuartile), 2.75);
        QCOMPARE(setA->at(QBoxSet::Median), 5.0);
        QCOMPARE(setA->at(QBoxSet::UpperQuartile), 7.25);
        QCOMPARE(setA->at(QBoxSet::LowerExtreme), 1.0);
        QCOMPARE(setA->at(QBoxSet::UpperExtreme), 8.0);

        // Both boxes equal the core's statistics.
        for (int i = 0; i < 2; ++i) {
            const std::vector<double>& x = i == 0 ? a : b;
            std::vector<double> scratch(x.size());
            const auto s =
                rimu::core::metrics::boxPlotStats(x.data(), static_cast<std::uint32_t>(x.size()), scratch.data());
            QBoxSet* set = plot.series()->boxSets().at(i);
            QCOMPARE(set->at(QBoxSet::LowerQuartile), s.q1);
            QCOMPARE(set->at(QBoxSet::Median), s.median);
            QCOMPARE(set->at(QBoxSet::UpperQuartile), s.q3);
            QCOMPARE(set->at(QBoxSet::LowerExtreme), s.lowerWhisker);
            QCOMPARE(set->at(QBoxSet::UpperExtreme), s.upperWhisker);
            QCOMPARE(plot.statistics().at(static_cast<std::size_t>(i)).count, s.count);
        }
        QCOMPARE(plot.statistics().at(1).count, 7u);  // the NaN is ignored

        // The outlier is drawn at its category, and the value axis reaches it.
        QScatterSeries* out = plot.outlierSeries();
        QCOMPARE(out->count(), 1);
        QCOMPARE(out->at(0), QPointF(0.0, 100.0));
        auto* axisY = qobject_cast<QValueAxis*>(plot.chart()->axes(Qt::Vertical).at(0));
        QVERIFY(axisY != nullptr);
        QVERIFY(axisY->max() >= 100.0);
        QVERIFY(axisY->min() <= -0.9);
        QCOMPARE(axisY->titleText(), QStringLiteral("Error (°)"));
        auto* axisX = qobject_cast<QBarCategoryAxis*>(plot.chart()->axes(Qt::Horizontal).at(0));
        QVERIFY(axisX != nullptr);
        QCOMPARE(axisX->categories(), (QStringList{QStringLiteral("Madgwick"), QStringLiteral("VQF")}));
    }

    void emptyAndRepeatedCategoriesKeepTheirPlace() {
        ErrorBoxPlot plot;
        plot.setData({QStringLiteral("x"), QStringLiteral("x"), QStringLiteral("none")}, {{1, 2, 3}, {4, 5, 6}},
                     QStringLiteral("rad"));
        QCOMPARE(plot.series()->count(), 3);
        QCOMPARE(plot.statistics().size(), std::size_t(3));
        QCOMPARE(plot.statistics().at(2).count, 0u);
        QCOMPARE(plot.series()->boxSets().at(1)->at(QBoxSet::Median), 5.0);
        auto* axisX = qobject_cast<QBarCategoryAxis*>(plot.chart()->axes(Qt::Horizontal).at(0));
        QCOMPARE(axisX->count(), 3);
        QVERIFY(axisX->at(2).contains(QStringLiteral("no data")));
        QCOMPARE(plot.categories().at(1), QStringLiteral("x"));
        QCOMPARE(plot.outlierSeries()->count(), 0);
    }

    void clearAndNewDataReplaceTheBoxes() {
        ErrorBoxPlot plot;
        plot.setData({QStringLiteral("a")}, {{1, 2, 3, 4}}, QStringLiteral("°"));
        plot.setData({QStringLiteral("b"), QStringLiteral("c")}, {{1, 1, 1}, {2, 3}}, QStringLiteral("°"));
        QCOMPARE(plot.series()->count(), 2);
        QCOMPARE(plot.series()->boxSets().at(0)->at(QBoxSet::Median), 1.0);
        plot.setValueAxisTitle(QStringLiteral("KTE (°)"));
        auto* axisY = qobject_cast<QValueAxis*>(plot.chart()->axes(Qt::Vertical).at(0));
        QCOMPARE(axisY->titleText(), QStringLiteral("KTE (°)"));
        plot.clear();
        QCOMPARE(plot.series()->count(), 0);
        QVERIFY(plot.statistics().empty());
    }

    void rendersBoxes() {
        // The boxes are drawn in their fill colour: count those pixels before and after setData().
        ErrorBoxPlot plot;
        plot.resize(500, 350);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        const QColor fill = plot.series()->brush().color();
        const auto boxPixels = [&] {
            const QImage img = plot.grab().toImage().convertToFormat(QImage::Format_RGB32);
            int n = 0;
            for (int y = 0; y < img.height(); ++y) {
                for (int x = 0; x < img.width(); ++x) {
                    n += QColor(img.pixel(x, y)) == fill ? 1 : 0;
                }
            }
            return n;
        };
        QCOMPARE(boxPixels(), 0);
        plot.setData({QStringLiteral("a"), QStringLiteral("b")}, {{1, 2, 3, 4, 9}, {2, 2.5, 3}}, QStringLiteral("°"));
        QVERIFY(boxPixels() > 500);
    }
};

QTEST_MAIN(ErrorBoxPlotTest)
#include "ErrorBoxPlotTest.moc"
