// SPDX-License-Identifier: Apache-2.0
#include "widgets/attitude/AttitudeView2D.hpp"

#include "rimu/core/math/Euler.hpp"
#include "rimu/core/math/Scalar.hpp"

#include <QCoreApplication>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <array>
#include <cmath>

namespace rimu::widgets {
namespace {

/// Half extents of the drawn board (arbitrary units; the body axes are 1 long): a 16 × 10 PCB.
constexpr float kHalfX = 0.8f;
constexpr float kHalfY = 0.5f;
constexpr float kHalfZ = 0.05f;

/// One orthographic projection: the world axes shown as screen right (u) and up (v), and the one towards the viewer.
struct Projection {
    const char* title;
    int u;
    int v;
    int toViewer;
    float toViewerSign;
};
const Projection kProjections[] = {
    {QT_TRANSLATE_NOOP("rimu::widgets::AttitudeWidget2D", "Top (x right, y up)"), 0, 1, 2, 1.0f},
    {QT_TRANSLATE_NOOP("rimu::widgets::AttitudeWidget2D", "Front (x right, z up)"), 0, 2, 1, -1.0f},
    {QT_TRANSLATE_NOOP("rimu::widgets::AttitudeWidget2D", "Side (y right, z up)"), 1, 2, 0, 1.0f},
};

const QColor kAxisColors[] = {QColor(220, 50, 47), QColor(0, 150, 60), QColor(38, 110, 220)};

float component(const QVector3D& p, int axis) { return axis == 0 ? p.x() : (axis == 1 ? p.y() : p.z()); }

std::array<QVector3D, 8> boxCorners(const QQuaternion& q) {
    std::array<QVector3D, 8> c;
    for (int i = 0; i < 8; ++i) {
        const QVector3D body((i & 1) ? kHalfX : -kHalfX, (i & 2) ? kHalfY : -kHalfY, (i & 4) ? kHalfZ : -kHalfZ);
        c[static_cast<std::size_t>(i)] = q.rotatedVector(body);
    }
    return c;
}

/// The six faces as corner indices (corner bit 0: +x, bit 1: +y, bit 2: +z), the +z (component side) face last.
constexpr int kFaces[6][4] = {{0, 1, 3, 2}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}, {4, 5, 7, 6}};
constexpr int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                               {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

QString formatQuaternion(const QQuaternion& q) {
    return QStringLiteral("[%1, %2, %3, %4]")
        .arg(static_cast<double>(q.scalar()), 0, 'f', 4)
        .arg(static_cast<double>(q.x()), 0, 'f', 4)
        .arg(static_cast<double>(q.y()), 0, 'f', 4)
        .arg(static_cast<double>(q.z()), 0, 'f', 4);
}

QString formatEuler(const QQuaternion& q) {
    const core::Quaternion<double> cq{static_cast<double>(q.scalar()), static_cast<double>(q.x()),
                                      static_cast<double>(q.y()), static_cast<double>(q.z())};
    const core::Vector3<double> e = core::quatToEuler(cq, core::EulerSequence::Zxy);
    return QCoreApplication::translate("rimu::widgets::AttitudeWidget2D", "yaw %1°  roll %2°  pitch %3°")
        .arg(e.x * core::sc::degPerRad<double>(), 0, 'f', 1)
        .arg(e.y * core::sc::degPerRad<double>(), 0, 'f', 1)
        .arg(e.z * core::sc::degPerRad<double>(), 0, 'f', 1);
}

}  // namespace

AttitudeWidget2D::AttitudeWidget2D(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_OpaquePaintEvent);
    setToolTip(tr("Board attitude (2D view: no OpenGL here). Wheel zooms, double click resets."));
}

QSize AttitudeWidget2D::sizeHint() const { return QSize(520, 420); }
QSize AttitudeWidget2D::minimumSizeHint() const { return QSize(200, 160); }

void AttitudeWidget2D::setEstimate(const QQuaternion& q) {
    if (normalisedQuaternion(q, m_estimate)) {
        update();
    }
}

