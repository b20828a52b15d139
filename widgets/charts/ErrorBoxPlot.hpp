// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file ErrorBoxPlot.hpp
/// Box plots of error distributions (one box per category: filter, sensor, axis, session …) as in the
/// dissertation's figures, on Qt Charts.

#include "rimu/core/metrics/ErrorMetrics.hpp"

#include <QStringList>
#include <QWidget>

#include <vector>

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QBoxPlotSeries;
class QScatterSeries;
class QBarCategoryAxis;
class QValueAxis;
class QBoxSet;
QT_END_NAMESPACE

namespace rimu::widgets {

/// @brief One box per category, with the statistics of core::metrics::boxPlotStats (MATLAB `boxplot`).
///
/// The box spans the quartiles q₁–q₃ (MATLAB `prctile` definition) with the median inside; each whisker reaches the
/// most extreme value within 1.5·IQR of its quartile (the default BoxPlotParams, as the dissertation's box plots);
/// values beyond are outliers, drawn as red circles. NaN values are ignored. Hovering a box shows its numbers.
class ErrorBoxPlot : public QWidget {
    Q_OBJECT

public:
    /// @brief An empty plot.
    /// @param parent owner widget
    explicit ErrorBoxPlot(QWidget* parent = nullptr);
    ~ErrorBoxPlot() override;

    /// @brief Replaces the boxes.
    /// @param categories one name per box (already translated), in display order; a repeated name gets a " (2)", …
    /// suffix on the axis (Qt Charts needs unique categories)
    /// @param values values[i] are the errors of categories[i] in `unit` (missing or empty: a box-less "no data"
    /// category); extra entries beyond categories.size() are ignored
    /// @param unit unit of the values, e.g. "°", shown in the value-axis title
    void setData(const QStringList& categories, const std::vector<std::vector<double>>& values, const QString& unit);

    /// @brief Removes all boxes.
    void clear();

    /// @brief Sets the chart title (empty: none).
    void setTitle(const QString& title);

    /// @brief Sets the value-axis title; by default "Error (unit)". Empty restores the default.
    void setValueAxisTitle(const QString& title);

    /// @brief Sets the whisker rule used by the next setData() (default: InterQuartile, 1.5·IQR).
    void setBoxPlotParams(const core::metrics::BoxPlotParams<double>& params);

    /// @brief The statistics of each category of the last setData() (count 0 for an empty one), in its order.
    const std::vector<core::metrics::BoxPlotStats<double>>& statistics() const { return m_stats; }
    /// @brief The categories of the last setData(), as given.
    QStringList categories() const { return m_categories; }
    /// @brief The unit of the last setData().
    QString unit() const { return m_unit; }

    /// @brief The chart, for exports (e.g. QChartView::grab()) and styling.
    QChart* chart() const { return m_chart; }
    /// @brief The chart view inside.
    QChartView* chartView() const { return m_view; }
    /// @brief The box series: set i is category i, with the values at QBoxSet::LowerExtreme (lower whisker end),
    /// LowerQuartile, Median, UpperQuartile, UpperExtreme (upper whisker end).
    QBoxPlotSeries* series() const { return m_series; }
    /// @brief The outliers: x is the category index, y the value.
    QScatterSeries* outlierSeries() const { return m_outliers; }

private:
    void updateAxisTitle();
    void showBoxToolTip(bool hovering, QBoxSet* set);

    QChart* m_chart{nullptr};
    QChartView* m_view{nullptr};
    QBoxPlotSeries* m_series{nullptr};
    QScatterSeries* m_outliers{nullptr};
    QBarCategoryAxis* m_axisX{nullptr};
    QValueAxis* m_axisY{nullptr};
    core::metrics::BoxPlotParams<double> m_params;
    std::vector<core::metrics::BoxPlotStats<double>> m_stats;
    QStringList m_categories;
    QString m_unit;
    QString m_axisTitle;
};

}  // namespace rimu::widgets
