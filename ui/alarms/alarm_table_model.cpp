#include "ui/alarms/alarm_table_model.h"

#include "ui/common/status_colors.h"

#include <QDateTime>
#include <QFont>

#include <cmath>

namespace deltapick::ui {

namespace {

/// "alarm" → Error, "warning" → Warning; info (or anything else) has no state colour.
bool severityColour(const QString &severity, Severity *out)
{
    if (severity == QLatin1String("alarm")) {
        *out = Severity::Error;
        return true;
    }
    if (severity == QLatin1String("warning")) {
        *out = Severity::Warning;
        return true;
    }
    return false;
}

} // namespace

AlarmTableModel::AlarmTableModel(QObject *parent)
    : QAbstractTableModel(parent)
{
}

void AlarmTableModel::setRows(QVector<AlarmRow> rows)
{
    beginResetModel();
    m_rows = std::move(rows);
    endResetModel();
}

int AlarmTableModel::rowCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : int(m_rows.size()); }

int AlarmTableModel::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

QString AlarmTableModel::timeText(double unixSeconds)
{
    if (!std::isfinite(unixSeconds))
        return {};
    return QDateTime::fromMSecsSinceEpoch(std::llround(unixSeconds * 1e3)).toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
}

QVariant AlarmTableModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= int(m_rows.size()))
        return {};
    const AlarmRow &row = m_rows[index.row()];
    const production::AlarmRecord &a = row.record;
    if (role == IdRole)
        return a.id;
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
        case Time: return timeText(a.time);
        case SeverityColumn: return a.severity;
        case Source: return a.source;
        case Message: return row.kept() ? a.message : tr("%1 (not kept)").arg(a.message);
        case AcknowledgedAt: return a.acknowledged ? timeText(a.acknowledgedAt) : QString();
        default: return {};
        }
    }
    if (role == Qt::ToolTipRole) {
        if (!row.kept())
            return tr("Shown only here: this alarm is not in the production database.");
        return a.acknowledged ? QVariant() : tr("Not acknowledged yet.");
    }
    Severity s = Severity::Ok;
    if (index.column() == SeverityColumn && severityColour(a.severity, &s)) {
        if (role == Qt::BackgroundRole)
            return colors::severityBackground(s);
        if (role == Qt::ForegroundRole)
            return colors::severityText(s);
    }
    if (role == Qt::FontRole && !a.acknowledged) {
        QFont bold;
        bold.setBold(true);
        return bold;
    }
    return {};
}

QVariant AlarmTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case Time: return tr("Time");
    case SeverityColumn: return tr("Severity");
    case Source: return tr("Source");
    case Message: return tr("Message");
    case AcknowledgedAt: return tr("Acknowledged at");
    default: return {};
    }
}

} // namespace deltapick::ui
