// SPDX-License-Identifier: Apache-2.0
// The Qt 3D attitude view under Xvfb (Mesa): the factory makes the 3D view, which renders a non-blank frame that
// changes with the estimate and with the reference ghost.
#include "ImageCompare.hpp"
#include "widgets/attitude/AttitudeView.hpp"

#include <QGuiApplication>
#include <QImage>
#include <QScreen>
#include <QWidget>
#include <QtTest>

#include <memory>
#include <set>

using rimu::widgets::AttitudeView;

namespace {

using rimu::test::differingPixels;
using rimu::test::distinctColours;

QImage frame(AttitudeView& view) { return view.grabFrame(10000).convertToFormat(QImage::Format_RGB32); }

}  // namespace

class AttitudeView3DTest : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void rendersTheBoardIn3D() {
        QVERIFY2(rimu::widgets::canCreate3DAttitudeView(),
                 qPrintable(QStringLiteral("no OpenGL on platform %1").arg(QGuiApplication::platformName())));
        QWidget window;
        window.resize(640, 480);
        std::unique_ptr<AttitudeView> view = rimu::widgets::createAttitudeView(&window);
        QVERIFY(view->is3D());
        view->widget()->resize(640, 480);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));

        view->setEstimate(QQuaternion::fromAxisAndAngle(0.0f, 0.0f, 1.0f, 30.0f));
        const QImage first = frame(*view);
        QVERIFY2(!first.isNull(), "no frame from the 3D renderer");
        first.save(QDir(QDir::tempPath()).filePath(QStringLiteral("rimu_attitude3d_test.png")));
        QVERIFY2(distinctColours(first) > 20, "the 3D frame is blank");

        // The capture is upright: it matches the X server's copy of the window better than its mirror image does.
        const QImage server = window.screen()
                                  ->grabWindow(window.winId())
                                  .toImage()
                                  .convertToFormat(QImage::Format_RGB32)
                                  .copy(0, 0, first.width(), first.height());
        QVERIFY(!server.isNull());
        QVERIFY2(differingPixels(first, server) < differingPixels(first.mirrored(false, true), server),
                 "the 3D capture is upside down");

        view->setEstimate(QQuaternion::fromAxisAndAngle(1.0f, 0.0f, 0.0f, 90.0f));
        const QImage second = frame(*view);
        QVERIFY(differingPixels(first, second) > 500);

        view->setReference(QQuaternion::fromAxisAndAngle(0.0f, 0.0f, 1.0f, -45.0f));
        view->setReferenceVisible(true);
        const QImage ghost = frame(*view);
        ghost.save(QDir(QDir::tempPath()).filePath(QStringLiteral("rimu_attitude3d_test_ghost.png")));
        QVERIFY(differingPixels(second, ghost) > 200);

        view->resetView();
        QCOMPARE(view->estimate(), QQuaternion::fromAxisAndAngle(1.0f, 0.0f, 0.0f, 90.0f).normalized());
    }
};

QTEST_MAIN(AttitudeView3DTest)
#include "AttitudeView3DTest.moc"
