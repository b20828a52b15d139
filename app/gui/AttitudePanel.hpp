// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file AttitudePanel.hpp
/// The 3D attitude panel: the selected live filter's estimate on the board model and the jig reference as a ghost
/// (widgets::AttitudeView, Qt 3D with a 2D fallback), the filter choice, the ghost switch and "reset view".

#include "gui/LiveFusion.hpp"

#include <QWidget>

#include <memory>
#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;

namespace rimu::widgets {
class AttitudeView;
}

namespace rimu::gui {

/// @brief The attitude panel.
class AttitudePanel : public QWidget {
    Q_OBJECT
public:
    /// @param prefer3D try Qt 3D first (the 2D view is used when no OpenGL context can be made)
    explicit AttitudePanel(bool prefer3D = true, QWidget* parent = nullptr);
    ~AttitudePanel() override;

    /// @brief The filters to choose from (index = position in FusionFrame::relative).
    void setFilterNames(const std::vector<std::string>& names);
    /// @brief Selects a filter by name; false when unknown.
    bool selectFilter(const QString& name);
    /// @brief The selected filter's name.
    QString selectedFilter() const;
    /// @brief Shows the last frame of the batch.
    void showFrames(const std::vector<FusionFrame>& frames);
    /// @brief True when the view is the Qt 3D one.
    bool is3D() const;
    /// @brief The attitude view (for screenshots and tests).
    widgets::AttitudeView* view() const { return m_view.get(); }

private:
    std::unique_ptr<widgets::AttitudeView> m_view;
    QComboBox* m_filter = nullptr;
    QCheckBox* m_ghost = nullptr;
    QLabel* m_angles = nullptr;
};

}  // namespace rimu::gui
