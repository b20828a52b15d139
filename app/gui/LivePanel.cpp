// SPDX-License-Identifier: Apache-2.0
#include "gui/LivePanel.hpp"

#include "widgets/plot/LivePlot.hpp"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QSplitter>
#include <QTabWidget>
#include <QToolButton>
#include <QVBoxLayout>

namespace rimu::gui {

namespace {

const QColor kAxisColors[3] = {QColor(220, 50, 47), QColor(38, 160, 60), QColor(38, 110, 220)};
const QColor kAxisColorsLight[3] = {QColor(240, 140, 120), QColor(130, 200, 120), QColor(120, 170, 240)};

QColor filterColor(size_t i) { return QColor::fromHsv(static_cast<int>((i * 47) % 360), 200, 210); }

}  // namespace

LivePanel::LivePanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* bar = new QHBoxLayout;
    m_pause = new QToolButton(this);
    m_pause->setText(tr("Pause"));
    m_pause->setCheckable(true);
    m_pause->setToolTip(tr("Pause or resume the live plots (F8)"));
    m_pause->setShortcut(QKeySequence(Qt::Key_F8));
    m_pause->setObjectName(QStringLiteral("livePause"));
    connect(m_pause, &QToolButton::toggled, this, &LivePanel::setPaused);
    auto* clearButton = new QToolButton(this);
    clearButton->setText(tr("Clear"));
    connect(clearButton, &QToolButton::clicked, this, &LivePanel::clear);
    m_span = new QDoubleSpinBox(this);
    m_span->setRange(1.0, 3600.0);
    m_span->setValue(10.0);
    m_span->setSuffix(tr(" s"));
    m_span->setToolTip(tr("Visible time span"));
    connect(m_span, &QDoubleSpinBox::valueChanged, this, &LivePanel::setTimeSpan);
    m_cursor = new QLabel(this);
    bar->addWidget(m_pause);
    bar->addWidget(clearButton);
    bar->addWidget(new QLabel(tr("Span:"), this));
    bar->addWidget(m_span);
    bar->addStretch(1);
    bar->addWidget(m_cursor);
    layout->addLayout(bar);

    m_tabs = new QTabWidget(this);
    layout->addWidget(m_tabs, 1);
    makePlot(Plot::Gyro, tr("Gyroscopes"));
    makePlot(Plot::Acc, tr("Accelerometers"));
    makePlot(Plot::Mag, tr("Magnetometers"));
    makePlot(Plot::Temperature, tr("Temperature"));
    makePlot(Plot::Euler, tr("Euler angles"));
    makePlot(Plot::Errors, tr("Errors"));

    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        const QString ax = QString::fromLatin1(axes[a]);
        m_gyro.push_back({addChannel(Plot::Gyro, tr("LSM6DS33 gyro %1").arg(ax), tr("°/s"), kAxisColors[a]), {}, {}});
        m_acc.push_back({addChannel(Plot::Acc, tr("LSM6DS33 acc %1").arg(ax), tr("g"), kAxisColors[a]), {}, {}});
        m_mag.push_back(
            {addChannel(Plot::Mag, tr("LIS3MDL mag %1").arg(ax), tr("raw·40/32768"), kAxisColors[a]), {}, {}});
    }
    for (int a = 0; a < 3; ++a) {
        const QString ax = QString::fromLatin1(axes[a]);
        m_gyro.push_back(
            {addChannel(Plot::Gyro, tr("BNO055 gyro %1").arg(ax), tr("°/s"), kAxisColorsLight[a]), {}, {}});
        m_acc.push_back({addChannel(Plot::Acc, tr("BNO055 acc %1").arg(ax), tr("g"), kAxisColorsLight[a]), {}, {}});
        m_mag.push_back(
            {addChannel(Plot::Mag, tr("BNO055 mag %1").arg(ax), tr("raw/409.6"), kAxisColorsLight[a]), {}, {}});
    }
    m_temp.push_back({addChannel(Plot::Temperature, tr("LSM6DS33 temperature"), tr("°C"), kAxisColors[0]), {}, {}});
}

