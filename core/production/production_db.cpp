#include "core/production/production_db.h"

#include "core/files/atomic_file.h"

#include "core/production/production_schema.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>

#include <atomic>
#include <cmath>

namespace deltapick::production {

namespace {

std::atomic<quint64> g_connectionCounter{0};

double nowUnix()
{
    return static_cast<double>(QDateTime::currentMSecsSinceEpoch()) / 1000.0;
}

/// NaN → SQL NULL (typed, so the driver binds a REAL column).
QVariant nullableReal(double value)
{
    return std::isnan(value) ? QVariant(QMetaType::fromType<double>()) : QVariant(value);
}

/// Run id 0 ("outside a run") → SQL NULL.
QVariant nullableRunId(qint64 runId)
{
    return runId == 0 ? QVariant(QMetaType::fromType<qint64>()) : QVariant(runId);
}

QString sqliteText(const QSqlError &e)
{
    const QString text = e.databaseText().isEmpty() ? e.driverText() : e.databaseText();
    return e.nativeErrorCode().isEmpty() ? text
                                         : QStringLiteral("%1 (SQLite code %2)").arg(text, e.nativeErrorCode());
}

/// A constraint or type mismatch is a rejected record, not a storage problem.
bool isRejection(const QSqlError &e)
{
    constexpr int kSqliteConstraint = 19;
    constexpr int kSqliteMismatch = 20;
    const int primary = e.nativeErrorCode().toInt() & 0xff;
    return primary == kSqliteConstraint || primary == kSqliteMismatch;
}

/// A null QString binds as SQL NULL; the text columns are NOT NULL.
QString textOrEmpty(const QString &text)
{
    return text.isNull() ? QStringLiteral("") : text;
}

bool finiteNonNegativeOrNaN(double v)
{
    return std::isnan(v) || (std::isfinite(v) && v >= 0.0);
}

} // namespace

ProductionDb::ProductionDb() = default;

ProductionDb::~ProductionDb()
{
    close();
}

QString ProductionDb::defaultPath()
{
    return files::userDataDirectory() + QStringLiteral("/production.sqlite");
}

bool ProductionDb::open(const QString &path, QString *error)
{
    close();
    const auto fail = [&](const QString &message) {
        m_lastError = message;
        if (error)
            *error = message;
        close();
        return false;
    };
    if (path.isEmpty())
        return fail(QStringLiteral("production database: the path is empty"));
    const QFileInfo info(path);
    if (info.exists() && !info.isFile())
        return fail(QStringLiteral("production database %1: the path exists and is not a file").arg(path));
    const QString folder = info.absolutePath();
    if (!QDir().mkpath(folder))
        return fail(QStringLiteral("production database %1: cannot create the folder %2").arg(path, folder));
    if (!QSqlDatabase::isDriverAvailable(QStringLiteral("QSQLITE")))
        return fail(QStringLiteral("production database %1: Qt's SQLite driver QSQLITE is not installed "
                                   "(Debian package libqt6sql6-sqlite)")
                        .arg(path));

    m_connectionName = QStringLiteral("deltapick_production_%1").arg(++g_connectionCounter);
    m_db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), m_connectionName);
    m_db.setDatabaseName(info.absoluteFilePath());
    if (!m_db.open())
        return fail(QStringLiteral("production database %1: cannot open: %2").arg(path, sqliteText(m_db.lastError())));
    QString schemaError;
    if (!prepareSchema(m_db, &schemaError))
        return fail(QStringLiteral("production database %1: %2").arg(path, schemaError));

    m_path = info.absoluteFilePath();
    m_healthy = true;
    m_reportedFailure.clear();
    return true;
}

void ProductionDb::close()
{
    if (m_connectionName.isEmpty())
        return;
    m_db.close();
    m_db = QSqlDatabase(); // the last handle must be gone before removeDatabase()
    QSqlDatabase::removeDatabase(m_connectionName);
    m_connectionName.clear();
    m_path.clear();
    m_healthy = false;
    m_reportedFailure.clear();
}

bool ProductionDb::isOpen() const
{
    return !m_path.isEmpty() && m_db.isOpen();
}

QString ProductionDb::path() const
{
    return m_path;
}

bool ProductionDb::healthy() const
{
    return isOpen() && m_healthy;
}

QString ProductionDb::lastError() const
{
    return m_lastError;
}

void ProductionDb::setErrorHandler(ErrorHandler handler)
{
    m_errorHandler = std::move(handler);
}

bool ProductionDb::requireOpen(const QString &what) const
{
    if (isOpen())
        return true;
    m_lastError = QStringLiteral("production database: %1: the database is not open").arg(what);
    return false;
}

