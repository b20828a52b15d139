// SPDX-License-Identifier: Apache-2.0
#include "gui/ResultsModel.hpp"

#include <QFont>
#include <QLocale>

namespace rimu::gui {

ResultsModel::ResultsModel(QObject* parent) : QAbstractTableModel(parent) {}

void ResultsModel::setResults(std::vector<engine::FilterEvaluation> results) {
    beginResetModel();
    m_results = std::move(results);
    endResetModel();
}

int ResultsModel::bestRow() const {
    int best = -1;
    for (size_t i = 0; i < m_results.size(); ++i) {
        if (best < 0 || m_results[i].metrics.meanKte < m_results[static_cast<size_t>(best)].metrics.meanKte) {
            best = static_cast<int>(i);
        }
    }
    return best;
}

int ResultsModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_results.size());
}

int ResultsModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant ResultsModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) {
        return {};
    }
    const engine::FilterEvaluation& r = m_results[static_cast<size_t>(index.row())];
    if (role == Qt::FontRole && index.row() == bestRow()) {
        QFont f;
        f.setBold(true);
        return f;
    }
    if (role == Qt::TextAlignmentRole && index.column() != Filter) {
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    }
    if (role != Qt::DisplayRole && role != Qt::EditRole) {
        return {};
    }
    const auto& m = r.metrics;
    auto num = [role](double v) -> QVariant {
        return role == Qt::EditRole ? QVariant(v) : QVariant(QLocale().toString(v, 'f', 3));
    };
    switch (index.column()) {
        case Filter:
            return QString::fromStdString(r.filter);
        case KteYaw:
            return num(m.kte.x);
        case KteRoll:
            return num(m.kte.y);
        case KtePitch:
            return num(m.kte.z);
        case KteMean:
            return num(m.meanKte);
        case RmseYaw:
            return num(m.rmse.x);
        case RmseRoll:
            return num(m.rmse.y);
        case RmsePitch:
            return num(m.rmse.z);
        case RmseMean:
            return num(m.meanRmse);
        case Lag:
            return r.lagApplied ? QVariant(r.lag) : QVariant(tr("%1 (not applied)").arg(r.lag));
        default:
            return {};
    }
}

QVariant ResultsModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (role != Qt::DisplayRole || orientation != Qt::Horizontal) {
        return {};
    }
    switch (section) {
        case Filter:
            return tr("Filter");
        case KteYaw:
            return tr("KTE yaw °");
        case KteRoll:
            return tr("KTE roll °");
        case KtePitch:
            return tr("KTE pitch °");
        case KteMean:
            return tr("KTE mean °");
        case RmseYaw:
            return tr("RMSE yaw °");
        case RmseRoll:
            return tr("RMSE roll °");
        case RmsePitch:
            return tr("RMSE pitch °");
        case RmseMean:
            return tr("RMSE mean °");
        case Lag:
            return tr("Lag (samples)");
        default:
            return {};
    }
}

}  // namespace rimu::gui