void AttitudeWidget2D::setReference(const QQuaternion& q) {
    if (normalisedQuaternion(q, m_reference)) {
        update();
    }
}

void AttitudeWidget2D::setReferenceVisible(bool visible) {
    m_referenceVisible = visible;
    update();
}

void AttitudeWidget2D::resetView() {
    m_zoom = 1.0;
    update();
}

void AttitudeWidget2D::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    m_zoom = std::clamp(m_zoom * std::pow(1.15, steps), 0.3, 4.0);
    update();
    event->accept();
}

void AttitudeWidget2D::mouseDoubleClickEvent(QMouseEvent* event) {
    resetView();
    event->accept();
}

void AttitudeWidget2D::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QPalette& pal = palette();
    p.fillRect(rect(), pal.base());

    const int halfW = width() / 2;
    const int halfH = height() / 2;
    const QRect panels[4] = {QRect(0, 0, halfW, halfH), QRect(halfW, 0, width() - halfW, halfH),
                             QRect(0, halfH, halfW, height() - halfH),
                             QRect(halfW, halfH, width() - halfW, height() - halfH)};
    const QColor grid = pal.color(QPalette::Mid);
    const QColor text = pal.color(QPalette::Text);

    for (int k = 0; k < 3; ++k) {
        const Projection& proj = kProjections[k];
        const QRect r = panels[k].adjusted(4, 4, -4, -4);
        p.setPen(QPen(grid, 1.0));
        p.setBrush(Qt::NoBrush);
        p.drawRect(r);
        p.setPen(text);
        p.drawText(r.adjusted(6, 4, -6, -4), Qt::AlignTop | Qt::AlignLeft, tr(proj.title));

        const QPointF centre = QRectF(r).center() + QPointF(0.0, 8.0);
        const double scale = 0.42 * m_zoom * std::min(r.width(), r.height() - 16);
        const auto toScreen = [&](const QVector3D& w) {
            return centre + QPointF(static_cast<double>(component(w, proj.u)) * scale,
                                    -static_cast<double>(component(w, proj.v)) * scale);
        };
        p.save();
        p.setClipRect(r.adjusted(1, 1, -1, -1));

        // World axes of this projection, faint.
        for (int axis : {proj.u, proj.v}) {
            QVector3D dir;
            dir[axis] = 1.15f;
            QColor c = kAxisColors[axis];
            c.setAlpha(90);
            p.setPen(QPen(c, 1.0, Qt::DotLine));
            p.drawLine(toScreen(-dir), toScreen(dir));
        }

        const auto drawAxes = [&](const QQuaternion& q, Qt::PenStyle style, int alpha, double width) {
            for (int axis = 0; axis < 3; ++axis) {
                QVector3D dir;
                dir[axis] = 1.0f;
                QColor c = kAxisColors[axis];
                c.setAlpha(alpha);
                p.setPen(QPen(c, width, style, Qt::RoundCap));
                p.drawLine(centre, toScreen(q.rotatedVector(dir)));
            }
        };

        if (m_referenceVisible) {
            const auto c = boxCorners(m_reference);
            p.setPen(QPen(QColor(130, 130, 130), 1.2, Qt::DashLine));
            p.setBrush(Qt::NoBrush);
            for (const auto& e : kEdges) {
                p.drawLine(toScreen(c[static_cast<std::size_t>(e[0])]), toScreen(c[static_cast<std::size_t>(e[1])]));
            }
            drawAxes(m_reference, Qt::DashLine, 150, 1.2);
        }

        // The estimate: faces back to front (painter's algorithm), the component side green, the rest darker.
        const auto c = boxCorners(m_estimate);
        std::array<int, 6> order{0, 1, 2, 3, 4, 5};
        std::array<float, 6> depth{};
        for (int f = 0; f < 6; ++f) {
            float d = 0.0f;
            for (int i = 0; i < 4; ++i) {
                d += component(c[static_cast<std::size_t>(kFaces[f][i])], proj.toViewer);
            }
            depth[static_cast<std::size_t>(f)] = d * proj.toViewerSign;
        }
        std::sort(order.begin(), order.end(), [&](int a, int b) {
            return depth[static_cast<std::size_t>(a)] < depth[static_cast<std::size_t>(b)];
        });
        for (int f : order) {
            QPolygonF poly;
            for (int i = 0; i < 4; ++i) {
                poly << toScreen(c[static_cast<std::size_t>(kFaces[f][i])]);
            }
            const QColor fill =
                f == 5 ? QColor(0, 128, 70, 220) : (f == 0 ? QColor(0, 70, 40, 220) : QColor(0, 95, 55, 220));
            p.setPen(QPen(QColor(0, 50, 30), 1.0));
            p.setBrush(fill);
            p.drawPolygon(poly);
        }
        // The BNO055 chip on the component side near −x,+y marks which way the board faces.
        const QVector3D chip[4] = {QVector3D(-0.6f, 0.05f, kHalfZ), QVector3D(-0.3f, 0.05f, kHalfZ),
                                   QVector3D(-0.3f, 0.35f, kHalfZ), QVector3D(-0.6f, 0.35f, kHalfZ)};
        QPolygonF chipPoly;
        for (const auto& v : chip) {
            chipPoly << toScreen(m_estimate.rotatedVector(v));
        }
        if (depth[5] >= depth[0]) {
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(30, 30, 30));
            p.drawPolygon(chipPoly);
        }
        drawAxes(m_estimate, Qt::SolidLine, 255, 2.5);
        p.restore();
    }

    // Numbers panel.
    const QRect r = panels[3].adjusted(4, 4, -4, -4);
    p.setPen(QPen(grid, 1.0));
    p.setBrush(Qt::NoBrush);
    p.drawRect(r);
    p.setPen(text);
    QStringList lines;
    lines << tr("Estimate (w, x, y, z)") << formatQuaternion(m_estimate) << formatEuler(m_estimate);
    if (m_referenceVisible) {
        const float dot = std::min(1.0f, std::abs(QQuaternion::dotProduct(m_estimate, m_reference)));
        const double angle = 2.0 * std::acos(static_cast<double>(dot)) * core::sc::degPerRad<double>();
        lines << QString() << tr("Reference (w, x, y, z)") << formatQuaternion(m_reference) << formatEuler(m_reference)
              << QString() << tr("Angle between them: %1°").arg(angle, 0, 'f', 2);
    }
    p.drawText(r.adjusted(8, 6, -8, -6), Qt::AlignTop | Qt::AlignLeft, lines.join(QLatin1Char('\n')));
}