bool ProductionDb::reject(const QString &message)
{
    m_lastError = QStringLiteral("production database %1: %2").arg(m_path, message);
    return false;
}

bool ProductionDb::runWrite(QSqlQuery &query, const QString &what)
{
    if (!query.exec()) {
        writeFailed(what, query.lastError());
        return false;
    }
    m_healthy = true;
    m_reportedFailure.clear();
    return true;
}

void ProductionDb::writeFailed(const QString &what, const QSqlError &error)
{
    m_lastError = QStringLiteral("production database %1: %2 failed: %3").arg(m_path, what, sqliteText(error));
    if (isRejection(error))
        return;
    m_healthy = false;
    const QString failure = error.nativeErrorCode() + QLatin1Char(' ') + error.databaseText();
    if (failure == m_reportedFailure)
        return;
    m_reportedFailure = failure; // before the call: the handler may write here and fail the same way
    if (m_errorHandler)
        m_errorHandler(m_lastError);
}

void ProductionDb::queryFailed(const QString &what, const QSqlError &error) const
{
    m_lastError = QStringLiteral("production database %1: %2 failed: %3").arg(m_path, what, sqliteText(error));
}

qint64 ProductionDb::startRun(const QString &description, const QJsonObject &settings)
{
    if (!requireOpen(QStringLiteral("starting a run")))
        return -1;
    QSqlQuery q(m_db);
    q.prepare(QStringLiteral("INSERT INTO runs (started_at, description, settings) VALUES (?, ?, ?)"));
    q.addBindValue(nowUnix());
    q.addBindValue(description);
    q.addBindValue(QString::fromUtf8(QJsonDocument(settings).toJson(QJsonDocument::Compact)));
    if (!runWrite(q, QStringLiteral("starting run \"%1\"").arg(description)))
        return -1;
    return q.lastInsertId().toLongLong();
}

bool ProductionDb::finishRun(qint64 runId, const QString &summary)
{
    const QString what = QStringLiteral("finishing run %1").arg(runId);
    if (!requireOpen(what))
        return false;
    QSqlQuery q(m_db);
    q.prepare(QStringLiteral("UPDATE runs SET finished_at = ?, summary = ? WHERE id = ?"));
    q.addBindValue(nowUnix());
    q.addBindValue(summary);
    q.addBindValue(runId);
    if (!runWrite(q, what))
        return false;
    if (q.numRowsAffected() == 0)
        return reject(QStringLiteral("%1: runId = %2 is not a run of this database").arg(what).arg(runId));
    return true;
}

