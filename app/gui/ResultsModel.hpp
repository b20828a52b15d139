// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file ResultsModel.hpp
/// The results table of one session in the dissertation's layout: one row per filter, KTE and RMSE per axis (yaw,
/// roll, pitch) and their means in degrees, and the lag found.

#include "engine/eval/JigEvaluation.hpp"

#include <QAbstractTableModel>

#include <vector>

namespace rimu::gui {

/// @brief Table model of the scores of the filters on one recording.
class ResultsModel : public QAbstractTableModel {
    Q_OBJECT
public:
    /// The columns.
    enum Column {
        Filter,
        KteYaw,
        KteRoll,
        KtePitch,
        KteMean,
        RmseYaw,
        RmseRoll,
        RmsePitch,
        RmseMean,
        Lag,
        ColumnCount
    };

    explicit ResultsModel(QObject* parent = nullptr);

    /// @brief Replaces the results.
    void setResults(std::vector<engine::FilterEvaluation> results);
    /// @brief The results.
    const std::vector<engine::FilterEvaluation>& results() const { return m_results; }
    /// @brief Index of the filter with the smallest mean KTE (−1 when empty).
    int bestRow() const;

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    std::vector<engine::FilterEvaluation> m_results;
};

}  // namespace rimu::gui
