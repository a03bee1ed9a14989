// The motion controller against the virtual rig over pseudo-terminals, through the real Modbus
// stack: enable → move → stop, and every fault path of the motion-control issue.
#include "rig_fixture.h"

#include "core/drives/kinco_registers.h"
#include "realtime_probe.h"

#include <QStandardPaths>

#include <QElapsedTimer>
#include <QThread>

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

using namespace deltapick;
using namespace deltapick::testing;
using control::MotionState;

namespace {

/// A SCHED_FIFO 50 thread on CPU 0 spins `bursts` times for `spin`, `gap` apart, and returns when done:
/// a thread pinned there, below that priority, is ready and not run meanwhile.
void hogCpu0(int bursts, std::chrono::milliseconds spin, std::chrono::milliseconds gap)
{
    std::thread hog([=] {
        cpu_set_t set;
        CPU_ZERO(&set);
        CPU_SET(0, &set);
        pthread_setaffinity_np(pthread_self(), sizeof set, &set);
        sched_param p{};
        p.sched_priority = 50;
        sched_setscheduler(0, SCHED_FIFO, &p);
        for (int i = 0; i < bursts; ++i) {
            const auto until = std::chrono::steady_clock::now() + spin;
            while (std::chrono::steady_clock::now() < until) {
            }
            std::this_thread::sleep_for(gap);
        }
    });
    hog.join();
}

} // namespace

