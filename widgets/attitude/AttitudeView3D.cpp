// SPDX-License-Identifier: Apache-2.0
#include "widgets/attitude/AttitudeView3D.hpp"

#include <QColor>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <QVBoxLayout>
#include <QWidget>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QConeMesh>
#include <Qt3DExtras/QCuboidMesh>
#include <Qt3DExtras/QCylinderMesh>
#include <Qt3DExtras/QDiffuseSpecularMaterial>
#include <Qt3DExtras/QForwardRenderer>
#include <Qt3DExtras/QOrbitCameraController>
#include <Qt3DExtras/QPhongMaterial>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QDirectionalLight>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSettings>

#include <algorithm>

namespace rimu::widgets {
namespace {

using Qt3DCore::QEntity;
using Qt3DCore::QTransform;

// The scene is y-up (what Qt 3D's orbit controller assumes); the world node rotates the z-up world frame into it:
// world (x, y, z) → scene (x, z, −y).
const QQuaternion kWorldToScene = QQuaternion::fromAxisAndAngle(1.0f, 0.0f, 0.0f, -90.0f);
// Camera in scene coordinates: world (2.2, −3, 1.8), i.e. in front of the board's x–z plane, slightly above.
const QVector3D kCameraPosition(2.2f, 1.8f, 3.0f);

/// Whether every pixel of the image has the same colour.
bool isUniform(const QImage& image) {
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    const QRgb first = img.pixel(0, 0);
    for (int y = 0; y < img.height(); y += 3) {
        for (int x = 0; x < img.width(); x += 3) {
            if (img.pixel(x, y) != first) {
                return false;
            }
        }
    }
    return true;
}

/// Qt 3D's RHI renderer (the default of Qt 6) returns OpenGL captures bottom-up: it reads the framebuffer with
/// glReadPixels and does not honour QRhi::isYUpInFramebuffer(). The older OpenGL renderer (QT3D_RENDERER=opengl) and
/// the other RHI back ends deliver top-down images. The Xvfb test checks this against the X server's copy.
bool captureIsBottomUp() {
    const QByteArray renderer = qgetenv("QT3D_RENDERER").toLower();
    const QByteArray api = qgetenv("QT3D_RHI_DEFAULT_API").toLower();
    return (renderer.isEmpty() || renderer == "rhi") && (api.isEmpty() || api == "opengl");
}

QString tr3d(const char* text) { return QCoreApplication::translate("rimu::widgets::AttitudeView3D", text); }

Qt3DRender::QMaterial* phong(QEntity* owner, const QColor& color) {
    auto* m = new Qt3DExtras::QPhongMaterial(owner);
    m->setDiffuse(color);
    m->setAmbient(color.darker(250));
    m->setSpecular(QColor(60, 60, 60));
    m->setShininess(40.0f);
    return m;
}

Qt3DRender::QMaterial* translucent(QEntity* owner, const QColor& color) {
    auto* m = new Qt3DExtras::QDiffuseSpecularMaterial(owner);
    m->setDiffuse(color);
    m->setAmbient(color.darker(200));
    m->setSpecular(QColor(20, 20, 20));
    m->setAlphaBlendingEnabled(true);
    return m;
}

void addBox(QEntity* parent, const QVector3D& size, const QVector3D& centre, Qt3DRender::QMaterial* material) {
    auto* e = new QEntity(parent);
    auto* mesh = new Qt3DExtras::QCuboidMesh(e);
    mesh->setXExtent(size.x());
    mesh->setYExtent(size.y());
    mesh->setZExtent(size.z());
    auto* tf = new QTransform(e);
    tf->setTranslation(centre);
    e->addComponent(mesh);
    e->addComponent(tf);
    e->addComponent(material);
}

/// An arrow along +axis (0 x, 1 y, 2 z) of its parent's frame, from the origin.
void addArrow(QEntity* parent, int axis, float length, float radius, Qt3DRender::QMaterial* material) {
    // The meshes run along their local y; turn y onto the axis.
    const QQuaternion turn = axis == 0   ? QQuaternion::fromAxisAndAngle(0.0f, 0.0f, 1.0f, -90.0f)
                             : axis == 2 ? QQuaternion::fromAxisAndAngle(1.0f, 0.0f, 0.0f, 90.0f)
                                         : QQuaternion();
    QVector3D dir;
    dir[axis] = 1.0f;
    const float shaft = 0.82f * length;

    auto* body = new QEntity(parent);
    auto* cyl = new Qt3DExtras::QCylinderMesh(body);
    cyl->setRadius(radius);
    cyl->setLength(shaft);
    cyl->setSlices(16);
    auto* bodyTf = new QTransform(body);
    bodyTf->setRotation(turn);
    bodyTf->setTranslation(dir * (0.5f * shaft));
    body->addComponent(cyl);
    body->addComponent(bodyTf);
    body->addComponent(material);

    auto* tip = new QEntity(parent);
    auto* cone = new Qt3DExtras::QConeMesh(tip);
    cone->setBottomRadius(2.4f * radius);
    cone->setTopRadius(0.0f);
    cone->setLength(length - shaft);
    cone->setSlices(16);
    auto* tipTf = new QTransform(tip);
    tipTf->setRotation(turn);
    tipTf->setTranslation(dir * (shaft + 0.5f * (length - shaft)));
    tip->addComponent(cone);
    tip->addComponent(tipTf);
    tip->addComponent(material);
}

/// The RIMU board in its body frame: a 1.6 × 1.0 PCB (z up = component side) with the three sensor chips and a
/// connector at +x, so both the heading and the side facing up read at a glance.
void addBoard(QEntity* parent, Qt3DRender::QMaterial* pcb, Qt3DRender::QMaterial* chip, Qt3DRender::QMaterial* metal) {
    addBox(parent, QVector3D(1.6f, 1.0f, 0.06f), QVector3D(0.0f, 0.0f, 0.0f), pcb);
    addBox(parent, QVector3D(0.36f, 0.36f, 0.08f), QVector3D(-0.45f, 0.2f, 0.07f), chip);  // BNO055
    addBox(parent, QVector3D(0.22f, 0.26f, 0.06f), QVector3D(0.1f, -0.22f, 0.06f), chip);  // LSM6DS33
    addBox(parent, QVector3D(0.22f, 0.22f, 0.06f), QVector3D(0.45f, 0.22f, 0.06f), chip);  // LIS3MDL
    addBox(parent, QVector3D(0.12f, 0.5f, 0.14f), QVector3D(0.74f, -0.1f, 0.1f), metal);   // connector at +x
}

}  // namespace

AttitudeView3D::AttitudeView3D(QWidget* parent) {
    auto* wrapper = new QWidget(parent);
    wrapper->setMinimumSize(240, 180);
    wrapper->setToolTip(tr3d("Board attitude: left drag orbits, right drag pans, wheel zooms"));
    auto* layout = new QVBoxLayout(wrapper);
    layout->setContentsMargins(0, 0, 0, 0);

    auto* window = new Qt3DExtras::Qt3DWindow();
    window->defaultFrameGraph()->setClearColor(QColor(236, 239, 243));
    // Render only on changes: a still board costs no CPU (llvmpipe under Xvfb renders in software).
    window->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::OnDemand);
    // A capture node at the root of the frame graph, for grabFrame().
    m_capture = new Qt3DRender::QRenderCapture();
    window->activeFrameGraph()->setParent(m_capture);
    window->setActiveFrameGraph(m_capture);

