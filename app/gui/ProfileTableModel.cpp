// SPDX-License-Identifier: Apache-2.0
#include "gui/ProfileTableModel.hpp"

#include <QBrush>
#include <QColor>
#include <QLocale>

namespace rimu::gui {

namespace {

using devices::MotorPart;
using devices::ProfileCommand;

bool parseNumber(const QVariant& value, double& out) {
    bool ok = false;
    if (value.typeId() == QMetaType::Double || value.typeId() == QMetaType::Int) {
        out = value.toDouble(&ok);
        return ok;
    }
    const QString text = value.toString().trimmed();
    out = QLocale().toDouble(text, &ok);
    if (!ok) {
        out = QLocale::c().toDouble(text, &ok);
    }
    return ok;
}

QString number(double v) { return QLocale().toString(v, 'g', 10); }

}  // namespace

ProfileTableModel::ProfileTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void ProfileTableModel::setProfile(const devices::MotionProfile& profile) {
    beginResetModel();
    m_profile = profile;
    endResetModel();
    changed();
}

const std::vector<devices::ProfileIssue>& ProfileTableModel::validate() {
    m_issues = devices::validateProfile(m_profile);
    if (rowCount() > 0) {
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
    }
    emit validated(m_issues);
    return m_issues;
}

void ProfileTableModel::changed() {
    validate();
    emit profileChanged();
}

QString ProfileTableModel::rowMessage(int row) const {
    QStringList lines;
    for (const devices::ProfileIssue& issue : m_issues) {
        if (issue.commandIndex != row) {
            continue;
        }
        const QString motor = devices::motorName(issue.motor);
        const QString severity = issue.severity == devices::IssueSeverity::Error ? tr("error") : tr("warning");
        lines << (motor.isEmpty() ? QStringLiteral("%1: %2").arg(severity, issue.message)
                                  : QStringLiteral("%1 (%2): %3").arg(severity, motor, issue.message));
    }
    return lines.join(QLatin1Char('\n'));
}

void ProfileTableModel::insertCommand(int row, bool wait) {
    const int at = row < 0 || row >= rowCount() ? rowCount() : row + 1;
    beginInsertRows(QModelIndex(), at, at);
    const ProfileCommand c = wait ? ProfileCommand::wait(1000.0) : ProfileCommand::move(MotorPart(), MotorPart());
    m_profile.commands.insert(m_profile.commands.begin() + at, c);
    endInsertRows();
    changed();
}

int ProfileTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_profile.commands.size());
}

int ProfileTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant ProfileTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) {
        return {};
    }
    const ProfileCommand& c = m_profile.commands[static_cast<size_t>(index.row())];
    const bool wait = c.kind == ProfileCommand::Kind::Wait;
    if (role == Qt::BackgroundRole || role == Qt::ToolTipRole) {
        bool error = false;
        bool warning = false;
        for (const devices::ProfileIssue& issue : m_issues) {
            if (issue.commandIndex == index.row()) {
                (issue.severity == devices::IssueSeverity::Error ? error : warning) = true;
            }
        }
        if (role == Qt::ToolTipRole) {
            const QString m = rowMessage(index.row());
            return m.isEmpty() ? QVariant() : QVariant(m);
        }
        if (error) {
            return QBrush(QColor(255, 120, 120, 90));
        }
        if (warning) {
            return QBrush(QColor(255, 210, 80, 80));
        }
        return {};
    }
    // Numbers are edited as text (a line edit), so that any precision can be typed: a spin box would round 10.0125.
    if (role != Qt::DisplayRole && role != Qt::EditRole) {
        return {};
    }
    auto part = [&](const MotorPart& p, int which) -> QVariant {
        if (wait) {
            return {};
        }
        const bool hold = p.kind == MotorPart::Kind::Wait;
        switch (which) {
            case 0:
                return hold ? QVariant() : QVariant(number(p.angleDeg));
            case 1:
                return hold ? QVariant() : QVariant(number(p.speedDps));
            default:
                return hold ? QVariant(number(p.waitMs)) : QVariant();
        }
    };
    switch (index.column()) {
        case Kind:
            return wait ? tr("Wait") : tr("Move");
        case BaseAngle:
            return part(c.base, 0);
        case BaseSpeed:
            return part(c.base, 1);
        case BaseHold:
            return part(c.base, 2);
        case TopAngle:
            return part(c.top, 0);
        case TopSpeed:
            return part(c.top, 1);
        case TopHold:
            return part(c.top, 2);
        case WaitMs:
            return wait ? QVariant(number(c.waitMs)) : QVariant();
        case Message:
            return rowMessage(index.row());
        default:
            return {};
    }
}

