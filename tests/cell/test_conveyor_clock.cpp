// The conveyor clock: unwrapping the board's 32-bit counter, the latch delay, prediction between
// reports, and a board reset that must not make the counts jump.
#include "core/cell/conveyor_clock.h"

#include <QTest>

#include <cmath>
#include <cstdint>
#include <limits>

using deltapick::cell::ConveyorClock;

class TestConveyorClock : public QObject
{
    Q_OBJECT

private slots:
    void noReport_isNaN()
    {
        ConveyorClock c;
        QVERIFY(std::isnan(c.countsAt(1.0)));
        QVERIFY(!c.hasSpeed());
        QCOMPARE(c.speed(), 0.0);
    }

    void steadyBelt_isPredictedBetweenReports()
    {
        ConveyorClock c(0.005, 1.0);
        for (int k = 0; k <= 10; ++k)
            c.addReport(10.0 + 0.02 * k + 0.005, 1000 + 120 * k); // 6000 counts/s, latched 5 ms before arrival
        QVERIFY(c.hasSpeed());
        QVERIFY(std::abs(c.speed() - 6000.0) < 1e-6);
        // Latched at 10.2 s with 2200 counts: 10 ms later the belt is 60 counts on.
        QVERIFY(std::abs(c.countsAt(10.21) - 2260.0) < 1e-6);
    }

    void wrapOfTheBoardCounter_isUnwrapped()
    {
        ConveyorClock c(0.0, 1.0);
        const std::int32_t top = std::numeric_limits<std::int32_t>::max();
        c.addReport(1.00, top - 100);
        c.addReport(1.01, static_cast<std::int32_t>(std::int64_t(top) + 100 - (std::int64_t(1) << 32)));
        QVERIFY(std::abs(c.countsAt(1.01) - (double(top) + 100.0)) < 1e-6);
        QVERIFY(std::abs(c.speed() - 20000.0) < 1e-6);
    }

    void jitteredReports_giveASteadySpeed()
    {
        // 20 ms reports at 6000 counts/s whose arrival jitters by up to ±4 ms: a two-point difference
        // is off by up to 40 %; the fitted speed must stay within 1 %, the position within 10 counts.
        ConveyorClock c(0.0, 0.3);
        const double jitter[] = {0.004, -0.003, 0.001, -0.004, 0.002, 0.0, 0.003, -0.002, -0.001, 0.004, -0.004, 0.002};
        for (int k = 0; k < 60; ++k) {
            const double t = 5.0 + 0.02 * k;
            c.addReport(t + jitter[k % 12], static_cast<std::int32_t>(std::lround(6000.0 * 0.02 * k)));
            if (k > 20) {
                QVERIFY2(std::abs(c.speed() - 6000.0) < 60.0, qPrintable(QString::number(c.speed())));
                QVERIFY(std::abs(c.countsAt(t) - 6000.0 * 0.02 * k) < 10.0);
            }
        }
    }

    void reportsReadInABurst_afterAStalledReader_doNotSkewTheSpeed()
    {
        // Seen in the ASan soak (session 9): the PC's reader stalled ~120 ms, then parsed the six reports
        // that had waited in the port's buffer within a millisecond. Stamped on reading, they made the
        // fitted speed 7 588 instead of 6 000 counts/s, and a pick planned then missed its part by 32 mm.
        // Only the last of a burst is fresh; the others must not enter the fit as if latched then.
        ConveyorClock c(0.005, 0.3);
        const auto latched = [](int k) { return 5.0 + 0.02 * k; };
        const auto count = [](int k) { return static_cast<std::int32_t>(120 * k); };
        int k = 0;
        for (; k < 30; ++k)
            c.addReport(latched(k) + 0.005, count(k));
        const double readAt = latched(k + 5) + 0.0055; // reports k .. k+5 wait for the reader
        for (int b = 0; b <= 5; ++b, ++k)
            c.addReport(readAt + 0.0001 * b, count(k));
        QVERIFY2(std::abs(c.speed() - 6000.0) < 120.0, qPrintable(QStringLiteral("%1 counts/s").arg(c.speed())));
        const double t = latched(k - 1) + 0.01;
        QVERIFY2(std::abs(c.countsAt(t) - 6000.0 * (t - 5.0)) < 30.0,
                 qPrintable(QStringLiteral("%1 counts, belt at %2").arg(c.countsAt(t)).arg(6000.0 * (t - 5.0))));
        for (; k < 45; ++k) // and the clock carries on normally
            c.addReport(latched(k) + 0.005, count(k));
        QVERIFY2(std::abs(c.speed() - 6000.0) < 20.0, qPrintable(QStringLiteral("%1 counts/s").arg(c.speed())));
    }

    void boardReset_countsContinueWithoutAJump()
    {
        ConveyorClock c(0.0, 1.0);
        c.addReport(1.0, 5000);
        c.addReport(1.1, 5600);
        c.rebase();
        c.addReport(2.0, 0);   // the board restarted its counter
        c.addReport(2.1, 300);
        QVERIFY(std::abs(c.countsAt(2.0) - 5600.0) < 1e-6 || std::abs(c.countsAt(2.1) - 5900.0) < 1e-6);
        QVERIFY(std::abs(c.countsAt(2.1) - 5900.0) < 1e-6);
    }
};

QTEST_GUILESS_MAIN(TestConveyorClock)
#include "test_conveyor_clock.moc"
