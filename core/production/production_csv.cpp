#include "core/production/production_csv.h"

#include "core/files/atomic_file.h"

#include <QDateTime>

#include <cmath>

namespace deltapick::production {

QString csvField(const QString &text)
{
    const bool needsQuotes = text.contains(QLatin1Char(',')) || text.contains(QLatin1Char('"'))
                             || text.contains(QLatin1Char('\n')) || text.contains(QLatin1Char('\r'));
    if (!needsQuotes)
        return text;
    QString quoted = text;
    quoted.replace(QLatin1String("\""), QLatin1String("\"\""));
    return QLatin1Char('"') + quoted + QLatin1Char('"');
}

QString csvTime(double unixSeconds)
{
    if (!std::isfinite(unixSeconds))
        return {};
    const qint64 ms = std::llround(unixSeconds * 1000.0);
    return QDateTime::fromMSecsSinceEpoch(ms, Qt::UTC).toString(Qt::ISODateWithMs);
}

QString csvNumber(double value, int decimals)
{
    if (!std::isfinite(value))
        return {};
    // QString::number always formats in the C locale.
    return QString::number(value, 'f', decimals);
}

bool writeCsvFile(const QString &path, const QStringList &header, const QList<QStringList> &rows,
                  QString *error)
{
    const auto fail = [&](const QString &why) {
        if (error)
            *error = QStringLiteral("cannot write the CSV file %1: %2").arg(path, why);
        return false;
    };
    if (path.isEmpty())
        return fail(QStringLiteral("the path is empty"));

    const auto line = [](const QStringList &fields) {
        QStringList quoted;
        quoted.reserve(fields.size());
        for (const QString &f : fields)
            quoted.append(csvField(f));
        return (quoted.join(QLatin1Char(',')) + QLatin1String("\r\n")).toUtf8();
    };
    QByteArray text = line(header);
    for (const QStringList &row : rows)
        text += line(row);
    if (const QString why = files::writeFileAtomically(path, text); !why.isEmpty())
        return fail(why);
    return true;
}

} // namespace deltapick::production