    QWidget* container = QWidget::createWindowContainer(window, wrapper);
    container->setFocusPolicy(Qt::StrongFocus);
    layout->addWidget(container);
    m_widget = wrapper;
    m_window = window;

    auto* root = new QEntity();
    // One light only: with two, Qt 6.4's RHI renderer washes the Phong surfaces out to white.
    auto* lightEntity = new QEntity(root);
    auto* light = new Qt3DRender::QDirectionalLight(lightEntity);
    light->setWorldDirection(QVector3D(-0.4f, -1.0f, -0.6f));
    light->setIntensity(0.9f);
    lightEntity->addComponent(light);

    auto* world = new QEntity(root);
    auto* worldTf = new QTransform(world);
    worldTf->setRotation(kWorldToScene);
    world->addComponent(worldTf);

    const QColor axisColors[] = {QColor(220, 50, 47), QColor(0, 150, 60), QColor(38, 110, 220)};
    for (int axis = 0; axis < 3; ++axis) {
        addArrow(world, axis, 1.7f, 0.008f, phong(root, axisColors[axis].lighter(150)));
    }

    auto* board = new QEntity(world);
    m_boardTransform = new QTransform(board);
    board->addComponent(m_boardTransform);
    addBoard(board, phong(root, QColor(0, 120, 66)), phong(root, QColor(35, 35, 38)),
             phong(root, QColor(200, 200, 205)));
    for (int axis = 0; axis < 3; ++axis) {
        addArrow(board, axis, 1.15f, 0.02f, phong(root, axisColors[axis]));
    }

