// SPDX-License-Identifier: Apache-2.0
#include "widgets/plot/LivePlot.hpp"

#include <QContextMenuEvent>
#include <QEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QShortcut>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rimu::widgets {
namespace {

/// Okabe–Ito and Tableau colours: distinguishable for the common colour-vision deficiencies.
const QColor kPalette[] = {QColor(0, 114, 178),  QColor(213, 94, 0),   QColor(0, 158, 115),   QColor(204, 121, 167),
                           QColor(230, 159, 0),  QColor(86, 180, 233), QColor(140, 86, 75),   QColor(127, 127, 127),
                           QColor(188, 189, 34), QColor(23, 190, 207), QColor(148, 103, 189), QColor(0, 0, 0)};
constexpr int kPaletteSize = static_cast<int>(sizeof(kPalette) / sizeof(kPalette[0]));

/// Labels closer than this to the right edge of the axis rect flip to the left of the cursor line (px).
constexpr int kLabelFlipMargin = 180;

}  // namespace

namespace detail {

/// Rasterises the lines of all ColumnGraphs of a plot straight into one image over the axis rect, then draws that
/// image once: for 20 dense channels this is several times cheaper than QPainter line by line (see
/// benchmarks/widgets). Lives on a layer above "main", so the graphs have handed in their lines when it draws.
class ColumnRaster : public QCPLayerable {
public:
    explicit ColumnRaster(QCustomPlot* plot) : QCPLayerable(plot) {}

    /// Queues one graph's lines (widget pixels, opaque colour) for this replot.
    void add(QRgb color, const QVector<QLine>& lines) { m_sets.push_back({color, lines}); }

protected:
    void applyDefaultAntialiasingHint(QCPPainter*) const override {}

    void draw(QCPPainter* painter) override {
        if (m_sets.empty() || parentPlot() == nullptr) {
            return;
        }
        const QRect ar = parentPlot()->axisRect()->rect();
        if (ar.width() <= 0 || ar.height() <= 0) {
            m_sets.clear();
            return;
        }
        if (m_image.size() != ar.size()) {
            m_image = QImage(ar.size(), QImage::Format_ARGB32_Premultiplied);
        }
        m_image.fill(Qt::transparent);
        const int w = m_image.width();
        const int h = m_image.height();
        auto* bits = reinterpret_cast<QRgb*>(m_image.bits());
        const auto stride = static_cast<std::ptrdiff_t>(m_image.bytesPerLine() / 4);
        for (const Set& set : m_sets) {
            for (const QLine& l : set.lines) {
                drawLine(bits, stride, w, h, l.translated(-ar.topLeft()), set.color);
            }
        }
        m_sets.clear();
        painter->drawImage(ar.topLeft(), m_image);
    }

private:
    struct Set {
        QRgb color;
        QVector<QLine> lines;
    };

    static void drawLine(QRgb* bits, std::ptrdiff_t stride, int w, int h, const QLine& l, QRgb c) {
        if (l.x1() == l.x2()) {
            if (l.x1() < 0 || l.x1() >= w) {
                return;
            }
            const int y0 = std::max(0, std::min(l.y1(), l.y2()));
            const int y1 = std::min(h - 1, std::max(l.y1(), l.y2()));
            QRgb* p = bits + static_cast<std::ptrdiff_t>(y0) * stride + l.x1();
            for (int y = y0; y <= y1; ++y, p += stride) {
                *p = c;
            }
            return;
        }
        // A joining line between distant points: clip to the image (Liang–Barsky), then step along the longer axis.
        double x0 = l.x1();
        double y0 = l.y1();
        const double dx = l.x2() - x0;
        const double dy = l.y2() - y0;
        double tMin = 0.0;
        double tMax = 1.0;
        const auto clip = [&](double p, double q) {
            if (p == 0.0) {
                return q >= 0.0;
            }
            const double r = q / p;
            if (p < 0.0) {
                tMin = std::max(tMin, r);
            } else {
                tMax = std::min(tMax, r);
            }
            return tMin <= tMax;
        };
        if (!clip(-dx, x0) || !clip(dx, (w - 1) - x0) || !clip(-dy, y0) || !clip(dy, (h - 1) - y0)) {
            return;
        }
        const double xa = x0 + tMin * dx;
        const double ya = y0 + tMin * dy;
        const double xb = x0 + tMax * dx;
        const double yb = y0 + tMax * dy;
        const int steps = static_cast<int>(std::ceil(std::max(std::abs(xb - xa), std::abs(yb - ya))));
        for (int i = 0; i <= steps; ++i) {
            const double f = steps > 0 ? static_cast<double>(i) / steps : 0.0;
            const int x = static_cast<int>(xa + f * (xb - xa) + 0.5);
            const int y = static_cast<int>(ya + f * (yb - ya) + 0.5);
            if (x >= 0 && x < w && y >= 0 && y < h) {
                bits[static_cast<std::ptrdiff_t>(y) * stride + x] = c;
            }
        }
    }