bool ProductionDb::recordPart(const PartRecord &part)
{
    const QString what = QStringLiteral("recording part (run %1, track %2)").arg(part.runId).arg(part.trackId);
    if (!requireOpen(what))
        return false;
    const auto invalid = [&](const char *field, const QString &value, const char *why) {
        return reject(QStringLiteral("%1: %2 = %3 %4")
                          .arg(what, QLatin1String(field), value, QLatin1String(why)));
    };
    if (part.runId < 1)
        return invalid("runId", QString::number(part.runId), "is not a run id (>= 1)");
    if (!std::isfinite(part.seenAt))
        return invalid("seenAt", QString::number(part.seenAt), "is not a finite time");
    if (!std::isfinite(part.decidedAt))
        return invalid("decidedAt", QString::number(part.decidedAt), "is not a finite time");
    if (part.outcome == PartOutcome::Missed && part.reason.isEmpty())
        return invalid("reason", QStringLiteral("\"\""), "must name why the part was missed");
    if (part.outcome == PartOutcome::Picked && !part.reason.isEmpty())
        return invalid("reason", part.reason, "must be empty for a picked part");
    if (!finiteNonNegativeOrNaN(part.cycleTime))
        return invalid("cycleTime", QString::number(part.cycleTime), "must be >= 0 s or NaN (unknown)");
    if (!finiteNonNegativeOrNaN(part.latency))
        return invalid("latency", QString::number(part.latency), "must be >= 0 s or NaN (unknown)");

    QSqlQuery q(m_db);
    q.prepare(QStringLiteral("INSERT INTO parts (run_id, track_id, part_class, seen_at, decided_at, outcome, "
                             "reason, cycle_time, latency, bin) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    q.addBindValue(part.runId);
    q.addBindValue(part.trackId);
    q.addBindValue(textOrEmpty(part.partClass));
    q.addBindValue(part.seenAt);
    q.addBindValue(part.decidedAt);
    q.addBindValue(partOutcomeCode(part.outcome));
    q.addBindValue(textOrEmpty(part.reason));
    q.addBindValue(nullableReal(part.cycleTime));
    q.addBindValue(nullableReal(part.latency));
    q.addBindValue(textOrEmpty(part.bin));
    return runWrite(q, what);
}

qint64 ProductionDb::recordAlarm(const AlarmRecord &alarm)
{
    return recordAlarm(alarm.runId, alarm.time, alarm.severity, alarm.source, alarm.message);
}

qint64 ProductionDb::recordAlarm(qint64 runId, double time, const QString &severity, const QString &source,
                                 const QString &message)
{
    const QString what = QStringLiteral("recording alarm \"%1\"").arg(message.left(60));
    if (!requireOpen(what))
        return -1;
    QString problem;
    if (runId < 0)
        problem = QStringLiteral("runId = %1 is negative").arg(runId);
    else if (!std::isfinite(time))
        problem = QStringLiteral("time = %1 is not a finite time").arg(time);
    else if (severity != QLatin1String("info") && severity != QLatin1String("warning")
             && severity != QLatin1String("alarm"))
        problem = QStringLiteral("severity = \"%1\" is not info, warning or alarm").arg(severity);
    if (!problem.isEmpty()) {
        reject(what + QStringLiteral(": ") + problem);
        return -1;
    }

    QSqlQuery q(m_db);
    q.prepare(QStringLiteral("INSERT INTO alarms (run_id, time, severity, source, message) "
                             "VALUES (?, ?, ?, ?, ?)"));
    q.addBindValue(nullableRunId(runId));
    q.addBindValue(time);
    q.addBindValue(severity);
    q.addBindValue(textOrEmpty(source));
    q.addBindValue(textOrEmpty(message));
    if (!runWrite(q, what))
        return -1;
    return q.lastInsertId().toLongLong();
}

bool ProductionDb::acknowledgeAlarm(qint64 id)
{
    const QString what = QStringLiteral("acknowledging alarm %1").arg(id);
    if (!requireOpen(what))
        return false;
    QSqlQuery q(m_db);
    q.prepare(QStringLiteral("UPDATE alarms SET acknowledged = 1, acknowledged_at = ? "
                             "WHERE id = ? AND acknowledged = 0"));
    q.addBindValue(nowUnix());
    q.addBindValue(id);
    if (!runWrite(q, what))
        return false;
    if (q.numRowsAffected() > 0)
        return true;
    QSqlQuery exists(m_db);
    exists.prepare(QStringLiteral("SELECT count(*) FROM alarms WHERE id = ?"));
    exists.addBindValue(id);
    if (!exists.exec() || !exists.next()) {
        queryFailed(what, exists.lastError());
        return false;
    }
    if (exists.value(0).toLongLong() == 0)
        return reject(QStringLiteral("%1: id = %2 is not an alarm of this database").arg(what).arg(id));
    return true;
}

bool ProductionDb::recordStateChange(const StateChange &change)
{
    return recordStateChange(change.runId, change.time, change.from, change.to, change.reason);
}

bool ProductionDb::recordStateChange(qint64 runId, double time, const QString &from, const QString &to,
                                     const QString &reason)
{
    const QString what = QStringLiteral("recording state change %1 -> %2").arg(from, to);
    if (!requireOpen(what))
        return false;
    if (runId < 0)
        return reject(QStringLiteral("%1: runId = %2 is negative").arg(what).arg(runId));
    if (!std::isfinite(time))
        return reject(QStringLiteral("%1: time = %2 is not a finite time").arg(what).arg(time));
    if (to.isEmpty())
        return reject(QStringLiteral("%1: to = \"\" must name the state entered").arg(what));

    QSqlQuery q(m_db);
    q.prepare(QStringLiteral("INSERT INTO state_changes (run_id, time, from_state, to_state, reason) "
                             "VALUES (?, ?, ?, ?, ?)"));
    q.addBindValue(nullableRunId(runId));
    q.addBindValue(time);
    q.addBindValue(textOrEmpty(from));
    q.addBindValue(to);
    q.addBindValue(textOrEmpty(reason));
    return runWrite(q, what);
}

qint64 ProductionDb::setMaxPageCountForTest(qint64 pages)
{
    if (!isOpen())
        return -1;
    QSqlQuery q(m_db);
    if (!q.exec(QStringLiteral("PRAGMA max_page_count = %1").arg(pages)) || !q.next())
        return -1;
    return q.value(0).toLongLong();
}

bool ProductionDb::setReadOnlyForTest(bool readOnly)
{
    if (!isOpen())
        return false;
    QSqlQuery q(m_db);
    return q.exec(QStringLiteral("PRAGMA query_only = %1").arg(readOnly ? 1 : 0));
}

} // namespace deltapick::production