    m_ghost = new QEntity(world);
    m_ghostTransform = new QTransform(m_ghost);
    // Slightly larger, so the ghost shows around the board when both agree.
    m_ghostTransform->setScale(1.04f);
    m_ghost->addComponent(m_ghostTransform);
    Qt3DRender::QMaterial* ghostMaterial = translucent(root, QColor(110, 160, 255, 80));
    addBoard(m_ghost, ghostMaterial, ghostMaterial, ghostMaterial);
    for (int axis = 0; axis < 3; ++axis) {
        QColor c = axisColors[axis];
        c.setAlpha(90);
        addArrow(m_ghost, axis, 1.15f, 0.02f, translucent(root, c));
    }
    m_ghost->setEnabled(false);

    Qt3DRender::QCamera* camera = window->camera();
    camera->lens()->setPerspectiveProjection(35.0f, 4.0f / 3.0f, 0.1f, 100.0f);
    auto* controller = new Qt3DExtras::QOrbitCameraController(root);
    controller->setCamera(camera);
    controller->setLinearSpeed(6.0f);
    controller->setLookSpeed(180.0f);

    window->setRootEntity(root);
    resetView();
}

AttitudeView3D::~AttitudeView3D() { delete m_widget.data(); }

void AttitudeView3D::setEstimate(const QQuaternion& q) {
    if (!normalisedQuaternion(q, m_estimate) || !m_window) {
        return;
    }
    m_boardTransform->setRotation(m_estimate);
}

void AttitudeView3D::setReference(const QQuaternion& q) {
    if (!normalisedQuaternion(q, m_reference) || !m_window) {
        return;
    }
    m_ghostTransform->setRotation(m_reference);
}

void AttitudeView3D::setReferenceVisible(bool visible) {
    m_referenceVisible = visible;
    if (m_window) {
        m_ghost->setEnabled(visible);
    }
}

void AttitudeView3D::resetView() {
    if (!m_window) {
        return;
    }
    Qt3DRender::QCamera* camera = m_window->camera();
    camera->setPosition(kCameraPosition);
    camera->setViewCenter(QVector3D(0.0f, 0.0f, 0.0f));
    camera->setUpVector(QVector3D(0.0f, 1.0f, 0.0f));
}

QImage AttitudeView3D::grabFrame(int timeoutMs) {
    if (!m_window || !m_window->isExposed()) {
        return QImage();
    }
    QElapsedTimer clock;
    clock.start();
    QImage image;
    // The first frames after showing come before the meshes are loaded and hold only the clear colour; the scene
    // always has its axes, so a uniform frame means "not ready yet": capture again until the timeout.
    while (m_window && clock.elapsed() < timeoutMs) {
        Qt3DRender::QRenderCaptureReply* reply = m_capture->requestCapture();
        if (reply == nullptr) {
            break;
        }
        QEventLoop loop;
        QTimer timeout;
        timeout.setSingleShot(true);
        QObject::connect(&timeout, &QTimer::timeout, &loop, &QEventLoop::quit);
        QObject::connect(reply, &Qt3DRender::QRenderCaptureReply::completed, &loop, &QEventLoop::quit);
        timeout.start(static_cast<int>(std::max<qint64>(1, timeoutMs - clock.elapsed())));
        if (!reply->isComplete()) {
            loop.exec();
        }
        image = reply->isComplete() ? reply->image() : QImage();
        delete reply;
        if (!image.isNull() && !isUniform(image)) {
            break;
        }
        QTimer::singleShot(50, &loop, &QEventLoop::quit);
        loop.exec();
    }
    if (image.isNull() || isUniform(image)) {
        return QImage();
    }
    if (captureIsBottomUp()) {
        image = image.mirrored(false, true);
    }
    return image;
}

}  // namespace rimu::widgets
