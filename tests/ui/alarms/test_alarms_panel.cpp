/// The alarms panel: alarms from a temporary production database listed newest first with their
/// severity colour, acknowledgements that persist in the file, the filters, the unacknowledged count
/// signal, the history of earlier runs, the CSV export; without a database (memory only), and with a
/// database that is closed or read-only (a message, the alarms still listed, nothing crashes).

#include "core/production/production_db.h"
#include "ui/alarms/alarms_panel.h"
#include "ui/common/status_colors.h"

#include <QDateTime>
#include <QElapsedTimer>
#include <QFile>
#include <QItemSelectionModel>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>

using namespace deltapick;
using namespace deltapick::ui;

namespace {

double now() { return double(QDateTime::currentMSecsSinceEpoch()) / 1e3; }

/// What VirtualCell does with the cell's alarm signal: the database's owner records it, then the panel
/// hears about it.
void raiseAlarm(production::ProductionDb &db, qint64 run, AlarmsPanel &panel, double time, const QString &severity,
           const QString &source, const QString &message)
{
    db.recordAlarm(run, time, severity, source, message);
    panel.addAlarm(source, severity, message);
}

QString message(const AlarmsPanel &panel, int row)
{
    return panel.model()->index(row, AlarmTableModel::Message).data().toString();
}

QStringList csvLines(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    QStringList lines = QString::fromUtf8(file.readAll()).split(QStringLiteral("\r\n"));
    if (!lines.isEmpty() && lines.back().isEmpty())
        lines.removeLast();
    return lines;
}

} // namespace

class TestAlarmsPanel : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    production::ProductionDb m_db;
    qint64 m_run = 0;
    double m_t0 = 0.0;

    /// Three alarms of the current run, 1 s apart: a warning, an alarm, an info.
    void raiseThree(AlarmsPanel &panel)
    {
        raiseAlarm(m_db, m_run, panel, m_t0, QStringLiteral("warning"), QStringLiteral("drives"), QStringLiteral("first"));
        raiseAlarm(m_db, m_run, panel, m_t0 + 1, QStringLiteral("alarm"), QStringLiteral("io"), QStringLiteral("second"));
        raiseAlarm(m_db, m_run, panel, m_t0 + 2, QStringLiteral("info"), QStringLiteral("cell"), QStringLiteral("third"));
    }

