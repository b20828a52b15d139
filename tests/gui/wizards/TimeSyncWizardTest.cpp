// SPDX-License-Identifier: Apache-2.0
// The time-synchronisation wizard: on a synthetic jig run whose replies arrive on a slightly fast clock with a known
// offset, the lag, clock rate and per-command residuals shown are the engine's; and the live path end to end, a short
// profile run on the simulated lab (real time, a few seconds) recorded and timed like a recorded session.
#include "WizardTestSupport.hpp"
#include "engine/io/Import.hpp"
#include "gui/wizards/TimeSyncWizard.hpp"

#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>
#include <qcustomplot.h>

using namespace rimu;
using namespace rimu::wizardtest;
using gui::TimeSyncWizard;

class TimeSyncWizardTest : public QObject {
    Q_OBJECT

private:
    /// The engine's answer on `file`, as the wizard computes it (scenario 1, default profile, BNO055 lag).
    static engine::TimeSyncReport engineReport(const QString& file, int* lag) {
        const engine::Recording rec = engine::loadRecording(file.toStdString());
        engine::JigEvalOptions options;
        options.profile = engine::EvalProfile::Default;
        options.scenario = 1;
        options.alignmentPath = gui::zeroAlignmentFile();
        const engine::JigEvaluation ev(rec, options);
        const engine::FilterEvaluation e = ev.evaluate(rec.bnoQuat.empty() ? "madgwick" : "bno");
        *lag = e.lag;
        return engine::timeSyncReport(rec, e.lag / rec.rateHz);
    }

    static void checkShown(const TimeSyncWizard& w, const engine::TimeSyncReport& report, int lag) {
        const QWidget* page = w.resultPage();
        const QString lagText = page->findChild<QLabel*>(QStringLiteral("lagValue"))->text();
        QVERIFY2(std::fabs(leadingNumber(lagText) - *report.lagSeconds) < 5.1e-4, qPrintable(lagText));
        QVERIFY2(lagText.contains(QStringLiteral("(%1 samples").arg(lag)), qPrintable(lagText));
        const QString clock = page->findChild<QLabel*>(QStringLiteral("clockValue"))->text();
        QVERIFY2(std::fabs(numberAt(clock, 1) - report.rate) < 5.1e-7, qPrintable(clock));
        const auto* table = page->findChild<QTableWidget*>(QStringLiteral("commandTable"));
        QCOMPARE(table->rowCount(), static_cast<int>(report.commands.size()));
        for (int i = 0; i < table->rowCount(); ++i) {
            const engine::CommandTiming& c = report.commands[static_cast<size_t>(i)];
            QVERIFY(std::fabs(table->item(i, 6)->text().toDouble() - c.residual * 1e3) < 5.1e-3);
            QVERIFY(std::fabs(table->item(i, 5)->text().toDouble() - c.scale) < 5.1e-6);
        }
        const auto* plot = page->findChild<QCustomPlot*>(QStringLiteral("timingPlot"));
        QCOMPARE(plot->graph(0)->dataCount(), static_cast<int>(report.commands.size()));
    }

private slots:
    void recordedRunShowsTheEngineTiming() {
        QTemporaryDir dir;
        test::SyntheticRunSpec spec;
        engine::Recording rec = test::syntheticJigRun(spec);
        // The replies on a clock 0.2 % fast, 40 ms late, with a known 15 ms jitter pattern.
        for (size_t i = 0; i < rec.jig->replyTimes.size(); ++i) {
            rec.jig->replyTimes[i] = 1.002 * rec.jig->replyTimes[i] + 0.04 + (i % 2 == 0 ? 0.015 : -0.015);
        }
        const QString file = writeMat(rec, dir.filePath(QStringLiteral("timed_run.mat")));
        gui::WizardContext ctx;
        ctx.sessionFiles = {file};
        TimeSyncWizard w(ctx);
        w.show();
        press(w, QWizard::NextButton);
        QTRY_VERIFY_WITH_TIMEOUT(!w.resultPage()->isBusy(), 60000);
        QVERIFY2(w.resultPage()->isDone(), qPrintable(w.resultPage()->errorText()));
        int lag = 0;
        const engine::TimeSyncReport report = engineReport(file, &lag);
        QVERIFY(std::fabs(report.rate - 1.002) < 1e-3);
        checkShown(w, report, lag);
        QVERIFY(w.button(QWizard::FinishButton)->isEnabled());
    }

    void liveRunOnTheSimulatedLab() {
        gui::WizardContext ctx;
        TimeSyncWizard w(ctx);
        w.show();
        gui::SourceSelector* source = w.sourcePage()->source();
        devices::MotionProfile shortProfile;
        shortProfile.name = QStringLiteral("short");
        shortProfile.commands = {
            devices::ProfileCommand::wait(2500.0),
            devices::ProfileCommand::move(devices::MotorPart::move(90.0, 90.0), devices::MotorPart::move(-45.0, 45.0)),
            devices::ProfileCommand::wait(500.0),
            devices::ProfileCommand::move(devices::MotorPart::move(-90.0, 90.0), devices::MotorPart::move(45.0, 45.0))};
        source->setLiveProfile(shortProfile, QStringLiteral("test"));
        source->setLive(true);
        QVERIFY(w.button(QWizard::NextButton)->isEnabled());
        press(w, QWizard::NextButton);
        QTRY_VERIFY_WITH_TIMEOUT(!w.resultPage()->isBusy(), 60000);
        QVERIFY2(w.resultPage()->isDone(), qPrintable(w.resultPage()->errorText()));
        const QString session = w.resultPage()->result().file;
        QVERIFY(QFileInfo::exists(session));
        QCOMPARE(w.resultPage()->result().report.commands.size(), size_t{4});
        int lag = 0;
        const engine::TimeSyncReport report = engineReport(session, &lag);
        checkShown(w, report, lag);
        // Real replies over a pseudo-terminal: the fitted clock is the jig's to a fraction of a percent.
        QVERIFY(std::fabs(report.rate - 1.0) < 0.01);
        QFile::remove(session);
    }
};

QTEST_MAIN(TimeSyncWizardTest)
#include "TimeSyncWizardTest.moc"