    std::vector<Set> m_sets;
    QImage m_image;
};

}  // namespace detail

namespace {

using detail::ColumnRaster;

/// A graph that draws its (already decimated) line column by column: all points falling into one pixel column become
/// one vertical run from their lowest to their highest pixel, joined to the previous column; points further apart
/// are joined by a plain line. At 1 px aliased that is the same picture as the polyline through the points, with
/// half the segments and without QCustomPlot's own resampling. On screen the runs go to the plot's ColumnRaster;
/// for vector exports, scaled painters (HiDPI, scaled PNG), wide or translucent pens they are drawn with QPainter.
/// Antialiased graphs use QCustomPlot's own drawing. A NaN breaks the line.
class ColumnGraph : public QCPGraph {
public:
    ColumnGraph(QCPAxis* keyAxis, QCPAxis* valueAxis, ColumnRaster* raster)
        : QCPGraph(keyAxis, valueAxis), m_raster(raster) {}

protected:
    void draw(QCPPainter* painter) override {
        QCPAxis* kx = keyAxis();
        QCPAxis* vy = valueAxis();
        if (antialiased() || lineStyle() != lsLine || !scatterStyle().isNone() || kx == nullptr || vy == nullptr ||
            kx->orientation() != Qt::Horizontal || kx->scaleType() != QCPAxis::stLinear ||
            vy->scaleType() != QCPAxis::stLinear || kx->rangeReversed() || vy->rangeReversed() ||
            kx->range().size() <= 0.0 || vy->range().size() <= 0.0) {
            QCPGraph::draw(painter);
            return;
        }
        // QCPAxis::coordToPixel() for these plain linear axes, inlined: this loop runs for every point of every
        // channel in every frame.
        const QRect ar = kx->axisRect()->rect();
        const double xScale = ar.width() / kx->range().size();
        const double xOffset = ar.left() - kx->range().lower * xScale;
        const double yScale = ar.height() / vy->range().size();
        const double yOffset = ar.bottom() + vy->range().lower * yScale;
        // Far-off pixels only need to stay on the right side: clamp, then shift to positive so the cast floors.
        constexpr double kFar = 1.0e6;
        const auto column = [&](double key) {
            return static_cast<int>(std::clamp(xOffset + key * xScale, -kFar, kFar) + kFar) - static_cast<int>(kFar);
        };
        const auto row = [&](double value) {
            return static_cast<int>(std::clamp(yOffset - value * yScale, -kFar, kFar) + kFar + 0.5) -
                   static_cast<int>(kFar);
        };
        m_lines.clear();
        bool open = false;  // a column is being collected
        int colX = 0;
        int colMin = 0;
        int colMax = 0;
        int lastY = 0;
        const auto flush = [&] { m_lines.append(QLine(colX, colMin, colX, colMax)); };
        for (auto it = data()->constBegin(); it != data()->constEnd(); ++it) {
            if (!std::isfinite(it->value)) {
                if (open) {
                    flush();
                }
                open = false;
                continue;
            }
            const int x = column(it->key);
            const int y = row(it->value);
            if (!open) {
                open = true;
                colX = x;
                colMin = colMax = y;
            } else if (x == colX) {
                colMin = std::min(colMin, y);
                colMax = std::max(colMax, y);
            } else if (x == colX + 1) {
                flush();
                colX = x;
                // Start the new column at the previous point's height, so the two columns join.
                colMin = std::min(lastY, y);
                colMax = std::max(lastY, y);
            } else {
                flush();
                m_lines.append(QLine(colX, lastY, x, y));
                colX = x;
                colMin = colMax = y;
            }
            lastY = y;
        }
        if (open) {
            flush();
        }
        if (m_lines.isEmpty()) {
            return;
        }
        const QPen& p = pen();
        const bool direct = m_raster != nullptr && !painter->modes().testFlag(QCPPainter::pmVectorized) &&
                            painter->device() != nullptr && painter->device()->devicePixelRatioF() == 1.0 &&
                            painter->transform().type() <= QTransform::TxTranslate && p.style() == Qt::SolidLine &&
                            p.widthF() <= 1.0 && p.color().alpha() == 255;
        if (direct) {
            m_raster->add(qPremultiply(p.color().rgba()), m_lines);
            return;
        }
        painter->setAntialiasing(false);
        painter->setPen(p);
        painter->setBrush(Qt::NoBrush);
        painter->drawLines(m_lines.constData(), static_cast<int>(m_lines.size()));
    }

private:
    ColumnRaster* m_raster;
    QVector<QLine> m_lines;
};

}  // namespace