widgets::LivePlot* LivePanel::makePlot(Plot which, const QString& title) {
    const auto i = static_cast<size_t>(which);
    auto* splitter = new QSplitter(Qt::Horizontal, m_tabs);
    auto* plot = new widgets::LivePlot(splitter);
    plot->setTimeSpan(10.0);
    plot->setHistoryCapacity(3600 * 1000);
    auto* list = new QListWidget(splitter);
    list->setToolTip(tr("Channels shown in the plot"));
    list->setMaximumWidth(220);
    splitter->addWidget(plot);
    splitter->addWidget(list);
    splitter->setStretchFactor(0, 1);
    connect(list, &QListWidget::itemChanged, this, [plot, list](QListWidgetItem* item) {
        plot->setChannelVisible(list->row(item), item->checkState() == Qt::Checked);
    });
    connect(plot, &widgets::LivePlot::cursorMoved, this,
            [this](double t) { m_cursor->setText(tr("cursor at %1 s").arg(t, 0, 'f', 3)); });
    m_plots[i] = plot;
    m_lists[i] = list;
    m_tabs->addTab(splitter, title);
    return plot;
}

int LivePanel::addChannel(Plot which, const QString& name, const QString& unit, const QColor& color) {
    const auto i = static_cast<size_t>(which);
    const int channel = m_plots[i]->addChannel(name, unit, color);
    auto* item = new QListWidgetItem(QStringLiteral("%1 [%2]").arg(name, unit));
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Checked);
    item->setForeground(color);
    const QSignalBlocker block(m_lists[i]);
    m_lists[i]->addItem(item);
    return channel;
}

void LivePanel::setFilterNames(const std::vector<std::string>& names) {
    for (Plot p : {Plot::Euler, Plot::Errors}) {
        const auto i = static_cast<size_t>(p);
        // LivePlot has no channel removal: a new plot replaces the old one.
        auto* splitter = static_cast<QSplitter*>(m_tabs->widget(static_cast<int>(i)));
        auto* fresh = new widgets::LivePlot;
        fresh->setTimeSpan(m_span->value());
        fresh->setHistoryCapacity(3600 * 1000);
        connect(fresh, &widgets::LivePlot::cursorMoved, this,
                [this](double t) { m_cursor->setText(tr("cursor at %1 s").arg(t, 0, 'f', 3)); });
        QWidget* old = splitter->replaceWidget(0, fresh);
        delete old;
        m_plots[i] = fresh;
        QListWidget* list = m_lists[i];
        disconnect(list, &QListWidget::itemChanged, nullptr, nullptr);
        list->clear();
        connect(list, &QListWidget::itemChanged, this, [fresh, list](QListWidgetItem* item) {
            fresh->setChannelVisible(list->row(item), item->checkState() == Qt::Checked);
        });
    }
    m_euler.clear();
    m_errors.clear();
    m_filterCount = names.size();
    static const char* const axes[3] = {QT_TR_NOOP("yaw"), QT_TR_NOOP("roll"), QT_TR_NOOP("pitch")};
    for (int a = 0; a < 3; ++a) {
        m_euler.push_back(
            {addChannel(Plot::Euler, tr("jig reference %1").arg(tr(axes[a])), tr("°"), QColor(90, 90, 90)), {}, {}});
    }
    for (size_t f = 0; f < names.size(); ++f) {
        const QString n = QString::fromStdString(names[f]);
        for (int a = 0; a < 3; ++a) {
            QColor c = filterColor(f);
            c = a == 0 ? c : (a == 1 ? c.darker(140) : c.lighter(130));
            m_euler.push_back(
                {addChannel(Plot::Euler, QStringLiteral("%1 %2").arg(n, tr(axes[a])), tr("°"), c), {}, {}});
            m_errors.push_back({addChannel(Plot::Errors, tr("%1 error %2").arg(n, tr(axes[a])), tr("°"), c), {}, {}});
        }
    }
}

