// SPDX-License-Identifier: Apache-2.0
// The results view on a synthetic jig run (the engine tests' generator, sensors that see exactly the jig's motion):
// the evaluation on the worker thread fills the table with every filter's KTE/RMSE, the comparison gets a column,
// exports write files, an unreadable file gives a message naming it.
#include "EvalTestSupport.hpp"
#include "GuiTestSupport.hpp"
#include "gui/ResultsModel.hpp"
#include "gui/ResultsView.hpp"

#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QStandardItemModel>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace rimu;

class ResultsViewTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { m_settings = std::make_unique<test::TemporarySettings>(); }

    void syntheticRecordingShowsTheTable() {
        QTemporaryDir dir;
        test::SyntheticRunSpec spec;
        auto rec = std::make_shared<engine::Recording>(test::syntheticJigRun(spec));
        rec->name = "synthetic";
        const QString cal = dir.filePath(QStringLiteral("cal_LIS_cal_mat.csv"));
        test::writeUnitCalibration(cal.toStdString());

        gui::ResultsView view;
        view.setMagCalibrationPath(cal);
        view.setOptions(engine::EvalProfile::Default, 8);
        view.setRecording(rec);
        QVERIFY(view.isBusy());
        QTRY_VERIFY_WITH_TIMEOUT(!view.isBusy(), 60000);
        QCoreApplication::processEvents();
        const int filters = static_cast<int>(engine::JigEvaluation::filterNames().size());
        QVERIFY2(view.model()->rowCount() == filters, qPrintable(view.statusLabel()->text()));
        for (int r = 0; r < filters; ++r) {
            const double kte =
                view.model()->data(view.model()->index(r, gui::ResultsModel::KteMean), Qt::EditRole).toDouble();
            QVERIFY(std::isfinite(kte));
            QVERIFY2(kte >= 0.0 && kte < 10.0, qPrintable(view.model()->data(view.model()->index(r, 0)).toString()));
        }
        QCOMPARE(view.model()->headerData(gui::ResultsModel::KteYaw, Qt::Horizontal).toString(),
                 QStringLiteral("KTE yaw °"));
        QVERIFY(view.statusLabel()->text().contains(QLatin1String("synthetic")));
        QCOMPARE(view.comparisonModel()->columnCount(), 1);
        QCOMPARE(view.comparisonModel()->rowCount(), filters);

        const QString csvDir = dir.filePath(QStringLiteral("csv"));
        QVERIFY(view.exportCsv(csvDir));
        QVERIFY(QFileInfo::exists(QDir(csvDir).filePath(QStringLiteral("recording.csv"))));
        QVERIFY(view.exportMat(dir.filePath(QStringLiteral("run.mat"))));
        QVERIFY(QFileInfo(dir.filePath(QStringLiteral("run.mat"))).size() > 1000);
        QVERIFY(view.savePlot(dir.filePath(QStringLiteral("euler.png"))));
        QVERIFY(QFileInfo(dir.filePath(QStringLiteral("euler.png"))).size() > 1000);
        QVERIFY(view.savePlot(dir.filePath(QStringLiteral("euler.pdf"))));
        QVERIFY(!view.savePlot(dir.filePath(QStringLiteral("euler.xyz"))));
        QVERIFY(view.statusLabel()->text().contains(QLatin1String("euler.xyz")));

        QVERIFY(view.writeReport(dir.filePath(QStringLiteral("report.html"))));
        QTRY_VERIFY_WITH_TIMEOUT(view.statusLabel()->text().contains(QLatin1String("report written")), 60000);
        QVERIFY(QFileInfo(dir.filePath(QStringLiteral("report.html"))).size() > 1000);
    }

    void badFileGivesAMessage() {
        QTemporaryDir dir;
        const QString bad = dir.filePath(QStringLiteral("garbage.mat"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("this is not a recording");
        f.close();
        gui::ResultsView view;
        view.openFile(bad);
        QTRY_VERIFY_WITH_TIMEOUT(!view.isBusy(), 20000);
        QCoreApplication::processEvents();
        QVERIFY2(view.statusLabel()->text().contains(QLatin1String("garbage.mat")),
                 qPrintable(view.statusLabel()->text()));
        QCOMPARE(view.model()->rowCount(), 0);
    }

private:
    std::unique_ptr<test::TemporarySettings> m_settings;
};

QTEST_MAIN(ResultsViewTest)
#include "ResultsViewTest.moc"
