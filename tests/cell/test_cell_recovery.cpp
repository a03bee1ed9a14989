// Recovery on the virtual cell: recovering again and again lifts the tool to the safe height and no
// further. Before the fix every recover() rose another 50 mm from wherever the tool was, and the fourth
// or fifth ran into a joint limit ("trajectory refused"), after which the cell could only be restarted.
#include "cell_test_util.h"
#include "core/headless/virtual_cell.h"

#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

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
    }
};

QTEST_GUILESS_MAIN(TestCellRecovery)
#include "test_cell_recovery.moc"
