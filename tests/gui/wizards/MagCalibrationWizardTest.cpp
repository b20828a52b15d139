// SPDX-License-Identifier: Apache-2.0
// The magnetometer calibration wizard driven as a user does: choose a recording, Next, wait for the fit; the shown
// coverage, gap and residual are the engine's on the same file; Finish is enabled only with good coverage and fit
// and writes a calibration the engine reads back; bad files are named on the page.
#include "Datasets.hpp"
#include "WizardTestSupport.hpp"
#include "engine/io/Import.hpp"
#include "gui/wizards/MagCalibrationWizard.hpp"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <qcustomplot.h>

using namespace rimu;
using namespace rimu::wizardtest;
using gui::MagCalibrationWizard;

class MagCalibrationWizardTest : public QObject {
    Q_OBJECT

private:
    /// Opens the wizard on `file`, presses Next and waits for the result page to finish.
    static void runTo(MagCalibrationWizard& w, const QString& file) {
        w.show();
        typeFile(w.sourcePage()->findChild<QComboBox*>(QStringLiteral("fileCombo")), file);
        QVERIFY(w.button(QWizard::NextButton)->isEnabled());
        press(w, QWizard::NextButton);
        QCOMPARE(w.currentPage(), w.resultPage());
        QTRY_VERIFY_WITH_TIMEOUT(!w.resultPage()->isBusy(), 30000);
    }

    static QString text(const QWidget* page, const char* name) {
        const auto* label = page->findChild<QLabel*>(QLatin1String(name));
        return label != nullptr ? label->text() : QString();
    }

private slots:
    void goodFitShowsTheEngineNumbersAndSaves() {
        QTemporaryDir dir;
        const QString file = writeMat(magRecording("mag.mat"), dir.filePath(QStringLiteral("mag.mat")));
        gui::WizardContext ctx;
        ctx.calibrationDir = dir.filePath(QStringLiteral("cal"));
        MagCalibrationWizard w(ctx);
        runTo(w, file);
        QVERIFY2(w.resultPage()->errorText().isEmpty(), qPrintable(w.resultPage()->errorText()));
        QVERIFY(w.resultPage()->isDone());

        const engine::Recording rec = engine::loadRecording(file.toStdString());
        const engine::MagFitResult fit = engine::fitMagCalibration(rec, engine::streams::kLisMag);
        const QWidget* page = w.resultPage();
        QCOMPARE(leadingNumber(text(page, "coverageValue")), std::round(1000.0 * fit.coverage.fraction) / 10.0);
        QCOMPARE(text(page, "coverageValue")
                     .contains(QStringLiteral("(%1 of %2").arg(fit.coverage.regionsHit).arg(fit.coverage.regions)),
                 true);
        QVERIFY(std::fabs(leadingNumber(text(page, "gapValue")) - fit.coverage.largestGapDeg) < 0.051);
        QVERIFY(std::fabs(leadingNumber(text(page, "residualValue")) - fit.calibration.residual) < 5e-6);
        QVERIFY(fit.calibration.residual < 0.03);
        QVERIFY(fit.coverage.fraction > 0.95);
        // The map is coloured from the engine's regions, the norms plot has one point per fitted sample.
        const auto* norms = page->findChild<QCustomPlot*>(QStringLiteral("normPlot"));
        const auto* before = page->findChild<QCustomPlot*>(QStringLiteral("normBeforePlot"));
        QVERIFY(norms != nullptr && before != nullptr);
        QCOMPARE(norms->graph(0)->dataCount(), static_cast<int>(fit.samples));
        QCOMPARE(before->graph(0)->dataCount(), static_cast<int>(fit.samples));
        // After the calibration the norm is 1 to the residual; before it swings with the offset and the axes.
        double afterMax = 0.0;
        double beforeMin = 10.0;
        double beforeMax = 0.0;
        for (int i = 0; i < norms->graph(0)->dataCount(); ++i) {
            afterMax = std::max(afterMax, std::fabs(norms->graph(0)->data()->at(i)->value - 1.0));
            beforeMin = std::min(beforeMin, before->graph(0)->data()->at(i)->value);
            beforeMax = std::max(beforeMax, before->graph(0)->data()->at(i)->value);
        }
        QVERIFY(afterMax < 0.05);
        QVERIFY(beforeMax - beforeMin > 0.3);  // |m| from about |c| − 0.25 to |c| + 0.25 gauss

        QVERIFY(w.button(QWizard::FinishButton)->isEnabled());
        const QByteArray shot = qgetenv("RIMU_WIZARD_SCREENSHOT_MAG");  // optional picture for docs/
        if (!shot.isEmpty()) {
            w.resize(1200, 800);
            QVERIFY(w.grab().save(QString::fromLocal8Bit(shot), "PNG"));
        }
        auto* device = page->findChild<QLineEdit*>(QStringLiteral("deviceEdit"));
        device->clear();
        QVERIFY(!w.button(QWizard::FinishButton)->isEnabled());  // no device id, nothing to name the file
        QTest::keyClicks(device, QStringLiteral("board 7"));
        QVERIFY(w.button(QWizard::FinishButton)->isEnabled());
        press(w, QWizard::FinishButton);
        const QString saved = dir.filePath(QStringLiteral("cal/board_7.mag.json"));
        QCOMPARE(w.resultPage()->savedPath(), saved);
        QVERIFY(QFile::exists(saved));
        const engine::MagCalibration back = engine::loadMagCalibration(saved.toStdString());
        for (uint8_t r = 0; r < 3; ++r) {
            for (uint8_t c = 0; c < 3; ++c) {
                QCOMPARE(back.ca(r, c), fit.calibration.ca(r, c));
            }
        }
        QCOMPARE(back.cb.x, fit.calibration.cb.x);
        QCOMPARE(back.residual, fit.calibration.residual);
        QFile f(saved);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(o.value(QStringLiteral("device")).toString(), QStringLiteral("board 7"));
        QCOMPARE(o.value(QStringLiteral("coverage")).toDouble(), fit.coverage.fraction);
        QCOMPARE(o.value(QStringLiteral("stream")).toString(), QStringLiteral("lis3mdl.mag"));
    }

