// The control cycle's statistics: the rolling window, and the figures kept since the start (a late
// cycle must not vanish from a long run's record when it leaves the window).
#include "core/control/cycle_statistics.h"
#include "core/control/cycle_time_split.h"

#include <QTest>

#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

using namespace deltapick;

class TestCycleStatistics : public QObject
{
    Q_OBJECT

private slots:
    void aLateCycle_staysInTheRecord_afterItLeftTheWindow()
    {
        control::CycleStatisticsWindow stats(512);
        for (int k = 0; k < 100; ++k)
            stats.addPeriod(0.016);
        stats.addPeriod(0.140);
        stats.addPeriod(control::kLateCyclePeriod); // exactly at the threshold: not late
        control::CycleStatistics s = stats.compute();
        QCOMPARE(s.maxPeriod, 0.140);
        QCOMPARE(s.longestPeriod, 0.140);
        QCOMPARE(s.lateCycles, std::uint64_t(1));
        for (int k = 0; k < 600; ++k)
            stats.addPeriod(0.016);
        s = stats.compute();
        QCOMPARE(s.maxPeriod, 0.016); // the window has moved on
        QCOMPARE(s.longestPeriod, 0.140);
        QCOMPARE(s.lateCycles, std::uint64_t(1));
        QCOMPARE(s.cycles, std::uint64_t(702));
    }

    void badPeriods_areIgnored_andResetClearsEverything()
    {
        control::CycleStatisticsWindow stats;
        stats.addPeriod(std::nan(""));
        stats.addPeriod(-1.0);
        stats.addPeriod(std::numeric_limits<double>::infinity());
        QCOMPARE(stats.compute().cycles, std::uint64_t(0));
        QCOMPARE(stats.compute().longestPeriod, 0.0);
        stats.addPeriod(0.2);
        stats.reset();
        const control::CycleStatistics s = stats.compute();
        QCOMPARE(s.cycles, std::uint64_t(0));
        QCOMPARE(s.lateCycles, std::uint64_t(0));
        QCOMPARE(s.longestPeriod, 0.0);
    }

    void heldOffCycles_countAndKeepTheLongestWait()
    {
        control::CycleStatisticsWindow stats;
        stats.addHeldOff(0.030);
        stats.addHeldOff(0.205);
        stats.addHeldOff(0.040);
        stats.addHeldOff(std::nan(""));
        stats.addHeldOff(-1.0);
        control::CycleStatistics s = stats.compute();
        QCOMPARE(s.heldOffCycles, std::uint64_t(3));
        QCOMPARE(s.longestHeldOff, 0.205);
        stats.reset();
        s = stats.compute();
        QCOMPARE(s.heldOffCycles, std::uint64_t(0));
        QCOMPARE(s.longestHeldOff, 0.0);
    }

    void split_saysWhereTheCyclesTimeWent()
    {
        const platform::ThreadCpuTimes before{1'000'000'000, 500'000'000};
        const platform::ThreadCpuTimes after{1'003'000'000, 705'000'000}; // ran 3 ms, waited 205 ms
        const control::CycleTimeSplit s = control::splitBetween(before, after, 220'000'000);
        QVERIFY(s.known);
        QCOMPARE(s.wall, 0.220);
        QCOMPARE(s.run, 0.003);
        QCOMPARE(s.wait, 0.205);
        QVERIFY(std::abs(s.asleep() - 0.012) < 1e-9);
        QVERIFY(control::heldOff(s));
        QCOMPARE(control::describeSplit(s), QStringLiteral("the motion thread ran 3 ms, waited 205 ms for a CPU and slept 12 ms"));
        QVERIFY(control::heldOffMessage(s).startsWith(
            QLatin1String("machine stall: this PC did not run the motion thread for 205 ms of a 220 ms control cycle although it was ready to run")));
        // At the threshold: not held off. Counters that went back (a reread thread) read as zero.
        QVERIFY(!control::heldOff(control::splitBetween({0, 0}, {0, 25'000'000}, 60'000'000)));
        // 40 ms of waits summed over 5 s without cycles (reconnecting): no cycle was held off.
        QVERIFY(!control::heldOff(control::splitBetween({0, 0}, {0, 40'000'000}, 5'000'000'000)));
        QVERIFY(control::heldOff(control::splitBetween({0, 0}, {0, 40'000'000}, 900'000'000)));
        const control::CycleTimeSplit back = control::splitBetween(after, before, -5);
        QCOMPARE(back.run, 0.0);
        QCOMPARE(back.wait, 0.0);
        QCOMPARE(back.wall, 0.0);
        QCOMPARE(back.asleep(), 0.0);
        // Unknown (the first cycle, or no counters): nothing to say, never held off.
        QVERIFY(control::describeSplit({}).isEmpty());
        QVERIFY(!control::heldOff({}));
    }

    void stallReports_onePerInterval_theHeldBackCountedIntoTheNext()
    {
        control::ReportLimiter limiter(250'000'000);
        constexpr std::int64_t ms = 1'000'000;
        QCOMPARE(limiter.admit(1000 * ms), std::optional<std::uint64_t>(0)); // the first
        QVERIFY(!limiter.admit(1040 * ms).has_value());                     // a cycle later: held back
        QVERIFY(!limiter.admit(1200 * ms).has_value());
        QCOMPARE(limiter.admit(1250 * ms), std::optional<std::uint64_t>(2)); // an interval on: 2 held back
        QCOMPARE(limiter.admit(5000 * ms), std::optional<std::uint64_t>(0));
        QCOMPARE(limiter.admit(4000 * ms), std::optional<std::uint64_t>(0)); // a clock that went back: report
        const control::CycleTimeSplit s = control::splitBetween({0, 0}, {0, 60'000'000}, 80'000'000);
        QVERIFY(control::heldOffMessage(s, 3).endsWith(QLatin1String("(docs/reliability.md) (3 more held-off cycles since the last report)")));
        QVERIFY(control::heldOffMessage(s, 0).endsWith(QLatin1String("(docs/reliability.md)")));
    }

    void account_firstSampleIsUnknown_thenSplitsTheCallingThread()
    {
        control::CycleTimeAccount account;
        const auto ns = [] { return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count(); };
        QVERIFY(!account.sample(ns()).known);
        const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(60);
        while (std::chrono::steady_clock::now() < until) {
        }
        const control::CycleTimeSplit s = account.sample(ns());
        if (!platform::ThreadCpuClock().available())
            QSKIP("no /proc/thread-self/schedstat on this kernel");
        QVERIFY(s.known);
        QVERIFY2(s.wall >= 0.06 && s.run + s.wait >= 0.05, qPrintable(control::describeSplit(s)));
    }
};

QTEST_GUILESS_MAIN(TestCycleStatistics)
#include "test_cycle_statistics.moc"
