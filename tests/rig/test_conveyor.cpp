// The conveyor plant: set-point → speed, ramp limit, encoder, stall.
#include "core/rig/cell/conveyor.h"

#include <QTest>

#include <cmath>

using namespace deltapick;

namespace {

void run(rig::Conveyor &c, double seconds, double dt = 1e-3)
{
    const auto n = static_cast<int>(std::lround(seconds / dt));
    for (int k = 0; k < n; ++k)
        c.step(dt);
}

} // namespace

class TestConveyor : public QObject
{
    Q_OBJECT

private slots:
    void setPoint_settlesAtMillimetresPerSecondPerVolt_data()
    {
        QTest::addColumn<double>("fullScale");
        QTest::addColumn<double>("mmPerVolt");
        QTest::addColumn<double>("volts");
        QTest::addColumn<double>("expectedSpeed"); // [m/s]
        QTest::newRow("0-5 V, 60 mm/s/V, 2.5 V") << 5.0 << 60.0 << 2.5 << 0.150;
        QTest::newRow("0-5 V, 60 mm/s/V, 5 V") << 5.0 << 60.0 << 5.0 << 0.300;
        QTest::newRow("0-10 V, 30 mm/s/V, 7 V") << 10.0 << 30.0 << 7.0 << 0.210;
        QTest::newRow("0-5 V clamps 8 V to 5 V") << 5.0 << 60.0 << 8.0 << 0.300;
        QTest::newRow("negative set-point is 0") << 5.0 << 60.0 << -1.0 << 0.0;
    }
    void setPoint_settlesAtMillimetresPerSecondPerVolt()
    {
        QFETCH(double, fullScale);
        QFETCH(double, mmPerVolt);
        QFETCH(double, volts);
        QFETCH(double, expectedSpeed);
        rig::ConveyorParams p;
        p.setPointFullScale = fullScale;
        p.mmPerSecondPerVolt = mmPerVolt;
        rig::Conveyor c(p);
        c.setSetPoint(volts);
        QCOMPARE(c.commandedSpeed(), expectedSpeed);
        run(c, 3.0); // 20 time constants
        QVERIFY2(std::abs(c.speed() - expectedSpeed) < 1e-6,
                 qPrintable(QStringLiteral("speed %1 m/s, expected %2").arg(c.speed()).arg(expectedSpeed)));
    }

    void firstOrderLag_reaches63PercentAfterOneTimeConstant()
    {
        rig::ConveyorParams p;
        p.maxAcceleration = 100.0; // out of the way
        rig::Conveyor c(p);
        c.setSetPoint(2.5);
        run(c, p.timeConstant);
        QVERIFY(std::abs(c.speed() / c.commandedSpeed() - (1.0 - std::exp(-1.0))) < 1e-6);
    }

    void acceleration_neverExceedsTheRampLimit_data()
    {
        QTest::addColumn<double>("dt");
        QTest::newRow("1 ms") << 1e-3;
        QTest::newRow("10 ms") << 1e-2;
    }
    void acceleration_neverExceedsTheRampLimit()
    {
        QFETCH(double, dt);
        rig::ConveyorParams p;
        p.maxAcceleration = 0.2;
        p.timeConstant = 0.05; // the lag alone would accelerate at 0.3 / 0.05 = 6 m/s²
        rig::Conveyor c(p);
        c.setSetPoint(5.0);
        double worst = 0.0;
        for (int k = 0; k < int(std::lround(1.0 / dt)); ++k) {
            c.step(dt);
            worst = std::max(worst, std::abs(c.acceleration()));
        }
        QVERIFY(worst <= p.maxAcceleration * (1.0 + 1e-12));
        QVERIFY(worst >= p.maxAcceleration * 0.999); // and the limit is what shaped the start
        // Ramp-limited, speed after 1 s is at most a_max · 1 s.
        QVERIFY(c.speed() <= 0.2 + 1e-12);
        c.setSetPoint(0.0);
        for (int k = 0; k < 10; ++k) {
            c.step(dt);
            QVERIFY(std::abs(c.acceleration()) <= p.maxAcceleration * (1.0 + 1e-12));
        }
    }

    void encoderCounts_equalDistanceTimesCountsPerMetre()
    {
        rig::ConveyorParams p;
        p.encoder.countsPerMetre = 40000.0;
        rig::Conveyor c(p);
        c.setSetPoint(3.3);
        for (int k = 0; k < 2500; ++k) {
            c.step(1e-3);
            const auto count = c.encoderCount();
            QVERIFY(count.has_value());
            QCOMPARE(*count, static_cast<std::int64_t>(std::floor(c.position() * 40000.0)));
        }
        QVERIFY(c.position() > 0.3);
        // Quadrature: A/B follow the count's phase, and one count moves exactly one of them.
        const auto ch = c.encoderChannels();
        QVERIFY(ch.has_value());
        const std::int64_t phase = *c.encoderCount() % 4;
        QCOMPARE(ch->a, phase == 1 || phase == 2);
        QCOMPARE(ch->b, phase == 2 || phase == 3);
    }

    void quadratureChannels_changeOneAtATimeGoingForwards()
    {
        rig::ConveyorParams p;
        p.encoder.countsPerMetre = 40000.0;
        p.mmPerSecondPerVolt = 2.0; // 10 mm/s = 0.4 counts per 1 ms step: every count is seen
        rig::Conveyor c(p);
        c.setSetPoint(5.0);
        auto previous = *c.encoderChannels();
        std::int64_t previousCount = *c.encoderCount();
        int edges = 0;
        for (int k = 0; k < 3000; ++k) {
            c.step(1e-3);
            const auto now = *c.encoderChannels();
            const std::int64_t count = *c.encoderCount();
            QVERIFY(count - previousCount <= 1);
            const int changed = (now.a != previous.a) + (now.b != previous.b);
            QCOMPARE(changed, int(count - previousCount));
            edges += changed;
            previous = now;
            previousCount = count;
        }
        QVERIFY(edges > 100);
    }

    void noEncoderFitted_reportsNothing()
    {
        rig::ConveyorParams p;
        p.encoder.fitted = false;
        rig::Conveyor c(p);
        QVERIFY(!c.encoderCount().has_value());
        QVERIFY(!c.encoderChannels().has_value());
    }

    void stall_stopsTheBeltWhileCommanded_andItRecoversWhenCleared()
    {
        rig::Conveyor c;
        c.setSetPoint(4.0);
        run(c, 2.0);
        QVERIFY(c.speed() > 0.2);
        c.setStallFault(true);
        c.step(1e-3);
        const double stuckAt = c.position();
        run(c, 0.5);
        QCOMPARE(c.speed(), 0.0);
        QCOMPARE(c.position(), stuckAt);
        QVERIFY(c.commandedSpeed() > 0.2); // still commanded: that is what makes it a stall
        QVERIFY(c.stalled());
        c.setStallFault(false);
        run(c, 2.0);
        QVERIFY(std::abs(c.speed() - c.commandedSpeed()) < 1e-4);
        QVERIFY(c.position() > stuckAt);
    }
};

QTEST_APPLESS_MAIN(TestConveyor)
#include "test_conveyor.moc"
