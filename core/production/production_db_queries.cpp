// ProductionDb: queries and CSV exports (the writes are in production_db.cpp).
#include "core/production/production_db.h"

#include "core/production/production_csv.h"
#include "core/production/statistics.h"

#include <QJsonDocument>
#include <QSqlError>
#include <QSqlQuery>

namespace deltapick::production {

namespace {

/// SQL NULL → NaN.
double realOrNaN(const QVariant &value)
{
    return value.isNull() ? kUnknown : value.toDouble();
}

/// " WHERE run_id = ?" for a run, nothing for 0 (all runs).
QString runFilter(qint64 runId, const char *keyword)
{
    return runId == 0 ? QString() : QStringLiteral(" %1 run_id = ?").arg(QLatin1String(keyword));
}

} // namespace

bool ProductionDb::queryParts(qint64 runId, QVector<PartRecord> *out) const
{
    const QString what = QStringLiteral("reading the parts of run %1").arg(runId);
    if (!requireOpen(what))
        return false;
    QSqlQuery q(m_db);
    q.setForwardOnly(true);
    q.prepare(QStringLiteral("SELECT run_id, track_id, part_class, seen_at, decided_at, outcome, reason, "
                             "cycle_time, latency, bin FROM parts")
              + runFilter(runId, "WHERE") + QStringLiteral(" ORDER BY id"));
    if (runId != 0)
        q.addBindValue(runId);
    if (!q.exec()) {
        queryFailed(what, q.lastError());
        return false;
    }
    while (q.next()) {
        PartRecord p;
        p.runId = q.value(0).toLongLong();
        p.trackId = q.value(1).toInt();
        p.partClass = q.value(2).toString();
        p.seenAt = realOrNaN(q.value(3));
        p.decidedAt = realOrNaN(q.value(4));
        p.outcome = partOutcomeFromCode(q.value(5).toString()).value_or(PartOutcome::Missed);
        p.reason = q.value(6).toString();
        p.cycleTime = realOrNaN(q.value(7));
        p.latency = realOrNaN(q.value(8));
        p.bin = q.value(9).toString();
        out->append(p);
    }
    return true;
}

bool ProductionDb::queryAlarms(qint64 runId, int limit, bool unacknowledgedOnly, bool newestFirst,
                               QVector<AlarmRecord> *out) const
{
    const QString what = QStringLiteral("reading the alarms of run %1").arg(runId);
    if (!requireOpen(what))
        return false;
    QString sql = QStringLiteral("SELECT id, run_id, time, severity, source, message, acknowledged, "
                                 "acknowledged_at FROM alarms WHERE 1")
                  + runFilter(runId, "AND");
    if (unacknowledgedOnly)
        sql += QStringLiteral(" AND acknowledged = 0");
    sql += newestFirst ? QStringLiteral(" ORDER BY time DESC, id DESC") : QStringLiteral(" ORDER BY time, id");
    if (limit > 0)
        sql += QStringLiteral(" LIMIT %1").arg(limit);
    QSqlQuery q(m_db);
    q.setForwardOnly(true);
    q.prepare(sql);
    if (runId != 0)
        q.addBindValue(runId);
    if (!q.exec()) {
        queryFailed(what, q.lastError());
        return false;
    }
    while (q.next()) {
        AlarmRecord a;
        a.id = q.value(0).toLongLong();
        a.runId = q.value(1).isNull() ? 0 : q.value(1).toLongLong();
        a.time = realOrNaN(q.value(2));
        a.severity = q.value(3).toString();
        a.source = q.value(4).toString();
        a.message = q.value(5).toString();
        a.acknowledged = q.value(6).toInt() != 0;
        a.acknowledgedAt = realOrNaN(q.value(7));
        out->append(a);
    }
    return true;
}

ProductionStatistics ProductionDb::statistics(qint64 runId) const
{
    return summarise(parts(runId));
}

QVector<AlarmRecord> ProductionDb::alarms(qint64 runId, int limit, bool unacknowledgedOnly) const
{
    QVector<AlarmRecord> out;
    if (!queryAlarms(runId, limit, unacknowledgedOnly, true, &out))
        out.clear();
    return out;
}

bool ProductionDb::readAlarms(qint64 runId, int limit, bool unacknowledgedOnly, QVector<AlarmRecord> *out) const
{
    QVector<AlarmRecord> records;
    if (!queryAlarms(runId, limit, unacknowledgedOnly, true, &records))
        return false;
    out->append(records);
    return true;
}

qint64 ProductionDb::unacknowledgedAlarmCount(qint64 runId) const
{
    const QString what = QStringLiteral("counting the unacknowledged alarms of run %1").arg(runId);
    if (!requireOpen(what))
        return -1;
    QSqlQuery q(m_db);
    q.setForwardOnly(true);
    q.prepare(QStringLiteral("SELECT count(*) FROM alarms WHERE acknowledged = 0") + runFilter(runId, "AND"));
    if (runId != 0)
        q.addBindValue(runId);
    if (!q.exec() || !q.next()) {
        queryFailed(what, q.lastError());
        return -1;
    }
    return q.value(0).toLongLong();
}

QVector<PartRecord> ProductionDb::parts(qint64 runId) const
{
    QVector<PartRecord> out;
    if (!queryParts(runId, &out))
        out.clear();
    return out;
}

QVector<StateChange> ProductionDb::stateChanges(qint64 runId) const
{
    const QString what = QStringLiteral("reading the state changes of run %1").arg(runId);
    QVector<StateChange> out;
    if (!requireOpen(what))
        return out;
    QSqlQuery q(m_db);
    q.setForwardOnly(true);
    q.prepare(QStringLiteral("SELECT run_id, time, from_state, to_state, reason FROM state_changes")
              + runFilter(runId, "WHERE") + QStringLiteral(" ORDER BY time, id"));
    if (runId != 0)
        q.addBindValue(runId);
    if (!q.exec()) {
        queryFailed(what, q.lastError());
        return out;
    }
    while (q.next()) {
        StateChange c;
        c.runId = q.value(0).isNull() ? 0 : q.value(0).toLongLong();
        c.time = realOrNaN(q.value(1));
        c.from = q.value(2).toString();
        c.to = q.value(3).toString();
        c.reason = q.value(4).toString();
        out.append(c);
    }
    return out;
}

QVector<RunRecord> ProductionDb::runs() const
{
    const QString what = QStringLiteral("reading the runs");
    QVector<RunRecord> out;
    if (!requireOpen(what))
        return out;
    QSqlQuery q(m_db);
    q.setForwardOnly(true);
    if (!q.exec(QStringLiteral("SELECT id, started_at, finished_at, description, settings, summary "
                               "FROM runs ORDER BY id"))) {
        queryFailed(what, q.lastError());
        return out;
    }
    while (q.next()) {
        RunRecord r;
        r.id = q.value(0).toLongLong();
        r.startedAt = realOrNaN(q.value(1));
        r.finishedAt = realOrNaN(q.value(2));
        r.description = q.value(3).toString();
        r.settings = QJsonDocument::fromJson(q.value(4).toString().toUtf8()).object();
        r.summary = q.value(5).toString();
        out.append(r);
    }
    return out;
}

bool ProductionDb::checkIntegrity(QString *details) const
{
    const QString what = QStringLiteral("checking integrity");
    if (!requireOpen(what))
        return false;
    QSqlQuery q(m_db);
    if (!q.exec(QStringLiteral("PRAGMA integrity_check"))) {
        queryFailed(what, q.lastError());
        if (details)
            *details = m_lastError;
        return false;
    }
    QStringList findings;
    while (q.next())
        findings.append(q.value(0).toString());
    if (details)
        *details = findings.join(QLatin1Char('\n'));
    return findings == QStringList{QStringLiteral("ok")};
}

bool ProductionDb::exportPartsCsv(const QString &path, qint64 runId, QString *error) const
{
    QVector<PartRecord> records;
    if (!queryParts(runId, &records)) {
        if (error)
            *error = m_lastError;
        return false;
    }
    QList<QStringList> rows;
    rows.reserve(records.size());
    for (const PartRecord &p : records) {
        rows.append({QString::number(p.runId), QString::number(p.trackId), p.partClass, csvTime(p.seenAt),
                     csvTime(p.decidedAt), partOutcomeCode(p.outcome), p.reason,
                     p.reason.isEmpty() ? QString() : missReasonText(p.reason), csvNumber(p.cycleTime, 6),
                     csvNumber(p.latency, 6), p.bin});
    }
    const QStringList header{QStringLiteral("run_id"),       QStringLiteral("track_id"),
                             QStringLiteral("part_class"),   QStringLiteral("seen_at"),
                             QStringLiteral("decided_at"),   QStringLiteral("outcome"),
                             QStringLiteral("reason"),       QStringLiteral("reason_text"),
                             QStringLiteral("cycle_time_s"), QStringLiteral("latency_s"),
                             QStringLiteral("bin")};
    QString why;
    if (!writeCsvFile(path, header, rows, &why)) {
        m_lastError = why;
        if (error)
            *error = why;
        return false;
    }
    return true;
}

bool ProductionDb::exportAlarmsCsv(const QString &path, qint64 runId, QString *error) const
{
    QVector<AlarmRecord> records;
    if (!queryAlarms(runId, 0, false, false, &records)) {
        if (error)
            *error = m_lastError;
        return false;
    }
    QList<QStringList> rows;
    rows.reserve(records.size());
    for (const AlarmRecord &a : records) {
        rows.append({QString::number(a.id), a.runId == 0 ? QString() : QString::number(a.runId),
                     csvTime(a.time), a.severity, a.source, a.message,
                     a.acknowledged ? QStringLiteral("1") : QStringLiteral("0"), csvTime(a.acknowledgedAt)});
    }
    const QStringList header{QStringLiteral("id"),       QStringLiteral("run_id"),
                             QStringLiteral("time"),     QStringLiteral("severity"),
                             QStringLiteral("source"),   QStringLiteral("message"),
                             QStringLiteral("acknowledged"), QStringLiteral("acknowledged_at")};
    QString why;
    if (!writeCsvFile(path, header, rows, &why)) {
        m_lastError = why;
        if (error)
            *error = why;
        return false;
    }
    return true;
}

} // namespace deltapick::production