struct LivePlot::Channel {
    explicit Channel(qsizetype capacity) : series(capacity) {}
    QString name;
    QString unit;
    QColor color;
    DecimatedSeries series;
    QCPGraph* graph{nullptr};
    QCPItemText* label{nullptr};
    QCPItemTracer* tracer{nullptr};
    bool visible{true};
};

LivePlot::LivePlot(QWidget* parent) : QWidget(parent), m_plot(new QCustomPlot(this)), m_frameTimer(new QTimer(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);

    m_plot->setMouseTracking(true);
    m_plot->setContextMenuPolicy(Qt::CustomContextMenu);
    m_plot->setAutoAddPlottableToLegend(false);
    m_plot->xAxis->setLabel(tr("Time (s)"));
    m_plot->xAxis->setRange(0.0, m_timeSpan);
    m_plot->axisRect()->setRangeDrag(Qt::Horizontal | Qt::Vertical);
    m_plot->axisRect()->setRangeZoom(Qt::Horizontal | Qt::Vertical);

    // The legend sits in its own column right of the axis rect, so 20 channels never cover the data.
    m_plot->legend->setVisible(true);
    m_plot->axisRect()->insetLayout()->take(m_plot->legend);
    auto* side = new QCPLayoutGrid;
    m_plot->plotLayout()->addElement(0, 1, side);
    m_plot->plotLayout()->setColumnStretchFactor(1, 0.001);
    side->addElement(0, 0, m_plot->legend);
    side->addElement(1, 0, new QCPLayoutElement(m_plot));  // filler: keeps the legend at the top
    side->setMargins(QMargins(0, 8, 4, 0));
    m_plot->setToolTip(tr("Click a channel in the legend to hide or show it; pause (Space) to zoom and pan"));

    m_plot->addLayer(QStringLiteral("columns"), m_plot->layer(QStringLiteral("main")), QCustomPlot::limAbove);
    m_raster = new ColumnRaster(m_plot);
    m_raster->setLayer(QStringLiteral("columns"));

    m_cursorLine = new QCPItemStraightLine(m_plot);
    m_cursorLine->setPen(QPen(QColor(90, 90, 90), 1.0, Qt::DashLine));
    m_cursorLine->setVisible(false);
    m_cursorLine->setSelectable(false);
    m_cursorTimeLabel = new QCPItemText(m_plot);
    m_cursorTimeLabel->position->setTypeX(QCPItemPosition::ptPlotCoords);
    m_cursorTimeLabel->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    m_cursorTimeLabel->setPadding(QMargins(4, 2, 4, 2));
    m_cursorTimeLabel->setBrush(QBrush(QColor(255, 255, 255, 210)));
    m_cursorTimeLabel->setVisible(false);
    m_cursorTimeLabel->setSelectable(false);

    m_plot->installEventFilter(this);
    connect(m_plot, &QCustomPlot::mouseMove, this, &LivePlot::onPlotMouseMove);
    connect(m_plot, &QCustomPlot::legendClick, this, &LivePlot::onLegendClick);
    connect(m_plot, &QCustomPlot::mouseDoubleClick, this, [this](QMouseEvent*) { resetView(); });
    connect(m_plot, &QWidget::customContextMenuRequested, this, &LivePlot::showContextMenu);
    const auto viewChanged = [this](const QCPRange&) {
        if (!m_settingRange) {
            m_dirty = true;
        }
    };
    connect(m_plot->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, viewChanged);
    connect(m_plot->yAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, viewChanged);

    auto* pause = new QShortcut(QKeySequence(Qt::Key_Space), this);
    pause->setContext(Qt::WidgetWithChildrenShortcut);
    connect(pause, &QShortcut::activated, this, [this] { setPaused(!m_paused); });

    connect(m_frameTimer, &QTimer::timeout, this, &LivePlot::onFrameTimer);
    setMaxFrameRate(m_maxFps);
    m_frameTimer->start();
}

