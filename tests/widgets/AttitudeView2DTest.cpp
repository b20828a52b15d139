// SPDX-License-Identifier: Apache-2.0
// The attitude view under the offscreen platform: the factory falls back to the 2D view, which renders the board and
// changes with the quaternions; normalisation and ownership are safe.
#include "ImageCompare.hpp"
#include "widgets/attitude/AttitudeView.hpp"

#include <QGuiApplication>
#include <QImage>
#include <QPointer>
#include <QWidget>
#include <QtTest>

#include <memory>
#include <set>

using rimu::widgets::AttitudeView;

namespace {

using rimu::test::differingPixels;
using rimu::test::distinctColours;

}  // namespace

class AttitudeView2DTest : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void offscreenGivesThe2DView() {
        QCOMPARE(QGuiApplication::platformName(), QStringLiteral("offscreen"));
        QVERIFY(!rimu::widgets::canCreate3DAttitudeView());
        QWidget parent;
        std::unique_ptr<AttitudeView> view = rimu::widgets::createAttitudeView(&parent);
        QVERIFY(view != nullptr);
        QVERIFY(!view->is3D());
        QCOMPARE(view->widget()->parentWidget(), &parent);
    }

    void rendersAndFollowsTheQuaternions() {
        std::unique_ptr<AttitudeView> view = rimu::widgets::createAttitudeView(nullptr, false);
        view->widget()->resize(480, 360);
        view->widget()->show();
        QVERIFY(QTest::qWaitForWindowExposed(view->widget()));

        const QImage identity = view->grabFrame().convertToFormat(QImage::Format_RGB32);
        QVERIFY(!identity.isNull());
        QVERIFY2(distinctColours(identity) > 20, "the view is blank");

        view->setEstimate(QQuaternion::fromAxisAndAngle(0.0f, 0.0f, 1.0f, 90.0f));
        const QImage yawed = view->grabFrame().convertToFormat(QImage::Format_RGB32);
        QVERIFY(differingPixels(identity, yawed) > 500);
        view->setEstimate(QQuaternion::fromAxisAndAngle(1.0f, 0.0f, 0.0f, 90.0f));
        const QImage rolled = view->grabFrame().convertToFormat(QImage::Format_RGB32);
        QVERIFY(differingPixels(yawed, rolled) > 500);

        // The reference ghost appears only when enabled, and follows its quaternion.
        view->setReference(QQuaternion::fromAxisAndAngle(0.0f, 1.0f, 0.0f, 30.0f));
        QCOMPARE(differingPixels(rolled, view->grabFrame().convertToFormat(QImage::Format_RGB32)), 0);
        view->setReferenceVisible(true);
        QVERIFY(view->isReferenceVisible());
        const QImage ghost = view->grabFrame().convertToFormat(QImage::Format_RGB32);
        QVERIFY(differingPixels(rolled, ghost) > 200);
        view->setReference(QQuaternion::fromAxisAndAngle(0.0f, 1.0f, 0.0f, -60.0f));
        QVERIFY(differingPixels(ghost, view->grabFrame().convertToFormat(QImage::Format_RGB32)) > 200);
    }

    void quaternionsAreNormalisedAndBadOnesIgnored() {
        std::unique_ptr<AttitudeView> view = rimu::widgets::createAttitudeView(nullptr, false);
        view->setEstimate(QQuaternion(2.0f, 0.0f, 0.0f, 0.0f));
        QCOMPARE(view->estimate(), QQuaternion(1.0f, 0.0f, 0.0f, 0.0f));
        view->setEstimate(QQuaternion(0.0f, 0.0f, 3.0f, 4.0f));
        QVERIFY(qFuzzyCompare(view->estimate(), QQuaternion(0.0f, 0.0f, 0.6f, 0.8f)));
        view->setEstimate(QQuaternion(0.0f, 0.0f, 0.0f, 0.0f));
        view->setEstimate(QQuaternion(NAN, 0.0f, 0.0f, 1.0f));
        QVERIFY(qFuzzyCompare(view->estimate(), QQuaternion(0.0f, 0.0f, 0.6f, 0.8f)));
        view->setReference(QQuaternion(0.0f, 5.0f, 0.0f, 0.0f));
        QCOMPARE(view->reference(), QQuaternion(0.0f, 1.0f, 0.0f, 0.0f));
    }

    void viewOutlivesOrPrecedesItsWidget() {
        auto* parent = new QWidget;
        std::unique_ptr<AttitudeView> view = rimu::widgets::createAttitudeView(parent, false);
        QPointer<QWidget> w = view->widget();
        delete parent;  // the widget goes with its parent …
        QVERIFY(w.isNull());
        view->setEstimate(QQuaternion());  // … and the view stays usable
        QVERIFY(view->grabFrame().isNull());
        view.reset();

        QWidget owner;
        view = rimu::widgets::createAttitudeView(&owner, false);
        w = view->widget();
        view.reset();  // destroying the view deletes its widget
        QVERIFY(w.isNull());
    }
};

QTEST_MAIN(AttitudeView2DTest)
#include "AttitudeView2DTest.moc"
