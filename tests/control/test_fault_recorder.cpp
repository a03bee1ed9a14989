// The motion controller's flight recorder: the seconds before a fault and the stop after it, one
// recording for a fault and the messages that follow it, the newest recordings kept, and a folder that
// cannot be written or an empty ring reported, never a crash.
#include "core/control/fault_recorder.h"
#include "core/control/telemetry_csv.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <memory>

using namespace deltapick::control;

namespace {

/// A ring with `seconds` of 16 ms cycles, the last at t = seconds.
std::shared_ptr<TelemetryBuffer> ringOf(double seconds)
{
    auto ring = std::make_shared<TelemetryBuffer>();
    const auto cycles = std::uint64_t(seconds / 0.016);
    for (std::uint64_t k = 0; k <= cycles; ++k) {
        TelemetrySample s;
        s.cycle = k;
        s.time = seconds - 0.016 * double(cycles - k);
        s.period = 0.016;
        s.desired[1] = 0.001 * double(k);
        ring->push(s);
    }
    return ring;
}

QList<QByteArray> rowsOf(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QList<QByteArray> rows = f.readAll().split('\n');
    while (!rows.isEmpty() && rows.back().isEmpty())
        rows.removeLast();
    return rows;
}

} // namespace

class TestFaultRecorder : public QObject
{
    Q_OBJECT

private slots:
    void fault_recordsTheSecondsBeforeIt_andTheStopAfter()
    {
        QTemporaryDir dir;
        FaultRecorder::Options o;
        o.directory = dir.filePath(QStringLiteral("faults")); // created on the first recording
        o.before = 10.0;
        o.after = 0.05;
        FaultRecorder recorder(ringOf(30.0), o);
        QSignalSpy recorded(&recorder, &FaultRecorder::recorded);
        recorder.onFault(QStringLiteral("following error on joint 2: -0.1187 rad (limit 0.100 rad)"));
        QVERIFY(recorded.isEmpty()); // it waits for the stop
        QVERIFY(recorded.wait(2000));
        const QString path = recorded.first().at(0).toString();
        QCOMPARE(recorded.first().at(1).toString(), QStringLiteral("following error on joint 2: -0.1187 rad (limit 0.100 rad)"));
        QVERIFY2(QFileInfo(path).fileName().startsWith(QLatin1String("fault-")) && path.endsWith(QLatin1String(".csv")), qPrintable(path));
        const QList<QByteArray> rows = rowsOf(path);
        QCOMPARE(rows.first(), telemetryCsvHeader());
        // 10.05 s of 16 ms cycles up to t = 30 s: 628 or 629 rows, the first at or after t = 19.95 s.
        QVERIFY2(rows.size() - 1 >= 628 && rows.size() - 1 <= 629, qPrintable(QString::number(rows.size() - 1)));
        const double first = rows[1].split(',').at(1).toDouble();
        QVERIFY2(first >= 19.95 && first < 19.95 + 0.016, qPrintable(QString::number(first)));
        QCOMPARE(rows.last().split(',').at(1).toDouble(), 30.0);
    }

    void faultsWhileOneIsPending_makeOneRecording()
    {
        QTemporaryDir dir;
        FaultRecorder recorder(ringOf(5.0), {dir.path(), 10.0, 0.05, 20});
        QSignalSpy recorded(&recorder, &FaultRecorder::recorded);
        recorder.onFault(QStringLiteral("following error on joint 3"));
        recorder.onFault(QStringLiteral("quick stop: following error on joint 3"));
        QVERIFY(recorded.wait(2000));
        QTest::qWait(200);
        QCOMPARE(recorded.size(), 1);
        QCOMPARE(recorded.first().at(1).toString(), QStringLiteral("following error on joint 3")); // the first cause
        QCOMPARE(QDir(dir.path()).entryList({QStringLiteral("fault-*.csv")}, QDir::Files).size(), 1);
        // The whole 5 s ring is shorter than `before`: all of it.
        QCOMPARE(rowsOf(recorded.first().at(0).toString()).size() - 1, 313);
    }

    void newestRecordingsAreKept_theOldestRemoved()
    {
        QTemporaryDir dir;
        QFile other(dir.filePath(QStringLiteral("notes.txt"))); // not a recording: left alone
        QVERIFY(other.open(QIODevice::WriteOnly));
        other.close();
        FaultRecorder recorder(ringOf(1.0), {dir.path(), 10.0, 0.0, 3});
        QSignalSpy recorded(&recorder, &FaultRecorder::recorded);
        for (int i = 0; i < 5; ++i) {
            recorder.onFault(QStringLiteral("fault %1").arg(i));
            QVERIFY(recorded.wait(2000));
            QTest::qWait(5); // the names have milliseconds
        }
        QCOMPARE(recorded.size(), 5);
        const QStringList kept = QDir(dir.path()).entryList({QStringLiteral("fault-*.csv")}, QDir::Files, QDir::Name);
        QStringList newest;
        for (int i = 2; i < 5; ++i)
            newest << QFileInfo(recorded.at(i).at(0).toString()).fileName();
        QCOMPARE(kept, newest);
        QVERIFY(other.exists());
    }

    void flush_writesAPendingRecordingAtOnce()
    {
        QTemporaryDir dir;
        FaultRecorder recorder(ringOf(2.0), {dir.path(), 10.0, 60.0, 20});
        QSignalSpy recorded(&recorder, &FaultRecorder::recorded);
        recorder.flush(); // nothing pending: nothing written
        QVERIFY(recorded.isEmpty());
        recorder.onFault(QStringLiteral("e-stop: closing"));
        recorder.flush();
        QCOMPARE(recorded.size(), 1);
        QVERIFY(QFile::exists(recorded.first().at(0).toString()));
    }

    void folderThatCannotBeWritten_orNoTelemetry_isReported()
    {
        QTemporaryDir dir;
        QFile file(dir.filePath(QStringLiteral("a-file")));
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.close();
        FaultRecorder blocked(ringOf(1.0), {file.fileName() + QStringLiteral("/faults"), 10.0, 0.0, 20});
        QSignalSpy failed(&blocked, &FaultRecorder::failed);
        blocked.onFault(QStringLiteral("following error"));
        QVERIFY(failed.wait(2000));
        QVERIFY2(failed.first().at(0).toString().contains(file.fileName()), qPrintable(failed.first().at(0).toString()));

        FaultRecorder empty(std::make_shared<TelemetryBuffer>(), {dir.path(), 10.0, 0.0, 20});
        QSignalSpy nothing(&empty, &FaultRecorder::failed);
        empty.onFault(QStringLiteral("bus 1 lost"));
        QVERIFY(nothing.wait(2000));
        QVERIFY(nothing.first().at(0).toString().contains(QLatin1String("no telemetry")));
        // A broken option does not make it record nothing or forever.
        FaultRecorder huge(ringOf(1.0), {dir.path(), 1e300, 1e300, 20}); // a wait of 1e300 s would overflow the timer
        QSignalSpy hugeRecorded(&huge, &FaultRecorder::recorded);
        huge.onFault(QStringLiteral("following error"));
        QVERIFY(hugeRecorded.wait(3000));
        FaultRecorder odd(ringOf(1.0), {dir.path(), std::nan(""), -1.0, 0});
        QSignalSpy oddRecorded(&odd, &FaultRecorder::recorded);
        odd.onFault(QString());
        QVERIFY(oddRecorded.wait(3000));
        QCOMPARE(oddRecorded.first().at(1).toString(), QStringLiteral("fault"));
    }
};

QTEST_GUILESS_MAIN(TestFaultRecorder)
#include "test_fault_recorder.moc"
