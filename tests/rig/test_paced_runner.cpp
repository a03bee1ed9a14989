// The paced thread runner: the mechanism stepped in its own thread, paced or free-running.
#include "realtime_probe.h"

#include "core/rig/mechanism/mechanism_sim.h"
#include "core/rig/mechanism/paced_runner.h"

#include <QTest>

#include <sched.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

using namespace deltapick;
using namespace std::chrono_literals;

class TestPacedRunner : public QObject
{
    Q_OBJECT

private slots:
    void mechanism_isSteppedInTheRunnersOwnThread()
    {
        const kinematics::DeltaKinematics kin;
        rig::MechanismSim sim(kin);
        std::mutex lock;
        rig::MechanismState snapshot;
        rig::PacedRunner runner(rig::PacedRunnerOptions{1e-3, 1.0, true, 10});
        const std::thread::id testThread = std::this_thread::get_id();
        std::atomic<bool> ranElsewhere{false};
        QVERIFY(runner.start([&] {
            ranElsewhere = std::this_thread::get_id() != testThread;
            std::lock_guard guard(lock);
            sim.setMotorTorques(rig::JointTorque::Constant(-0.14));
            const bool ok = sim.step();
            snapshot = sim.groundTruth();
            return ok && snapshot.steps < 500;
        }));
        QVERIFY(!runner.start([] { return true; })); // already running
        const auto t0 = std::chrono::steady_clock::now();
        while (runner.running() && std::chrono::steady_clock::now() - t0 < 60s) // generous for sanitiser builds
            std::this_thread::sleep_for(5ms);
        runner.stop();
        QVERIFY(ranElsewhere.load());
        std::lock_guard guard(lock);
        QCOMPARE(snapshot.steps, std::uint64_t(500));
        QCOMPARE(runner.steps(), std::uint64_t(500));
        QVERIFY(std::abs(snapshot.time - 0.5) < 1e-12);
        qInfo("mechanism free-running in its thread: %.1f× real time", runner.achievedRealTimeFactor());
    }

    void freeRunning_doesNotWaitForTheClock()
    {
        // 5000 trivial steps of 1 ms: paced they would take 5 s.
        rig::PacedRunner runner(rig::PacedRunnerOptions{1e-3, 1.0, true, 10});
        std::atomic<int> calls{0};
        const auto t0 = std::chrono::steady_clock::now();
        QVERIFY(runner.start([&] { return ++calls < 5000; }));
        while (runner.running() && std::chrono::steady_clock::now() - t0 < 10s)
            std::this_thread::sleep_for(1ms);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        runner.stop();
        QCOMPARE(calls.load(), 5000);
        QVERIFY2(wall < 1.0, qPrintable(QStringLiteral("took %1 s").arg(wall)));
        QVERIFY(runner.achievedRealTimeFactor() > 5.0);
    }

    void paced_neverRunsAheadOfItsSchedule_data()
    {
        QTest::addColumn<double>("realTimeFactor");
        QTest::newRow("1×") << 1.0;
        QTest::newRow("4×") << 4.0;
    }
    void paced_neverRunsAheadOfItsSchedule()
    {
        QFETCH(double, realTimeFactor);
        rig::PacedRunner runner(rig::PacedRunnerOptions{1e-3, realTimeFactor, false, 10});
        std::atomic<int> calls{0};
        const auto t0 = std::chrono::steady_clock::now();
        QVERIFY(runner.start([&] {
            ++calls;
            return true;
        }));
        std::this_thread::sleep_for(200ms);
        runner.stop();
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double expected = wall * realTimeFactor / 1e-3;
        qInfo("paced %.0f×: %d steps in %.3f s (schedule allows %.0f), %llu overruns, achieved %.2f×", realTimeFactor,
              calls.load(), wall, expected, static_cast<unsigned long long>(runner.overruns()),
              runner.achievedRealTimeFactor());
        // Upper bound is exact (absolute deadlines); the lower bound leaves room for a loaded host.
        QVERIFY(calls.load() <= int(expected) + 2);
        QVERIFY(calls.load() >= int(0.3 * expected));
        QVERIFY(!runner.running());
    }

    void heldOffThread_catchesUpTheWallClock()
    {
        // One step holds the thread for 100 ms (a busy host); with 250 steps of catch-up allowed the
        // runner steps through the backlog and keeps the wall clock's time: no overrun, no time lost.
        rig::PacedRunner runner(rig::PacedRunnerOptions{1e-3, 1.0, false, 250});
        std::atomic<int> calls{0};
        const auto t0 = std::chrono::steady_clock::now();
        QVERIFY(runner.start([&] {
            if (++calls == 50)
                std::this_thread::sleep_for(100ms);
            return true;
        }));
        std::this_thread::sleep_for(400ms);
        runner.stop();
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        qInfo("held off 100 ms: %d steps in %.3f s, %llu overruns, %.3f s lost", calls.load(), wall,
              static_cast<unsigned long long>(runner.overruns()), runner.lostTime());
        QCOMPARE(runner.overruns(), std::uint64_t(0));
        QCOMPARE(runner.lostTime(), 0.0);
        QVERIFY2(runner.maxLag() >= 0.095, qPrintable(QStringLiteral("max lag %1 s").arg(runner.maxLag())));
        QVERIFY2(calls.load() >= int(0.9 * wall / 1e-3), qPrintable(QStringLiteral("%1 steps in %2 s").arg(calls.load()).arg(wall)));
    }

