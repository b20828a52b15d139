// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file AttitudeView3D.hpp
/// The Qt 3D attitude view: a board model (PCB and sensor chips) for the estimate, a translucent ghost of it for the
/// reference, world and body axes, an orbit camera. Needs OpenGL (see canCreate3DAttitudeView()).

#include "widgets/attitude/AttitudeView.hpp"

#include <QPointer>

class QWidget;

namespace Qt3DCore {
class QEntity;
class QTransform;
}  // namespace Qt3DCore
namespace Qt3DExtras {
class Qt3DWindow;
}  // namespace Qt3DExtras
namespace Qt3DRender {
class QRenderCapture;
}  // namespace Qt3DRender

namespace rimu::widgets {

/// @brief AttitudeView on Qt 3D: a Qt3DExtras::Qt3DWindow in a window container.
///
/// The scene is drawn in the world frame of AttitudeView.hpp (z up): the camera looks at the board from world
/// (+x, −y, +z); the left mouse button orbits, the right pans, the wheel zooms; resetView() restores the camera.
/// Quaternions as in AttitudeView.hpp. Create it only where canCreate3DAttitudeView() is true.
class AttitudeView3D final : public AttitudeView {
public:
    /// @param parent parent of the widget
    explicit AttitudeView3D(QWidget* parent);
    ~AttitudeView3D() override;

    QWidget* widget() override { return m_widget; }
    void setEstimate(const QQuaternion& q) override;
    void setReference(const QQuaternion& q) override;
    void setReferenceVisible(bool visible) override;
    void resetView() override;
    bool is3D() const override { return true; }
    QQuaternion estimate() const override { return m_estimate; }
    QQuaternion reference() const override { return m_reference; }
    bool isReferenceVisible() const override { return m_referenceVisible; }
    QImage grabFrame(int timeoutMs = 5000) override;

private:
    QPointer<QWidget> m_widget;
    QPointer<Qt3DExtras::Qt3DWindow> m_window;  ///< owned by the window container inside m_widget
    Qt3DCore::QTransform* m_boardTransform{nullptr};
    Qt3DCore::QTransform* m_ghostTransform{nullptr};
    Qt3DCore::QEntity* m_ghost{nullptr};
    Qt3DRender::QRenderCapture* m_capture{nullptr};
    QQuaternion m_estimate;
    QQuaternion m_reference;
    bool m_referenceVisible{false};
};

}  // namespace rimu::widgets
