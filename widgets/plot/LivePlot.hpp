// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file LivePlot.hpp
/// A scrolling multi-channel time plot (QCustomPlot) with bounded history, min/max decimation, pause/zoom/pan,
/// a value cursor and a legend that switches channels on and off.

#include "widgets/plot/DecimatedSeries.hpp"

#include <QColor>
#include <QString>
#include <QVector>
#include <QWidget>
#include <qcustomplot.h>

#include <memory>
#include <vector>

class QTimer;

namespace rimu::widgets {
namespace detail {
class ColumnRaster;
}  // namespace detail

/// @brief A live time plot of several channels sharing one time axis.
///
/// Data arrive through append()/appendSamples() in any amount (one call per batch at the display tick is the
/// intended use); each channel keeps a bounded history (historyCapacity() samples, see DecimatedSeries). The plot
/// redraws on a timer at up to maxFrameRate() frames per second, and only when something changed: each frame
/// decimates every visible channel to at most two points per pixel column of the window shown, so the cost of a
/// frame does not grow with the history or the data rate.
///
/// Running, the time axis scrolls: it shows the last timeSpan() seconds up to the newest sample of any channel
/// (rounded up to a whole pixel column, so that the columns stay fixed in time and only new ones are decimated),
/// and the value axis fits the visible data. Paused, the view stays still while data keep arriving into the history,
/// and the mouse pans (drag) and zooms (wheel) both axes; a double click fits the whole history. Space toggles pause.
///
/// A vertical cursor follows the mouse over the plot and shows the time and the value of every visible channel
/// there (interpolated); cursorMoved() reports its time so several plots can share one cursor (setCursorTime()).
/// Clicking a channel in the legend (or its entry in the context menu) hides or shows it.
///
/// Times are in seconds on any origin (e.g. since the start of the run); values in the unit given per channel.
class LivePlot : public QWidget {
    Q_OBJECT

public:
    /// Default history per channel: one hour at 1 kHz (about 49 MB per full channel, allocated as data arrive).
    static constexpr qsizetype kDefaultHistoryCapacity = 3600 * 1000;

    /// @brief An empty plot (no channels), running, showing 10 s.
    /// @param parent owner widget
    explicit LivePlot(QWidget* parent = nullptr);
    ~LivePlot() override;

    /// @brief Adds a channel (a graph and a legend entry).
    /// @param name channel name shown in the legend and the cursor label (already translated)
    /// @param unit unit of the values (e.g. "rad/s", "°"), shown next to the name and on the value axis
    /// @param color line colour; invalid picks the next colour of a colour-blind-safe palette
    /// @return the channel index (0, 1, … in order of addition)
    int addChannel(const QString& name, const QString& unit, const QColor& color = QColor());

    /// @brief Appends one sample to a channel (ignored for an unknown channel).
    /// @param channel channel index
    /// @param t_s time in s, not older than the channel's newest sample (else dropped, see DecimatedSeries)
    /// @param value value in the channel's unit; NaN marks a gap
    void append(int channel, double t_s, double value);

    /// @brief Appends `n` samples to a channel (ignored for an unknown channel).
    /// @param channel channel index
    /// @param t_s n times in s, non-decreasing
    /// @param values n values in the channel's unit
    /// @param n number of samples
    void appendSamples(int channel, const double* t_s, const double* values, qsizetype n);

    /// @brief Sets the length of the scrolling window (used while running and by resetView()).
    /// @param seconds window length in s; non-positive or non-finite values are ignored
    void setTimeSpan(double seconds);
    /// @brief Length of the scrolling window, in s.
    double timeSpan() const { return m_timeSpan; }

    /// @brief Pauses (freezes the view, enables mouse pan/zoom) or resumes scrolling. Data keep being stored.
    /// @param paused true to pause
    void setPaused(bool paused);
    /// @brief Whether the plot is paused.
    bool isPaused() const { return m_paused; }

    /// @brief Shows or hides a channel (its graph, legend state, cursor value); ignored for an unknown channel.
    /// @param channel channel index
    /// @param visible true to show
    void setChannelVisible(int channel, bool visible);
    /// @brief Whether a channel is shown (false for an unknown channel).
    bool isChannelVisible(int channel) const;

    /// @brief Number of channels.
    int channelCount() const;
    /// @brief Name of a channel (empty for an unknown channel).
    QString channelName(int channel) const;
    /// @brief Unit of a channel (empty for an unknown channel).
    QString channelUnit(int channel) const;
    /// @brief Colour of a channel (invalid for an unknown channel).
    QColor channelColor(int channel) const;
    /// @brief The history of a channel (nullptr for an unknown channel).
    const DecimatedSeries* series(int channel) const;
    /// @brief The QCustomPlot graph of a channel (nullptr for an unknown channel); its data are the decimated
    /// points of the last frame.
    QCPGraph* graph(int channel) const;

    /// @brief Removes the data of every channel (the channels stay).
    void clear();
    /// @brief Removes every channel.
    void removeAllChannels();