    void holdOffs_countOneEpisodeEach_notTheStepsCaughtUpAfterIt()
    {
        // The rig's "machine stall" report (headless/rig_stall_watch.h): two 60 ms hold-offs are two
        // hold-offs, whatever the number of late steps caught up behind each; shorter jitter is none.
        rig::PacedRunnerOptions o{1e-3, 1.0, false, 250};
        o.holdOffThreshold = 0.025;
        rig::PacedRunner runner(o);
        std::atomic<int> calls{0};
        QVERIFY(runner.start([&] {
            const int n = ++calls;
            if (n == 50 || n == 300)
                std::this_thread::sleep_for(60ms);
            else if (n == 150)
                std::this_thread::sleep_for(10ms);
            return n < 450;
        }));
        QTRY_VERIFY_WITH_TIMEOUT(!runner.running(), 5000);
        runner.stop();
        const std::uint64_t expected = 2;
        QCOMPARE(runner.holdOffs(), expected);
        QVERIFY2(runner.lastHoldOff() >= 0.055 && runner.lastHoldOff() <= runner.maxLag(),
                 qPrintable(QStringLiteral("last hold-off %1 s, max lag %2 s").arg(runner.lastHoldOff()).arg(runner.maxLag())));
        // A new run starts counting again.
        QVERIFY(runner.start([&] { return false; }));
        QTRY_VERIFY_WITH_TIMEOUT(!runner.running(), 5000);
        runner.stop();
        QCOMPARE(runner.holdOffs(), std::uint64_t(0));
        QCOMPARE(runner.lastHoldOff(), 0.0);
    }

    void stepDue_fallsBehindTheClockWhileCatchingUp_andKeepsThePeriod()
    {
        // What a step's result stands for (VirtualRig::observeCell): right after a 100 ms hold-off the
        // steps run back to back, each still due one period after the last, so "now" is 100 ms ahead of
        // the world. An observer that extrapolated from now would misplace everything on the belt.
        rig::PacedRunner runner(rig::PacedRunnerOptions{1e-3, 1.0, false, 250});
        std::atomic<int> calls{0};
        double due50 = 0, due51 = 0, behind51 = 0;
        const auto steady = [] { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); };
        QVERIFY(runner.start([&] {
            const int n = ++calls;
            if (n == 50) {
                due50 = runner.stepDue();
                std::this_thread::sleep_for(100ms);
            } else if (n == 51) {
                due51 = runner.stepDue();
                behind51 = steady() - due51;
            }
            return n < 60;
        }));
        QTRY_VERIFY_WITH_TIMEOUT(!runner.running(), 5000);
        runner.stop();
        QVERIFY2(std::abs(due51 - due50 - 1e-3) < 1e-6, qPrintable(QStringLiteral("%1 s apart").arg(due51 - due50)));
        QVERIFY2(behind51 >= 0.095, qPrintable(QStringLiteral("behind by %1 s").arg(behind51)));
    }

    void heldOffPastTheBound_losesThatTime()
    {
        // Only 10 steps of catch-up allowed: the 100 ms hold is an overrun and ~90 ms of it are lost
        // (the world is that much behind the wall clock from then on).
        rig::PacedRunner runner(rig::PacedRunnerOptions{1e-3, 1.0, false, 10});
        std::atomic<int> calls{0};
        QVERIFY(runner.start([&] {
            if (++calls == 50)
                std::this_thread::sleep_for(100ms);
            return true;
        }));
        std::this_thread::sleep_for(300ms);
        runner.stop();
        QVERIFY(runner.overruns() >= 1);
        QVERIFY2(runner.lostTime() >= 0.085, qPrintable(QStringLiteral("lost %1 s").arg(runner.lostTime())));
    }

    void stepReturningFalse_endsTheRun()
    {
        rig::PacedRunner runner(rig::PacedRunnerOptions{1e-3, 1.0, true, 10});
        QVERIFY(runner.start([] { return false; }));
        const auto t0 = std::chrono::steady_clock::now();
        while (runner.running() && std::chrono::steady_clock::now() - t0 < 2s)
            std::this_thread::sleep_for(1ms);
        QVERIFY(!runner.running());
        QCOMPARE(runner.steps(), std::uint64_t(1));
        runner.stop();
        QVERIFY(runner.start([] { return false; })); // restartable after stop()
        runner.stop();
    }

    void pacedThread_asksForSchedFifo_freeRunningNever()
    {
        const bool allowed = test::realTimeAllowed(40);
        for (const bool freeRunning : {false, true}) {
            rig::PacedRunnerOptions options;
            options.freeRunning = freeRunning;
            options.realTimePriority = 40;
            rig::PacedRunner runner(options);
            std::atomic<int> policy{-1};
            QVERIFY(runner.start([&] {
                policy = sched_getscheduler(0) & ~SCHED_RESET_ON_FORK;
                return false;
            }));
            const auto t0 = std::chrono::steady_clock::now();
            while (runner.running() && std::chrono::steady_clock::now() - t0 < 2s)
                std::this_thread::sleep_for(1ms);
            runner.stop();
            const bool expected = allowed && !freeRunning;
            QCOMPARE(policy.load(), expected ? SCHED_FIFO : SCHED_OTHER);
            QCOMPARE(runner.realTime(), expected);
        }
    }
};

QTEST_APPLESS_MAIN(TestPacedRunner)
#include "test_paced_runner.moc"
