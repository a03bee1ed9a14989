// The control cycle's statistics: the rolling window, and the figures kept since the start (a late
// cycle must not vanish from a long run's record when it leaves the window).
#include "core/control/cycle_statistics.h"

#include <QTest>

#include <cmath>
#include <limits>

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
};

QTEST_APPLESS_MAIN(TestCycleStatistics)
#include "test_cycle_statistics.moc"