QVariant ProfileTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (role != Qt::DisplayRole) {
        return {};
    }
    if (orientation == Qt::Vertical) {
        return section;  // 0-based: the command index of the file and of the jig
    }
    switch (section) {
        case Kind:
            return tr("Command");
        case BaseAngle:
            return tr("Base °");
        case BaseSpeed:
            return tr("Base °/s");
        case BaseHold:
            return tr("Base hold ms");
        case TopAngle:
            return tr("Top °");
        case TopSpeed:
            return tr("Top °/s");
        case TopHold:
            return tr("Top hold ms");
        case WaitMs:
            return tr("Wait ms");
        case Message:
            return tr("Validation");
        default:
            return {};
    }
}

bool ProfileTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || role != Qt::EditRole || index.row() >= rowCount()) {
        return false;
    }
    ProfileCommand& c = m_profile.commands[static_cast<size_t>(index.row())];
    if (index.column() == Kind) {
        const QString t = value.toString().trimmed().toLower();
        if (t == QLatin1String("wait") || t == tr("Wait").toLower()) {
            if (c.kind != ProfileCommand::Kind::Wait) {
                c = ProfileCommand::wait(1000.0, c.sourceLine);
            }
        } else if (t == QLatin1String("move") || t == tr("Move").toLower()) {
            if (c.kind != ProfileCommand::Kind::Move) {
                c = ProfileCommand::move(MotorPart(), MotorPart(), c.sourceLine);
            }
        } else {
            return false;
        }
    } else if (index.column() == Message) {
        return false;
    } else {
        double v = 0.0;
        if (!parseNumber(value, v)) {
            return false;
        }
        const int col = index.column();
        if (col == WaitMs) {
            if (c.kind != ProfileCommand::Kind::Wait) {
                c = ProfileCommand::wait(v, c.sourceLine);
            } else {
                c.waitMs = v;
            }
        } else {
            if (c.kind != ProfileCommand::Kind::Move) {
                c = ProfileCommand::move(MotorPart(), MotorPart(), c.sourceLine);
            }
            MotorPart& p = col <= BaseHold ? c.base : c.top;
            const int which = (col - BaseAngle) % 3;  // 0 angle, 1 speed, 2 hold
            if (which == 2) {
                p = MotorPart::wait(v);
            } else {
                if (p.kind != MotorPart::Kind::Move) {
                    p = MotorPart();
                }
                (which == 0 ? p.angleDeg : p.speedDps) = v;
            }
        }
    }
    emit dataChanged(this->index(index.row(), 0), this->index(index.row(), ColumnCount - 1));
    changed();
    return true;
}

Qt::ItemFlags ProfileTableModel::flags(const QModelIndex& index) const {
    if (!index.isValid()) {
        return Qt::NoItemFlags;
    }
    Qt::ItemFlags f = Qt::ItemIsSelectable | Qt::ItemIsEnabled;
    if (index.column() != Message) {
        f |= Qt::ItemIsEditable;
    }
    return f;
}

bool ProfileTableModel::removeRows(int row, int count, const QModelIndex& parent) {
    if (parent.isValid() || row < 0 || count <= 0 || row + count > rowCount()) {
        return false;
    }
    beginRemoveRows(QModelIndex(), row, row + count - 1);
    m_profile.commands.erase(m_profile.commands.begin() + row, m_profile.commands.begin() + row + count);
    endRemoveRows();
    changed();
    return true;
}

}  // namespace rimu::gui
