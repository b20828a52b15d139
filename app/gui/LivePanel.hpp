// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file LivePanel.hpp
/// The live plots: raw gyro, acc and mag of each sensor, the temperature, the Euler angles of every live filter next
/// to the jig reference, and the live errors, one widgets::LivePlot per tab with a checkable channel list beside it
/// (channel selection), pause, time span and clear. Samples arrive in batches (a link batch or a session poll) and go
/// to the plots one appendSamples() per channel.

#include "gui/LiveFusion.hpp"
#include "gui/LiveSample.hpp"

#include <QWidget>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QTabWidget;
class QToolButton;

namespace rimu::widgets {
class LivePlot;
}

namespace rimu::gui {

/// @brief The live plots panel.
class LivePanel : public QWidget {
    Q_OBJECT
public:
    /// The plots of the panel, in tab order.
    enum class Plot { Gyro, Acc, Mag, Temperature, Euler, Errors };
    /// Number of plots.
    static constexpr int kPlotCount = 6;

    explicit LivePanel(QWidget* parent = nullptr);

    /// @brief Creates the Euler and error channels of these filters (replacing earlier ones).
    void setFilterNames(const std::vector<std::string>& names);
    /// @brief Appends raw samples to the sensor and temperature plots.
    void appendSamples(const std::vector<PhysicalSample>& samples);
    /// @brief Appends filter outputs (and the reference) to the Euler and error plots.
    void appendFusion(const std::vector<FusionFrame>& frames);
    /// @brief Empties every plot.
    void clear();
    /// @brief Pauses or resumes every plot (data that arrive while paused are dropped from the view).
    void setPaused(bool paused);
    /// @brief True when paused.
    bool isPaused() const { return m_paused; }
    /// @brief Visible time span of every plot, s.
    void setTimeSpan(double seconds);
    /// @brief The plot widget of one tab.
    widgets::LivePlot* plot(Plot which) const { return m_plots[static_cast<size_t>(which)]; }
    /// @brief Raw samples handed to the plots so far.
    uint64_t samplesShown() const { return m_samples; }
    /// @brief Filter frames handed to the plots so far.
    uint64_t framesShown() const { return m_frames; }
    /// @brief Points handed to the plots so far (samples × channels).
    uint64_t pointsShown() const { return m_points; }

signals:
    /// @brief Pause was toggled (by the button or setPaused()).
    void pausedChanged(bool paused);

private:
    struct Channel {
        int index = -1;  // channel of the plot
        std::vector<double> t, v;
    };
    widgets::LivePlot* makePlot(Plot which, const QString& title);
    int addChannel(Plot which, const QString& name, const QString& unit, const QColor& color);
    void flush(Plot which, std::vector<Channel>& channels);

    QTabWidget* m_tabs = nullptr;
    std::array<widgets::LivePlot*, kPlotCount> m_plots{};
    std::array<QListWidget*, kPlotCount> m_lists{};
    QToolButton* m_pause = nullptr;
    QDoubleSpinBox* m_span = nullptr;
    QLabel* m_cursor = nullptr;
    std::vector<Channel> m_gyro, m_acc, m_mag, m_temp, m_euler, m_errors;
    size_t m_filterCount = 0;
    bool m_paused = false;
    uint64_t m_samples = 0;
    uint64_t m_frames = 0;
    uint64_t m_points = 0;
};

}  // namespace rimu::gui