AttitudeView2D::AttitudeView2D(QWidget* parent) : m_widget(new AttitudeWidget2D(parent)) {}

AttitudeView2D::~AttitudeView2D() { delete m_widget.data(); }

void AttitudeView2D::setEstimate(const QQuaternion& q) {
    if (m_widget) {
        m_widget->setEstimate(q);
    }
}

void AttitudeView2D::setReference(const QQuaternion& q) {
    if (m_widget) {
        m_widget->setReference(q);
    }
}

void AttitudeView2D::setReferenceVisible(bool visible) {
    if (m_widget) {
        m_widget->setReferenceVisible(visible);
    }
}

void AttitudeView2D::resetView() {
    if (m_widget) {
        m_widget->resetView();
    }
}

QQuaternion AttitudeView2D::estimate() const { return m_widget ? m_widget->estimate() : QQuaternion(); }
QQuaternion AttitudeView2D::reference() const { return m_widget ? m_widget->reference() : QQuaternion(); }
bool AttitudeView2D::isReferenceVisible() const { return m_widget && m_widget->isReferenceVisible(); }

QImage AttitudeView2D::grabFrame(int) {
    if (!m_widget) {
        return QImage();
    }
    if (!m_widget->testAttribute(Qt::WA_WState_Polished)) {
        m_widget->ensurePolished();
    }
    QWidget* w = m_widget;
    if (w->size().isEmpty()) {
        w->resize(w->sizeHint());
    }
    return w->grab().toImage();
}

}  // namespace rimu::widgets
