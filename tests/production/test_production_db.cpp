// Production database, normal use: round trips of parts, alarms, state changes and runs; statistics of a
// run agree with summarise() and the hand-checked numbers; acknowledgement; two databases at once;
// reopening keeps the data; NaN ↔ NULL; CSV content and quoting; the per-record write time.
#include "core/production/production_db.h"
#include "core/production/statistics.h"

#include "production_test_support.h"

#include <QElapsedTimer>
#include <QFile>
#include <QJsonObject>
#include <QLocale>
#include <QRegularExpression>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <numeric>

using namespace deltapick::production;
using namespace deltapick::production::test;

class TestProductionDb : public QObject
{
    Q_OBJECT

private:
    QString dbPath(const QTemporaryDir &dir, const char *name = "production.sqlite")
    {
        return dir.filePath(QLatin1String(name));
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
    }

    void init()
    {
        // Covers "QSqlDatabasePrivate::removeDatabase: connection ... is still in use" and any other.
        QTest::failOnWarning(QRegularExpression(QStringLiteral(".*")));
    }

    void open_createsFolderAndFile_andDefaultPathIsAppData()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("deep/er/production.sqlite"));
        ProductionDb db;
        QString error;
        QVERIFY2(db.open(path, &error), qPrintable(error));
        QVERIFY(db.isOpen());
        QVERIFY(db.healthy());
        QVERIFY(QFile::exists(path));
        QVERIFY(db.checkIntegrity());
        QVERIFY(withRawConnection(path, [](QSqlDatabase &raw) {
            QSqlQuery q(raw);
            QVERIFY(q.exec(QStringLiteral("PRAGMA journal_mode")) && q.next());
            QCOMPARE(q.value(0).toString(), QStringLiteral("wal"));
            QVERIFY(q.exec(QStringLiteral("PRAGMA user_version")) && q.next());
            QCOMPARE(q.value(0).toInt(), 1);
        }));
        QVERIFY(ProductionDb::defaultPath().endsWith(QStringLiteral("/production.sqlite")));
        // In the documented place, $XDG_DATA_HOME/deltapick (Qt's AppDataLocation adds "DeltaPick/").
        QCOMPARE(ProductionDb::defaultPath(),
                 QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation)
                     + QStringLiteral("/deltapick/production.sqlite"));
    }

    void roundTrip_partsAlarmsStateChangesRuns()
    {
        QTemporaryDir dir;
        ProductionDb db;
        QVERIFY(db.open(dbPath(dir)));
        const double before = static_cast<double>(QDateTime::currentMSecsSinceEpoch()) / 1000.0 - 0.01;
        QJsonObject settings{{QStringLiteral("speed"), 0.3}, {QStringLiteral("detector"), QStringLiteral("fast")}};
        const qint64 run = db.startRun(QStringLiteral("shift 1"), settings);
        QVERIFY2(run >= 1, qPrintable(db.lastError()));

        PartRecord picked = pickedPart(run, 11, 1.7e9 + 0.25, 0.875, 0.0625);
        PartRecord missed = missedPart(run, 12, 1.7e9 + 1.5, MissReason::Dropped);
        missed.latency = 0.03125;
        QVERIFY2(db.recordPart(picked), qPrintable(db.lastError()));
        QVERIFY(db.recordPart(missed));
        const qint64 a1 = db.recordAlarm(run, 1.7e9 + 2.0, QStringLiteral("warning"), QStringLiteral("camera"),
                                         QStringLiteral("frame dropped"));
        AlarmRecord outside;
        outside.time = 1.7e9 + 3.0;
        outside.severity = QStringLiteral("alarm");
        outside.source = QStringLiteral("drives");
        outside.message = QStringLiteral("drive 2 fault");
        const qint64 a2 = db.recordAlarm(outside);
        QVERIFY(a1 >= 1 && a2 > a1);
        QVERIFY(db.recordStateChange(run, 1.7e9 + 5.0, QStringLiteral("running"), QStringLiteral("fault"),
                                     QStringLiteral("drive 2 fault")));
        QVERIFY(db.recordStateChange({run, 1.7e9 + 4.0, QStringLiteral("idle"), QStringLiteral("running"),
                                      QStringLiteral("operator start")}));
        QVERIFY(db.finishRun(run, QStringLiteral("1 of 2 picked")));

        const QVector<PartRecord> parts = db.parts(run);
        QCOMPARE(parts.size(), 2);
        QCOMPARE(parts[0].trackId, 11);
        QCOMPARE(parts[0].partClass, QStringLiteral("red_disc"));
        QCOMPARE(parts[0].seenAt, picked.seenAt);
        QCOMPARE(parts[0].decidedAt, picked.decidedAt);
        QCOMPARE(parts[0].outcome, PartOutcome::Picked);
        QVERIFY(parts[0].reason.isEmpty());
        QCOMPARE(parts[0].cycleTime, 0.875);
        QCOMPARE(parts[0].latency, 0.0625);
        QCOMPARE(parts[0].bin, QStringLiteral("A"));
        QCOMPARE(parts[1].outcome, PartOutcome::Missed);
        QCOMPARE(parts[1].reason, QStringLiteral("dropped"));
        QVERIFY(std::isnan(parts[1].cycleTime));
        QCOMPARE(parts[1].latency, 0.03125);

        const QVector<AlarmRecord> all = db.alarms(0, 0, false);
        QCOMPARE(all.size(), 2);
        QCOMPARE(all[0].id, a2); // newest first
        QCOMPARE(all[0].runId, 0);
        QCOMPARE(all[0].message, QStringLiteral("drive 2 fault"));
        QCOMPARE(all[1].source, QStringLiteral("camera"));
        QCOMPARE(all[1].severity, QStringLiteral("warning"));
        QVERIFY(!all[1].acknowledged);
        QVERIFY(std::isnan(all[1].acknowledgedAt));
        QCOMPARE(db.alarms(run, 0, false).size(), 1);
        QCOMPARE(db.alarms(0, 1, false).size(), 1);

        const QVector<StateChange> changes = db.stateChanges(run);
        QCOMPARE(changes.size(), 2);
        QCOMPARE(changes[0].to, QStringLiteral("running")); // time order
        QCOMPARE(changes[1].from, QStringLiteral("running"));
        QCOMPARE(changes[1].reason, QStringLiteral("drive 2 fault"));

        const QVector<RunRecord> runs = db.runs();
        QCOMPARE(runs.size(), 1);
        QCOMPARE(runs[0].description, QStringLiteral("shift 1"));
        QCOMPARE(runs[0].settings, settings);
        QCOMPARE(runs[0].summary, QStringLiteral("1 of 2 picked"));
        QVERIFY(runs[0].startedAt >= before && runs[0].finishedAt >= runs[0].startedAt);
        QVERIFY(db.healthy());
    }

    void statistics_ofRun_matchSummariseAndHand()
    {
        QTemporaryDir dir;
        ProductionDb db;
        QVERIFY(db.open(dbPath(dir)));
        const qint64 run1 = db.startRun(QStringLiteral("a"), {});
        const qint64 run2 = db.startRun(QStringLiteral("b"), {});
        // Run 1: picks with cycle 1.0 1.2 0.8 over 1000 → 1030 s, one out of reach, one window passed.
        QVector<PartRecord> records{pickedPart(run1, 1, 1000.0, 1.0, 0.05), pickedPart(run1, 2, 1010.0, 1.2, 0.07),
                                    missedPart(run1, 3, 1015.0, MissReason::OutOfReach),
                                    missedPart(run1, 4, 1020.0, MissReason::WindowPassed),
                                    pickedPart(run1, 5, 1028.0, 0.8, 0.06)};
        for (const PartRecord &p : records)
            QVERIFY(db.recordPart(p));
        QVERIFY(db.recordPart(pickedPart(run2, 1, 5000.0, 3.0, 0.2)));

        const ProductionStatistics s = db.statistics(run1);
        QCOMPARE(s.parts, 5);
        QCOMPARE(s.picked, 3);
        QCOMPARE(s.missed, 2);
        QCOMPARE(s.successRate, 0.6);
        QCOMPARE(s.reachableSuccessRate, 0.75);  // 3 / 4
        QCOMPARE(s.picksPerMinute, 6.0);         // 3 picks over 1000 → 1030 s
        QCOMPARE(s.cycleP50, 1.0);
        QCOMPARE(s.cycleMax, 1.2);
        QVERIFY(qFuzzyCompare(s.cycleMean, 1.0));
        QCOMPARE(s.latencyP95, 0.07);
        const ProductionStatistics memory = summarise(records);
        QCOMPARE(s.cycleP95, memory.cycleP95);
        QCOMPARE(s.latencyMean, memory.latencyMean);
        QCOMPARE(s.missesByReason, memory.missesByReason);

        const ProductionStatistics everything = db.statistics(0);
        QCOMPARE(everything.parts, 6);
        QCOMPARE(everything.picked, 4);
        QCOMPARE(everything.cycleMax, 3.0);
    }

    void acknowledgeAlarm_setsTimeOnce_andFiltersUnacknowledged()
    {
        QTemporaryDir dir;
        ProductionDb db;
        QVERIFY(db.open(dbPath(dir)));
        const qint64 first = db.recordAlarm(0, 100.0, QStringLiteral("alarm"), QStringLiteral("io"),
                                            QStringLiteral("e-stop"));
        const qint64 second = db.recordAlarm(0, 101.0, QStringLiteral("info"), QStringLiteral("cell"),
                                             QStringLiteral("homed"));
        const double before = static_cast<double>(QDateTime::currentMSecsSinceEpoch()) / 1000.0 - 0.01;
        QVERIFY2(db.acknowledgeAlarm(first), qPrintable(db.lastError()));
        const QVector<AlarmRecord> open = db.alarms(0, 0, true);
        QCOMPARE(open.size(), 1);
        QCOMPARE(open[0].id, second);
        const AlarmRecord acked = db.alarms(0, 0, false).last();
        QCOMPARE(acked.id, first);
        QVERIFY(acked.acknowledged);
        QVERIFY(acked.acknowledgedAt >= before);
        QTest::qWait(20);
        QVERIFY(db.acknowledgeAlarm(first)); // again: true, first time kept
        QCOMPARE(db.alarms(0, 0, false).last().acknowledgedAt, acked.acknowledgedAt);
        QVERIFY(!db.acknowledgeAlarm(second + 100));
        QVERIFY(db.lastError().contains(QString::number(second + 100)));
        QVERIFY(db.healthy());
    }

    void twoDatabases_atOnce_andTwoInstancesOnOneFile()
    {
        QTemporaryDir dir;
        ProductionDb a;
        ProductionDb b;
        QVERIFY(a.open(dbPath(dir, "a.sqlite")));
        QVERIFY(b.open(dbPath(dir, "b.sqlite")));
        const qint64 runA = a.startRun(QStringLiteral("a"), {});
        const qint64 runB = b.startRun(QStringLiteral("b"), {});
        QVERIFY(a.recordPart(pickedPart(runA, 1, 10.0, 1.0, 0.1)));
        QVERIFY(b.recordPart(pickedPart(runB, 1, 10.0, 1.0, 0.1)));
        QVERIFY(b.recordPart(missedPart(runB, 2, 11.0, MissReason::Aborted)));
        QCOMPARE(a.parts(0).size(), 1);
        QCOMPARE(b.parts(0).size(), 2);
        a.close();
        QVERIFY(!a.isOpen());
        QVERIFY(!a.healthy());
        QVERIFY(b.recordPart(missedPart(runB, 3, 12.0, MissReason::LostInView)));

        ProductionDb reader;
        QVERIFY(reader.open(dbPath(dir, "b.sqlite")));
        QCOMPARE(reader.parts(runB).size(), 3);
        QVERIFY(b.recordPart(missedPart(runB, 4, 13.0, MissReason::LostInView)));
        QCOMPARE(reader.parts(runB).size(), 4); // sees the other connection's commit
    }

    void reopen_afterClose_keepsData()
    {
        QTemporaryDir dir;
        qint64 run = 0;
        {
            ProductionDb db;
            QVERIFY(db.open(dbPath(dir)));
            run = db.startRun(QStringLiteral("before"), {});
            QVERIFY(db.recordPart(pickedPart(run, 1, 10.0, 1.0, 0.1)));
            db.close();
            db.close(); // idempotent
            QVERIFY(db.open(dbPath(dir)));
            QCOMPARE(db.parts(run).size(), 1);
            QVERIFY(db.recordPart(pickedPart(run, 2, 11.0, 1.0, 0.1)));
        } // destructor closes
        ProductionDb again;
        QVERIFY(again.open(dbPath(dir)));
        QCOMPARE(again.parts(run).size(), 2);
        QCOMPARE(again.runs().size(), 1);
        again.close();
        QVERIFY(!QFile::exists(dbPath(dir) + QStringLiteral("-wal"))); // folded into the file on close
    }

    void nanFields_storedAsNull_readBackNaN()
    {
        QTemporaryDir dir;
        ProductionDb db;
        QVERIFY(db.open(dbPath(dir)));
        const qint64 run = db.startRun(QStringLiteral("nan"), {});
        QVERIFY(db.recordPart(missedPart(run, 1, 10.0, MissReason::LostInView)));   // cycle, latency NaN
        QVERIFY(db.recordPart(pickedPart(run, 2, 11.0, kUnknown, kUnknown)));
        QVERIFY(db.recordPart(pickedPart(run, 3, 12.0, 0.5, 0.0)));
        db.close();
        QVERIFY(withRawConnection(dbPath(dir), [](QSqlDatabase &raw) {
            QSqlQuery q(raw);
            QVERIFY(q.exec(QStringLiteral("SELECT count(*) FROM parts WHERE cycle_time IS NULL AND latency IS NULL")));
            QVERIFY(q.next());
            QCOMPARE(q.value(0).toInt(), 2);
        }));
        QVERIFY(db.open(dbPath(dir)));
        const QVector<PartRecord> parts = db.parts(run);
        QCOMPARE(parts.size(), 3);
        QVERIFY(std::isnan(parts[1].cycleTime) && std::isnan(parts[1].latency));
        QCOMPARE(parts[2].latency, 0.0);
        QCOMPARE(db.statistics(run).latencyP50, 0.0); // the one known latency
    }

    void csvExport_quotingTimesAndLocale()
    {
        QTemporaryDir dir;
        ProductionDb db;
        QVERIFY(db.open(dbPath(dir)));
        const QLocale previous;
        QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany)); // decimal comma locale
        const qint64 run = db.startRun(QStringLiteral("csv"), {});
        PartRecord p = pickedPart(run, 7, 1700000000.125, 0.8125, kUnknown);
        p.partClass = QStringLiteral("red, round");
        p.decidedAt = 1700000001.5;
        QVERIFY(db.recordPart(p));
        QVERIFY(db.recordPart(missedPart(run, 8, 1700000002.0, MissReason::OutOfReach)));
        const QString tricky = QStringLiteral("Drive 2, axis \"B\"\nfault");
        const qint64 alarm = db.recordAlarm(run, 1700000003.007, QStringLiteral("alarm"), QStringLiteral("drives"),
                                            tricky);
        const qint64 acked = db.recordAlarm(run, 1700000004.0, QStringLiteral("info"), QStringLiteral("cell"),
                                            QStringLiteral("ok"));
        QVERIFY(db.acknowledgeAlarm(acked));

        const QString partsCsv = dir.filePath(QStringLiteral("parts.csv"));
        QString error;
        QVERIFY2(db.exportPartsCsv(partsCsv, run, &error), qPrintable(error));
        QFile pf(partsCsv);
        QVERIFY(pf.open(QIODevice::ReadOnly));
        const QString partsText = QString::fromUtf8(pf.readAll());
        QCOMPARE(partsText,
                 QStringLiteral("run_id,track_id,part_class,seen_at,decided_at,outcome,reason,reason_text,"
                                "cycle_time_s,latency_s,bin\r\n"
                                "%1,7,\"red, round\",2023-11-14T22:13:20.125Z,2023-11-14T22:13:21.500Z,picked,,,"
                                "0.812500,,A\r\n"
                                "%1,8,blue_square,2023-11-14T22:13:22.000Z,2023-11-14T22:13:25.000Z,missed,"
                                "out_of_reach,intercept outside the workspace or pick window,,,\r\n")
                     .arg(run));

        const QString alarmsCsv = dir.filePath(QStringLiteral("alarms.csv"));
        QVERIFY2(db.exportAlarmsCsv(alarmsCsv, run, &error), qPrintable(error));
        QFile af(alarmsCsv);
        QVERIFY(af.open(QIODevice::ReadOnly));
        const QString alarmsText = QString::fromUtf8(af.readAll());
        const QString expectedStart =
            QStringLiteral("id,run_id,time,severity,source,message,acknowledged,acknowledged_at\r\n"
                           "%1,%2,2023-11-14T22:13:23.007Z,alarm,drives,\"Drive 2, axis \"\"B\"\"\nfault\",0,\r\n"
                           "%3,%2,2023-11-14T22:13:24.000Z,info,cell,ok,1,")
                .arg(alarm)
                .arg(run)
                .arg(acked);
        QVERIFY2(alarmsText.startsWith(expectedStart), qPrintable(alarmsText));
        const QString ackTime = alarmsText.mid(expectedStart.size());
        QVERIFY2(QRegularExpression(QStringLiteral("^\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\d\\.\\d{3}Z\r\n$"))
                     .match(ackTime)
                     .hasMatch(),
                 qPrintable(ackTime));
        QLocale::setDefault(previous);
    }

    void writeTime_perRecord_isBelowTwoMilliseconds()
    {
        QTemporaryDir dir;
        ProductionDb db;
        QVERIFY(db.open(dbPath(dir)));
        const qint64 run = db.startRun(QStringLiteral("timing"), {});
        constexpr int kRecords = 500;
        std::vector<double> ms;
        ms.reserve(kRecords);
        QElapsedTimer timer;
        for (int i = 0; i < kRecords; ++i) {
            const PartRecord p = i % 4 == 0 ? missedPart(run, i, 1000.0 + i, MissReason::WindowPassed)
                                            : pickedPart(run, i, 1000.0 + i, 0.9, 0.05);
            timer.start();
            const bool ok = db.recordPart(p);
            ms.push_back(static_cast<double>(timer.nsecsElapsed()) / 1e6);
            QVERIFY(ok);
        }
        const double mean = std::accumulate(ms.begin(), ms.end(), 0.0) / kRecords;
        const double median = percentile(ms, 50.0);
        qInfo("recordPart over %d records: mean %.3f ms, median %.3f ms, p99 %.3f ms, max %.3f ms", kRecords,
              mean, median, percentile(ms, 99.0), percentile(ms, 100.0));
        QVERIFY2(median < 2.0, qPrintable(QStringLiteral("median %1 ms").arg(median)));
        QCOMPARE(db.parts(run).size(), kRecords);
    }
};

QTEST_GUILESS_MAIN(TestProductionDb)
#include "test_production_db.moc"
