// SPDX-License-Identifier: Apache-2.0
// Languages: the embedded Brazilian Portuguese translation loads, and the main window comes up in it (menu titles,
// dock titles); English needs no file.
#include "GuiTestSupport.hpp"
#include "gui/MainWindow.hpp"

#include <QDockWidget>
#include <QMenuBar>
#include <QTest>

using namespace rimu;

class LanguageTest : public QObject {
    Q_OBJECT

private slots:
    void brazilianPortugueseLoads() {
        test::TemporarySettings settings;
        QVERIFY(gui::installTranslations(*QCoreApplication::instance(), QStringLiteral("pt_BR")));
        QCOMPARE(QCoreApplication::translate("rimu::gui::MainWindow", "&File"), QStringLiteral("&Arquivo"));
        gui::MainWindowOptions options;
        options.simulation = gui::MainWindowOptions::Simulation::Never;
        gui::MainWindow window(options);
        QStringList menus;
        for (QAction* a : window.menuBar()->actions()) {
            menus << a->text();
        }
        QVERIFY2(menus.contains(QStringLiteral("&Arquivo")), qPrintable(menus.join(QLatin1Char(','))));
        QCOMPARE(window.dock(QStringLiteral("liveDock"))->windowTitle(), QStringLiteral("Gráficos ao vivo"));

        QVERIFY(gui::installTranslations(*QCoreApplication::instance(), QStringLiteral("en")));
        QCOMPARE(QCoreApplication::translate("rimu::gui::MainWindow", "&File"), QStringLiteral("&File"));
        QVERIFY(!gui::installTranslations(*QCoreApplication::instance(), QStringLiteral("xx_XX")));
    }
};

QTEST_MAIN(LanguageTest)
#include "LanguageTest.moc"
