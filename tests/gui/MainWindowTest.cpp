// SPDX-License-Identifier: Apache-2.0
// The main window: it opens on the simulated lab (both links connected, samples reaching the live plots and the
// live filters), its dock layout is saved to QSettings and restored by the next window, the settings dialog writes
// its choices, and the wizards menu opens a wizard.
#include "GuiTestSupport.hpp"
#include "gui/AttitudePanel.hpp"
#include "gui/DevicesPanel.hpp"
#include "gui/LivePanel.hpp"
#include "gui/MainWindow.hpp"
#include "gui/SettingsDialog.hpp"
#include "gui/SimulatedLab.hpp"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QWizard>

using namespace rimu;
using gui::MainWindow;
using gui::MainWindowOptions;

class MainWindowTest : public QObject {
    Q_OBJECT

private slots:
    void opensOnTheSimulatedLab() {
        test::TemporarySettings settings(true);
        MainWindowOptions options;
        options.simulation = MainWindowOptions::Simulation::Always;
        MainWindow window(options);
        window.show();
        QVERIFY(window.simulatedLab()->isRunning());
        QCOMPARE(window.devicesPanel()->rimuPort(), window.simulatedLab()->rimuPort());
        QCOMPARE(window.devicesPanel()->jigPort(), window.simulatedLab()->jigPort());
        QVERIFY(window.devicesPanel()->rimuPort().startsWith(QLatin1String("/dev/")));
        QTRY_COMPARE_WITH_TIMEOUT(window.devicesPanel()->rimuState(), devices::LinkState::Connected, 10000);
        QTRY_COMPARE_WITH_TIMEOUT(window.devicesPanel()->jigState(), devices::LinkState::Connected, 10000);
        // The simulated RIMU streams 0xA5 at 100 Hz: samples reach the plots, then the filters after their 1 s rest.
        QTRY_VERIFY_WITH_TIMEOUT(window.livePanel()->samplesShown() > 150, 15000);
        QTRY_VERIFY_WITH_TIMEOUT(window.livePanel()->framesShown() > 20, 15000);
        QVERIFY(window.fusion().isRunning());
        QVERIFY(window.livePanel()->pointsShown() > window.livePanel()->samplesShown());
        QTRY_VERIFY_WITH_TIMEOUT(window.devicesPanel()->statisticText(QStringLiteral("frames")).toInt() > 100, 10000);
        QCOMPARE(window.devicesPanel()->statisticText(QStringLiteral("errors")), QStringLiteral("0"));
        QTRY_VERIFY_WITH_TIMEOUT(window.linkStatusText().contains(QLatin1String("Hz")), 5000);
        QVERIFY2(window.linkStatusText().contains(devices::linkStateText(devices::LinkState::Connected)),
                 qPrintable(window.linkStatusText()));
        QVERIFY(!window.attitudePanel()->selectedFilter().isEmpty());
    }

    void docksAreSavedAndRestored() {
        test::TemporarySettings settings;
        MainWindowOptions options;
        options.simulation = MainWindowOptions::Simulation::Never;
        {
            MainWindow window(options);
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            QDockWidget* devices = window.dock(QStringLiteral("devicesDock"));
            QDockWidget* attitude = window.dock(QStringLiteral("attitudeDock"));
            QVERIFY(devices != nullptr && attitude != nullptr);
            QCOMPARE(window.dockWidgetArea(devices), Qt::LeftDockWidgetArea);
            window.addDockWidget(Qt::BottomDockWidgetArea, devices);  // what dragging it to the bottom does
            attitude->close();
            QCoreApplication::processEvents();
            QVERIFY(window.close());  // saves the layout
        }
        QVERIFY(!QSettings().value(QLatin1String(gui::settingskey::kState)).toByteArray().isEmpty());
        MainWindow again(options);
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        QCOMPARE(again.dockWidgetArea(again.dock(QStringLiteral("devicesDock"))), Qt::BottomDockWidgetArea);
        QVERIFY(again.dock(QStringLiteral("attitudeDock"))->isHidden());
        QVERIFY(!again.dock(QStringLiteral("liveDock"))->isHidden());
        again.resetLayout();
        QCOMPARE(again.dockWidgetArea(again.dock(QStringLiteral("devicesDock"))), Qt::LeftDockWidgetArea);
        QVERIFY(!again.dock(QStringLiteral("attitudeDock"))->isHidden());
    }

    void settingsDialogWritesItsChoices() {
        test::TemporarySettings settings;
        gui::SettingsDialog dialog;
        QSignalSpy palette(&dialog, &gui::SettingsDialog::paletteChanged);
        QSignalSpy language(&dialog, &gui::SettingsDialog::languageChanged);
        dialog.languageBox()->setCurrentIndex(dialog.languageBox()->findData(QStringLiteral("pt_BR")));
        dialog.paletteBox()->setCurrentIndex(dialog.paletteBox()->findData(QStringLiteral("dark")));
        dialog.accept();
        QCOMPARE(QSettings().value(QLatin1String(gui::settingskey::kLanguage)).toString(), QStringLiteral("pt_BR"));
        QCOMPARE(QSettings().value(QLatin1String(gui::settingskey::kPalette)).toString(), QStringLiteral("dark"));
        QCOMPARE(palette.count(), 1);
        QCOMPARE(language.count(), 1);
    }

    void liveParametersApply() {
        test::TemporarySettings settings;
        MainWindowOptions options;
        options.simulation = MainWindowOptions::Simulation::Never;
        MainWindow window(options);
        window.applyFilterParameters(QStringLiteral("madgwick"), {{QStringLiteral("madgwick.beta"), 0.25}});
        QCOMPARE(window.fusion().parameter("madgwick", "madgwick.beta"), 0.25);
    }

    void wizardsMenuOpensAWizard() {
#ifdef RIMU_GUI_HAS_WIZARDS
        test::TemporarySettings settings;
        MainWindowOptions options;
        options.simulation = MainWindowOptions::Simulation::Never;
        MainWindow window(options);
        QAction* opt = window.action(QStringLiteral("actionWizardOpt"));
        QVERIFY(opt != nullptr && opt->isEnabled());
        opt->trigger();
        QTRY_VERIFY(window.findChild<QWizard*>() != nullptr);
        window.findChild<QWizard*>()->close();
#else
        QSKIP("built without the wizards library");
#endif
    }
};

QTEST_MAIN(MainWindowTest)
#include "MainWindowTest.moc"
