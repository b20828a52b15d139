// SPDX-License-Identifier: Apache-2.0
// LivePlot driven as a user and the GUI would: channels, appends, visibility (API and legend click), pause with mouse
// zoom, scrolling, clear, history bound, decimated graph size, the cursor under the mouse, redraws only on change.
#include "widgets/plot/LivePlot.hpp"

#include <QSignalSpy>
#include <QWheelEvent>
#include <QtTest>

#include <cmath>
#include <vector>

using rimu::widgets::LivePlot;

namespace {

/// n samples of a sine at `rate` Hz starting at t0.
void fill(LivePlot& plot, int channel, double t0, double rate, int n, double spikeAt = -1.0) {
    std::vector<double> t(static_cast<std::size_t>(n));
    std::vector<double> v(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        t[static_cast<std::size_t>(i)] = t0 + i / rate;
        v[static_cast<std::size_t>(i)] = std::sin(2.0 * M_PI * 0.5 * t[static_cast<std::size_t>(i)]);
    }
    if (spikeAt >= 0.0) {
        v[static_cast<std::size_t>((spikeAt - t0) * rate)] = 25.0;
    }
    plot.appendSamples(channel, t.data(), v.data(), n);
}

double maxValue(const QCPGraph* g) {
    double m = -1e300;
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) {
        m = std::max(m, it->value);
    }
    return m;
}

}  // namespace

