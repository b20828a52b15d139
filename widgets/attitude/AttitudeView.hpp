// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file AttitudeView.hpp
/// The attitude view behind a small interface, so the Qt 3D scene can be swapped (Qt 3D is deprecated since Qt 6.8)
/// and a 2D fallback takes over where no OpenGL context can be made.
///
/// Quaternion convention (the core's, conventions.hpp): Hamilton, scalar first. A QQuaternion(w, x, y, z) carries the
/// core's Quaternion{w, x, y, z} unchanged; it is the orientation of the board, mapping body-frame vectors to the
/// world (earth) frame: v_world = q ⊗ [0, v_body] ⊗ q*. The world frame has z up (NWU or ENU, as the filter reports
/// it); the views draw world x, y, z in red, green, blue and the body axes likewise on the board.

#include <QImage>
#include <QQuaternion>

#include <memory>

class QWidget;

namespace rimu::widgets {

/// @brief A view of one board orientation (the selected estimate) and, as a ghost, a reference orientation.
///
/// Ownership: widget() has the parent given to the factory and lives in the Qt object tree as usual; destroying the
/// AttitudeView also deletes the widget if it still exists, and the AttitudeView stays safe to destroy after its
/// widget was deleted with its parent. Use from the GUI thread only.
class AttitudeView {
public:
    virtual ~AttitudeView();

    /// @brief The widget to put in a layout or a dock.
    virtual QWidget* widget() = 0;

    /// @brief Sets the estimated orientation (the solid board).
    /// @param q unit quaternion body → world, (w, x, y, z); normalised here, a zero or non-finite one is ignored
    virtual void setEstimate(const QQuaternion& q) = 0;

    /// @brief Sets the reference orientation (the translucent ghost board), e.g. the jig's.
    /// @param q unit quaternion body → world, (w, x, y, z); normalised here, a zero or non-finite one is ignored
    virtual void setReference(const QQuaternion& q) = 0;

    /// @brief Shows or hides the reference ghost (hidden until the first call with true).
    /// @param visible true to show
    virtual void setReferenceVisible(bool visible) = 0;

    /// @brief Returns the camera (3D) or the zoom (2D) to the initial view.
    virtual void resetView() = 0;

    /// @brief True for the Qt 3D view, false for the 2D fallback.
    virtual bool is3D() const = 0;

    /// @brief The estimate last set (identity initially).
    virtual QQuaternion estimate() const = 0;
    /// @brief The reference last set (identity initially).
    virtual QQuaternion reference() const = 0;
    /// @brief Whether the reference ghost is shown.
    virtual bool isReferenceVisible() const = 0;

    /// @brief One rendered frame of the view as an image, for screenshots and tests.
    ///
    /// The 3D view asks the renderer for a capture (Qt3DRender::QRenderCapture) and spins a local event loop until it
    /// arrives (QWidget::grab() of a window container is blank); the 2D view renders its widget.
    /// @param timeoutMs how long to wait for the 3D renderer, in ms
    /// @return the image; null when the 3D view is not exposed on screen or the renderer did not answer in time
    virtual QImage grabFrame(int timeoutMs = 5000) = 0;

protected:
    AttitudeView() = default;
    AttitudeView(const AttitudeView&) = delete;
    AttitudeView& operator=(const AttitudeView&) = delete;
};

/// @brief Whether the Qt 3D view can run here: a QGuiApplication exists, the platform is not "offscreen" or
/// "minimal", RIMU_NO_3D is not set in the environment, and an OpenGL context can be created.
bool canCreate3DAttitudeView();

/// @brief Creates the attitude view: the Qt 3D view when prefer3D and canCreate3DAttitudeView(), else the 2D
/// fallback (three orthographic projections drawn with QPainter).
/// @param parent parent of the view's widget
/// @param prefer3D false forces the 2D view
std::unique_ptr<AttitudeView> createAttitudeView(QWidget* parent, bool prefer3D = true);

/// @brief A unit copy of q, or false when q is zero or not finite (shared by the views' setters).
/// @param q quaternion (w, x, y, z)
/// @param[out] unit q / |q|
bool normalisedQuaternion(const QQuaternion& q, QQuaternion& unit);

}  // namespace rimu::widgets