    void poorCoverageKeepsFinishDisabledWithTheReason() {
        QTemporaryDir dir;
        const QString file = writeMat(magRecording("cap.mat", 0.4), dir.filePath(QStringLiteral("cap.mat")));
        gui::WizardContext ctx;
        ctx.sessionFiles = {file};
        ctx.calibrationDir = dir.path();
        MagCalibrationWizard w(ctx);
        w.show();
        press(w, QWizard::NextButton);  // the context's session is preselected
        QTRY_VERIFY_WITH_TIMEOUT(!w.resultPage()->isBusy(), 30000);
        QVERIFY(w.resultPage()->isDone());
        const engine::MagFitResult fit =
            engine::fitMagCalibration(engine::loadRecording(file.toStdString()), engine::streams::kLisMag);
        QVERIFY(fit.coverage.fraction < 0.8);
        QVERIFY(!w.button(QWizard::FinishButton)->isEnabled());
        const QString verdict = text(w.resultPage(), "acceptanceLabel");
        QVERIFY2(verdict.contains(QStringLiteral("Coverage")), qPrintable(verdict));
        QVERIFY2(verdict.contains(QStringLiteral("largest gap")), qPrintable(verdict));
        // Relaxed thresholds (the engine's numbers do not change): Finish is allowed.
        gui::MagAcceptance loose;
        loose.minCoverage = 0.0;
        loose.maxGapDeg = 180.0;
        w.resultPage()->setAcceptance(loose);
        QVERIFY(w.button(QWizard::FinishButton)->isEnabled());
    }

