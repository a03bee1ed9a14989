#pragma once
/// The rows of the alarms table: time, severity (tinted red for "alarm", amber for "warning", plain
/// for "info"), source, message and when it was acknowledged. A row held only in memory (no database,
/// or the database could not store it) says so in its tooltip and its message column.

#include "core/production/production_types.h"

#include <QAbstractTableModel>
#include <QVector>

namespace deltapick::ui {

/// One alarm on screen.
struct AlarmRow
{
    production::AlarmRecord record; ///< id ≥ 1: the database's; id < 0: held in memory only
    [[nodiscard]] bool kept() const { return record.id > 0; }
};

class AlarmTableModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { Time, SeverityColumn, Source, Message, AcknowledgedAt, ColumnCount };
    /// data() role giving the alarm id (qint64) of any cell.
    static constexpr int IdRole = Qt::UserRole + 1;

    explicit AlarmTableModel(QObject *parent = nullptr);

    /// Replaces every row (in display order).
    void setRows(QVector<AlarmRow> rows);
    [[nodiscard]] const QVector<AlarmRow> &rows() const { return m_rows; }

    [[nodiscard]] int rowCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex &index, int role) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

    /// [s, Unix] → local "yyyy-MM-dd HH:mm:ss"; empty for NaN.
    [[nodiscard]] static QString timeText(double unixSeconds);

private:
    QVector<AlarmRow> m_rows;
};

} // namespace deltapick::ui
