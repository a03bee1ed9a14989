// The rig's "machine stall" report (headless/rig_stall_watch.h) on a real one: this test process is
// stopped (SIGSTOP) for 150 ms by a helper and continued (SIGCONT), which holds off every thread of it,
// the rig's real-time plant thread included, as a PC or a virtual machine's host does when it does not
// run them: the report itself, the motion controller's batch deadline across such a stop, and the
// headless run's (the soak's) recovery after a fault that followed one. (Its output therefore says
// "machine stall:" by design; tests/run-retrying-machine-stalls.sh would run it once more if it failed.)
#include "cell_test_util.h"
#include "core/headless/headless_run.h"
#include "core/headless/rig_stall_watch.h"
#include "core/headless/virtual_cell.h"
#include "core/rig/assembly/virtual_rig.h"

#include <QJsonObject>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTextStream>

#include <unistd.h>

using namespace deltapick;

namespace {

/// Stops this process for `ms` milliseconds, `afterMs` from now, from a helper shell.
bool freezeThisProcess(int afterMs, int ms)
{
    const QString pid = QString::number(::getpid());
    return QProcess::startDetached(QStringLiteral("sh"), {QStringLiteral("-c"),
        QStringLiteral("sleep %1; kill -STOP %2; sleep %3; kill -CONT %2").arg(afterMs / 1000.0).arg(pid).arg(ms / 1000.0)});
}

} // namespace

class TestMachineStall : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void processStopped_isReportedOnce_asAMachineStall_withItsLength()
    {
        rig::VirtualRigConfig rc;
        rc.withCell = false;
        rig::VirtualRig rig(rc);
        std::string why;
        QVERIFY2(rig.start(&why), why.c_str());
        headless::RigStallWatch watch(rig);
        QSignalSpy stalled(&watch, &headless::RigStallWatch::stalled);
        const std::uint64_t before = rig.holdOffs(); // a noisy machine may have had its own
        QVERIFY(freezeThisProcess(200, 150));
        QTRY_VERIFY_WITH_TIMEOUT(rig.holdOffs() > before, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(!stalled.isEmpty(), 2000);
        const double longest = stalled.last().at(1).toDouble();
        const QString message = stalled.last().at(2).toString();
        qInfo().noquote() << message;
        QVERIFY2(longest >= 0.12 && longest < 2.0, qPrintable(QString::number(longest)));
        QVERIFY(message.startsWith(QLatin1String("machine stall: this PC did not run the virtual rig's plant thread")));
        QVERIFY(message.contains(QStringLiteral("for %1 ms").arg(longest * 1e3, 0, 'f', 0)));
        QCOMPARE(watch.reported(), rig.holdOffs());
        // Reported once: the watch's next checks have nothing new.
        const qsizetype reports = stalled.size();
        watch.check();
        QCOMPARE(stalled.size(), reports);
        rig.stop();
    }

    void holdingStill_aStalledMotionThreadDoesNotBlameTheBus()
    {
        // The drives hold still (manual, enabled) while this process is stopped for 400 ms, longer than
        // a batch's deadline (~350 ms). On its return the deadline's timer and the drives' answers are
        // both due; the answers are there, so no bus is lost and nothing faults (before: "bus 1 lost: no
        // result within 350 ms", and the drives on the closed bus kept their last command meanwhile).
        QTemporaryDir dir;
        headless::VirtualCellOptions o;
        o.partRate = 0.0001;
        o.calibrationDirectory = dir.path() + QStringLiteral("/calibration");
        headless::VirtualCell vc(o);
        QString error;
        QVERIFY2(vc.open(&error), qPrintable(error));
        auto *c = vc.cell();
        QSignalSpy alarms(c, &cell::CellController::alarm);
        c->enterManual();
        QVERIFY2(celltest::waitForState(c, cell::CellState::Manual, 10000), qPrintable(c->stateReason()));
        for (int i = 0; i < 3; ++i) {
            QVERIFY(freezeThisProcess(100, 400));
            QTest::qWait(1200);
            QVERIFY2(c->state() == cell::CellState::Manual, qPrintable(QStringLiteral("after stop %1: %2 (%3)")
                                                                  .arg(i + 1).arg(QLatin1String(cell::cellStateName(c->state())), c->stateReason())));
        }
        QVERIFY(vc.machineStalls() >= 3);
        bool stallAlarm = false;
        for (const auto &a : alarms)
            stallAlarm = stallAlarm || (a.at(0).toString() == QLatin1String("virtual rig") && a.at(2).toString().startsWith(QLatin1String("machine stall:")));
        QVERIFY2(stallAlarm, "the stall was not raised as an alarm");
        vc.close();
    }

    void headlessProduction_ridesThroughStalls_withoutUnsafeEvents()
    {
        // The soak's policy (run-soak.sh: --recover-machine-stalls) on two 400 ms stops during
        // production: a fault that follows one is recovered and counted, nothing counts as unsafe (the
        // fault's 0.5 s grace is time the PC ran), and the run ends running. With a bus closed after a
        // stop (fixed above) its drive ran on past the grace: an unsafe event in the headless count.
        QTemporaryDir dir;
        headless::HeadlessOptions o;
        o.cell.partRate = 0.5;
        o.cell.seed = 5;
        o.cell.calibrationDirectory = dir.path() + QStringLiteral("/calibration");
        o.duration = 22.0;
        o.recoverMachineStalls = true;
        QVERIFY(QProcess::startDetached(QStringLiteral("sh"), {QStringLiteral("-c"),
            QStringLiteral("sleep 10; kill -STOP %1; sleep 0.4; kill -CONT %1; sleep 6; kill -STOP %1; sleep 0.4; kill -CONT %1")
                .arg(::getpid())}));
        QString text;
        QTextStream out(&text);
        const headless::HeadlessReport r = headless::runHeadless(o, out);
        out.flush();
        qInfo().noquote() << text;
        QVERIFY2(r.error.isEmpty(), qPrintable(r.error));
        QVERIFY2(r.json.value(QStringLiteral("machine_stalls")).toInt() >= 2, "the stops were not seen as machine stalls");
        QCOMPARE(r.unsafeEvents, std::uint64_t(0));
        QCOMPARE(r.machineStallFaultsRecovered, r.machineStallFaults);
        QCOMPARE(r.json.value(QStringLiteral("end_state")).toString(), QStringLiteral("running"));
        QVERIFY(r.completed);
        QVERIFY(r.picked > 0);
    }

    void message_countsSeveralHoldOffs_andNamesTheScheduling()
    {
        const QString one = headless::RigStallWatch::message(1, 0.1434, true);
        QVERIFY(one.contains(QLatin1String("(SCHED_FIFO) for 143 ms.")));
        const QString three = headless::RigStallWatch::message(3, 0.05, false);
        QVERIFY(three.contains(QLatin1String("(normal scheduling) for 50 ms (3 times since the last report).")));
    }
};

QTEST_GUILESS_MAIN(TestMachineStall)
#include "test_machine_stall.moc"