LivePlot::~LivePlot() = default;

int LivePlot::addChannel(const QString& name, const QString& unit, const QColor& color) {
    const int index = static_cast<int>(m_channels.size());
    auto ch = std::make_unique<Channel>(m_capacity);
    ch->name = name;
    ch->unit = unit;
    ch->color = color.isValid() ? color : kPalette[index % kPaletteSize];

    ch->graph = new ColumnGraph(m_plot->xAxis, m_plot->yAxis, m_raster);
    ch->graph->setPen(QPen(ch->color, 1.0));
    ch->graph->setAntialiased(m_antialiased);
    ch->graph->setName(unit.isEmpty() ? name : QStringLiteral("%1 [%2]").arg(name, unit));
    ch->graph->addToLegend();

    ch->tracer = new QCPItemTracer(m_plot);
    ch->tracer->setStyle(QCPItemTracer::tsCircle);
    ch->tracer->setSize(6.0);
    ch->tracer->setPen(QPen(ch->color));
    ch->tracer->setBrush(QBrush(ch->color));
    ch->tracer->setVisible(false);
    ch->tracer->setSelectable(false);

    ch->label = new QCPItemText(m_plot);
    ch->label->setColor(ch->color);
    ch->label->setPadding(QMargins(4, 1, 4, 1));
    ch->label->setBrush(QBrush(QColor(255, 255, 255, 210)));
    ch->label->setVisible(false);
    ch->label->setSelectable(false);

    m_channels.push_back(std::move(ch));
    fitLegend();
    updateValueAxisLabel();
    m_dirty = true;
    return index;
}

void LivePlot::fitLegend() {
    // A legend in a layout cell spreads its rows over the full height; cap it at its natural height.
    m_plot->legend->setMaximumSize(QWIDGETSIZE_MAX, std::max(1, m_plot->legend->minimumOuterSizeHint().height()));
}

void LivePlot::append(int channel, double t_s, double value) {
    if (channel < 0 || channel >= channelCount()) {
        return;
    }
    m_channels[static_cast<std::size_t>(channel)]->series.append(t_s, value);
    markDirtyFor(t_s);
}