class TestMotionOnRig : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void enableMoveStop_followsTrajectory()
    {
        RigFixture f;
        QVERIFY2(f.ok, qPrintable(f.error));
        QVERIFY(f.bringUp());
        const kinematics::Pose a = f.rig->initialPose();
        const kinematics::Pose b{a.x + 0.08, a.y - 0.05, a.z + 0.03, 0.3};
        QSignalSpy finished(f.controller, &control::MotionController::trajectoryFinished);
        auto traj = f.line(a, b, 1.0);
        QVERIFY(traj);
        f.thread->invoke([traj](control::MotionController &c) { c.runTrajectory(traj); });
        QVERIFY(f.waitFor(MotionState::Moving, 1000));
        QVERIFY(QTest::qWaitFor([&] { return !finished.isEmpty(); }, 5000));
        QCOMPARE(finished.first().at(0).toBool(), true);
        QTest::qWait(300); // settle
        const auto truth = f.rig->groundTruth().mechanism.pose;
        const double err = (truth.position() - b.position()).norm();
        qInfo("end pose error after settling: %.3f mm, %.4f rad", err * 1e3, truth.phi - b.phi);
        QVERIFY(err < 1.0e-3);
        QVERIFY(std::abs(truth.phi - b.phi) < 0.01);
        const auto stats = f.controller->statistics();
        qInfo("cycle period: median %.1f ms, p99 %.1f ms", stats.medianPeriod * 1e3, stats.p99Period * 1e3);
        QVERIFY(stats.cycles > 10);
        // The telemetry's period is the cycle period the statistics describe (it was the time from the
        // cycle's start to its reading, ~40 % of it: the plots and the GUI jitter benchmark showed that).
        std::vector<control::TelemetrySample> samples;
        f.thread->telemetry()->readSince(0, samples);
        std::vector<double> periods;
        for (const auto &s : samples)
            if (s.period > 0.0)
                periods.push_back(s.period);
        QVERIFY(periods.size() > 10);
        std::sort(periods.begin(), periods.end());
        const double median = periods[periods.size() / 2];
        QVERIFY2(std::abs(median - stats.medianPeriod) < 0.2 * stats.medianPeriod,
                 qPrintable(QStringLiteral("telemetry period median %1 ms, statistics %2 ms").arg(median * 1e3).arg(stats.medianPeriod * 1e3)));
    }

    void anchoredStart_followsTheWallClockNotTheQueue()
    {
        RigFixture f;
        QVERIFY2(f.ok, qPrintable(f.error));
        QVERIFY(f.bringUp());
        QTest::qWait(300);
        const kinematics::Pose a = f.rig->initialPose();
        const kinematics::Pose b{a.x + 0.06, a.y, a.z, 0.0};
        auto traj = f.line(a, b, 0.6);
        QVERIFY(traj);
        QSignalSpy finished(f.controller, &control::MotionController::trajectoryFinished);
        // Due a second ago: refused, nothing moves.
        const double past = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count() - 1.0;
        f.thread->invoke([traj, past](control::MotionController &c) { c.runTrajectory(traj, past); });
        QVERIFY(QTest::qWaitFor([&] { return !finished.isEmpty(); }, 2000));
        QCOMPARE(finished.first().at(0).toBool(), false);
        QVERIFY2(finished.first().at(1).toString().contains(QLatin1String("due")), qPrintable(finished.first().at(1).toString()));
        finished.clear();
        // Due in 0.4 s: the tool stays put until then, and the move ends 0.6 s later on the wall clock.
        const auto t0 = std::chrono::steady_clock::now();
        const double startAt = std::chrono::duration<double>(t0.time_since_epoch()).count() + 0.4;
        f.thread->invoke([traj, startAt](control::MotionController &c) { c.runTrajectory(traj, startAt); });
        QTest::qWait(300);
        const double early = (f.rig->groundTruth().mechanism.pose.position() - a.position()).norm();
        QVERIFY(QTest::qWaitFor([&] { return !finished.isEmpty(); }, 3000));
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        qInfo("moved %.3f mm before the start time; finished %.3f s after the call (due 1.0 s)", early * 1e3, elapsed);
        QVERIFY(early < 0.5e-3);
        QCOMPARE(finished.first().at(0).toBool(), true);
        QVERIFY(elapsed > 0.98);
        QVERIFY(elapsed < 1.25);
    }

    void unreachableOrNanTarget_isRefusedBeforeMotion()
    {
        RigFixture f;
        QVERIFY2(f.ok, qPrintable(f.error));
        QVERIFY(f.bringUp());
        const kinematics::Pose a = f.rig->initialPose();
        QTest::qWait(500); // let the arms settle after the brakes released
        const kinematics::Vec3 before = f.rig->groundTruth().mechanism.pose.position();
        QSignalSpy finished(f.controller, &control::MotionController::trajectoryFinished);
        auto far = f.line(a, kinematics::Pose{a.x + 0.9, a.y, a.z, 0}, 1.0);
        f.thread->invoke([far](control::MotionController &c) { c.runTrajectory(far); });
        QVERIFY(QTest::qWaitFor([&] { return !finished.isEmpty(); }, 2000));
        QCOMPARE(finished.first().at(0).toBool(), false);
        const QString why = finished.first().at(1).toString();
        QVERIFY2(why.contains(QLatin1String("unreachable")) || why.contains(QLatin1String("limit")), qPrintable(why));
        QVERIFY(why.contains(QLatin1String("arm ")));
        auto nan = f.line(a, kinematics::Pose{std::nan(""), a.y, a.z, 0}, 1.0);
        finished.clear();
        f.thread->invoke([nan](control::MotionController &c) { c.runTrajectory(nan); });
        QVERIFY(QTest::qWaitFor([&] { return !finished.isEmpty(); }, 2000));
        QCOMPARE(finished.first().at(0).toBool(), false);
        QCOMPARE(f.stateNow(), MotionState::Enabled);
        QTest::qWait(300);
        const double moved = (f.rig->groundTruth().mechanism.pose.position() - before).norm();
        qInfo("tool moved %.3f mm while the refused moves were handled", moved * 1e3);
        QVERIFY(moved < 0.2e-3);
    }

    void driveStopsAnswering_allDrivesZeroWithinTwoCycles()
    {
        RigFixture f;
        QVERIFY2(f.ok, qPrintable(f.error));
        QVERIFY(f.bringUp());
        const kinematics::Pose a = f.rig->initialPose();
        QSignalSpy faults(f.controller, &control::MotionController::faultRaised);
        auto traj = f.line(a, kinematics::Pose{a.x + 0.15, a.y, a.z, 0}, 1.5);
        f.thread->invoke([traj](control::MotionController &c) { c.runTrajectory(traj); });
        QVERIFY(f.waitFor(MotionState::Moving, 1000));
        QTest::qWait(500);
        const auto telemetryBefore = f.thread->telemetry()->written();
        f.rig->setDriveSilent(2, true);
        QVERIFY(f.waitFor(MotionState::Fault, 2000));
        QVERIFY(!faults.isEmpty());
        const QString msg = faults.first().at(0).toString();
        qInfo("fault: %s", qPrintable(msg));
        QVERIFY(msg.contains(QLatin1String("joint 3")));
        QVERIFY(msg.contains(QLatin1String("stopped answering")));
        // Every drive that still answers was commanded zero by the cycle that raised the fault.
        QTest::qWait(300);
        std::vector<control::TelemetrySample> samples;
        f.thread->telemetry()->readSince(telemetryBefore, samples);
        // Count from the first cycle in which the silent drive's read failed.
        int firstMiss = -1, cyclesToZero = -1;
        for (std::size_t i = 0; i < samples.size(); ++i) {
            if (firstMiss < 0 && samples[i].commErrors > 0)
                firstMiss = int(i);
            const auto &c = samples[i].command;
            if (firstMiss >= 0 && c[0] == 0 && c[1] == 0 && c[2] == 0 && c[3] == 0) {
                cyclesToZero = int(i) - firstMiss + 1;
                break;
            }
        }
        qInfo("zero command in cycle %d counted from the first unanswered read", cyclesToZero);
        QVERIFY(cyclesToZero > 0 && cyclesToZero <= 2);
        QTest::qWait(200);
        for (int j : {0, 1, 3})
            QCOMPARE(f.rig->groundTruth().drives[std::size_t(j)].targetVelocity, 0);
    }

    void crcCorruption_motionContinuesAndCountersRise()
    {
        RigFixture f;
        QVERIFY2(f.ok, qPrintable(f.error));
        QVERIFY(f.bringUp());
        f.rig->setCrcCorruption(0.01);
        const kinematics::Pose a = f.rig->initialPose();
        const kinematics::Pose b{a.x, a.y + 0.1, a.z, 0};
        QSignalSpy finished(f.controller, &control::MotionController::trajectoryFinished);
        auto traj = f.line(a, b, 2.0);
        f.thread->invoke([traj](control::MotionController &c) { c.runTrajectory(traj); });
        QVERIFY(QTest::qWaitFor([&] { return !finished.isEmpty(); }, 8000));
        QVERIFY2(finished.first().at(0).toBool(), qPrintable(finished.first().at(1).toString()));
        const auto stats = f.controller->statistics();
        qInfo("after the move: %llu failed transactions, %llu CRC errors seen by Qt",
              static_cast<unsigned long long>(stats.commErrors), static_cast<unsigned long long>(stats.crcErrors));
        QVERIFY(stats.commErrors + stats.crcErrors > 0);
        QCOMPARE(f.stateNow(), MotionState::Enabled);
    }

    void driveAlarm_takesEmergencyPath()
    {
        rig::VirtualRigConfig rc;
        control::MotionConfig mc;
        mc.statusPollEvery = 1;
        RigFixture f(rc, mc);
        QVERIFY2(f.ok, qPrintable(f.error));
        QVERIFY(f.bringUp());
        QSignalSpy faults(f.controller, &control::MotionController::faultRaised);
        f.rig->injectDriveAlarm(1, drives::kinco::error_bit::OverCurrent);
        QVERIFY(f.waitFor(MotionState::EStop, 3000));
        QTest::qWait(300);
        const auto truth = f.rig->groundTruth();
        for (int j : {0, 2, 3})
            QVERIFY(truth.drives[std::size_t(j)].state != drives::ds402::State::OperationEnabled);
        // Recovery without restarting: reset, enable again.
        f.thread->invoke([](control::MotionController &c) { c.resetFault(); });
        const bool reset = f.waitFor(MotionState::Connected, 3000);
        for (const auto &fault : faults)
            qInfo("fault: %s", qPrintable(fault.at(0).toString()));
        QVERIFY(reset);
        f.thread->invoke([](control::MotionController &c) { c.enableDrives(); });
        QVERIFY(f.waitFor(MotionState::Enabled, 3000));
    }

    void followingError_tripsWithJointNamed()
    {
        rig::VirtualRigConfig rc;
        control::MotionConfig mc;
        mc.followingErrorLimit = 0.002; // tight: a fast move cannot stay inside it
        mc.gains.law = control::ControlLaw::P;
        mc.gains.kp = 2.0;
        RigFixture f(rc, mc);
        QVERIFY2(f.ok, qPrintable(f.error));
        QVERIFY(f.bringUp());
        QSignalSpy faults(f.controller, &control::MotionController::faultRaised);
        const kinematics::Pose a = f.rig->initialPose();
        auto traj = f.line(a, kinematics::Pose{a.x + 0.2, a.y, a.z, 0}, 0.6);
        f.thread->invoke([traj](control::MotionController &c) { c.runTrajectory(traj); });
        QVERIFY(f.waitFor(MotionState::Fault, 3000));
        QVERIFY(faults.first().at(0).toString().startsWith(QLatin1String("following error on joint ")));
    }

    void busUnplugged_reconnectsWithoutRestart()
    {
        RigFixture f;
        QVERIFY2(f.ok, qPrintable(f.error));
        QVERIFY(f.bringUp());
        f.rig->hangUpBus(0);
        QVERIFY(f.waitFor(MotionState::Disconnected, 3000));
        f.rig->reopenBus(0);
        QVERIFY(f.waitFor(MotionState::Connected, 5000));
        f.thread->invoke([](control::MotionController &c) { c.enableDrives(); });
        QVERIFY(f.waitFor(MotionState::Enabled, 3000));
    }

    void hungAdapter_midMove_faultsWithinTheGuardTime()
    {
        // The bus adapter stops passing writes (no error, nothing on the wire). Before the drive bus had
        // a guard, the request never ended and the control loop waited for it forever while the
        // drives kept their last speed command.
        RigFixture f;
        QVERIFY2(f.ok, qPrintable(f.error));
        QVERIFY(f.bringUp());
        const kinematics::Pose a = f.rig->initialPose();
        QSignalSpy faults(f.controller, &control::MotionController::faultRaised);
        auto traj = f.line(a, kinematics::Pose{a.x + 0.15, a.y, a.z, 0}, 1.5);
        f.thread->invoke([traj](control::MotionController &c) { c.runTrajectory(traj); });
        QVERIFY(f.waitFor(MotionState::Moving, 1000));
        QTest::qWait(300);
        QElapsedTimer clock;
        clock.start();
        f.rig->setBusAdapterHung(0, true);
        QVERIFY2(QTest::qWaitFor([&] { return !faults.isEmpty(); }, 3000), "no fault while the adapter hung");
        const qint64 toFault = clock.elapsed();
        const QString msg = faults.first().at(0).toString();
        qInfo("fault %lld ms after the adapter hung: %s", static_cast<long long>(toFault), qPrintable(msg));
        QVERIFY2(msg.contains(QLatin1String("hung")), qPrintable(msg));
        QVERIFY(toFault < 600); // one guard time and the cycle around it
        QVERIFY(f.waitFor(MotionState::Disconnected, 1000));
        // The adapter recovers: the controller reconnects by itself. The drives kept their last speed
        // while nobody could reach them (no Modbus watchdog: the hardware e-stop chain's case), so the
        // controller asks for a new reference; after it they can be enabled without a restart.
        f.rig->setBusAdapterHung(0, false);
        QVERIFY(f.waitFor(MotionState::Connected, 5000));
        QTest::qWait(300); // the rig's robot settles against its limits
        const kinematics::Pose now = f.rig->groundTruth().mechanism.pose;
        f.thread->invoke([now](control::MotionController &c) {
            c.referenceAt(now);
            c.enableDrives();
        });
        QVERIFY(f.waitFor(MotionState::Enabled, 3000));
    }

    void lostBatchResult_faultsAtThePhaseDeadline()
    {
        // A deadline shorter than the bus's guard stands for a bus that never reports its batch: the
        // controller must not wait for it. Before the deadline existed it waited forever.
        control::MotionConfig motion;
        motion.phaseDeadlinePerTransactionMs = 10; // 4 cyclic reads: 140 ms, under the bus's 160 ms guard
        RigFixture f({}, motion);
        QVERIFY2(f.ok, qPrintable(f.error));
        QVERIFY(f.bringUp());
        QSignalSpy faults(f.controller, &control::MotionController::faultRaised);
        QElapsedTimer clock;
        clock.start();
        f.rig->setBusAdapterHung(0, true);
        QVERIFY2(QTest::qWaitFor([&] { return !faults.isEmpty(); }, 2000), "no fault while a batch did not report");
        const qint64 toFault = clock.elapsed();
        const QString msg = faults.first().at(0).toString();
        qInfo("fault %lld ms after the adapter hung: %s", static_cast<long long>(toFault), qPrintable(msg));
        QVERIFY2(msg.contains(QLatin1String("stalled")), qPrintable(msg));
        QVERIFY(toFault < 600);
        QVERIFY(f.waitFor(MotionState::Disconnected, 1000));
        f.rig->setBusAdapterHung(0, false);
        QVERIFY(f.waitFor(MotionState::Connected, 5000)); // the reconnect timer opens the bus again
        f.thread->invoke([](control::MotionController &c) { c.enableDrives(); });
        QVERIFY(f.waitFor(MotionState::Enabled, 3000));
    }

    void heldOffMotionThread_isReportedAsAMachineStall()
    {
        // A SCHED_FIFO thread above the motion thread's priority spins 150 ms on the one CPU the motion
        // thread may use: the motion thread is ready and not run, and says so (cycle_time_split.h).
        if (!test::realTimeAllowed(50) || std::thread::hardware_concurrency() < 2)
            QSKIP("needs SCHED_FIFO 50 and two CPUs (the rig runs on the other)");
        RigFixture f;
        QVERIFY2(f.ok, qPrintable(f.error));
        QVERIFY(f.bringUp());
        QSignalSpy stalls(f.controller, &control::MotionController::machineStall);
        std::atomic<int> pinned{-1};
        f.thread->invoke([&pinned](control::MotionController &) {
            cpu_set_t set;
            CPU_ZERO(&set);
            CPU_SET(0, &set);
            pinned = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
        });
        QVERIFY(QTest::qWaitFor([&] { return pinned.load() >= 0; }, 2000));
        QCOMPARE(pinned.load(), 0);
        QTest::qWait(300); // cycles on CPU 0
        QCOMPARE(stalls.count(), 0);
        hogCpu0(1, std::chrono::milliseconds(150), std::chrono::milliseconds(0));
        QVERIFY(QTest::qWaitFor([&] { return stalls.count() > 0; }, 3000));
        const QString message = stalls.first().at(0).toString();
        QVERIFY2(message.startsWith(QLatin1String("machine stall: this PC did not run the motion thread for ")), qPrintable(message));
        control::CycleStatistics s;
        QMetaObject::invokeMethod(f.controller, [&] { s = f.controller->statistics(); }, Qt::BlockingQueuedConnection);
        QVERIFY(s.heldOffCycles >= 1);
        QVERIFY2(s.longestHeldOff > 0.1, qPrintable(QString::number(s.longestHeldOff)));
        QVERIFY(s.longestHeldOff < 1.0);

        // Starved again and again for 2.2 s (16 bursts of 60 ms, 80 ms apart for a cycle to finish: each
        // holds off a cycle): one report per 250 ms at most, the cycles held back meanwhile counted.
        QTest::qWait(400); // past the last report's interval
        const qsizetype reportsBefore = stalls.count();
        QElapsedTimer burstClock;
        burstClock.start();
        hogCpu0(16, std::chrono::milliseconds(60), std::chrono::milliseconds(80));
        QTest::qWait(300); // the reports of the last cycles arrive
        const double windowMs = double(burstClock.elapsed());
        control::CycleStatistics after;
        QMetaObject::invokeMethod(f.controller, [&] { after = f.controller->statistics(); }, Qt::BlockingQueuedConnection);
        const auto reports = std::uint64_t(stalls.count() - reportsBefore);
        const std::uint64_t cycles = after.heldOffCycles - s.heldOffCycles;
        qInfo("bursts: %llu held-off cycles, %llu reports in %.0f ms", static_cast<unsigned long long>(cycles),
              static_cast<unsigned long long>(reports), windowMs);
        const auto bound = std::uint64_t(windowMs / 250.0) + 1;
        QVERIFY2(cycles > bound, "the bursts held off too few cycles to test the limit");
        QVERIFY(reports <= bound);
        QVERIFY(reports >= 1);
    }

    void blockedGuiThread_doesNotStopTheControlLoop()
    {
        RigFixture f;
        QVERIFY2(f.ok, qPrintable(f.error));
        QVERIFY(f.bringUp());
        const auto before = f.thread->telemetry()->written();
        QThread::msleep(1000); // this test's thread plays the GUI: blocked for a second
        const auto after = f.thread->telemetry()->written();
        std::vector<control::TelemetrySample> s;
        f.thread->telemetry()->readSince(before, s);
        double worst = 0;
        for (std::size_t i = 1; i < s.size(); ++i)
            worst = std::max(worst, s[i].time - s[i - 1].time);
        qInfo("%llu cycles while the test thread was blocked; worst gap %.1f ms",
              static_cast<unsigned long long>(after - before), worst * 1e3);
        QVERIFY(after - before > 10);
        QVERIFY(worst < 0.2);
    }
};

QTEST_GUILESS_MAIN(TestMotionOnRig)
#include "test_motion_on_rig.moc"
