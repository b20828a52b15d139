// SPDX-License-Identifier: Apache-2.0
#include "widgets/charts/ErrorBoxPlot.hpp"

#include <QBarCategoryAxis>
#include <QBoxPlotSeries>
#include <QBoxSet>
#include <QChart>
#include <QChartView>
#include <QCursor>
#include <QScatterSeries>
#include <QToolTip>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rimu::widgets {

ErrorBoxPlot::ErrorBoxPlot(QWidget* parent)
    : QWidget(parent),
      m_chart(new QChart()),
      m_series(new QBoxPlotSeries()),
      m_outliers(new QScatterSeries()),
      m_axisX(new QBarCategoryAxis()),
      m_axisY(new QValueAxis()) {
    m_chart->setAnimationOptions(QChart::NoAnimation);
    m_chart->legend()->hide();
    m_series->setName(tr("Errors"));
    m_series->setBrush(QColor(120, 170, 230));
    m_series->setPen(QPen(QColor(20, 60, 120), 1.2));
    m_outliers->setName(tr("Outliers"));
    m_outliers->setMarkerShape(QScatterSeries::MarkerShapeCircle);
    m_outliers->setMarkerSize(7.0);
    m_outliers->setColor(Qt::transparent);
    m_outliers->setBorderColor(QColor(210, 30, 30));
    m_chart->addSeries(m_series);
    m_chart->addSeries(m_outliers);
    m_chart->addAxis(m_axisX, Qt::AlignBottom);
    m_chart->addAxis(m_axisY, Qt::AlignLeft);
    m_series->attachAxis(m_axisX);
    m_series->attachAxis(m_axisY);
    m_outliers->attachAxis(m_axisX);
    m_outliers->attachAxis(m_axisY);

    m_view = new QChartView(m_chart, this);
    m_view->setRenderHint(QPainter::Antialiasing);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_view);

    connect(m_series, &QBoxPlotSeries::hovered, this, &ErrorBoxPlot::showBoxToolTip);
    updateAxisTitle();
}

ErrorBoxPlot::~ErrorBoxPlot() = default;

void ErrorBoxPlot::clear() {
    m_series->clear();
    m_outliers->clear();
    m_axisX->clear();
    m_stats.clear();
    m_categories.clear();
}

void ErrorBoxPlot::setData(const QStringList& categories, const std::vector<std::vector<double>>& values,
                           const QString& unit) {
    clear();
    m_categories = categories;
    m_unit = unit;
    updateAxisTitle();

    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    QStringList axisLabels;
    std::vector<double> scratch;
    for (qsizetype i = 0; i < categories.size(); ++i) {
        static const std::vector<double> kNone;
        const std::vector<double>& v =
            static_cast<std::size_t>(i) < values.size() ? values[static_cast<std::size_t>(i)] : kNone;
        scratch.resize(v.size());
        const auto n = static_cast<std::uint32_t>(std::min<std::size_t>(v.size(), UINT32_MAX));
        const core::metrics::BoxPlotStats<double> s =
            core::metrics::boxPlotStats(v.data(), n, scratch.data(), m_params);
        m_stats.push_back(s);

        // Qt Charts merges equal category names; keep one box per given category.
        QString label = categories[i];
        for (int k = 2; axisLabels.contains(label); ++k) {
            label = QStringLiteral("%1 (%2)").arg(categories[i]).arg(k);
        }
        if (s.count == 0) {
            label = tr("%1 (no data)").arg(label);
        }
        axisLabels.append(label);

        QBoxSet* set = nullptr;
        if (s.count == 0) {
            // A placeholder keeps the category's slot; nothing of it is drawn.
            set = new QBoxSet(0.0, 0.0, 0.0, 0.0, 0.0, label);
            // Transparent rather than NoPen/NoBrush, which Qt Charts replaces with the series' pen and brush.
            set->setPen(QPen(QColor(0, 0, 0, 0)));
            set->setBrush(QBrush(QColor(0, 0, 0, 0)));
        } else {
            set = new QBoxSet(s.lowerWhisker, s.q1, s.median, s.q3, s.upperWhisker, label);
            lo = std::min(lo, s.lowerWhisker);
            hi = std::max(hi, s.upperWhisker);
            for (std::uint32_t k = 0; k < s.count; ++k) {
                const double x = scratch[k];  // sorted, NaN-free
                if (x < s.lowerLimit || x > s.upperLimit) {
                    m_outliers->append(static_cast<double>(i), x);
                    lo = std::min(lo, x);
                    hi = std::max(hi, x);
                }
            }
        }
        m_series->append(set);
    }
    m_axisX->append(axisLabels);
    if (lo <= hi) {
        const double span = hi - lo;
        const double margin = span > 0.0 ? 0.06 * span : std::max(1e-6, 0.1 * std::abs(hi));
        m_axisY->setRange(lo - margin, hi + margin);
        m_axisY->applyNiceNumbers();
    } else {
        m_axisY->setRange(0.0, 1.0);
    }
}

void ErrorBoxPlot::setTitle(const QString& title) { m_chart->setTitle(title); }

void ErrorBoxPlot::setValueAxisTitle(const QString& title) {
    m_axisTitle = title;
    updateAxisTitle();
}

void ErrorBoxPlot::setBoxPlotParams(const core::metrics::BoxPlotParams<double>& params) { m_params = params; }

void ErrorBoxPlot::updateAxisTitle() {
    if (!m_axisTitle.isEmpty()) {
        m_axisY->setTitleText(m_axisTitle);
    } else {
        m_axisY->setTitleText(m_unit.isEmpty() ? tr("Error") : tr("Error (%1)").arg(m_unit));
    }
}

void ErrorBoxPlot::showBoxToolTip(bool hovering, QBoxSet* set) {
    if (!hovering || set == nullptr) {
        QToolTip::hideText();
        return;
    }
    const qsizetype index = m_series->boxSets().indexOf(set);
    if (index < 0 || static_cast<std::size_t>(index) >= m_stats.size()) {
        return;
    }
    const auto& s = m_stats[static_cast<std::size_t>(index)];
    const auto num = [](double x) { return QString::number(x, 'g', 4); };
    const QString text = tr("%1\nn = %2\nmedian %3 %9\nquartiles %4 … %5 %9\nwhiskers %6 … %7 %9\noutliers %8")
                             .arg(set->label())
                             .arg(s.count)
                             .arg(num(s.median), num(s.q1), num(s.q3), num(s.lowerWhisker), num(s.upperWhisker))
                             .arg(s.lowOutliers + s.highOutliers)
                             .arg(m_unit);
    QToolTip::showText(QCursor::pos(), text, this);
}

}  // namespace rimu::widgets