void LivePlot::appendSamples(int channel, const double* t_s, const double* values, qsizetype n) {
    if (channel < 0 || channel >= channelCount() || n <= 0 || t_s == nullptr || values == nullptr) {
        return;
    }
    Channel& ch = *m_channels[static_cast<std::size_t>(channel)];
    ch.series.append(t_s, values, n);
    // The batch is in time order, so its first and last times bound what it can change.
    markDirtyFor(t_s[0]);
    markDirtyFor(t_s[n - 1]);
}

void LivePlot::markDirtyFor(double t_s) {
    if (!std::isfinite(t_s)) {
        return;
    }
    if (!m_haveData || t_s > m_latestT) {
        m_latestT = t_s;
    }
    m_haveData = true;
    // Paused, only data inside the frozen view need a new frame.
    if (!m_paused || m_plot->xAxis->range().contains(t_s)) {
        m_dirty = true;
    }
}

void LivePlot::setTimeSpan(double seconds) {
    if (!(seconds > 0.0) || !std::isfinite(seconds)) {
        return;
    }
    m_timeSpan = seconds;
    m_dirty = true;
}

void LivePlot::setPaused(bool paused) {
    if (paused == m_paused) {
        return;
    }
    m_paused = paused;
    m_plot->setInteractions(paused ? QCP::Interactions(QCP::iRangeDrag | QCP::iRangeZoom) : QCP::Interactions());
    m_dirty = true;
    Q_EMIT pausedChanged(paused);
}

void LivePlot::setChannelVisible(int channel, bool visible) {
    if (channel < 0 || channel >= channelCount()) {
        return;
    }
    Channel& ch = *m_channels[static_cast<std::size_t>(channel)];
    if (ch.visible == visible) {
        return;
    }
    ch.visible = visible;
    ch.graph->setVisible(visible);
    if (!visible) {
        ch.graph->data()->clear();
    }
    if (auto* item = m_plot->legend->itemWithPlottable(ch.graph)) {
        item->setTextColor(visible ? QColor(Qt::black) : QColor(160, 160, 160));
        QFont font = item->font();
        font.setStrikeOut(!visible);
        item->setFont(font);
    }
    updateValueAxisLabel();
    m_dirty = true;
    Q_EMIT channelVisibilityChanged(channel, visible);
}

bool LivePlot::isChannelVisible(int channel) const {
    return channel >= 0 && channel < channelCount() && m_channels[static_cast<std::size_t>(channel)]->visible;
}

int LivePlot::channelCount() const { return static_cast<int>(m_channels.size()); }

QString LivePlot::channelName(int channel) const {
    return channel >= 0 && channel < channelCount() ? m_channels[static_cast<std::size_t>(channel)]->name : QString();
}

QString LivePlot::channelUnit(int channel) const {
    return channel >= 0 && channel < channelCount() ? m_channels[static_cast<std::size_t>(channel)]->unit : QString();
}

QColor LivePlot::channelColor(int channel) const {
    return channel >= 0 && channel < channelCount() ? m_channels[static_cast<std::size_t>(channel)]->color : QColor();
}

const DecimatedSeries* LivePlot::series(int channel) const {
    return channel >= 0 && channel < channelCount() ? &m_channels[static_cast<std::size_t>(channel)]->series : nullptr;
}

QCPGraph* LivePlot::graph(int channel) const {
    return channel >= 0 && channel < channelCount() ? m_channels[static_cast<std::size_t>(channel)]->graph : nullptr;
}

void LivePlot::clear() {
    for (auto& ch : m_channels) {
        ch->series.clear();
        ch->graph->data()->clear();
    }
    m_haveData = false;
    m_latestT = 0.0;
    m_dirty = true;
}

void LivePlot::removeAllChannels() {
    for (auto& ch : m_channels) {
        m_plot->removeItem(ch->label);
        m_plot->removeItem(ch->tracer);
    }
    m_plot->clearGraphs();
    m_channels.clear();
    fitLegend();
    m_haveData = false;
    m_latestT = 0.0;
    updateValueAxisLabel();
    m_dirty = true;
}

