// SPDX-License-Identifier: Apache-2.0
#include "widgets/attitude/AttitudeView.hpp"

#include "widgets/attitude/AttitudeView2D.hpp"
#include "widgets/attitude/AttitudeView3D.hpp"

#include <QGuiApplication>
#include <QLoggingCategory>
#include <QOffscreenSurface>
#include <QOpenGLContext>

#include <cmath>

namespace rimu::widgets {
namespace {
Q_LOGGING_CATEGORY(lcAttitude, "rimu.widgets.attitude")
}  // namespace

AttitudeView::~AttitudeView() = default;

bool normalisedQuaternion(const QQuaternion& q, QQuaternion& unit) {
    const double w = static_cast<double>(q.scalar());
    const double x = static_cast<double>(q.x());
    const double y = static_cast<double>(q.y());
    const double z = static_cast<double>(q.z());
    const double n = std::sqrt(w * w + x * x + y * y + z * z);
    if (!std::isfinite(n) || !(n > 1e-12)) {
        return false;
    }
    unit = QQuaternion(static_cast<float>(w / n), static_cast<float>(x / n), static_cast<float>(y / n),
                       static_cast<float>(z / n));
    return true;
}

bool canCreate3DAttitudeView() {
    if (qobject_cast<QGuiApplication*>(QCoreApplication::instance()) == nullptr) {
        return false;
    }
    const QString platform = QGuiApplication::platformName();
    if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal")) {
        return false;
    }
    if (qEnvironmentVariableIsSet("RIMU_NO_3D")) {
        return false;
    }
    QOpenGLContext context;
    if (!context.create()) {
        qCInfo(lcAttitude) << "no OpenGL context on platform" << platform << "- using the 2D attitude view";
        return false;
    }
    // A context that cannot be made current on a surface is as good as none (seen with broken drivers).
    QOffscreenSurface surface;
    surface.setFormat(context.format());
    surface.create();
    const bool current = surface.isValid() && context.makeCurrent(&surface);
    if (current) {
        context.doneCurrent();
    } else {
        qCInfo(lcAttitude) << "OpenGL context cannot be made current - using the 2D attitude view";
    }
    return current;
}

std::unique_ptr<AttitudeView> createAttitudeView(QWidget* parent, bool prefer3D) {
    if (prefer3D && canCreate3DAttitudeView()) {
        return std::make_unique<AttitudeView3D>(parent);
    }
    return std::make_unique<AttitudeView2D>(parent);
}

}  // namespace rimu::widgets