private slots:
    void init()
    {
        QVERIFY(m_dir.isValid());
        QFile::remove(m_dir.filePath(QStringLiteral("production.sqlite")));
        QString error;
        QVERIFY2(m_db.open(m_dir.filePath(QStringLiteral("production.sqlite")), &error), qPrintable(error));
        m_run = m_db.startRun(QStringLiteral("test"), {});
        QVERIFY(m_run > 0);
        m_t0 = now() - 10.0;
    }

    void cleanup() { m_db.close(); }

    void alarms_listedNewestFirstWithSeverityColour()
    {
        AlarmsPanel panel;
        panel.setDatabase(&m_db, m_run);
        QCOMPARE(panel.model()->rowCount(), 0);
        QVERIFY(panel.problemText().isEmpty());
        raiseThree(panel);
        QTRY_COMPARE(panel.model()->rowCount(), 3); // the coalesced refresh
        QCOMPARE(message(panel, 0), QStringLiteral("third"));
        QCOMPARE(message(panel, 1), QStringLiteral("second"));
        QCOMPARE(message(panel, 2), QStringLiteral("first"));
        const QModelIndex alarm = panel.model()->index(1, AlarmTableModel::SeverityColumn);
        QCOMPARE(alarm.data().toString(), QStringLiteral("alarm"));
        QCOMPARE(alarm.data(Qt::BackgroundRole).value<QColor>(), colors::severityBackground(Severity::Error));
        QCOMPARE(panel.model()->index(2, AlarmTableModel::SeverityColumn).data(Qt::BackgroundRole).value<QColor>(),
                 colors::severityBackground(Severity::Warning));
        QVERIFY(!panel.model()->index(0, AlarmTableModel::SeverityColumn).data(Qt::BackgroundRole).isValid());
        QCOMPARE(panel.model()->index(1, AlarmTableModel::Source).data().toString(), QStringLiteral("io"));
        QVERIFY(panel.model()->index(1, AlarmTableModel::AcknowledgedAt).data().toString().isEmpty());
        QVERIFY(panel.problemText().isEmpty());
        // Recorded by the owner, so listed once, from the database (positive ids), never "not kept".
        for (const AlarmRow &row : panel.model()->rows())
            QVERIFY(row.kept());
    }

    void acknowledgeSelected_persistsInTheFile()
    {
        AlarmsPanel panel;
        panel.setDatabase(&m_db, m_run);
        raiseThree(panel);
        panel.refreshNow();
        panel.table()->selectionModel()->select(panel.model()->index(1, 0),
                                                QItemSelectionModel::Select | QItemSelectionModel::Rows);
        const qint64 id = panel.model()->rows()[1].record.id;
        panel.acknowledgeSelected();
        QVERIFY(!panel.model()->index(1, AlarmTableModel::AcknowledgedAt).data().toString().isEmpty());
        QCOMPARE(panel.unacknowledgedCount(), 2);

        panel.setDatabase(nullptr, 0);
        const QString path = m_db.path();
        m_db.close();
        production::ProductionDb reopened;
        QVERIFY(reopened.open(path));
        const QVector<production::AlarmRecord> all = reopened.alarms(m_run, 0, false);
        QCOMPARE(all.size(), 3);
        for (const production::AlarmRecord &a : all)
            QCOMPARE(a.acknowledged, a.id == id);
        QCOMPARE(reopened.unacknowledgedAlarmCount(m_run), qint64(2));
        AlarmsPanel again;
        again.setDatabase(&reopened, m_run);
        QCOMPARE(again.unacknowledgedCount(), 2);
        QCOMPARE(again.model()->rowCount(), 3);
        again.setDatabase(nullptr, 0);
    }

    void filters_hideAcknowledgedAndOtherSeverities()
    {
        AlarmsPanel panel;
        panel.setDatabase(&m_db, m_run);
        raiseThree(panel);
        panel.refreshNow();
        QVERIFY(m_db.acknowledgeAlarm(panel.model()->rows()[0].record.id)); // "third"
        panel.setUnacknowledgedOnly(true);
        QCOMPARE(panel.model()->rowCount(), 2);
        QCOMPARE(message(panel, 0), QStringLiteral("second"));
        QVERIFY(panel.setSeverityFilter(QStringLiteral("warning")));
        QCOMPARE(panel.model()->rowCount(), 1);
        QCOMPARE(message(panel, 0), QStringLiteral("first"));
        QVERIFY(!panel.setSeverityFilter(QStringLiteral("fatal")));
        QCOMPARE(panel.model()->rowCount(), 1);
        QVERIFY(panel.setSeverityFilter(QString()));
        panel.setUnacknowledgedOnly(false);
        QCOMPARE(panel.model()->rowCount(), 3);
    }

    void unacknowledgedChanged_countsTheCurrentRun()
    {
        AlarmsPanel panel;
        QSignalSpy spy(&panel, &AlarmsPanel::unacknowledgedChanged);
        panel.setDatabase(&m_db, m_run);
        QCOMPARE(spy.size(), 0); // still 0
        raiseThree(panel);
        QTRY_COMPARE(panel.unacknowledgedCount(), 3);
        QCOMPARE(spy.size(), 1);
        QCOMPARE(spy.back().at(0).toInt(), 3);
        panel.acknowledgeAll();
        QCOMPARE(spy.back().at(0).toInt(), 0);
        QCOMPARE(m_db.unacknowledgedAlarmCount(m_run), qint64(0));
        // An alarm outside the current run does not count.
        m_db.recordAlarm(0, m_t0, QStringLiteral("alarm"), QStringLiteral("cell"), QStringLiteral("outside"));
        panel.refreshNow();
        QCOMPARE(panel.unacknowledgedCount(), 0);
        QCOMPARE(spy.size(), 2);
    }

    void refresh_isCoalesced()
    {
        AlarmsPanel panel;
        panel.setDatabase(&m_db, m_run);
        QSignalSpy resets(panel.model(), &QAbstractItemModel::modelReset);
        QElapsedTimer clock;
        clock.start();
        for (int i = 0; i < 40; ++i) {
            raiseAlarm(m_db, m_run, panel, m_t0 + i, QStringLiteral("warning"), QStringLiteral("drives"),
                  QStringLiteral("burst %1").arg(i));
            QTest::qWait(15);
        }
        QTRY_COMPARE(panel.model()->rowCount(), 40);
        const qint64 elapsed = clock.elapsed();
        QVERIFY2(resets.size() <= int(elapsed * AlarmsPanel::kMaxRefreshRate / 1000) + 2,
                 qPrintable(QStringLiteral("%1 refreshes in %2 ms").arg(resets.size()).arg(elapsed)));
        QVERIFY(resets.size() >= 2);
    }

    void history_listsEarlierRuns()
    {
        QVERIFY(m_db.recordAlarm(m_run, m_t0, QStringLiteral("alarm"), QStringLiteral("drives"), QStringLiteral("old run")) > 0);
        QVERIFY(m_db.finishRun(m_run, QStringLiteral("done")));
        const qint64 current = m_db.startRun(QStringLiteral("second"), {});
        AlarmsPanel panel;
        panel.setDatabase(&m_db, current);
        raiseAlarm(m_db, current, panel, m_t0 + 1, QStringLiteral("warning"), QStringLiteral("io"), QStringLiteral("new run"));
        panel.refreshNow();
        QCOMPARE(panel.historyRuns(), (QVector<qint64>{current, 0, m_run}));
        QCOMPARE(panel.viewedRun(), current);
        QCOMPARE(panel.model()->rowCount(), 1);
        QCOMPARE(message(panel, 0), QStringLiteral("new run"));
        QCOMPARE(panel.unacknowledgedCount(), 1); // the old run's alarm is history
        QVERIFY(panel.setViewedRun(m_run));
        QCOMPARE(panel.model()->rowCount(), 1);
        QCOMPARE(message(panel, 0), QStringLiteral("old run"));
        QVERIFY(panel.setViewedRun(0));
        QCOMPARE(panel.model()->rowCount(), 2);
        QVERIFY(!panel.setViewedRun(999));
        QCOMPARE(panel.viewedRun(), 0);
    }

    void exportCsv_writesTheListedAlarmsInTimeOrder()
    {
        AlarmsPanel panel;
        panel.setDatabase(&m_db, m_run);
        raiseThree(panel);
        panel.refreshNow();
        const QString path = m_dir.filePath(QStringLiteral("alarms.csv"));
        QString error;
        QVERIFY2(panel.exportCsv(path, &error), qPrintable(error));
        const QStringList lines = csvLines(path);
        QCOMPARE(lines.size(), 4);
        QCOMPARE(lines[0], QStringLiteral("id,run_id,time,severity,source,message,acknowledged,acknowledged_at"));
        QVERIFY(lines[1].contains(QStringLiteral(",warning,drives,first,0,")));
        QVERIFY(lines[3].contains(QStringLiteral(",info,cell,third,0,")));
        QVERIFY(panel.setSeverityFilter(QStringLiteral("alarm")));
        QVERIFY(panel.exportCsv(path, &error));
        QCOMPARE(csvLines(path).size(), 2);
        QVERIFY(!panel.exportCsv(m_dir.filePath(QStringLiteral("no/such/dir.csv")), &error));
        QVERIFY(!error.isEmpty());
    }

    void noDatabase_keepsAlarmsInMemory()
    {
        AlarmsPanel panel;
        QSignalSpy spy(&panel, &AlarmsPanel::unacknowledgedChanged);
        QVERIFY(panel.problemText().contains(QStringLiteral("not kept")));
        QCOMPARE(panel.historyRuns(), QVector<qint64>{0});
        panel.addAlarm(QStringLiteral("drives"), QStringLiteral("alarm"), QStringLiteral("drive 2 fault"));
        panel.addAlarm(QStringLiteral("camera"), QStringLiteral("warning"), QStringLiteral("frame dropped"));
        QTRY_COMPARE(panel.model()->rowCount(), 2);
        QCOMPARE(panel.unacknowledgedCount(), 2);
        QCOMPARE(spy.back().at(0).toInt(), 2);
        QVERIFY(message(panel, 0).contains(QStringLiteral("frame dropped")));
        QVERIFY(!panel.model()->rows()[0].kept());
        panel.table()->selectionModel()->select(panel.model()->index(0, 0),
                                                QItemSelectionModel::Select | QItemSelectionModel::Rows);
        panel.acknowledgeSelected();
        QCOMPARE(panel.unacknowledgedCount(), 1);
        panel.setUnacknowledgedOnly(true);
        QCOMPARE(panel.model()->rowCount(), 1);
        panel.acknowledgeAll();
        QCOMPARE(panel.unacknowledgedCount(), 0);
        QCOMPARE(panel.model()->rowCount(), 0);
        panel.setUnacknowledgedOnly(false);
        const QString path = m_dir.filePath(QStringLiteral("memory.csv"));
        QString error;
        QVERIFY2(panel.exportCsv(path, &error), qPrintable(error));
        const QStringList lines = csvLines(path);
        QCOMPARE(lines.size(), 3);
        QVERIFY(lines[1].startsWith(QStringLiteral(",,"))); // no database id, no run
        QVERIFY(lines[1].contains(QStringLiteral("drive 2 fault,1,")));
    }

    void closedDatabase_showsAMessageAndKeepsTheAlarms()
    {
        AlarmsPanel panel;
        panel.setDatabase(&m_db, m_run);
        raiseThree(panel);
        panel.refreshNow();
        m_db.close();
        raiseAlarm(m_db, m_run, panel, now(), QStringLiteral("alarm"), QStringLiteral("cell"), QStringLiteral("after close"));
        panel.refreshNow();
        QVERIFY2(panel.problemText().contains(QStringLiteral("not open")), qPrintable(panel.problemText()));
        QCOMPARE(panel.model()->rowCount(), 1);
        QVERIFY(message(panel, 0).contains(QStringLiteral("after close")));
        QVERIFY(!panel.model()->rows()[0].kept());
        QCOMPARE(panel.unacknowledgedCount(), 1);
        panel.acknowledgeAll();
        QCOMPARE(panel.unacknowledgedCount(), 0);
        QString error;
        QVERIFY(!panel.exportCsv(m_dir.filePath(QStringLiteral("closed.csv")), &error));
        QVERIFY(error.contains(QStringLiteral("not open")));
        QVERIFY(!panel.setViewedRun(12345));
    }

    void readOnlyDatabase_listsWhatItCouldNotStore()
    {
        AlarmsPanel panel;
        panel.setDatabase(&m_db, m_run);
        raiseThree(panel);
        panel.refreshNow();
        QVERIFY(m_db.setReadOnlyForTest(true));
        raiseAlarm(m_db, m_run, panel, now(), QStringLiteral("alarm"), QStringLiteral("database"), QStringLiteral("disk full"));
        panel.refreshNow();
        QCOMPARE(panel.model()->rowCount(), 4);
        QCOMPARE(message(panel, 0), QStringLiteral("disk full (not kept)"));
        QVERIFY2(panel.problemText().contains(QStringLiteral("failed")), qPrintable(panel.problemText()));
        QCOMPARE(panel.unacknowledgedCount(), 4);
        panel.table()->selectionModel()->select(panel.model()->index(1, 0),
                                                QItemSelectionModel::Select | QItemSelectionModel::Rows);
        panel.acknowledgeSelected(); // a database row: the write is refused
        QVERIFY2(panel.problemText().contains(QStringLiteral("Could not acknowledge")), qPrintable(panel.problemText()));
        QCOMPARE(panel.unacknowledgedCount(), 4);
        QVERIFY(m_db.setReadOnlyForTest(false));
    }
};

QTEST_MAIN(TestAlarmsPanel)
#include "test_alarms_panel.moc"