void LivePlot::setHistoryCapacity(qsizetype samplesPerChannel) {
    m_capacity = std::max<qsizetype>(samplesPerChannel, 1);
    for (auto& ch : m_channels) {
        ch->series.setCapacity(m_capacity);
    }
    m_dirty = true;
}

void LivePlot::setMaxFrameRate(int fps) {
    m_maxFps = std::clamp(fps, 1, 120);
    // Round the period up so the rate never exceeds the limit.
    m_frameTimer->setInterval((1000 + m_maxFps - 1) / m_maxFps);
}

void LivePlot::setAntialiasedLines(bool on) {
    m_antialiased = on;
    for (auto& ch : m_channels) {
        ch->graph->setAntialiased(on);
    }
    m_dirty = true;
}

void LivePlot::setValueRange(double lower, double upper) {
    if (!(upper > lower) || !std::isfinite(lower) || !std::isfinite(upper)) {
        setAutoValueRange();
        return;
    }
    m_autoY = false;
    m_fixedYLower = lower;
    m_fixedYUpper = upper;
    m_dirty = true;
}

void LivePlot::setAutoValueRange() {
    m_autoY = true;
    m_dirty = true;
}

void LivePlot::setCursorTime(double t_s) {
    if (!std::isfinite(t_s)) {
        return;
    }
    m_cursorT = t_s;
    m_cursorVisible = true;
    updateCursorItems();
    m_dirty = true;
}

void LivePlot::setCursorVisible(bool visible) {
    m_cursorVisible = visible;
    updateCursorItems();
    m_dirty = true;
}

bool LivePlot::cursorValue(int channel, double& value) const {
    if (channel < 0 || channel >= channelCount()) {
        return false;
    }
    return m_channels[static_cast<std::size_t>(channel)]->series.valueAt(m_cursorT, value);
}

QString LivePlot::cursorText(int channel) const {
    if (channel < 0 || channel >= channelCount()) {
        return QString();
    }
    return labelText(*m_channels[static_cast<std::size_t>(channel)]);
}

QString LivePlot::labelText(const Channel& ch) const {
    double v = 0.0;
    const QString value = ch.series.valueAt(m_cursorT, v) ? QString::number(v, 'g', 6) : tr("n/a");
    return ch.unit.isEmpty() ? tr("%1: %2").arg(ch.name, value) : tr("%1: %2 %3").arg(ch.name, value, ch.unit);
}

bool LivePlot::historyRange(double& first, double& last) const {
    bool any = false;
    for (const auto& ch : m_channels) {
        double a = 0.0;
        double b = 0.0;
        if (ch->series.timeRange(a, b)) {
            first = any ? std::min(first, a) : a;
            last = any ? std::max(last, b) : b;
            any = true;
        }
    }
    return any;
}

void LivePlot::resetView() {
    if (m_paused) {
        double first = 0.0;
        double last = 0.0;
        if (historyRange(first, last)) {
            m_settingRange = true;
            m_plot->xAxis->setRange(first, last > first ? last : first + m_timeSpan);
            m_settingRange = false;
        }
        m_fitYOnce = true;
    }
    m_dirty = true;
}

void LivePlot::updateRunningRange(int cols) {
    // The window ends at the newest sample rounded up to a whole column, so columns stay fixed in time and the
    // decimation of the older ones is reused while the view scrolls (DecimatedSeries::decimateAligned()).
    const double upper = m_haveData ? m_latestT : m_timeSpan;
    m_runDt = m_timeSpan / cols;
    const auto k1 = static_cast<std::int64_t>(std::ceil(upper / m_runDt));
    m_runK0 = k1 - cols;
    m_settingRange = true;
    m_plot->xAxis->setRange(static_cast<double>(m_runK0) * m_runDt, static_cast<double>(k1) * m_runDt);
    m_settingRange = false;
}

int LivePlot::columns() const { return std::max(1, m_plot->axisRect()->width()); }

void LivePlot::onFrameTimer() {
    if (!m_dirty || !isVisible()) {
        return;
    }
    refresh(QCustomPlot::rpQueuedReplot);
}

