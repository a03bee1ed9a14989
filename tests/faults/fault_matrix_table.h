#pragma once
/// The fault matrix's rows: printed as a fixed-width table (qInfo) and, when the environment variable
/// DELTAPICK_FAULT_MATRIX_JSON names a file, merged into that JSON file under the suite's name (several
/// test executables share one file; a lock file serialises them).

#include <QByteArray>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QSaveFile>
#include <QString>
#include <QtGlobal>

#include <cmath>
#include <vector>

namespace faultmatrix {

/// One fault: what it took to reach the safe state and what was left afterwards.
struct FaultRow
{
    QString fault;                         ///< what was injected
    double timeToSafeMs = std::nan("");    ///< injection → safe state [ms]; NaN: the fault must not stop the cell
    QString message;                       ///< what the operator was told (cell reason, alarm or error text)
    QString recovers;                      ///< "yes", "no: why", "n/a: why"
    QString dataIntact;                    ///< "yes: what was checked" or what was lost
    QString notes;                         ///< measured extras (counters, speeds)
};

inline QString fit(QString text, int width)
{
    if (text.size() > width)
        text = text.left(width - 1) + QChar(0x2026);
    return text.leftJustified(width, QLatin1Char(' '));
}

/// Prints the rows as a fixed-width table, then each row's notes.
inline void printTable(const QString &suite, const std::vector<FaultRow> &rows)
{
    qInfo().noquote() << QStringLiteral("fault matrix: %1 (virtual rig, all figures simulated)").arg(suite);
    qInfo().noquote() << QStringLiteral("%1 | %2 | %3 | %4 | %5")
                             .arg(fit(QStringLiteral("fault"), 28), QStringLiteral("time to safe [ms]"),
                                  fit(QStringLiteral("message"), 60), fit(QStringLiteral("recovers"), 12),
                                  QStringLiteral("data intact"));
    for (const FaultRow &r : rows) {
        const QString time = std::isnan(r.timeToSafeMs) ? QStringLiteral("-") : QString::number(r.timeToSafeMs, 'f', 0);
        qInfo().noquote() << QStringLiteral("%1 | %2 | %3 | %4 | %5")
                                 .arg(fit(r.fault, 28), time.rightJustified(17, QLatin1Char(' ')), fit(r.message, 60),
                                      fit(r.recovers, 12), r.dataIntact);
    }
    for (const FaultRow &r : rows)
        if (!r.notes.isEmpty())
            qInfo().noquote() << QStringLiteral("  %1: %2").arg(r.fault, r.notes);
}

inline QJsonObject toJson(const FaultRow &r)
{
    return QJsonObject{{QStringLiteral("fault"), r.fault},
                       {QStringLiteral("time_to_safe_ms"), std::isnan(r.timeToSafeMs) ? QJsonValue(QJsonValue::Null) : QJsonValue(r.timeToSafeMs)},
                       {QStringLiteral("message"), r.message},
                       {QStringLiteral("recovers"), r.recovers},
                       {QStringLiteral("data_intact"), r.dataIntact},
                       {QStringLiteral("notes"), r.notes}};
}

/// Merges `rows` as suites[suite] into the file named by DELTAPICK_FAULT_MATRIX_JSON (if set).
/// Returns "" or why the file could not be written.
inline QString writeJson(const QString &suite, const std::vector<FaultRow> &rows)
{
    const QString path = qEnvironmentVariable("DELTAPICK_FAULT_MATRIX_JSON");
    if (path.isEmpty())
        return {};
    QLockFile lock(path + QStringLiteral(".lock"));
    if (!lock.tryLock(10000))
        return QStringLiteral("DELTAPICK_FAULT_MATRIX_JSON=%1: cannot lock it").arg(path);
    QJsonObject top;
    QFile in(path);
    if (in.open(QIODevice::ReadOnly))
        top = QJsonDocument::fromJson(in.readAll()).object();
    in.close();
    QJsonArray array;
    for (const FaultRow &r : rows)
        array.append(toJson(r));
    QJsonObject suites = top.value(QStringLiteral("suites")).toObject();
    suites.insert(suite, array);
    top.insert(QStringLiteral("simulated"), true);
    top.insert(QStringLiteral("suites"), suites);
    QSaveFile out(path);
    if (!out.open(QIODevice::WriteOnly))
        return QStringLiteral("DELTAPICK_FAULT_MATRIX_JSON=%1: %2").arg(path, out.errorString());
    out.write(QJsonDocument(top).toJson(QJsonDocument::Indented));
    if (!out.commit())
        return QStringLiteral("DELTAPICK_FAULT_MATRIX_JSON=%1: %2").arg(path, out.errorString());
    return {};
}

} // namespace faultmatrix
