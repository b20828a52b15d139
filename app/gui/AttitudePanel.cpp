// SPDX-License-Identifier: Apache-2.0
#include "gui/AttitudePanel.hpp"

#include "widgets/attitude/AttitudeView.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QQuaternion>
#include <QVBoxLayout>

namespace rimu::gui {

namespace {

QQuaternion toQt(const engine::Quat& q) {
    return QQuaternion(static_cast<float>(q.w), static_cast<float>(q.x), static_cast<float>(q.y),
                       static_cast<float>(q.z));
}

}  // namespace

AttitudePanel::AttitudePanel(bool prefer3D, QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* bar = new QHBoxLayout;
    m_filter = new QComboBox(this);
    m_filter->setObjectName(QStringLiteral("attitudeFilter"));
    m_filter->setToolTip(tr("Filter whose estimate the board shows"));
    m_ghost = new QCheckBox(tr("Reference ghost"), this);
    m_ghost->setChecked(true);
    auto* reset = new QPushButton(tr("Reset view"), this);
    bar->addWidget(new QLabel(tr("Filter:"), this));
    bar->addWidget(m_filter, 1);
    layout->addLayout(bar);
    auto* bar2 = new QHBoxLayout;
    bar2->addWidget(m_ghost);
    bar2->addWidget(reset);
    bar2->addStretch(1);
    layout->addLayout(bar2);
    m_view = widgets::createAttitudeView(this, prefer3D);
    layout->addWidget(m_view->widget(), 1);
    m_angles = new QLabel(this);
    m_angles->setObjectName(QStringLiteral("attitudeAngles"));
    layout->addWidget(m_angles);
    connect(m_ghost, &QCheckBox::toggled, this, [this](bool on) { m_view->setReferenceVisible(on); });
    connect(reset, &QPushButton::clicked, this, [this] { m_view->resetView(); });
}

AttitudePanel::~AttitudePanel() = default;

void AttitudePanel::setFilterNames(const std::vector<std::string>& names) {
    const QString previous = m_filter->currentText();
    m_filter->clear();
    for (const std::string& n : names) {
        m_filter->addItem(QString::fromStdString(n));
    }
    // The most accurate of our own filters by default (the registry lists it first after the dissertation's five).
    if (!selectFilter(previous) && !selectFilter(QStringLiteral("vqf"))) {
        m_filter->setCurrentIndex(0);
    }
}

bool AttitudePanel::selectFilter(const QString& name) {
    const int i = m_filter->findText(name);
    if (i < 0) {
        return false;
    }
    m_filter->setCurrentIndex(i);
    return true;
}

QString AttitudePanel::selectedFilter() const { return m_filter->currentText(); }

void AttitudePanel::showFrames(const std::vector<FusionFrame>& frames) {
    if (frames.empty()) {
        return;
    }
    const FusionFrame& f = frames.back();
    const int i = m_filter->currentIndex();
    if (i < 0 || static_cast<size_t>(i) >= f.relative.size()) {
        return;
    }
    m_view->setEstimate(toQt(f.relative[static_cast<size_t>(i)]));
    if (f.hasReference) {
        m_view->setReference(toQt(f.reference));
    }
    const engine::Vec3& e = f.eulerDeg[static_cast<size_t>(i)];
    m_angles->setText(tr("yaw %1°  roll %2°  pitch %3°").arg(e.x, 0, 'f', 1).arg(e.y, 0, 'f', 1).arg(e.z, 0, 'f', 1));
}

bool AttitudePanel::is3D() const { return m_view->is3D(); }

}  // namespace rimu::gui
