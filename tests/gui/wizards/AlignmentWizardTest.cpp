// SPDX-License-Identifier: Apache-2.0
// The alignment wizard on two synthetic 10°-step runs of a misaligned board: the coefficient table and the plots
// (points, fit, prediction band) show `engine::fitAlignmentSet` on the same files, and Finish writes polynomials
// that `engine::loadAlignmentPolynomials` reads back unchanged.
#include "WizardTestSupport.hpp"
#include "engine/io/Import.hpp"
#include "gui/wizards/AlignmentWizard.hpp"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <qcustomplot.h>

using namespace rimu;
using namespace rimu::wizardtest;
using gui::AlignmentWizard;

class AlignmentWizardTest : public QObject {
    Q_OBJECT

private slots:
    void twoStepRunsGiveTheEnginePolynomials() {
        QTemporaryDir dir;
        const QString yawFile = dir.filePath(QStringLiteral("yaw_steps.mat"));
        const QString pitchFile = dir.filePath(QStringLiteral("pitch_steps.mat"));
        writeMat(alignmentRun(core::motion::Motor::Base, 6, yawFile.toStdString()), yawFile);
        writeMat(alignmentRun(core::motion::Motor::Top, 6, pitchFile.toStdString()), pitchFile);

        gui::WizardContext ctx;
        ctx.calibrationDir = dir.path();
        AlignmentWizard w(ctx);
        w.show();
        const QList<QComboBox*> files = w.sourcePage()->findChildren<QComboBox*>(QStringLiteral("fileCombo"));
        QCOMPARE(files.size(), 2);
        typeFile(files[0], yawFile);
        QVERIFY(!w.button(QWizard::NextButton)->isEnabled());  // the pitch run is still missing
        typeFile(files[1], pitchFile);
        QVERIFY(w.button(QWizard::NextButton)->isEnabled());
        w.options()->setProfile(engine::EvalProfile::Default);
        w.options()->setScenario(1);  // the BNO055 streams of the synthetic runs
        press(w, QWizard::NextButton);
        QTRY_VERIFY_WITH_TIMEOUT(!w.resultPage()->isBusy(), 120000);
        QVERIFY2(w.resultPage()->isDone(), qPrintable(w.resultPage()->errorText()));

        engine::JigEvalOptions options;
        options.profile = engine::EvalProfile::Default;
        options.scenario = 1;
        options.alignmentPath = gui::zeroAlignmentFile();
        const engine::Recording yawRec = engine::loadRecording(yawFile.toStdString());
        const engine::Recording pitchRec = engine::loadRecording(pitchFile.toStdString());
        const engine::AlignmentSetFit yaw = engine::fitAlignmentSet(yawRec, engine::JigEvaluation(yawRec, options), 0);
        const engine::AlignmentSetFit pitch =
            engine::fitAlignmentSet(pitchRec, engine::JigEvaluation(pitchRec, options), 2);
        QCOMPARE(yaw.points.angle.size(), size_t{7});  // the start and the 6 steps

        const auto* table = w.resultPage()->findChild<QTableWidget*>(QStringLiteral("coefficientTable"));
        QCOMPARE(table->rowCount(), 6);
        const engine::AlignmentSetFit* sets[2] = {&yaw, &pitch};
        for (int s = 0; s < 2; ++s) {
            for (int a = 0; a < 3; ++a) {
                const int row = s * 3 + a;
                QCOMPARE(table->item(row, 0)->text(), QString::fromLatin1(engine::kAlignmentPolynomialNames[s][a]));
                const engine::Poly4Fit& fit = sets[s]->fits[static_cast<size_t>(a)];
                for (int c = 0; c < 5; ++c) {
                    const double shown = leadingNumber(table->item(row, 1 + c)->text());
                    const double p = fit.poly.p[static_cast<size_t>(c)];
                    QVERIFY2(std::fabs(shown - p) <= 1e-4 * std::fabs(p) + 1e-300,
                             qPrintable(table->item(row, 1 + c)->text()));
                }
                QVERIFY(std::fabs(table->item(row, 6)->text().toDouble() - fit.rmse * 180.0 / M_PI) < 5.1e-5);
                const auto* plot = w.resultPage()->findChild<QCustomPlot*>(
                    QStringLiteral("alignmentPlot_%1_%2")
                        .arg(s == 0 ? QStringLiteral("yaw") : QStringLiteral("pitch"))
                        .arg(a));
                QVERIFY(plot != nullptr);
                QCOMPARE(plot->graphCount(), 4);  // band low, band high (filled), fit, points
                QCOMPARE(plot->graph(1)->channelFillGraph(), plot->graph(0));
                QCOMPARE(plot->graph(3)->dataCount(), static_cast<int>(sets[s]->points.angle.size()));
                // The band is the prediction interval around the fit at the middle of the range.
                const int mid = plot->graph(2)->dataCount() / 2;
                const double x = plot->graph(2)->data()->at(mid)->key * M_PI / 180.0;
                const double half =
                    (plot->graph(1)->data()->at(mid)->value - plot->graph(0)->data()->at(mid)->value) / 2.0;
                QVERIFY(std::fabs(half - fit.predictionHalfWidth(x) * 180.0 / M_PI) < 1e-9);
            }
        }

        press(w, QWizard::FinishButton);
        const QString saved = dir.filePath(QStringLiteral("rimu.alignment.json"));
        QCOMPARE(w.resultPage()->savedPath(), saved);
        const engine::AlignmentPolynomials back = engine::loadAlignmentPolynomials(saved.toStdString());
        const engine::AlignmentPolynomials expected = engine::toAlignmentPolynomials(yaw, pitch);
        for (size_t c = 0; c < 5; ++c) {
            QCOMPARE(back.yawSetYaw.p[c], expected.yawSetYaw.p[c]);
            QCOMPARE(back.yawSetRoll.p[c], expected.yawSetRoll.p[c]);
            QCOMPARE(back.pitchSetPitch.p[c], expected.pitchSetPitch.p[c]);
        }
    }

    void aMissingStreamIsNamedWithTheFile() {
        QTemporaryDir dir;
        const QString pitchFile = dir.filePath(QStringLiteral("pitch_steps.mat"));
        const QString magFile = writeMat(magRecording("mag.mat"), dir.filePath(QStringLiteral("only_mag.mat")));
        writeMat(alignmentRun(core::motion::Motor::Top, 6, pitchFile.toStdString()), pitchFile);
        gui::WizardContext ctx;
        ctx.calibrationDir = dir.path();
        AlignmentWizard w(ctx);
        w.show();
        const QList<QComboBox*> files = w.sourcePage()->findChildren<QComboBox*>(QStringLiteral("fileCombo"));
        typeFile(files[0], magFile);  // a calibration recording given as the yaw run
        typeFile(files[1], pitchFile);
        w.options()->setScenario(1);
        press(w, QWizard::NextButton);
        QTRY_VERIFY_WITH_TIMEOUT(!w.resultPage()->isBusy(), 120000);
        QVERIFY(!w.resultPage()->isDone());
        QVERIFY2(w.resultPage()->errorText().contains(QStringLiteral("only_mag.mat")),
                 qPrintable(w.resultPage()->errorText()));
        QVERIFY(!w.button(QWizard::FinishButton)->isEnabled());
    }
};

QTEST_MAIN(AlignmentWizardTest)
#include "AlignmentWizardTest.moc"
