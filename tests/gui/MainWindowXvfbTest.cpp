// SPDX-License-Identifier: Apache-2.0
// Under Xvfb (Mesa): the main window with the Qt 3D attitude view on the streaming simulated lab; the 3D view renders
// a frame and the window's screenshot is saved (RIMU_SCREENSHOT, else next to the binary).
#include "GuiTestSupport.hpp"
#include "gui/AttitudePanel.hpp"
#include "gui/LivePanel.hpp"
#include "gui/MainWindow.hpp"
#include "widgets/attitude/AttitudeView.hpp"

#include <QDockWidget>
#include <QFileInfo>
#include <QImage>
#include <QTest>

using namespace rimu;

class MainWindowXvfbTest : public QObject {
    Q_OBJECT

private slots:
    void mainWindowWith3DView() {
        test::TemporarySettings settings(true);
        gui::MainWindowOptions options;
        options.simulation = gui::MainWindowOptions::Simulation::Always;
        options.prefer3D = true;
        gui::MainWindow window(options);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY2(window.attitudePanel()->is3D(), "no OpenGL context: the 2D fallback was used");
        QTRY_VERIFY_WITH_TIMEOUT(window.livePanel()->framesShown() > 50, 20000);
        const QImage frame = window.attitudePanel()->view()->grabFrame(10000);
        QVERIFY(!frame.isNull());
        QVERIFY(frame.width() > 50 && frame.height() > 50);

        QString path = qEnvironmentVariable("RIMU_SCREENSHOT");
        if (path.isEmpty()) {
            path = QCoreApplication::applicationDirPath() + QStringLiteral("/main-window-xvfb.png");
        }
        const QImage shot = window.screenshot();
        QVERIFY(shot.width() >= 800);
        QVERIFY(shot.save(path));
        QVERIFY(QFileInfo(path).size() > 10000);
    }
};

QTEST_MAIN(MainWindowXvfbTest)
#include "MainWindowXvfbTest.moc"