void LivePanel::flush(Plot which, std::vector<Channel>& channels) {
    widgets::LivePlot* plot = m_plots[static_cast<size_t>(which)];
    for (Channel& c : channels) {
        if (!c.t.empty()) {
            plot->appendSamples(c.index, c.t.data(), c.v.data(), static_cast<qsizetype>(c.t.size()));
            m_points += c.t.size();
        }
        c.t.clear();
        c.v.clear();
    }
}

void LivePanel::appendSamples(const std::vector<PhysicalSample>& samples) {
    if (m_paused || samples.empty()) {
        return;
    }
    auto put = [](std::vector<Channel>& ch, size_t first, double t, const engine::Vec3& v) {
        for (uint8_t a = 0; a < 3; ++a) {
            ch[first + a].t.push_back(t);
            ch[first + a].v.push_back(v[a]);
        }
    };
    for (const PhysicalSample& s : samples) {
        if (s.hasLsm) {
            put(m_gyro, 0, s.t, s.lsmGyrDps);
            put(m_acc, 0, s.t, s.lsmAccG);
        }
        if (s.hasLis) {
            put(m_mag, 0, s.t, s.lisMag);
        }
        if (s.hasBno) {
            put(m_gyro, 3, s.t, s.bnoGyrDps);
            put(m_acc, 3, s.t, s.bnoAccG);
            put(m_mag, 3, s.t, s.bnoMag);
        }
        if (s.hasTemp) {
            m_temp[0].t.push_back(s.t);
            m_temp[0].v.push_back(s.temperatureC);
        }
    }
    flush(Plot::Gyro, m_gyro);
    flush(Plot::Acc, m_acc);
    flush(Plot::Mag, m_mag);
    flush(Plot::Temperature, m_temp);
    m_samples += samples.size();
}

void LivePanel::appendFusion(const std::vector<FusionFrame>& frames) {
    if (m_paused || frames.empty() || m_euler.empty()) {
        return;
    }
    for (const FusionFrame& f : frames) {
        if (f.hasReference) {
            for (uint8_t a = 0; a < 3; ++a) {
                m_euler[a].t.push_back(f.t);
                m_euler[a].v.push_back(f.referenceDeg[a]);
            }
        }
        const size_t n = std::min(f.eulerDeg.size(), m_filterCount);
        for (size_t k = 0; k < n; ++k) {
            for (uint8_t a = 0; a < 3; ++a) {
                Channel& e = m_euler[3 + 3 * k + a];
                e.t.push_back(f.t);
                e.v.push_back(f.eulerDeg[k][a]);
                if (f.hasReference) {
                    Channel& r = m_errors[3 * k + a];
                    r.t.push_back(f.t);
                    r.v.push_back(f.errorDeg[k][a]);
                }
            }
        }
    }
    flush(Plot::Euler, m_euler);
    flush(Plot::Errors, m_errors);
    m_frames += frames.size();
}

void LivePanel::clear() {
    for (widgets::LivePlot* p : m_plots) {
        p->clear();
    }
}

void LivePanel::setPaused(bool paused) {
    if (paused == m_paused) {
        return;
    }
    m_paused = paused;
    for (widgets::LivePlot* p : m_plots) {
        p->setPaused(paused);
    }
    const QSignalBlocker block(m_pause);
    m_pause->setChecked(paused);
    m_pause->setText(paused ? tr("Resume") : tr("Pause"));
    emit pausedChanged(paused);
}

void LivePanel::setTimeSpan(double seconds) {
    for (widgets::LivePlot* p : m_plots) {
        p->setTimeSpan(seconds);
    }
}

}  // namespace rimu::gui
