// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file AttitudeView2D.hpp
/// The 2D fallback of the attitude view: the board drawn in three orthographic projections with QPainter.

#include "widgets/attitude/AttitudeView.hpp"

#include <QPointer>
#include <QWidget>

namespace rimu::widgets {

/// @brief Draws the board (estimate, solid) and its reference (grey, dashed) seen from the top (world x right, y up),
/// the front (x right, z up) and the side (y right, z up), with the body axes in red/green/blue and a fourth panel
/// with the quaternions, the ZXY Euler angles (yaw, roll, pitch) and the angle between estimate and reference.
/// Quaternions as in AttitudeView.hpp.
class AttitudeWidget2D : public QWidget {
    Q_OBJECT

public:
    /// @brief A view at identity, reference hidden.
    /// @param parent owner widget
    explicit AttitudeWidget2D(QWidget* parent = nullptr);

    /// @brief Sets the estimate (body → world, normalised; zero/non-finite ignored) and repaints.
    void setEstimate(const QQuaternion& q);
    /// @brief Sets the reference (body → world, normalised; zero/non-finite ignored) and repaints.
    void setReference(const QQuaternion& q);
    /// @brief Shows or hides the reference ghost.
    void setReferenceVisible(bool visible);
    /// @brief Restores the default zoom.
    void resetView();
    /// @brief The estimate shown.
    QQuaternion estimate() const { return m_estimate; }
    /// @brief The reference shown.
    QQuaternion reference() const { return m_reference; }
    /// @brief Whether the reference is drawn.
    bool isReferenceVisible() const { return m_referenceVisible; }

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;

private:
    QQuaternion m_estimate;
    QQuaternion m_reference;
    bool m_referenceVisible{false};
    double m_zoom{1.0};
};

/// @brief AttitudeView over an AttitudeWidget2D.
class AttitudeView2D final : public AttitudeView {
public:
    /// @param parent parent of the widget
    explicit AttitudeView2D(QWidget* parent);
    ~AttitudeView2D() override;

    QWidget* widget() override { return m_widget; }
    void setEstimate(const QQuaternion& q) override;
    void setReference(const QQuaternion& q) override;
    void setReferenceVisible(bool visible) override;
    void resetView() override;
    bool is3D() const override { return false; }
    QQuaternion estimate() const override;
    QQuaternion reference() const override;
    bool isReferenceVisible() const override;
    QImage grabFrame(int timeoutMs = 5000) override;

private:
    QPointer<AttitudeWidget2D> m_widget;
};

}  // namespace rimu::widgets
