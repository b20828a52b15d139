// SPDX-License-Identifier: Apache-2.0
// A short lab run started from the GUI on the in-process simulated lab (pseudo-terminals, real time): the profile
// editor's Run, the jig's progress in the editor, samples in the live plots and the live filters against the jig
// reference, a session file with the samples and the jig commands, the session in the recent list.
#include "GuiTestSupport.hpp"
#include "devices/acquire/LabRun.hpp"
#include "engine/io/SessionImport.hpp"
#include "gui/DevicesPanel.hpp"
#include "gui/LivePanel.hpp"
#include "gui/MainWindow.hpp"
#include "gui/ProfileEditor.hpp"
#include "gui/RunController.hpp"

#include <QFileInfo>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include <cmath>

using namespace rimu;
using devices::MotorPart;
using devices::ProfileCommand;

class LabRunGuiTest : public QObject {
    Q_OBJECT

private slots:
    void shortSimulatedRunFromTheGui() {
        test::TemporarySettings settings;
        gui::MainWindowOptions options;
        options.simulation = gui::MainWindowOptions::Simulation::Always;
        options.evaluateAfterRun = false;
        gui::MainWindow window(options);
        window.show();
        QTRY_COMPARE_WITH_TIMEOUT(window.devicesPanel()->rimuState(), devices::LinkState::Connected, 10000);

        // 2.6 s: a rest (the live filters' rest window), a 30° base move, a short rest.
        devices::MotionProfile profile;
        profile.name = QStringLiteral("gui test");
        profile.commands.push_back(ProfileCommand::wait(1200));
        profile.commands.push_back(ProfileCommand::move(MotorPart::move(30, 60), MotorPart::still()));
        profile.commands.push_back(ProfileCommand::wait(500));
        window.profileEditor()->setProfile(profile);
        QVERIFY(window.profileEditor()->isRunnable());
        QVERIFY(window.profileEditor()->preview().durationS > 2.0);
        QVERIFY(window.profileEditor()->preview().durationS < 3.5);

        QSignalSpy finished(window.runController(), &gui::RunController::finished);
        QSignalSpy progress(window.runController(), &gui::RunController::progress);
        auto* run = window.profileEditor()->findChild<QPushButton*>(QStringLiteral("profileRun"));
        QVERIFY(run != nullptr && run->isEnabled());
        QTest::mouseClick(run, Qt::LeftButton);
        QVERIFY(window.runController()->isRunning());
        QVERIFY(!run->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 40000);

        const auto result = finished.front().at(0).value<devices::LabRunResult>();
        QVERIFY2(result.outcome == devices::LabRunOutcome::Completed, qPrintable(result.message));
        QVERIFY(result.samples > 250);   // 100 Hz for the profile + 2 s
        QVERIFY(progress.count() >= 3);  // 'S', 'N', 'N', 'E'
        QCOMPARE(window.profileEditor()->progressBar()->value(), 3);
        QVERIFY(run->isEnabled());

        // What the live views got from the session while it was written.
        QVERIFY(window.livePanel()->samplesShown() > 200);
        QVERIFY(window.livePanel()->framesShown() > 100);
        QVERIFY(window.liveSamples() >= window.livePanel()->samplesShown());

        const QString session = finished.front().at(1).toString();
        QVERIFY(QFileInfo::exists(session));
        QVERIFY(session.startsWith(settings.sessions()));
        QCOMPARE(gui::recentSessions().value(0), QFileInfo(session).absoluteFilePath());
        const engine::Recording rec = engine::importSession(session.toStdString());
        QVERIFY(std::abs(static_cast<double>(rec.size()) - static_cast<double>(result.samples)) <=
                0.05 * static_cast<double>(result.samples));
        QVERIFY(rec.jig.has_value());
        QCOMPARE(rec.jig->commands.size(), size_t{3});
        QVERIFY(rec.metadata.count("live_parameters") == 1);
        // The devices panel got its links back.
        QTRY_COMPARE_WITH_TIMEOUT(window.devicesPanel()->rimuState(), devices::LinkState::Connected, 10000);
    }
};

QTEST_MAIN(LabRunGuiTest)
#include "LabRunGuiTest.moc"
