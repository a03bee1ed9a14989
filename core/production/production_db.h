#pragma once
/// The production database of the cell: runs, parts, alarms and state changes in one SQLite file.
///
/// Durability: every write is one SQLite transaction (a single auto-committed statement). The file runs
/// in WAL mode with synchronous = NORMAL, so a commit costs no fsync; a killed process loses at most the
/// record being written, a power cut at most the last commits since the last checkpoint, and the file
/// stays consistent in both cases. Records are not batched: each call has hit the database when it
/// returns true.
///
/// Failures never throw. A write returns false (or −1 for an id) and sets lastError(). A storage failure
/// (disk full, read-only file, I/O error, …) also makes healthy() false and calls the error handler once
/// per distinct failure; the next writes keep trying, and the first one that succeeds makes healthy()
/// true again. A rejected record (invalid field, unknown run or alarm id) leaves healthy() as it is.
///
/// One instance is used from one thread. Each instance has its own QSqlDatabase connection, so several
/// databases (or several instances on one file) can be open in one process.

#include "core/production/production_types.h"

#include <QJsonObject>
#include <QSqlDatabase>
#include <QString>
#include <QVector>

#include <functional>

class QSqlError;
class QSqlQuery;

namespace deltapick::production {

class ProductionDb
{
public:
    using ErrorHandler = std::function<void(const QString &message)>;

    ProductionDb();
    ~ProductionDb();
    ProductionDb(const ProductionDb &) = delete;
    ProductionDb &operator=(const ProductionDb &) = delete;

    /// files::userDataDirectory() + "/production.sqlite".
    static QString defaultPath();

    /// Opens (creating the folder and the file if missing) the database at @p path and migrates it to
    /// the current schema. Closes a database this instance had open. Refuses a file that is not a
    /// DeltaPick production database or has a newer schema; the file is then left untouched.
    /// @return false with the reason in @p error (if given) and lastError()
    bool open(const QString &path, QString *error = nullptr);
    /// Closes the file (a checkpoint folds the WAL into it) and releases the connection. Idempotent.
    void close();
    bool isOpen() const;
    /// Absolute path of the open file; empty when closed.
    QString path() const;

    /// Open and the last write did not fail on storage.
    bool healthy() const;
    /// The last failure (open, write, query or export); not cleared by later successes.
    QString lastError() const;
    /// Called (synchronously, from the failing write) once per distinct storage failure; it may write to
    /// this database, e.g. to record a "database" alarm.
    void setErrorHandler(ErrorHandler handler);

    // -- writes ----------------------------------------------------------------------------------------

    /// Starts a run now; @p settings is stored as a compact JSON snapshot. @return its id (≥ 1), −1 on failure
    qint64 startRun(const QString &description, const QJsonObject &settings);
    /// Sets the run's finish time (now) and summary text. False for an unknown run.
    bool finishRun(qint64 runId, const QString &summary);
    /// Stores one decided part. Rejected: runId < 1 or unknown, non-finite seenAt/decidedAt, a missed part
    /// without reason, a picked part with a reason, negative or infinite cycleTime/latency (NaN = unknown).
    bool recordPart(const PartRecord &part);
    /// Stores an alarm (alarm.id and the acknowledgement fields are ignored: a new alarm is open).
    /// Severity must be "info", "warning" or "alarm"; runId 0 = outside a run. @return its id, −1 on failure
    qint64 recordAlarm(const AlarmRecord &alarm);
    /// Same, from its fields.
    qint64 recordAlarm(qint64 runId, double time, const QString &severity, const QString &source,
                       const QString &message);
    /// Marks the alarm acknowledged now. Acknowledging it again keeps the first time and returns true;
    /// an unknown id returns false.
    bool acknowledgeAlarm(qint64 id);
    /// Stores a state change (runId 0 = outside a run; `to` must not be empty).
    bool recordStateChange(const StateChange &change);
    /// Same, from its fields.
    bool recordStateChange(qint64 runId, double time, const QString &from, const QString &to,
                           const QString &reason);

    // -- queries (empty on failure, with lastError() set) ---------------------------------------------

    /// summarise() over parts(runId); runId 0 = all runs.
    ProductionStatistics statistics(qint64 runId) const;
    /// Alarms of @p runId (0 = all, including those outside runs), newest first, at most @p limit
    /// (≤ 0 = no limit), optionally only those not yet acknowledged.
    QVector<AlarmRecord> alarms(qint64 runId, int limit, bool unacknowledgedOnly) const;
    /// Same as alarms(), but tells a failure from an empty result: appends to @p out and returns true,
    /// or returns false with lastError() set (nothing appended).
    bool readAlarms(qint64 runId, int limit, bool unacknowledgedOnly, QVector<AlarmRecord> *out) const;
    /// Number of alarms of @p runId (0 = all, including those outside runs) not yet acknowledged;
    /// −1 on failure, with lastError() set.
    qint64 unacknowledgedAlarmCount(qint64 runId) const;
    /// Parts of @p runId (0 = all runs) in recording order.
    QVector<PartRecord> parts(qint64 runId) const;
    /// State changes of @p runId (0 = all) in time order.
    QVector<StateChange> stateChanges(qint64 runId) const;
    /// All runs, oldest first.
    QVector<RunRecord> runs() const;
    /// PRAGMA integrity_check: true when SQLite reports "ok"; otherwise its findings in @p details.
    bool checkIntegrity(QString *details = nullptr) const;

    // -- exports (CSV, RFC 4180, atomic through QSaveFile; see production_csv.h) ------------------------

    /// Columns run_id, track_id, part_class, seen_at, decided_at, outcome, reason, reason_text,
    /// cycle_time_s, latency_s, bin; one row per part of @p runId (0 = all) in recording order.
    bool exportPartsCsv(const QString &path, qint64 runId, QString *error = nullptr) const;
    /// Columns id, run_id, time, severity, source, message, acknowledged, acknowledged_at; alarms of
    /// @p runId (0 = all) in time order.
    bool exportAlarmsCsv(const QString &path, qint64 runId, QString *error = nullptr) const;

    // -- test hooks --------------------------------------------------------------------------------------

    /// Test hook emulating a full disk: PRAGMA max_page_count for this connection (SQLite does not go
    /// below the current size; a write that needs a page beyond it fails with "database or disk is full").
    /// @return the limit in effect [pages], −1 when not open
    qint64 setMaxPageCountForTest(qint64 pages);
    /// Test hook emulating a read-only file: PRAGMA query_only for this connection.
    bool setReadOnlyForTest(bool readOnly);

private:
    bool queryParts(qint64 runId, QVector<PartRecord> *out) const;
    bool queryAlarms(qint64 runId, int limit, bool unacknowledgedOnly, bool newestFirst,
                     QVector<AlarmRecord> *out) const;
    bool requireOpen(const QString &what) const;
    bool reject(const QString &message);
    bool runWrite(QSqlQuery &query, const QString &what);
    void writeFailed(const QString &what, const QSqlError &error);
    void queryFailed(const QString &what, const QSqlError &error) const;

    QSqlDatabase m_db;
    QString m_connectionName;
    QString m_path;
    bool m_healthy = false;
    QString m_reportedFailure;           ///< SQLite code + text of the failure last handed to the handler
    mutable QString m_lastError;
    ErrorHandler m_errorHandler;
};

} // namespace deltapick::production
