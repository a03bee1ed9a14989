// PriorityInheritanceMutex: a mutex first (exclusion, try_lock), and the classic priority inversion
// resolved. Three SCHED_FIFO threads share one CPU: low (10) holds the lock and has 40 ms of work to do
// under it, high (30) waits for the lock, medium (20) then spins for 400 ms without touching it. With a
// plain mutex medium preempts low and high waits for medium; with inheritance low runs at 30 and high
// gets the lock before medium has finished (medium cannot even start until then). Needs real-time
// scheduling (root, CAP_SYS_NICE or an rtprio limit >= 30) and two CPUs (the test thread must stay off
// the contended one); skipped otherwise.

#include "core/platform/priority_inheritance_mutex.h"
#include "realtime_probe.h"

#include <QtTest>

#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

using deltapick::platform::PriorityInheritanceMutex;

namespace {

using Clock = std::chrono::steady_clock;

std::vector<std::size_t> allowedCpus()
{
    cpu_set_t set;
    CPU_ZERO(&set);
    std::vector<std::size_t> cpus;
    if (sched_getaffinity(0, sizeof set, &set) == 0)
        for (std::size_t c = 0; c < CPU_SETSIZE; ++c)
            if (CPU_ISSET(c, &set))
                cpus.push_back(c);
    return cpus;
}

bool pinTo(std::size_t cpu)
{
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    return sched_setaffinity(0, sizeof set, &set) == 0;
}

bool fifo(int priority)
{
    sched_param p{};
    p.sched_priority = priority;
    return sched_setscheduler(0, SCHED_FIFO, &p) == 0;
}

double threadCpuSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct InversionResult
{
    bool setUp = false;                 ///< every thread got its CPU and priority
    bool highGotItBeforeMediumEnded = false;
    double highWaitMs = 0.0;
};

// Runs on the caller's CPU `control`; the three contenders share `contended`.
template <class Mutex>
InversionResult inversion(std::size_t contended)
{
    Mutex mutex;
    std::atomic<bool> ok{true}, lowHolds{false}, highWaiting{false}, mediumDone{false};
    InversionResult r;

    std::thread low([&] {
        if (!fifo(10) || !pinTo(contended)) // priority first: a normal thread would wait behind low
            ok = false;
        const std::lock_guard lock(mutex);
        lowHolds = true;
        const double start = threadCpuSeconds();
        const auto deadline = Clock::now() + std::chrono::seconds(3);
        while (threadCpuSeconds() - start < 0.040 && Clock::now() < deadline) {
        }
    });
    while (!lowHolds)
        std::this_thread::yield();

    std::thread high([&] {
        if (!fifo(30) || !pinTo(contended)) // priority first: a normal thread would wait behind low
            ok = false;
        const auto t0 = Clock::now();
        highWaiting = true;
        const std::lock_guard lock(mutex);
        r.highWaitMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        r.highGotItBeforeMediumEnded = !mediumDone;
    });
    while (!highWaiting)
        std::this_thread::yield();
    std::this_thread::sleep_for(std::chrono::milliseconds(5)); // high is blocked in lock() now

    std::thread medium([&] {
        if (!fifo(20) || !pinTo(contended)) // priority first: a normal thread would wait behind low
            ok = false;
        const auto until = Clock::now() + std::chrono::milliseconds(400);
        while (Clock::now() < until) {
        }
        mediumDone = true;
    });
    low.join();
    high.join();
    medium.join();
    r.setUp = ok;
    return r;
}

} // namespace

class TestPriorityInheritanceMutex : public QObject
{
    Q_OBJECT

private slots:
    void excludes_andTryLockFailsWhileHeld()
    {
        PriorityInheritanceMutex m;
        QVERIFY(m.inheritsPriority()); // glibc on Linux has the protocol
        long counter = 0;
        std::vector<std::thread> threads;
        for (int t = 0; t < 4; ++t)
            threads.emplace_back([&] {
                for (int i = 0; i < 20000; ++i) {
                    const std::lock_guard lock(m);
                    ++counter;
                }
            });
        for (auto &t : threads)
            t.join();
        QCOMPARE(counter, 80000L);

        std::unique_lock held(m);
        bool other = true;
        std::thread([&] { other = m.try_lock(); }).join();
        QVERIFY(!other);
        held.unlock();
        std::thread([&] {
            other = m.try_lock();
            if (other)
                m.unlock();
        }).join();
        QVERIFY(other);
    }

    void highPriorityWaiter_isNotHeldOffByAMediumThread()
    {
        const auto cpus = allowedCpus();
        if (cpus.size() < 2)
            QSKIP("needs two CPUs");
        if (!deltapick::test::realTimeAllowed(30))
            QSKIP("SCHED_FIFO 30 is not allowed for this process (no CAP_SYS_NICE, RLIMIT_RTPRIO < 30)");
        QVERIFY(pinTo(cpus[0])); // this thread (normal priority) must not share the contended CPU

        // The scenario itself, with a plain mutex: the inversion happens (so the test can tell).
        const InversionResult plain = inversion<std::mutex>(cpus[1]);
        QVERIFY(plain.setUp);
        QVERIFY2(!plain.highGotItBeforeMediumEnded, qPrintable(QString::number(plain.highWaitMs)));
        QVERIFY2(plain.highWaitMs > 300.0, qPrintable(QString::number(plain.highWaitMs)));

        const InversionResult pi = inversion<PriorityInheritanceMutex>(cpus[1]);
        QVERIFY(pi.setUp);
        QVERIFY2(pi.highGotItBeforeMediumEnded, qPrintable(QString::number(pi.highWaitMs)));
        QVERIFY2(pi.highWaitMs < 200.0, qPrintable(QString::number(pi.highWaitMs)));
    }
};

QTEST_GUILESS_MAIN(TestPriorityInheritanceMutex)
#include "test_priority_inheritance_mutex.moc"
