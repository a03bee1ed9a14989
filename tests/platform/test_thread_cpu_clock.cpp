// ThreadCpuClock: the kernel's count of a thread's time on a CPU and of its time ready but not run.
// A spinning thread runs; a sleeping thread neither runs nor waits; a thread held off by a SCHED_FIFO
// spinner on its CPU waits (needs real-time scheduling, skipped without it). The counters are those of
// the thread that made the clock, whoever reads them.

#include "core/platform/thread_cpu_clock.h"
#include "realtime_probe.h"

#include <QtTest>

#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <thread>

using deltapick::platform::parseSchedStat;
using deltapick::platform::ThreadCpuClock;
using deltapick::platform::ThreadCpuTimes;

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::int64_t kMs = 1000000;

void spinFor(std::chrono::milliseconds d)
{
    const auto until = Clock::now() + d;
    while (Clock::now() < until) {
    }
}

/// Pins the calling thread to `cpu`; false if the kernel refuses.
bool pinTo(int cpu)
{
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<std::size_t>(cpu), &set);
    return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

} // namespace

class TestThreadCpuClock : public QObject
{
    Q_OBJECT

private slots:
    void parse_readsRunAndWait()
    {
        const auto t = parseSchedStat("1102998 250 2\n");
        QVERIFY(t.has_value());
        QCOMPARE(t->runNs, std::int64_t(1102998));
        QCOMPARE(t->waitNs, std::int64_t(250));
    }

    void parse_malformed_isNothing_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::newRow("empty") << QByteArray();
        QTest::newRow("one number") << QByteArray("1234\n");
        QTest::newRow("letters") << QByteArray("abc def 1\n");
        QTest::newRow("glued") << QByteArray("12x 3 4\n");
        QTest::newRow("negative") << QByteArray("-5 3 1\n");
        QTest::newRow("second glued") << QByteArray("5 3y 1\n");
        QTest::newRow("overflow") << QByteArray("99999999999999999999999 1 1\n");
    }
    void parse_malformed_isNothing()
    {
        QFETCH(QByteArray, text);
        QVERIFY(!parseSchedStat(std::string_view(text.constData(), std::size_t(text.size()))).has_value());
    }

    void spinningThread_runs_andSleepingThread_doesNot()
    {
        std::optional<ThreadCpuTimes> beforeSpin, afterSpin, afterSleep;
        bool available = false;
        std::thread worker([&] {
            ThreadCpuClock clock;
            available = clock.available();
            beforeSpin = clock.read();
            spinFor(std::chrono::milliseconds(80));
            afterSpin = clock.read();
            std::this_thread::sleep_for(std::chrono::milliseconds(150));
            afterSleep = clock.read();
        });
        worker.join();
        if (!available)
            QSKIP("this kernel has no /proc/thread-self/schedstat (CONFIG_SCHED_INFO)");
        QVERIFY(beforeSpin && afterSpin && afterSleep);
        // 80 ms of wall time spinning: on a CPU for most of it (a loaded machine may make it wait some).
        const std::int64_t spun = afterSpin->runNs - beforeSpin->runNs;
        const std::int64_t spunWait = afterSpin->waitNs - beforeSpin->waitNs;
        QVERIFY2(spun + spunWait >= 70 * kMs, qPrintable(QStringLiteral("ran %1 ms, waited %2 ms").arg(spun / kMs).arg(spunWait / kMs)));
        QVERIFY2(spun >= 20 * kMs, qPrintable(QStringLiteral("ran %1 ms").arg(spun / kMs)));
        // 150 ms asleep: neither on a CPU nor waiting for one.
        const std::int64_t slept = afterSleep->runNs - afterSpin->runNs;
        QVERIFY2(slept < 20 * kMs, qPrintable(QStringLiteral("ran %1 ms while asleep").arg(slept / kMs)));
        QVERIFY(afterSleep->waitNs - afterSpin->waitNs < 20 * kMs);
    }

    void read_fromAnotherThread_givesTheConstructingThreadsCounters()
    {
        std::unique_ptr<ThreadCpuClock> clock;
        std::atomic<int> step{0};
        std::thread worker([&] {
            clock = std::make_unique<ThreadCpuClock>();
            step = 1;
            while (step.load() != 2) {
            }
            spinFor(std::chrono::milliseconds(80)); // the worker's time, not the reader's
            step = 3;
            while (step.load() != 4)
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
        });
        while (step.load() != 1)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        if (!clock->available()) {
            step = 2;
            while (step.load() != 3)
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            step = 4;
            worker.join();
            QSKIP("this kernel has no /proc/thread-self/schedstat (CONFIG_SCHED_INFO)");
        }
        const auto before = clock->read();
        step = 2;
        while (step.load() != 3)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        const auto after = clock->read();
        step = 4;
        worker.join();
        QVERIFY(before && after);
        const std::int64_t busy = (after->runNs - before->runNs) + (after->waitNs - before->waitNs);
        QVERIFY2(busy >= 70 * kMs, qPrintable(QStringLiteral("the worker's counters moved by %1 ms").arg(busy / kMs)));
    }

    void threadHeldOffByAHigherPriorityThread_waits()
    {
        if (!deltapick::test::realTimeAllowed(20))
            QSKIP("needs SCHED_FIFO (root, CAP_SYS_NICE or an rtprio limit >= 20)");
        // The measured thread spins at normal priority on CPU 0; a SCHED_FIFO thread then spins 150 ms
        // on the same CPU. The measured thread is ready all along and runs for none of it.
        std::atomic<bool> stop{false}, ready{false};
        std::optional<ThreadCpuTimes> before, after;
        bool pinned = true;
        std::thread measured([&] {
            pinned = pinTo(0) && pinned;
            ThreadCpuClock clock;
            before = clock.read();
            ready = true;
            while (!stop.load()) {
            }
            after = clock.read();
        });
        while (!ready.load())
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        std::thread hog([&] {
            pinned = pinTo(0) && pinned;
            sched_param p{};
            p.sched_priority = 20;
            sched_setscheduler(0, SCHED_FIFO, &p);
            spinFor(std::chrono::milliseconds(150));
        });
        hog.join();
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        stop = true;
        measured.join();
        if (!pinned)
            QSKIP("could not pin the threads to CPU 0");
        QVERIFY(before && after);
        const std::int64_t waited = after->waitNs - before->waitNs;
        QVERIFY2(waited >= 120 * kMs, qPrintable(QStringLiteral("waited %1 ms of the hog's 150 ms").arg(waited / kMs)));
    }
};

QTEST_GUILESS_MAIN(TestThreadCpuClock)
#include "test_thread_cpu_clock.moc"
