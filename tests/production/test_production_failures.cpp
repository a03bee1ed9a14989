// Production database under failure: a writer killed with SIGKILL mid-stream loses no committed record and
// leaves a file that passes integrity_check; a full disk (max_page_count) and a read-only file make writes
// fail without crashing, flip healthy() and call the error handler once, and recover; bad paths, foreign
// files, newer schemas, invalid records and impossible CSV paths are refused with a reason.
#include "file_size_limit.h"
#include "core/production/production_db.h"

#include "production_test_support.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <limits>

#include <sys/types.h>

using namespace deltapick::production;
using namespace deltapick::production::test;

namespace {

/// Reads "committed N" lines of the child until N ≥ @p target or 15 s passed. @return the last N, −1 if none
int readCommitted(QProcess &child, int target, QByteArray *pending)
{
    int last = -1;
    QElapsedTimer clock;
    clock.start();
    while (last < target && clock.elapsed() < 15000 && child.state() == QProcess::Running) {
        child.waitForReadyRead(200);
        pending->append(child.readAllStandardOutput());
        qsizetype newline;
        while ((newline = pending->indexOf('\n')) >= 0) {
            const QByteArray line = pending->left(newline);
            pending->remove(0, newline + 1);
            if (line.startsWith("committed "))
                last = line.mid(10).toInt();
        }
    }
    return last;
}

} // namespace

class TestProductionFailures : public QObject
{
    Q_OBJECT

private slots:
    void init()
    {
        QTest::failOnWarning(QRegularExpression(QStringLiteral(".*")));
    }