void LivePlot::refreshNow() { refresh(QCustomPlot::rpImmediateRefresh); }

void LivePlot::layoutNow() {
    // What QCustomPlot::replot() does first (its updateLayout() is protected): the axis rect gets its final width.
    QCPLayoutGrid* layout = m_plot->plotLayout();
    layout->update(QCPLayoutElement::upPreparation);
    layout->update(QCPLayoutElement::upMargins);
    layout->update(QCPLayoutElement::upLayout);
}

void LivePlot::refresh(QCustomPlot::RefreshPriority priority) {
    m_dirty = false;
    // Decimate into as many columns as the axis rect has pixels. The value range found changes the tick labels and
    // so the axis rect's width; in the rare frame where it does, decimate once more.
    for (int pass = 0; pass < 2; ++pass) {
        layoutNow();
        const int cols = columns();
        if (!m_paused) {
            updateRunningRange(cols);
        }
        decimateVisible(cols);
        layoutNow();
        if (columns() == cols) {
            break;
        }
    }
    m_fitYOnce = false;
    updateCursorItems();
    m_plot->replot(priority);
    ++m_frames;
}

void LivePlot::decimateVisible(int cols) {
    const QCPRange xr = m_plot->xAxis->range();
    double yMin = std::numeric_limits<double>::infinity();
    double yMax = -std::numeric_limits<double>::infinity();
    for (auto& ch : m_channels) {
        if (!ch->visible) {
            continue;
        }
        if (m_paused) {
            ch->series.decimate(xr.lower, xr.upper, cols, m_tBuf, m_vBuf);
        } else {
            ch->series.decimateAligned(m_runDt, m_runK0, cols, m_tBuf, m_vBuf);
        }
        m_graphBuf.resize(m_tBuf.size());
        for (qsizetype i = 0; i < m_tBuf.size(); ++i) {
            m_graphBuf[i] = QCPGraphData(m_tBuf[i], m_vBuf[i]);
            // The two edge points lie outside the window; they must not stretch the value axis.
            if (m_tBuf[i] >= xr.lower && m_tBuf[i] <= xr.upper && std::isfinite(m_vBuf[i])) {
                yMin = std::min(yMin, m_vBuf[i]);
                yMax = std::max(yMax, m_vBuf[i]);
            }
        }
        ch->graph->data()->set(m_graphBuf, true);
    }

    m_settingRange = true;
    if (!m_paused || m_fitYOnce) {
        if (!m_autoY && !m_fitYOnce) {
            m_plot->yAxis->setRange(m_fixedYLower, m_fixedYUpper);
        } else if (yMin <= yMax) {
            const double span = yMax - yMin;
            const double margin = span > 0.0 ? 0.05 * span : std::max(1e-9, 0.05 * std::abs(yMax)) + 0.5;
            m_plot->yAxis->setRange(yMin - margin, yMax + margin);
        }
    }
    m_settingRange = false;
}

void LivePlot::updateCursorItems() {
    const bool show = m_cursorVisible;
    m_cursorLine->setVisible(show);
    m_cursorTimeLabel->setVisible(show);
    if (!show) {
        for (auto& ch : m_channels) {
            ch->label->setVisible(false);
            ch->tracer->setVisible(false);
        }
        return;
    }
    m_cursorLine->point1->setCoords(m_cursorT, 0.0);
    m_cursorLine->point2->setCoords(m_cursorT, 1.0);

    // Near the right edge the label column flips to the left of the line so it stays readable.
    const double px = m_plot->xAxis->coordToPixel(m_cursorT);
    const bool flip = px > m_plot->axisRect()->right() - kLabelFlipMargin;
    const Qt::Alignment align = Qt::AlignTop | (flip ? Qt::AlignRight : Qt::AlignLeft);
    m_cursorTimeLabel->setPositionAlignment(align);
    m_cursorTimeLabel->position->setCoords(m_cursorT, 0.0);
    m_cursorTimeLabel->setText(tr("t = %1 s").arg(QString::number(m_cursorT, 'f', 3)));

    QCPItemText* previous = m_cursorTimeLabel;
    for (auto& ch : m_channels) {
        double v = 0.0;
        const bool has = ch->visible && ch->series.valueAt(m_cursorT, v);
        ch->label->setVisible(ch->visible);
        ch->tracer->setVisible(has);
        if (!ch->visible) {
            continue;
        }
        if (has) {
            ch->tracer->position->setCoords(m_cursorT, v);
        }
        // Stack the labels: each hangs from the bottom corner of the previous visible one.
        ch->label->setPositionAlignment(align);
        ch->label->position->setParentAnchor(flip ? previous->bottomRight : previous->bottomLeft);
        ch->label->position->setCoords(0.0, 0.0);
        ch->label->setText(labelText(*ch));
        previous = ch->label;
    }
}

