// Recovery on the virtual cell: recovering again and again lifts the tool to the safe height and no
// further. Before the fix every recover() rose another 50 mm from wherever the tool was, and the fourth
// or fifth ran into a joint limit ("trajectory refused"), after which the cell could only be restarted.
// Each of the drives' e-stops leaves a fault recording of the joints' telemetry (control/fault_recorder.h).
#include "cell_test_util.h"
#include "core/headless/virtual_cell.h"

#include <QFile>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

using namespace deltapick;
using cell::CellState;

class TestCellRecovery : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void repeatedRecovery_staysBelowTheSafeHeight()
    {
        QTemporaryDir dir;
        headless::VirtualCell vc(celltest::robotCellOptions(dir.path()));
        QString error;
        QVERIFY2(vc.open(&error), qPrintable(error));
        auto *c = vc.cell();
        QVERIFY(vc.faultRecorder());
        QSignalSpy recorded(vc.faultRecorder(), &control::FaultRecorder::recorded);
        c->enterManual();
        QTRY_COMPARE_WITH_TIMEOUT(c->state(), CellState::Manual, 10000);
        const double ceiling = c->config().waitPose.z + c->config().safeLift;
        for (int i = 0; i < 6; ++i) {
            c->emergencyStop(QStringLiteral("test e-stop %1").arg(i));
            QCOMPARE(c->state(), CellState::EStop);
            QTest::qWait(200);
            c->recover();
            QTRY_VERIFY2_WITH_TIMEOUT(c->state() == CellState::Paused || c->state() == CellState::Fault, qPrintable(c->stateReason()), 15000);
            QVERIFY2(c->state() == CellState::Paused, qPrintable(QStringLiteral("recovery %1: %2").arg(i).arg(c->stateReason())));
            const double z = vc.rig()->groundTruth().mechanism.pose.z;
            QVERIFY2(z <= ceiling + 0.002, qPrintable(QStringLiteral("recovery %1 lifted the tool to z = %2 m (safe height %3 m)").arg(i).arg(z).arg(ceiling)));
        }
        vc.close();
        // Each e-stop of the drives is a motion fault: its telemetry was recorded, in the test's folder.
        QVERIFY2(recorded.size() >= 1, "no fault recording");
        for (const auto &r : recorded) {
            const QString path = r.at(0).toString();
            QVERIFY2(path.startsWith(dir.path() + QStringLiteral("/fault-recordings/")), qPrintable(path));
            QVERIFY2(r.at(1).toString().startsWith(QLatin1String("test e-stop ")), qPrintable(r.at(1).toString()));
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            QVERIFY(f.readLine().startsWith("cycle,"));
            // The cycles before the e-stop (the controller's first second, at least), and the e-stop itself.
            const QList<QByteArray> rows = f.readAll().trimmed().split('\n');
            QVERIFY2(rows.size() >= 20, qPrintable(QStringLiteral("%1: %2 rows").arg(path).arg(rows.size())));
            QVERIFY2(std::any_of(rows.begin(), rows.end(), [](const QByteArray &row) { return row.split(',').value(4) == "e-stop"; }),
                     qPrintable(path));
        }
    }
};

QTEST_GUILESS_MAIN(TestCellRecovery)
#include "test_cell_recovery.moc"
