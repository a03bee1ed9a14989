#pragma once
/// The alarms of the cell: a table (time, severity, source, message, acknowledged at), newest first,
/// filtered to the unacknowledged ones or one severity, over the current run or an earlier one (the
/// history) or all runs; Acknowledge selected / all; Export CSV; the number of unacknowledged alarms of
/// the current run as unacknowledgedChanged(int).
///
/// With a database the panel does not write alarms: whoever owns the database records the cell's alarms
/// (VirtualCell does), and addAlarm() only schedules a refresh from it. An alarm the database did not
/// store (closed, full, read-only: no matching new row appeared) is kept in memory and marked "not
/// kept", with the database's error above the table. Without a database every alarm is kept in memory
/// only, and the panel says so. Refreshes are coalesced to at most kMaxRefreshRate.

#include "core/production/production_db.h"
#include "ui/alarms/alarm_table_model.h"
#include "ui/alarms/session_alarms.h"

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QTableView;

namespace deltapick::ui {

class AlarmsPanel : public QWidget
{
    Q_OBJECT

public:
    /// Refreshes at most this often [1/s].
    static constexpr int kMaxRefreshRate = 4;
    /// At most this many rows are listed (the newest).
    static constexpr int kRowLimit = 1000;

    explicit AlarmsPanel(QWidget *parent = nullptr);

    /// The database to show and acknowledge alarms in (not owned; it must outlive the panel or be
    /// replaced with nullptr first) and the current run (0 = outside any run: every run is current).
    /// nullptr: no database, alarms are kept in memory only. Alarms held in memory so far stay listed.
    void setDatabase(production::ProductionDb *db, qint64 runId);
    [[nodiscard]] production::ProductionDb *database() const { return m_db; }

    /// Shows only the alarms not yet acknowledged.
    void setUnacknowledgedOnly(bool on);
    /// Shows only this severity ("info", "warning", "alarm"); empty = all. False for another value.
    bool setSeverityFilter(const QString &severity);
    /// The run whose alarms are listed: the current one by default, 0 = all runs. False (nothing
    /// changed) for a run the history does not list.
    bool setViewedRun(qint64 runId);
    [[nodiscard]] qint64 viewedRun() const { return m_viewRun; }
    /// The runs the history offers, in its order (current, all = 0, earlier ones newest first).
    [[nodiscard]] QVector<qint64> historyRuns() const;

    [[nodiscard]] const AlarmTableModel *model() const { return &m_model; }
    [[nodiscard]] QTableView *table() const { return m_table; }
    /// Unacknowledged alarms of the current run, database and memory together.
    [[nodiscard]] int unacknowledgedCount() const { return m_unacknowledged; }
    /// The note or error above the table; empty when there is none.
    [[nodiscard]] QString problemText() const;

    /// Writes the listed alarms (the filters apply, no row limit) in time order as CSV: id (empty for
    /// one held in memory only), run_id, time, severity, source, message, acknowledged, acknowledged_at.
    /// False with `*error` set.
    bool exportCsv(const QString &path, QString *error) const;

public slots:
    /// An alarm of the cell (CellController::alarm). Listed at the next refresh.
    void addAlarm(const QString &source, const QString &severity, const QString &message);
    /// Acknowledges the alarms of the selected rows.
    void acknowledgeSelected();
    /// Acknowledges every listed alarm.
    void acknowledgeAll();
    /// Refreshes now, bypassing the coalescing.
    void refreshNow();
    void exportCsvInteractive();

signals:
    /// The number of unacknowledged alarms of the current run changed.
    void unacknowledgedChanged(int count);

private:
    [[nodiscard]] QWidget *buildControls();
    void scheduleRefresh();
    void reconcilePending();
    void reloadHistory();
    void acknowledge(const QVector<qint64> &ids);
    [[nodiscard]] bool listed(const production::AlarmRecord &a) const;
    [[nodiscard]] bool readDatabase(int limit, QVector<production::AlarmRecord> *out, QString *problem) const;
    void showProblem();

    production::ProductionDb *m_db = nullptr;
    qint64 m_runId = 0;
    qint64 m_viewRun = 0;
    bool m_unacknowledgedOnly = false;
    QString m_severity;                               ///< empty = all
    SessionAlarms m_memory;
    std::vector<production::AlarmRecord> m_pending;   ///< received with a database, not yet checked
    qint64 m_checkedUpTo = 0;                         ///< newest database id already paired
    int m_unacknowledged = 0;
    QString m_problem;
    AlarmTableModel m_model;
    QTimer m_refreshTimer;
    QElapsedTimer m_sinceRefresh;

    QCheckBox *m_unackBox = nullptr;
    QComboBox *m_severityBox = nullptr;
    QComboBox *m_runBox = nullptr;
    QLabel *m_note = nullptr;
    QLabel *m_exportStatus = nullptr;
    QTableView *m_table = nullptr;
};

} // namespace deltapick::ui