void LivePlot::updateValueAxisLabel() {
    QStringList units;
    for (const auto& ch : m_channels) {
        if (ch->visible && !ch->unit.isEmpty() && !units.contains(ch->unit)) {
            units.append(ch->unit);
        }
    }
    m_plot->yAxis->setLabel(units.join(QStringLiteral(", ")));
}

void LivePlot::onPlotMouseMove(QMouseEvent* event) {
    if (!m_plot->axisRect()->rect().contains(event->position().toPoint())) {
        return;
    }
    const double t = m_plot->xAxis->pixelToCoord(event->position().x());
    m_cursorT = t;
    m_cursorVisible = true;
    updateCursorItems();
    // A cursor move alone needs no new decimation, just a repaint of the items.
    m_plot->replot(QCustomPlot::rpQueuedReplot);
    Q_EMIT cursorMoved(t);
}

void LivePlot::onLegendClick(QCPLegend*, QCPAbstractLegendItem* item, QMouseEvent*) {
    auto* plItem = qobject_cast<QCPPlottableLegendItem*>(item);
    if (plItem == nullptr) {
        return;
    }
    for (int i = 0; i < channelCount(); ++i) {
        if (m_channels[static_cast<std::size_t>(i)]->graph == plItem->plottable()) {
            setChannelVisible(i, !isChannelVisible(i));
            break;
        }
    }
}

void LivePlot::showContextMenu(const QPoint& pos) {
    QMenu menu(this);
    QAction* pause = menu.addAction(tr("Pause"));
    pause->setCheckable(true);
    pause->setChecked(m_paused);
    pause->setShortcut(QKeySequence(Qt::Key_Space));
    connect(pause, &QAction::toggled, this, &LivePlot::setPaused);
    menu.addAction(tr("Reset view"), this, &LivePlot::resetView);
    QAction* cursor = menu.addAction(tr("Show cursor"));
    cursor->setCheckable(true);
    cursor->setChecked(m_cursorVisible);
    connect(cursor, &QAction::toggled, this, &LivePlot::setCursorVisible);
    QMenu* channels = menu.addMenu(tr("Channels"));
    channels->setEnabled(!m_channels.empty());
    for (int i = 0; i < channelCount(); ++i) {
        QAction* a = channels->addAction(m_channels[static_cast<std::size_t>(i)]->graph->name());
        a->setCheckable(true);
        a->setChecked(isChannelVisible(i));
        connect(a, &QAction::toggled, this, [this, i](bool on) { setChannelVisible(i, on); });
    }
    channels->addSeparator();
    channels->addAction(tr("Show all"), this, [this] {
        for (int i = 0; i < channelCount(); ++i) {
            setChannelVisible(i, true);
        }
    });
    menu.exec(m_plot->mapToGlobal(pos));
}

bool LivePlot::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_plot && event->type() == QEvent::Resize) {
        // More or fewer pixel columns: the decimation must be redone.
        m_dirty = true;
    }
    return QWidget::eventFilter(watched, event);
}

}  // namespace rimu::widgets