    void killedWriter_keepsEveryCommittedRecord()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("killed.sqlite"));
        int first = 1;
        for (int round = 0; round < 3; ++round) {
            QProcess child;
            child.setProcessChannelMode(QProcess::SeparateChannels);
            child.start(QStringLiteral(DELTAPICK_CRASH_WRITER), {path, QString::number(first)});
            QVERIFY2(child.waitForStarted(5000), qPrintable(child.errorString()));
            QByteArray pending;
            const int target = first + 150 + 97 * round; // a different point in the stream each round
            const int seen = readCommitted(child, target, &pending);
            QVERIFY2(seen >= target, qPrintable(QString::fromUtf8(child.readAllStandardError())));
            QCOMPARE(::kill(static_cast<pid_t>(child.processId()), SIGKILL), 0);
            QVERIFY(child.waitForFinished(5000));
            QCOMPARE(child.exitStatus(), QProcess::CrashExit);
            pending.append(child.readAllStandardOutput());
            int committed = seen;
            for (const QByteArray &line : pending.split('\n'))
                if (line.startsWith("committed "))
                    committed = std::max(committed, line.mid(10).toInt());

            ProductionDb db;
            QString error;
            QVERIFY2(db.open(path, &error), qPrintable(error));
            QString findings;
            QVERIFY2(db.checkIntegrity(&findings), qPrintable(findings));
            const QVector<RunRecord> runs = db.runs();
            QCOMPARE(runs.size(), round + 1);
            QVERIFY(std::isnan(runs.last().finishedAt));
            const QVector<PartRecord> parts = db.parts(runs.last().id);
            // Every reported commit is there, in order; at most the one being written after it too.
            QVERIFY2(parts.size() >= committed - first + 1,
                     qPrintable(QStringLiteral("%1 rows, %2 reported").arg(parts.size()).arg(committed - first + 1)));
            QVERIFY(parts.size() <= committed - first + 2);
            qInfo("round %d: killed after %d reported commits, %lld rows found", round, committed - first + 1,
                  static_cast<long long>(parts.size()));
            for (qsizetype i = 0; i < parts.size(); ++i)
                QCOMPARE(parts[i].trackId, first + static_cast<int>(i));
            QVERIFY(db.healthy());
            first = committed + 10;
        }
    }

    void fullDisk_failsHealthyFalse_handlerOnce_thenRecovers()
    {
        QTemporaryDir dir;
        ProductionDb db;
        QVERIFY(db.open(dir.filePath(QStringLiteral("full.sqlite"))));
        const qint64 run = db.startRun(QStringLiteral("full"), {});
        QStringList handled;
        db.setErrorHandler([&](const QString &message) { handled.append(message); });
        QVERIFY(db.setMaxPageCountForTest(1) > 0); // SQLite keeps it at the current size

        PartRecord big = pickedPart(run, 0, 100.0, 1.0, 0.1);
        big.bin = QString(3000, QLatin1Char('b'));
        int stored = 0;
        int failed = 0;
        for (int i = 0; i < 40; ++i) {
            big.trackId = i;
            if (db.recordPart(big))
                ++stored;
            else
                ++failed;
        }
        qInfo("max_page_count: %d parts stored, %d refused; handler got \"%s\"", stored, failed,
              qPrintable(handled.value(0)));
        QVERIFY(failed >= 30);
        QVERIFY2(db.lastError().contains(QStringLiteral("full")), qPrintable(db.lastError()));
        QVERIFY(!db.healthy());
        QCOMPARE(handled.size(), 1);
        QVERIFY(handled.first().contains(QStringLiteral("full")));
        QCOMPARE(db.recordAlarm(run, 1.0, QStringLiteral("alarm"), QStringLiteral("database"),
                                QString(5000, QLatin1Char('m'))),
                 -1);
        QCOMPARE(handled.size(), 1); // same failure: no second call
        QCOMPARE(db.parts(run).size(), stored);

        QVERIFY(db.setMaxPageCountForTest(1000000) >= 1000000);
        QVERIFY2(db.recordPart(big), qPrintable(db.lastError()));
        QVERIFY(db.healthy());
        QCOMPARE(db.parts(run).size(), stored + 1);
        QVERIFY(db.checkIntegrity());

        // A later, different failure is reported again.
        QVERIFY(db.setReadOnlyForTest(true));
        QVERIFY(!db.recordPart(big));
        QVERIFY(!db.healthy());
        QCOMPARE(handled.size(), 2);
        QVERIFY2(handled.last().contains(QStringLiteral("readonly")), qPrintable(handled.last()));
        QVERIFY(!db.recordStateChange(run, 1.0, QStringLiteral("a"), QStringLiteral("b"), {}));
        QCOMPARE(handled.size(), 2);
        QVERIFY(db.setReadOnlyForTest(false));
        QVERIFY(db.recordStateChange(run, 1.0, QStringLiteral("a"), QStringLiteral("b"), {}));
        QVERIFY(db.healthy());
    }

    void badPaths_andForeignFiles_areRefused()
    {
        QTemporaryDir dir;
        const QString regularFile = dir.filePath(QStringLiteral("x.txt"));
        const QByteArray text = QByteArray("this is a text file, not a database\n").repeated(50);
        {
            QFile f(regularFile);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(text);
        }
        ProductionDb db;
        QString error;
        QVERIFY(!db.open(regularFile + QStringLiteral("/db.sqlite"), &error));
        QVERIFY2(error.contains(QStringLiteral("cannot create the folder")), qPrintable(error));
        QVERIFY(!db.isOpen() && !db.healthy());
        QVERIFY(!db.recordPart(pickedPart(1, 1, 1.0, 1.0, 1.0)));
        QVERIFY(db.lastError().contains(QStringLiteral("not open")));
        QCOMPARE(db.startRun(QStringLiteral("x"), {}), -1);
        QVERIFY(db.parts(0).isEmpty());

        QVERIFY(!db.open(regularFile, &error));
        QVERIFY2(error.contains(QStringLiteral("not a DeltaPick production database")), qPrintable(error));
        QFile unchanged(regularFile);
        QVERIFY(unchanged.open(QIODevice::ReadOnly));
        QCOMPARE(unchanged.readAll(), text);

        QVERIFY(!db.open(dir.path(), &error));
        QVERIFY2(error.contains(QStringLiteral("not a file")), qPrintable(error));
        QVERIFY(!db.open(QString(), &error));
        QVERIFY(error.contains(QStringLiteral("empty")));

        const QString foreign = dir.filePath(QStringLiteral("foreign.sqlite"));
        QVERIFY(withRawConnection(foreign, [](QSqlDatabase &raw) {
            QSqlQuery q(raw);
            QVERIFY(q.exec(QStringLiteral("CREATE TABLE recipes (name TEXT)")));
        }));
        QVERIFY(!db.open(foreign, &error));
        QVERIFY2(error.contains(QStringLiteral("not a DeltaPick production database")), qPrintable(error));

        const QString newer = dir.filePath(QStringLiteral("newer.sqlite"));
        QVERIFY(db.open(newer));
        db.close();
        QVERIFY(withRawConnection(newer, [](QSqlDatabase &raw) {
            QSqlQuery q(raw);
            QVERIFY(q.exec(QStringLiteral("PRAGMA user_version = 99")));
        }));
        QVERIFY(!db.open(newer, &error));
        QVERIFY2(error.contains(QStringLiteral("newer")) && error.contains(QStringLiteral("99")), qPrintable(error));

        const QString empty = dir.filePath(QStringLiteral("empty.sqlite"));
        QVERIFY(QFile(empty).open(QIODevice::WriteOnly)); // 0 bytes: becomes a new database
        QVERIFY2(db.open(empty, &error), qPrintable(error));
        QVERIFY(db.checkIntegrity());
    }

    void invalidRecords_areRejected_withoutHealthChange()
    {
        QTemporaryDir dir;
        ProductionDb db;
        QVERIFY(db.open(dir.filePath(QStringLiteral("rejects.sqlite"))));
        int handlerCalls = 0;
        db.setErrorHandler([&](const QString &) { ++handlerCalls; });
        const qint64 run = db.startRun(QStringLiteral("r"), {});

        PartRecord p = pickedPart(run, 1, kUnknown, 1.0, 0.1);
        QVERIFY(!db.recordPart(p));
        QVERIFY2(db.lastError().contains(QStringLiteral("seenAt = nan")), qPrintable(db.lastError()));
        p = pickedPart(run, 1, 1.0, -0.5, 0.1);
        QVERIFY(!db.recordPart(p));
        QVERIFY(db.lastError().contains(QStringLiteral("cycleTime = -0.5")));
        p = pickedPart(run, 1, 1.0, 1.0, std::numeric_limits<double>::infinity());
        QVERIFY(!db.recordPart(p));
        QVERIFY(db.lastError().contains(QStringLiteral("latency = inf")));
        QVERIFY(!db.recordPart(missedPart(run, 1, 1.0, QString())));
        QVERIFY(db.lastError().contains(QStringLiteral("reason")));
        p = pickedPart(run, 1, 1.0, 1.0, 0.1);
        p.reason = QStringLiteral("dropped");
        QVERIFY(!db.recordPart(p));
        QVERIFY(!db.recordPart(pickedPart(run + 41, 1, 1.0, 1.0, 0.1))); // no such run: foreign key
        QVERIFY2(db.lastError().contains(QStringLiteral("FOREIGN KEY")), qPrintable(db.lastError()));
        QCOMPARE(db.recordAlarm(run, 1.0, QStringLiteral("critical"), QStringLiteral("io"), QStringLiteral("x")),
                 -1);
        QVERIFY(db.lastError().contains(QStringLiteral("severity = \"critical\"")));
        QCOMPARE(db.recordAlarm(run + 41, 1.0, QStringLiteral("info"), QStringLiteral("io"), QStringLiteral("x")),
                 -1);
        QVERIFY(!db.recordStateChange(run, kUnknown, QStringLiteral("a"), QStringLiteral("b"), {}));
        QVERIFY(!db.recordStateChange(run, 1.0, QStringLiteral("a"), QString(), {}));
        QVERIFY(!db.finishRun(run + 41, QStringLiteral("x")));
        QVERIFY(db.lastError().contains(QString::number(run + 41)));

        QVERIFY(db.healthy());
        QCOMPARE(handlerCalls, 0);
        QVERIFY(db.parts(run).isEmpty());
        QVERIFY(db.recordPart(pickedPart(run, 1, 1.0, 1.0, 0.1)));
    }

    void csvExport_toImpossiblePath_failsAndLeavesNoFile()
    {
        QTemporaryDir dir;
        ProductionDb db;
        QVERIFY(db.open(dir.filePath(QStringLiteral("csv.sqlite"))));
        const qint64 run = db.startRun(QStringLiteral("csv"), {});
        QVERIFY(db.recordPart(pickedPart(run, 1, 1.0, 1.0, 0.1)));
        QVERIFY(db.recordAlarm(run, 1.0, QStringLiteral("info"), QStringLiteral("io"), QStringLiteral("x")) > 0);
        const QString regularFile = dir.filePath(QStringLiteral("x.txt"));
        QVERIFY(QFile(regularFile).open(QIODevice::WriteOnly));
        const QStringList before = QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden);

        QString error;
        QVERIFY(!db.exportPartsCsv(regularFile + QStringLiteral("/parts.csv"), run, &error));
        QVERIFY2(error.contains(QStringLiteral("parts.csv")) && error.size() > 40, qPrintable(error));
        QVERIFY(!db.exportAlarmsCsv(regularFile + QStringLiteral("/alarms.csv"), run, &error));
        QVERIFY(!error.isEmpty());
        QVERIFY(!db.exportPartsCsv(dir.path(), run, &error)); // a folder
        QVERIFY(!error.isEmpty());
        QVERIFY(!db.exportPartsCsv(QString(), run, &error));
        QVERIFY(error.contains(QStringLiteral("empty")));
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden), before);

        // A full disk after a partial write: refused, and no truncated export is left (QSaveFile's
        // commit() renamed it into place: the failed flush of its buffer went unnoticed).
        {
            deltapick::testsupport::FileSizeLimit limit(64);
            QVERIFY(limit.ok());
            QVERIFY2(!db.exportPartsCsv(dir.filePath(QStringLiteral("full.csv")), run, &error), "a truncated export was reported as written");
        }
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("full.csv"))));

        db.close();
        QVERIFY(!db.exportPartsCsv(dir.filePath(QStringLiteral("closed.csv")), run, &error));
        QVERIFY(error.contains(QStringLiteral("not open")));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("closed.csv"))));
    }
};

QTEST_GUILESS_MAIN(TestProductionFailures)
#include "test_production_failures.moc"