    /// @brief Sets the history kept per channel, for the existing channels (newest samples kept) and new ones.
    /// @param samplesPerChannel capacity in samples (≥ 1), e.g. seconds × rate in Hz
    void setHistoryCapacity(qsizetype samplesPerChannel);
    /// @brief History kept per channel, in samples.
    qsizetype historyCapacity() const { return m_capacity; }

    /// @brief Sets the redraw rate limit.
    /// @param fps frames per second, clamped to [1, 120]; default 60
    void setMaxFrameRate(int fps);
    /// @brief The redraw rate limit, in frames per second.
    int maxFrameRate() const { return m_maxFps; }

    /// @brief Draws the channel lines antialiased (smoother, about 3× the raster cost) or not (the default: at two
    /// points per pixel column the lines are dense enough that antialiasing adds little but CPU).
    /// @param on true for antialiased lines
    void setAntialiasedLines(bool on);
    /// @brief Whether the channel lines are antialiased.
    bool antialiasedLines() const { return m_antialiased; }

    /// @brief Fixes the value axis to [lower, upper] (no autoscale) while running.
    /// @param lower lower end in the channels' unit
    /// @param upper upper end (> lower, else autoscale is restored)
    void setValueRange(double lower, double upper);
    /// @brief Lets the value axis fit the visible data while running (the default).
    void setAutoValueRange();

    /// @brief Moves the cursor to a time and shows it (does not emit cursorMoved()).
    /// @param t_s cursor time in s
    void setCursorTime(double t_s);
    /// @brief Hides or shows the cursor.
    /// @param visible true to show (at the last cursor time)
    void setCursorVisible(bool visible);
    /// @brief Whether the cursor is shown.
    bool isCursorVisible() const { return m_cursorVisible; }
    /// @brief Time of the cursor, in s.
    double cursorTime() const { return m_cursorT; }
    /// @brief The value of a channel at the cursor, interpolated (see DecimatedSeries::valueAt()).
    /// @param channel channel index
    /// @param[out] value the value in the channel's unit
    /// @return false for an unknown channel or when the channel has no value at the cursor time
    bool cursorValue(int channel, double& value) const;
    /// @brief The text of a channel's cursor label as shown ("name: value unit"; empty for an unknown channel).
    QString cursorText(int channel) const;

    /// @brief Fits the view: running, back to the newest timeSpan(); paused, the whole history of all channels.
    void resetView();

    /// @brief Decimates and replots at once (immediate replot), bypassing the frame timer; for tests and
    /// benchmarks, and to force a frame.
    void refreshNow();

    /// @brief Number of frames drawn since construction (timer frames and refreshNow()).
    quint64 frameCount() const { return m_frames; }

    /// @brief The QCustomPlot inside, for styling and exports (do not remove its graphs).
    QCustomPlot* plot() { return m_plot; }

Q_SIGNALS:
    /// @brief The user moved the cursor with the mouse.
    /// @param t_s cursor time in s
    void cursorMoved(double t_s);
    /// @brief The plot was paused or resumed.
    /// @param paused the new state
    void pausedChanged(bool paused);
    /// @brief A channel was shown or hidden (by the legend, the menu or setChannelVisible()).
    /// @param channel channel index
    /// @param visible the new state
    void channelVisibilityChanged(int channel, bool visible);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Channel;

    void onFrameTimer();
    void refresh(QCustomPlot::RefreshPriority priority);
    void layoutNow();
    void fitLegend();
    void decimateVisible(int columns);
    void markDirtyFor(double t_s);
    void updateRunningRange(int cols);
    void updateCursorItems();
    void updateValueAxisLabel();
    void onPlotMouseMove(QMouseEvent* event);
    void onLegendClick(QCPLegend* legend, QCPAbstractLegendItem* item, QMouseEvent* event);
    void showContextMenu(const QPoint& pos);
    int columns() const;
    QString labelText(const Channel& ch) const;
    bool historyRange(double& first, double& last) const;

    QCustomPlot* m_plot{nullptr};
    detail::ColumnRaster* m_raster{nullptr};
    QTimer* m_frameTimer{nullptr};
    std::vector<std::unique_ptr<Channel>> m_channels;
    QCPItemStraightLine* m_cursorLine{nullptr};
    QCPItemText* m_cursorTimeLabel{nullptr};
    QVector<double> m_tBuf;
    QVector<double> m_vBuf;
    QVector<QCPGraphData> m_graphBuf;
    qsizetype m_capacity{kDefaultHistoryCapacity};
    double m_timeSpan{10.0};
    double m_latestT{0.0};
    double m_runDt{1.0};      ///< column width of the running view, in s
    std::int64_t m_runK0{0};  ///< first column of the running view
    bool m_haveData{false};
    bool m_paused{false};
    bool m_dirty{true};
    bool m_settingRange{false};
    bool m_autoY{true};
    double m_fixedYLower{0.0};
    double m_fixedYUpper{1.0};
    bool m_fitYOnce{false};
    bool m_cursorVisible{false};
    double m_cursorT{0.0};
    int m_maxFps{60};
    bool m_antialiased{false};
    quint64 m_frames{0};
};

}  // namespace rimu::widgets
