// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file ProfileTableModel.hpp
/// The table view's model over one devices::MotionProfile: one row per command, editable cells for the kind, the
/// base and top moves (angle °, speed °/s), the per-motor holds (ms) and the wait of both motors (ms), and a message
/// column with core's validation reasons at the offending row (colour and tooltip too).

#include "devices/profile/MotionProfile.hpp"

#include <QAbstractTableModel>

#include <vector>

namespace rimu::gui {

/// @brief Table model of a motion profile.
class ProfileTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    /// The columns.
    enum Column {
        Kind,       ///< "Move" or "Wait"
        BaseAngle,  ///< base relative angle, ° (sign = direction)
        BaseSpeed,  ///< base speed magnitude, °/s
        BaseHold,   ///< base alone holds, ms (a per-motor wait)
        TopAngle,   ///< top relative angle, °
        TopSpeed,   ///< top speed magnitude, °/s
        TopHold,    ///< top alone holds, ms
        WaitMs,     ///< both motors wait, ms
        Message,    ///< validation messages of the row (read-only)
        ColumnCount
    };

    explicit ProfileTableModel(QObject* parent = nullptr);

    /// @brief Replaces the profile (and validates it).
    void setProfile(const devices::MotionProfile& profile);
    /// @brief The profile as edited.
    const devices::MotionProfile& profile() const { return m_profile; }
    /// @brief Validates the profile now (also done after every edit); returns the issues.
    const std::vector<devices::ProfileIssue>& validate();
    /// @brief The issues of the last validation.
    const std::vector<devices::ProfileIssue>& issues() const { return m_issues; }
    /// @brief The messages of row `row` joined by newlines (empty when the row has none).
    QString rowMessage(int row) const;
    /// @brief Appends a command (a move of both motors still, or a wait of 1000 ms) after `row` (−1: at the end).
    void insertCommand(int row, bool wait);

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool removeRows(int row, int count, const QModelIndex& parent = QModelIndex()) override;

signals:
    /// @brief The profile changed (edit, insert, remove, replace).
    void profileChanged();
    /// @brief A validation ran.
    void validated(const std::vector<rimu::devices::ProfileIssue>& issues);

private:
    void changed();

    devices::MotionProfile m_profile;
    std::vector<devices::ProfileIssue> m_issues;
};

}  // namespace rimu::gui
