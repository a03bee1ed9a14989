// The motion thread runs under SCHED_FIFO where this user may have it, and says why not where it may
// not. Found behind the one-hour soak's following errors (issue #9): MotionThread started its QThread
// with TimeCriticalPriority, which Linux ignores for a normal thread (SCHED_OTHER has one static
// priority), so the control loop competed with detection and rendering at the same priority.
// The expectation is probed on a throw-away thread first (realtime_probe.h).
#include "realtime_probe.h"

#include "core/control/motion_thread.h"

#include <QSemaphore>
#include <QTest>

#include <sched.h>

using namespace deltapick;

namespace {

struct KernelView
{
    int policy = -1; ///< with SCHED_RESET_ON_FORK masked out
    bool resetOnFork = false;
    int priority = -1;
};

/// The worker thread's scheduling, read by the kernel calls from inside it.
KernelView workerScheduling(control::MotionThread &thread)
{
    KernelView v;
    QSemaphore done;
    thread.invoke([&](control::MotionController &) {
        const int policy = sched_getscheduler(0);
        sched_param p{};
        sched_getparam(0, &p);
        v.policy = policy & ~SCHED_RESET_ON_FORK;
        v.resetOnFork = (policy & SCHED_RESET_ON_FORK) != 0;
        v.priority = p.sched_priority;
        done.release();
    });
    if (!done.tryAcquire(1, 5000))
        v.policy = -2;
    return v;
}

} // namespace

class TestMotionThreadScheduling : public QObject
{
    Q_OBJECT

private slots:
    void motionThread_getsSchedFifo_whereAllowed()
    {
        control::MotionConfig config;
        QCOMPARE(config.realTimePriority, 30);
        const bool allowed = test::realTimeAllowed(config.realTimePriority);
        qInfo("SCHED_FIFO %d is %s for this process", config.realTimePriority, allowed ? "allowed" : "not allowed");
        control::MotionThread thread(config);
        thread.start();
        QVERIFY(thread.controller());
        const KernelView v = workerScheduling(thread);
        const platform::SchedulingResult reported = thread.scheduling();
        thread.stop();
        if (allowed) {
            QCOMPARE(v.policy, SCHED_FIFO);
            QCOMPARE(v.priority, 30);
            QVERIFY(v.resetOnFork); // a program started from the thread does not inherit it
            QVERIFY(reported.realTime);
            QCOMPARE(reported.priority, 30);
            QCOMPARE(QString::fromStdString(reported.description), QStringLiteral("SCHED_FIFO priority 30"));
        } else {
            QCOMPARE(v.policy, SCHED_OTHER);
            QVERIFY(!reported.realTime);
            QVERIFY2(reported.description.find("RLIMIT_RTPRIO") != std::string::npos, reported.description.c_str());
        }
    }

    void priorityZero_orOutOfRange_keepsNormalScheduling_andSaysSo()
    {
        for (const int priority : {0, 100, -5}) {
            control::MotionConfig config;
            config.realTimePriority = priority;
            control::MotionThread thread(config);
            thread.start();
            const KernelView v = workerScheduling(thread);
            const platform::SchedulingResult reported = thread.scheduling();
            thread.stop();
            QCOMPARE(v.policy, SCHED_OTHER);
            QVERIFY(!reported.realTime);
            const char *expected = priority == 0 ? "not requested" : "outside 1..99";
            QVERIFY2(reported.description.find(expected) != std::string::npos, reported.description.c_str());
        }
    }
};

QTEST_GUILESS_MAIN(TestMotionThreadScheduling)
#include "test_motion_thread_scheduling.moc"
