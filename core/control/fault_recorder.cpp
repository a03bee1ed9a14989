#include "core/control/fault_recorder.h"

#include "core/control/telemetry_csv.h"

#include <QDateTime>
#include <QDir>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace deltapick::control {

FaultRecorder::FaultRecorder(std::shared_ptr<const TelemetryBuffer> ring, Options options, QObject *parent)
    : QObject(parent), m_ring(std::move(ring)), m_options(std::move(options))
{
    // NaN, negative or absurd values fall back to the defaults (a wait beyond a minute would also
    // overflow the timer's milliseconds).
    if (!(m_options.before > 0.0 && m_options.before <= 3600.0))
        m_options.before = 10.0;
    if (!(m_options.after >= 0.0 && m_options.after <= 60.0))
        m_options.after = 1.0;
    m_options.keep = std::max(1, m_options.keep);
    m_delay.setSingleShot(true);
    connect(&m_delay, &QTimer::timeout, this, &FaultRecorder::write);
}

void FaultRecorder::onFault(const QString &reason)
{
    if (!m_reason.isEmpty())
        return; // this fault's recording is pending already
    m_reason = reason.isEmpty() ? QStringLiteral("fault") : reason;
    m_delay.start(int(std::lround(m_options.after * 1000.0)));
}

void FaultRecorder::flush()
{
    if (m_reason.isEmpty())
        return;
    m_delay.stop();
    write();
}

void FaultRecorder::write()
{
    const QString reason = std::exchange(m_reason, QString());
    if (!m_ring || m_options.directory.isEmpty())
        return;
    std::vector<TelemetrySample> samples;
    m_ring->readSince(0, samples);
    if (samples.empty()) {
        emit failed(QStringLiteral("no telemetry to record for the fault \"%1\"").arg(reason));
        return;
    }
    const double from = samples.back().time - m_options.before - m_options.after;
    if (std::isfinite(from)) // else (a sample without a time) the whole ring, rather than nothing
        samples.erase(samples.begin(), std::find_if(samples.begin(), samples.end(), [from](const TelemetrySample &s) { return s.time >= from; }));
    if (!QDir().mkpath(m_options.directory)) {
        emit failed(QStringLiteral("cannot create the fault recordings' folder %1").arg(m_options.directory));
        return;
    }
    // UTC with milliseconds: names sort by time, and two faults within a second do not collide.
    const QString name = QStringLiteral("fault-%1.csv").arg(QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss.zzz")));
    const QString path = QDir(m_options.directory).filePath(name);
    QString error;
    if (!writeTelemetryCsv(samples, path, &error)) {
        emit failed(error);
        return;
    }
    prune();
    emit recorded(path, reason);
}

void FaultRecorder::prune()
{
    QDir dir(m_options.directory);
    const QStringList files = dir.entryList({QStringLiteral("fault-*.csv")}, QDir::Files, QDir::Name);
    for (qsizetype i = 0; i + m_options.keep < files.size(); ++i)
        dir.remove(files[i]);
}

} // namespace deltapick::control