class LivePlotTest : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void channelsAreAddedInOrder() {
        LivePlot plot;
        QCOMPARE(plot.channelCount(), 0);
        QCOMPARE(plot.addChannel(QStringLiteral("gyro x"), QStringLiteral("rad/s")), 0);
        QCOMPARE(plot.addChannel(QStringLiteral("gyro y"), QStringLiteral("rad/s"), QColor(Qt::magenta)), 1);
        QCOMPARE(plot.channelCount(), 2);
        QCOMPARE(plot.channelName(1), QStringLiteral("gyro y"));
        QCOMPARE(plot.channelUnit(0), QStringLiteral("rad/s"));
        QCOMPARE(plot.channelColor(1), QColor(Qt::magenta));
        QVERIFY(plot.channelColor(0).isValid());
        QVERIFY(plot.channelColor(0) != plot.channelColor(1));
        QCOMPARE(plot.channelName(5), QString());
        QCOMPARE(plot.plot()->graphCount(), 2);
        QCOMPARE(plot.plot()->legend->itemCount(), 2);
        QCOMPARE(plot.graph(0)->name(), QStringLiteral("gyro x [rad/s]"));
        QCOMPARE(plot.plot()->yAxis->label(), QStringLiteral("rad/s"));
        plot.removeAllChannels();
        QCOMPARE(plot.channelCount(), 0);
        QCOMPARE(plot.plot()->graphCount(), 0);
    }

    void appendsReachTheChannelHistory() {
        LivePlot plot;
        const int a = plot.addChannel(QStringLiteral("a"), QString());
        const int b = plot.addChannel(QStringLiteral("b"), QString());
        plot.append(a, 0.0, 1.0);
        plot.append(a, 0.5, 2.0);
        fill(plot, b, 0.0, 100.0, 250);
        plot.append(7, 1.0, 1.0);  // unknown channel: ignored
        plot.appendSamples(-1, nullptr, nullptr, 3);
        QCOMPARE(plot.series(a)->size(), qsizetype(2));
        QCOMPARE(plot.series(b)->size(), qsizetype(250));
        double v = 0.0;
        QVERIFY(plot.series(a)->valueAt(0.25, v));
        QCOMPARE(v, 1.5);
    }

    void scrollsToTheNewestSampleWhileRunning() {
        LivePlot plot;
        plot.resize(600, 300);
        plot.setTimeSpan(10.0);
        const int c = plot.addChannel(QStringLiteral("a"), QString());
        fill(plot, c, 0.0, 100.0, 2001);  // up to t = 20 s
        plot.refreshNow();
        // The window ends at the newest sample, rounded up to a whole pixel column.
        const auto column = [&] { return plot.timeSpan() / plot.plot()->axisRect()->width(); };
        QCPRange r = plot.plot()->xAxis->range();
        QVERIFY2(r.upper >= 20.0 && r.upper < 20.0 + column(), qPrintable(QString::number(r.upper, 'g', 17)));
        QVERIFY(std::abs(r.size() - 10.0) < 1e-9);
        plot.setTimeSpan(5.0);
        plot.refreshNow();
        r = plot.plot()->xAxis->range();
        QVERIFY(r.upper >= 20.0 && r.upper < 20.0 + column());
        QVERIFY(std::abs(r.size() - 5.0) < 1e-9);
        // The value axis fits the sine (±1) with a margin.
        QVERIFY(plot.plot()->yAxis->range().upper >= 1.0 && plot.plot()->yAxis->range().upper < 1.5);
        QVERIFY(plot.plot()->yAxis->range().lower <= -1.0 && plot.plot()->yAxis->range().lower > -1.5);
    }

    void pauseFreezesTheViewAndResumeCatchesUp() {
        LivePlot plot;
        plot.resize(600, 300);
        const int c = plot.addChannel(QStringLiteral("a"), QString());
        QSignalSpy paused(&plot, &LivePlot::pausedChanged);
        fill(plot, c, 0.0, 100.0, 1001);
        plot.refreshNow();
        const QCPRange before = plot.plot()->xAxis->range();
        plot.setPaused(true);
        QVERIFY(plot.isPaused());
        QCOMPARE(paused.count(), 1);
        QCOMPARE(paused.at(0).at(0).toBool(), true);
        fill(plot, c, 10.01, 100.0, 1000);  // data keep arriving
        plot.refreshNow();
        QCOMPARE(plot.plot()->xAxis->range(), before);
        QCOMPARE(plot.series(c)->size(), qsizetype(2001));
        plot.setPaused(false);
        QCOMPARE(paused.count(), 2);
        plot.refreshNow();
        const double newest = 10.01 + 999 / 100.0;
        const double column = plot.timeSpan() / plot.plot()->axisRect()->width();
        QVERIFY(plot.plot()->xAxis->range().upper >= newest);
        QVERIFY(plot.plot()->xAxis->range().upper < newest + column);
    }

    void mouseZoomsOnlyWhenPaused() {
        LivePlot plot;
        plot.resize(600, 300);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        const int c = plot.addChannel(QStringLiteral("a"), QString());
        fill(plot, c, 0.0, 100.0, 1001);
        plot.refreshNow();
        QCustomPlot* cp = plot.plot();
        const QPointF centre = QRectF(cp->axisRect()->rect()).center();
        const auto wheel = [&] {
            QWheelEvent event(centre, cp->mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                              Qt::NoScrollPhase, false);
            QApplication::sendEvent(cp, &event);
        };
        const QCPRange running = cp->xAxis->range();
        wheel();
        QCOMPARE(cp->xAxis->range(), running);
        plot.setPaused(true);
        wheel();
        QVERIFY(cp->xAxis->range().size() < running.size());
        // A double click fits the whole history, here 0…10 s.
        QTest::mouseDClick(cp, Qt::LeftButton, Qt::NoModifier, centre.toPoint());
        plot.refreshNow();
        QCOMPARE(cp->xAxis->range().lower, 0.0);
        QCOMPARE(cp->xAxis->range().upper, 10.0);
    }

    void hiddenChannelsAreNotDrawn() {
        LivePlot plot;
        plot.resize(600, 300);
        const int a = plot.addChannel(QStringLiteral("a"), QStringLiteral("m/s²"));
        const int b = plot.addChannel(QStringLiteral("b"), QStringLiteral("°"));
        fill(plot, a, 0.0, 100.0, 500);
        fill(plot, b, 0.0, 100.0, 500);
        QSignalSpy spy(&plot, &LivePlot::channelVisibilityChanged);
        plot.setChannelVisible(b, false);
        QVERIFY(!plot.isChannelVisible(b));
        QVERIFY(plot.isChannelVisible(a));
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy.at(0).at(0).toInt(), b);
        QCOMPARE(spy.at(0).at(1).toBool(), false);
        plot.refreshNow();
        QVERIFY(!plot.graph(b)->visible());
        QCOMPARE(plot.graph(b)->data()->size(), 0);
        QVERIFY(plot.graph(a)->data()->size() > 0);
        QCOMPARE(plot.plot()->yAxis->label(), QStringLiteral("m/s²"));
        plot.setChannelVisible(b, false);  // no change, no signal
        QCOMPARE(spy.count(), 1);
        plot.setChannelVisible(b, true);
        plot.refreshNow();
        QVERIFY(plot.graph(b)->data()->size() > 0);
        QCOMPARE(plot.plot()->yAxis->label(), QStringLiteral("m/s², °"));
    }

    void clickingTheLegendTogglesAChannel() {
        LivePlot plot;
        plot.resize(700, 300);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        plot.addChannel(QStringLiteral("a"), QString());
        const int b = plot.addChannel(QStringLiteral("b"), QString());
        plot.refreshNow();
        QCPAbstractLegendItem* item = plot.plot()->legend->itemWithPlottable(plot.graph(b));
        QVERIFY(item != nullptr);
        const QPoint at = QRectF(item->rect()).center().toPoint();
        QTest::mouseClick(plot.plot(), Qt::LeftButton, Qt::NoModifier, at);
        QVERIFY(!plot.isChannelVisible(b));
        QVERIFY(plot.isChannelVisible(0));
        QTest::mouseClick(plot.plot(), Qt::LeftButton, Qt::NoModifier, at);
        QVERIFY(plot.isChannelVisible(b));
    }

    void clearEmptiesTheChannelsButKeepsThem() {
        LivePlot plot;
        plot.resize(600, 300);
        const int c = plot.addChannel(QStringLiteral("a"), QString());
        fill(plot, c, 0.0, 100.0, 500);
        plot.refreshNow();
        QVERIFY(plot.graph(c)->data()->size() > 0);
        plot.clear();
        plot.refreshNow();
        QCOMPARE(plot.channelCount(), 1);
        QCOMPARE(plot.series(c)->size(), qsizetype(0));
        QCOMPARE(plot.graph(c)->data()->size(), 0);
        // After a clear the time may start again from zero.
        plot.append(c, 0.0, 3.0);
        QCOMPARE(plot.series(c)->size(), qsizetype(1));
    }

    void historyIsBounded() {
        LivePlot plot;
        QCOMPARE(plot.historyCapacity(), LivePlot::kDefaultHistoryCapacity);
        const int a = plot.addChannel(QStringLiteral("a"), QString());
        fill(plot, a, 0.0, 100.0, 1000);
        plot.setHistoryCapacity(300);
        QCOMPARE(plot.series(a)->size(), qsizetype(300));
        const int b = plot.addChannel(QStringLiteral("b"), QString());
        fill(plot, b, 0.0, 100.0, 1000);
        QCOMPARE(plot.series(b)->size(), qsizetype(300));
        QCOMPARE(plot.series(b)->capacity(), qsizetype(300));
    }

    void graphHoldsAtMostTwoPointsPerPixelColumnAndKeepsSpikes() {
        LivePlot plot;
        plot.resize(640, 320);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        plot.setTimeSpan(10.0);
        const int c = plot.addChannel(QStringLiteral("a"), QString());
        fill(plot, c, 0.0, 20000.0, 200000, 4.321);  // 20 kHz for 10 s, one spike
        plot.refreshNow();
        const int columns = plot.plot()->axisRect()->width();
        QVERIFY(columns > 100);
        const int points = plot.graph(c)->data()->size();
        QVERIFY2(points <= 2 * columns + 2,
                 qPrintable(QStringLiteral("%1 points, %2 columns").arg(points).arg(columns)));
        QVERIFY(points > columns);
        QCOMPARE(maxValue(plot.graph(c)), 25.0);
    }

    void cursorFollowsTheMouse() {
        LivePlot plot;
        plot.resize(640, 320);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        const int c = plot.addChannel(QStringLiteral("ramp"), QStringLiteral("V"));
        for (int i = 0; i <= 1000; ++i) {
            plot.append(c, 0.01 * i, 0.01 * i);  // v = t
        }
        plot.refreshNow();
        QSignalSpy moved(&plot, &LivePlot::cursorMoved);
        QCustomPlot* cp = plot.plot();
        const QRect r = cp->axisRect()->rect();
        const QPoint at(r.left() + r.width() / 3, r.center().y());
        QTest::mouseMove(cp, at);
        QTRY_VERIFY(moved.count() >= 1);
        const double t = moved.last().at(0).toDouble();
        QVERIFY(std::abs(t - cp->xAxis->pixelToCoord(at.x())) < 1e-9);
        QVERIFY(t > 0.0 && t < 10.0);
        QVERIFY(plot.isCursorVisible());
        QCOMPARE(plot.cursorTime(), t);
        double v = 0.0;
        QVERIFY(plot.cursorValue(c, v));
        QVERIFY(std::abs(v - t) < 1e-4);
        QVERIFY(plot.cursorText(c).startsWith(QStringLiteral("ramp: ")));
        QVERIFY(plot.cursorText(c).endsWith(QStringLiteral(" V")));
        // Outside the axis rect (on the legend) the cursor stays where it was.
        QTest::mouseMove(cp, QPoint(cp->width() - 5, 5));
        QCOMPARE(plot.cursorTime(), t);
        // Set from another plot: moves, does not echo.
        const int before = static_cast<int>(moved.count());
        plot.setCursorTime(2.5);
        QCOMPARE(plot.cursorTime(), 2.5);
        QVERIFY(plot.cursorValue(c, v));
        QCOMPARE(v, 2.5);
        QCOMPARE(static_cast<int>(moved.count()), before);
    }

    void linesAreDrawnInTheChannelColours() {
        LivePlot plot;
        plot.resize(640, 320);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        const int a = plot.addChannel(QStringLiteral("a"), QString(), QColor(255, 0, 0));
        const int b = plot.addChannel(QStringLiteral("b"), QString(), QColor(0, 0, 255));
        fill(plot, a, 0.0, 1000.0, 10000, 3.0);
        for (int i = 0; i < 10000; ++i) {
            plot.append(b, 0.001 * i, -2.0 + 0.0002 * i);  // a ramp below the sine
        }
        plot.refreshNow();
        const auto count = [&](QRgb colour) {
            // Inside the axis rect only: the legend icons keep their colours.
            const QRect r = plot.plot()->axisRect()->rect();
            const QImage img = plot.plot()->grab(r).toImage().convertToFormat(QImage::Format_RGB32);
            int n = 0;
            for (int y = 0; y < img.height(); ++y) {
                for (int x = 0; x < img.width(); ++x) {
                    n += (img.pixel(x, y) & 0xffffff) == (colour & 0xffffff) ? 1 : 0;
                }
            }
            return n;
        };
        if (!qEnvironmentVariableIsEmpty("RIMU_TEST_SAVE")) {
            plot.plot()->grab().save(qEnvironmentVariable("RIMU_TEST_SAVE"));
        }
        // The sine crosses the width, the spike adds a tall column; the ramp is a line of about the plot's width.
        const int width = plot.plot()->axisRect()->width();
        QVERIFY(count(qRgb(255, 0, 0)) > width);
        QVERIFY(count(qRgb(0, 0, 255)) > width / 2);
        plot.setChannelVisible(b, false);
        plot.refreshNow();
        QCOMPARE(count(qRgb(0, 0, 255)), 0);
        // Paused and zoomed in far (a few samples across the plot): joining lines, still drawn.
        plot.setPaused(true);
        plot.plot()->xAxis->setRange(4.0, 4.004);
        plot.refreshNow();
        QVERIFY(plot.graph(a)->data()->size() <= 10);
        QVERIFY(count(qRgb(255, 0, 0)) > width / 2);
    }

    void redrawsOnTheTimerOnlyWhenSomethingChanged() {
        LivePlot plot;
        plot.resize(600, 300);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        const int c = plot.addChannel(QStringLiteral("a"), QString());
        QTRY_VERIFY(plot.frameCount() >= 1);  // the first frame
        QTest::qWait(100);
        const quint64 idle = plot.frameCount();
        QTest::qWait(200);
        QCOMPARE(plot.frameCount(), idle);
        fill(plot, c, 0.0, 100.0, 100);
        QTRY_VERIFY(plot.frameCount() > idle);
        QTRY_VERIFY(plot.graph(c)->data()->size() > 0);
    }
};

QTEST_MAIN(LivePlotTest)
#include "LivePlotTest.moc"
