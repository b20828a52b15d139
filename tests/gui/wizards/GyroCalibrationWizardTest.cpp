// SPDX-License-Identifier: Apache-2.0
// The gyro calibration wizard on a simulated speed-step run (known bias and slope): the bias, gain and table it shows
// are `engine::fitGyroSpeedSteps` on the same file, Finish saves them; a run without jig data is refused by name.
#include "Datasets.hpp"
#include "WizardTestSupport.hpp"
#include "engine/io/Import.hpp"
#include "gui/wizards/GyroCalibrationWizard.hpp"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <qcustomplot.h>

using namespace rimu;
using namespace rimu::wizardtest;
using gui::GyroCalibrationWizard;

class GyroCalibrationWizardTest : public QObject {
    Q_OBJECT

private:
    static void runTo(GyroCalibrationWizard& w, const QString& file) {
        w.show();
        typeFile(w.sourcePage()->findChild<QComboBox*>(QStringLiteral("fileCombo")), file);
        QVERIFY(w.button(QWizard::NextButton)->isEnabled());
        press(w, QWizard::NextButton);
        QTRY_VERIFY_WITH_TIMEOUT(!w.resultPage()->isBusy(), 60000);
    }

private slots:
    void speedStepsGiveTheEngineBiasAndGain() {
        QTemporaryDir dir;
        engine::test::SpeedStepSpec spec;
        const QString file =
            writeMat(engine::test::simulateSpeedSteps(spec), dir.filePath(QStringLiteral("giro_sim.mat")));
        gui::WizardContext ctx;
        ctx.calibrationDir = dir.path();
        GyroCalibrationWizard w(ctx);
        runTo(w, file);
        QVERIFY2(w.resultPage()->isDone(), qPrintable(w.resultPage()->errorText()));

        const engine::GyroFitResult fit =
            engine::fitGyroSpeedSteps(engine::loadRecording(file.toStdString()), engine::streams::kLsmGyr);
        const QWidget* page = w.resultPage();
        const QString bias = page->findChild<QLabel*>(QStringLiteral("biasValue"))->text();
        for (int a = 0; a < 3; ++a) {
            QVERIFY2(std::fabs(numberAt(bias, a) - fit.calibration.bias[static_cast<uint8_t>(a)]) < 5.1e-5,
                     qPrintable(bias));
        }
        const QString gain = page->findChild<QLabel*>(QStringLiteral("gainValue"))->text();
        QVERIFY2(std::fabs(leadingNumber(gain) - fit.calibration.gain[fit.axis]) < 5.1e-7, qPrintable(gain));
        // The truth of the simulation: axis y driven with slope −0.85, bias (2.1, −5.7, −4.9) °/s.
        QCOMPARE(fit.axis, uint8_t{1});
        QVERIFY(std::fabs(fit.calibration.gain[1] - 1.0 / 0.85) < 0.01);
        QVERIFY(std::fabs(fit.calibration.bias.y + 5.7) < 0.2);

        const auto* fits = page->findChild<QTableWidget*>(QStringLiteral("fitTable"));
        QCOMPARE(fits->rowCount(), 3);
        for (int a = 0; a < 3; ++a) {
            QVERIFY(std::fabs(fits->item(a, 1)->text().toDouble() - fit.fits[static_cast<size_t>(a)].slope) < 5.1e-7);
            QVERIFY(std::fabs(fits->item(a, 3)->text().toDouble() - fit.fits[static_cast<size_t>(a)].offset) < 5.1e-5);
        }
        const auto* windows = page->findChild<QTableWidget*>(QStringLiteral("windowTable"));
        QCOMPARE(windows->rowCount(), static_cast<int>(fit.windows.size()));
        const auto* plot = page->findChild<QCustomPlot*>(QStringLiteral("gyroFitPlot"));
        QCOMPARE(plot->graphCount(), 6);  // points and line per axis
        QCOMPARE(plot->graph(2)->dataCount(), static_cast<int>(fit.windows.size()));

        QVERIFY(w.button(QWizard::FinishButton)->isEnabled());
        press(w, QWizard::FinishButton);
        const QString saved = dir.filePath(QStringLiteral("rimu-lsm6ds33.gyro.json"));
        QCOMPARE(w.resultPage()->savedPath(), saved);
        QFile f(saved);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(o.value(QStringLiteral("gain")).toArray().at(1).toDouble(), fit.calibration.gain.y);
        QCOMPARE(o.value(QStringLiteral("bias")).toArray().at(2).toDouble(), fit.calibration.bias.z);
        QCOMPARE(o.value(QStringLiteral("axis")).toString(), QStringLiteral("y"));
        QCOMPARE(o.value(QStringLiteral("windows")).toArray().size(), static_cast<int>(fit.windows.size()));
    }

    void aRecordingWithoutJigDataIsRefusedByName() {
        QTemporaryDir dir;
        engine::Recording r = engine::test::simulateSpeedSteps(engine::test::SpeedStepSpec());
        r.jig.reset();
        r.kind = engine::RecordingKind::Free;
        const QString file = writeMat(r, dir.filePath(QStringLiteral("free_run.mat")));
        gui::WizardContext ctx;
        ctx.calibrationDir = dir.path();
        GyroCalibrationWizard w(ctx);
        runTo(w, file);
        QVERIFY(!w.resultPage()->isDone());
        QVERIFY2(w.resultPage()->errorText().contains(QStringLiteral("free_run.mat")),
                 qPrintable(w.resultPage()->errorText()));
        QVERIFY(!w.button(QWizard::FinishButton)->isEnabled());
    }

    void sharedGyroRunMatchesTheEngine() {
        const std::string path = test::datasetPath("rimu/giro_test_filt2.mat");
        if (path.empty()) {
            QSKIP("shared dataset rimu/giro_test_filt2.mat not found (RIMU_SHARED_DATASETS)");
        }
        QTemporaryDir dir;
        gui::WizardContext ctx;
        ctx.calibrationDir = dir.path();
        GyroCalibrationWizard w(ctx);
        w.sourcePage()->findChild<QComboBox*>(QStringLiteral("sensorCombo"))->setCurrentIndex(2);  // BNO055
        runTo(w, QString::fromStdString(path));
        QVERIFY2(w.resultPage()->isDone(), qPrintable(w.resultPage()->errorText()));
        const engine::GyroFitResult fit =
            engine::fitGyroSpeedSteps(engine::loadRecording(path), engine::streams::kBnoGyr);
        const QString gain = w.resultPage()->findChild<QLabel*>(QStringLiteral("gainValue"))->text();
        QVERIFY2(std::fabs(leadingNumber(gain) - fit.calibration.gain[fit.axis]) < 5.1e-7, qPrintable(gain));
        qInfo("giro_test_filt2 (BNO055): gain %.6f on axis %d, ramp %.1f °/s²", fit.calibration.gain[fit.axis],
              fit.axis, fit.rampAccelerationRawDps2);
    }
};

QTEST_MAIN(GyroCalibrationWizardTest)
#include "GyroCalibrationWizardTest.moc"
