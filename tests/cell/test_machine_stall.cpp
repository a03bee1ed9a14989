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
        // The hold-off's report (steal-time reports of a virtual machine's host, newHoldOffs 0, may come too).
        const auto holdOffReports = [&] {
            QList<QVariantList> r;
            for (const QVariantList &args : stalled)
                if (args.at(0).toULongLong() > 0)
                    r << args;
            return r;
        };
        QTRY_VERIFY_WITH_TIMEOUT(!holdOffReports().isEmpty(), 2000);
        const double longest = holdOffReports().last().at(1).toDouble();
        const QString message = holdOffReports().last().at(2).toString();
        qInfo().noquote() << message;
        QVERIFY2(longest >= 0.12 && longest < 2.0, qPrintable(QString::number(longest)));
        QVERIFY(message.startsWith(QLatin1String("machine stall: this PC did not run the virtual rig's plant thread")));
        QVERIFY(message.contains(QStringLiteral("for %1 ms").arg(longest * 1e3, 0, 'f', 0)));
        QCOMPARE(watch.reported(), rig.holdOffs());
        // Reported once: the watch's next checks have nothing new.
        const qsizetype reports = holdOffReports().size();
        watch.check();
        QCOMPARE(holdOffReports().size(), reports);
        rig.stop();
    }

    void holdingStill_aStalledMotionThreadDoesNotBlameTheBus()
    {
        // The drives hold still (manual, enabled) while this process is stopped for 400 ms, longer than
        // a batch's deadline (~350 ms). On its return the deadline's timer and the drives' answers are
        // both due; the answers are there, so no bus is lost and nothing faults (before: "bus 1 lost: no
        // result within 350 ms", and the drives on the closed bus kept their last command meanwhile).
        QTemporaryDir dir;
        headless::VirtualCell vc(celltest::robotCellOptions(dir.path()));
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
        // The stops count from the moment the cell is built (the rig runs by then), not from the call:
        // CI once took so long to start that the first stop, 10 s after the call, came before the rig's
        // plant ran ("the stops were not seen as machine stalls").
        bool stopsStarted = false;
        o.cell.tuneCell = [&stopsStarted](cell::CellConfig &) {
            stopsStarted = QProcess::startDetached(QStringLiteral("sh"), {QStringLiteral("-c"),
                QStringLiteral("sleep 5; kill -STOP %1; sleep 0.4; kill -CONT %1; sleep 6; kill -STOP %1; sleep 0.4; kill -CONT %1")
                    .arg(::getpid())});
        };
        QString text;
        QTextStream out(&text);
        const headless::HeadlessReport r = headless::runHeadless(o, out);
        out.flush();
        qInfo().noquote() << text;
        QVERIFY2(r.error.isEmpty(), qPrintable(r.error));
        QVERIFY(stopsStarted);
        QVERIFY2(r.json.value(QStringLiteral("machine_stalls")).toInt() >= 2, "the stops were not seen as machine stalls");
        QCOMPARE(r.unsafeEvents, std::uint64_t(0));
        QCOMPARE(r.machineStallFaultsRecovered, r.machineStallFaults);
        QCOMPARE(r.json.value(QStringLiteral("end_state")).toString(), QStringLiteral("running"));
        QVERIFY(r.completed);
        QVERIFY(r.picked > 0);
    }

    void stealTime_isReadPerCpu_fromProcStat()
    {
        // A virtual machine's host that does not run one vCPU: the kernel counts it as that CPU's steal
        // time, the 8th value of its /proc/stat line (clock ticks). The total line "cpu " is not a CPU.
        const QByteArray stat = "cpu  1610480 99584 200929 1284365 4602 0 3062 2457 0 0\n"
                                "cpu0 793661 46216 98641 659991 1648 0 1141 1238 0 0\n"
                                "cpu1 816818 53368 102288 624373 2953 0 1920 1219 0 0\n"
                                "intr 123 4 5\nctxt 99\ncpufreq 1\n";
        const std::vector<std::uint64_t> expected{1238, 1219};
        QCOMPARE(headless::RigStallWatch::parseStealTicks(stat), expected);
        // Old kernels without the steal column, and junk: a CPU with 0, never a crash.
        QCOMPARE(headless::RigStallWatch::parseStealTicks("cpu0 1 2 3 4\n"), std::vector<std::uint64_t>{0});
        QVERIFY(headless::RigStallWatch::parseStealTicks(QByteArray("\0\xff cpu", 6)).empty());
        QVERIFY(headless::RigStallWatch::stealMessage(1, 40, 250).startsWith(
            QLatin1String("machine stall: the host took 40 ms of CPU 1 from this virtual machine within 250 ms (steal time).")));
    }

    void message_countsSeveralHoldOffs_andNamesTheScheduling()
    {
        const QString one = headless::RigStallWatch::message(1, 0.1434, true);
        QVERIFY(one.contains(QLatin1String("(SCHED_FIFO) for 143 ms.")));
        const QString three = headless::RigStallWatch::message(3, 0.05, false);
        QVERIFY(three.contains(QLatin1String("(normal scheduling) for 50 ms (3 times since the last report).")));
        QVERIFY(headless::RigStallWatch::busMessage(1, 0.0714)
                    .startsWith(QLatin1String("machine stall: this PC did not run a drive bus thread of the virtual rig for 71 ms "
                                              "although it was ready to run. ")));
        QVERIFY(headless::RigStallWatch::busMessage(2, 0.03).contains(QLatin1String("for 30 ms although it was ready to run (2 times since the last report).")));
    }
};

QTEST_GUILESS_MAIN(TestMachineStall)
#include "test_machine_stall.moc"