    void badFilesAreNamedOnThePage() {
        QTemporaryDir dir;
        const QString garbage = dir.filePath(QStringLiteral("garbage.mat"));
        QFile f(garbage);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("MATLAB 5.0 MAT-file, but not really");
        f.close();
        gui::WizardContext ctx;
        ctx.calibrationDir = dir.path();
        MagCalibrationWizard w(ctx);
        runTo(w, garbage);
        QVERIFY(!w.resultPage()->isDone());
        QVERIFY2(w.resultPage()->errorText().contains(QStringLiteral("garbage.mat")),
                 qPrintable(w.resultPage()->errorText()));
        QVERIFY(!w.button(QWizard::FinishButton)->isEnabled());

        // A valid recording without a magnetometer: the missing stream is named with the file.
        engine::Recording gyroOnly = engine::test::simulateSpeedSteps(engine::test::SpeedStepSpec());
        const QString noMag = writeMat(gyroOnly, dir.filePath(QStringLiteral("no_mag.mat")));
        press(w, QWizard::BackButton);
        typeFile(w.sourcePage()->findChild<QComboBox*>(QStringLiteral("fileCombo")), noMag);
        press(w, QWizard::NextButton);
        QTRY_VERIFY_WITH_TIMEOUT(!w.resultPage()->isBusy(), 30000);
        QVERIFY2(w.resultPage()->errorText().contains(QStringLiteral("no_mag.mat")) &&
                     w.resultPage()->errorText().contains(QStringLiteral("magnetometer")),
                 qPrintable(w.resultPage()->errorText()));

        // A file that does not exist cannot even be chosen.
        press(w, QWizard::BackButton);
        typeFile(w.sourcePage()->findChild<QComboBox*>(QStringLiteral("fileCombo")), dir.filePath("none.mat"));
        QVERIFY(!w.button(QWizard::NextButton)->isEnabled());
        QVERIFY(w.sourcePage()->findChild<QLabel*>(QStringLiteral("problemLabel"))->text().contains("none.mat"));
    }

    void liveProfileSweepsTheSphereWithinTheJigsLimits() {
        const devices::MotionProfile p = gui::magRotationProfile();
        QVERIFY(!devices::hasErrors(devices::validateProfile(p)));
        // The field directions the sweep shows the board: every 20° of top angle, a full base turn.
        double top = 0.0;
        std::vector<Vec3> directions;
        for (const devices::ProfileCommand& c : p.commands) {
            if (c.kind == devices::ProfileCommand::Kind::Move && c.top.angleDeg != 0.0) {
                top += c.top.angleDeg;
            }
            if (c.kind == devices::ProfileCommand::Kind::Move && c.base.angleDeg != 0.0) {
                for (int b = 0; b < 360; b += 5) {
                    const engine::Quat q = sim::jigOrientation(b, top);
                    directions.push_back(q.conjugate().rotate(Vec3{0.0, 21.03, -10.71}));
                }
            }
        }
        const engine::SphereCoverage c = engine::sphereCoverage(directions, 100);
        QVERIFY2(c.fraction >= 0.8, qPrintable(QString::number(c.fraction)));
    }

    void sharedRecordingMatchesTheTool() {
        const std::string path = test::datasetPath("rimu/mag_vs_trafo_calibration.mat");
        if (path.empty()) {
            QSKIP("shared dataset rimu/mag_vs_trafo_calibration.mat not found (RIMU_SHARED_DATASETS)");
        }
        QTemporaryDir dir;
        gui::WizardContext ctx;
        ctx.calibrationDir = dir.path();
        MagCalibrationWizard w(ctx);
        runTo(w, QString::fromStdString(path));
        QVERIFY2(w.resultPage()->isDone(), qPrintable(w.resultPage()->errorText()));
        const engine::MagFitResult fit =
            engine::fitMagCalibration(engine::loadRecording(path), engine::streams::kLisMag);
        QVERIFY(std::fabs(leadingNumber(text(w.resultPage(), "residualValue")) - fit.calibration.residual) < 5e-6);
        QCOMPARE(leadingNumber(text(w.resultPage(), "coverageValue")),
                 std::round(1000.0 * fit.coverage.fraction) / 10.0);
        qInfo("shared recording: coverage %.1f %%, gap %.1f°, residual %.5f, Finish %s", 100.0 * fit.coverage.fraction,
              fit.coverage.largestGapDeg, fit.calibration.residual,
              w.button(QWizard::FinishButton)->isEnabled() ? "enabled" : "disabled");
        QCOMPARE(w.button(QWizard::FinishButton)->isEnabled(),
                 gui::magAcceptanceProblems(fit, gui::MagAcceptance()).isEmpty());
    }
};

QTEST_MAIN(MagCalibrationWizardTest)
#include "MagCalibrationWizardTest.moc"
