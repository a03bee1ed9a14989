#include <QtTest>

// moc (Qt 6.4) fails to parse GCC 12's <numbers>, which the kinematics headers include; it needs
// none of these headers to generate the test class.
#ifndef Q_MOC_RUN
#include "core/motion/motion_law.h"

#include "motion_test_util.h"

#include <cmath>
#include <numbers>
#endif
using namespace deltapick::motion;
using motiontest::describe;
using motiontest::near;

class TestMotionLaws : public QObject
{
    Q_OBJECT

private:
    static void addLaws()
    {
        QTest::addColumn<int>("law");
        QTest::newRow("345") << int(MotionLaw::Polynomial345);
        QTest::newRow("4567") << int(MotionLaw::Polynomial4567);
        QTest::newRow("cycloidal") << int(MotionLaw::Cycloidal);
    }

private slots:
    void endpoints_areExactAndAtRest_data() { addLaws(); }
    void endpoints_areExactAndAtRest()
    {
        QFETCH(int, law);
        const auto l = static_cast<MotionLaw>(law);
        const LawSample a = sampleLaw(l, 0.0), b = sampleLaw(l, 1.0);
        QVERIFY(a.s == 0.0 && a.ds == 0.0 && a.dds == 0.0);
        QVERIFY(b.s == 1.0 && b.ds == 0.0 && b.dds == 0.0);
        // The formulas themselves (not only the clamp) must be at rest just inside the interval.
        const LawSample a1 = sampleLaw(l, 1e-9), b1 = sampleLaw(l, 1.0 - 1e-9);
        QVERIFY2(std::abs(a1.s) < 1e-15 && std::abs(a1.ds) < 1e-12 && std::abs(a1.dds) < 1e-6, "start");
        QVERIFY2(std::abs(b1.s - 1.0) < 1e-15 && std::abs(b1.ds) < 1e-12 && std::abs(b1.dds) < 1e-6, "end");
    }

    void analyticDerivatives_matchCentralDifferences_data() { addLaws(); }
    void analyticDerivatives_matchCentralDifferences()
    {
        QFETCH(int, law);
        const auto l = static_cast<MotionLaw>(law);
        const double h = 1e-5;
        for (int k = 1; k < 200; ++k) {
            const double t = k / 200.0;
            const LawSample m = sampleLaw(l, t - h), c = sampleLaw(l, t), p = sampleLaw(l, t + h);
            QVERIFY2(near((p.s - m.s) / (2 * h), c.ds, 1e-8), qPrintable(describe("s'", (p.s - m.s) / (2 * h), c.ds)));
            QVERIFY2(near((p.ds - m.ds) / (2 * h), c.dds, 1e-6), qPrintable(describe("s''", (p.ds - m.ds) / (2 * h), c.dds)));
            QVERIFY2(near((p.dds - m.dds) / (2 * h), c.ddds, 1e-4),
                     qPrintable(describe("s'''", (p.dds - m.dds) / (2 * h), c.ddds)));
        }
    }

    void law_isPointSymmetricAndMonotonic_data() { addLaws(); }
    void law_isPointSymmetricAndMonotonic()
    {
        QFETCH(int, law);
        const auto l = static_cast<MotionLaw>(law);
        double last = 0.0;
        for (int k = 0; k <= 1000; ++k) {
            const double t = k / 1000.0;
            const double s = sampleLaw(l, t).s;
            QVERIFY(near(s, 1.0 - sampleLaw(l, 1.0 - t).s, 1e-14));
            QVERIFY2(s >= last, "s must never decrease (a goal post must not dip)");
            QVERIFY(s >= 0.0 && s <= 1.0);
            last = s;
        }
    }

    void peakCoefficients_equalDenseSampledMaxima_data()
    {
        QTest::addColumn<int>("law");
        QTest::addColumn<double>("cv");
        QTest::addColumn<double>("ca");
        QTest::addColumn<double>("cj");
        QTest::newRow("345") << int(MotionLaw::Polynomial345) << 1.875 << 5.773502691896258 << 60.0;
        QTest::newRow("4567") << int(MotionLaw::Polynomial4567) << 2.1875 << 7.513188404399293 << 52.5;
        QTest::newRow("cycloidal") << int(MotionLaw::Cycloidal) << 2.0 << 2 * std::numbers::pi
                                   << 4 * std::numbers::pi * std::numbers::pi;
    }
    void peakCoefficients_equalDenseSampledMaxima()
    {
        QFETCH(int, law);
        QFETCH(double, cv);
        QFETCH(double, ca);
        QFETCH(double, cj);
        const auto l = static_cast<MotionLaw>(law);
        const LawPeaks p = lawPeaks(l);
        QVERIFY2(near(p.velocity, cv, 1e-14), qPrintable(describe("Cv", p.velocity, cv)));
        QVERIFY2(near(p.acceleration, ca, 1e-13), qPrintable(describe("Ca", p.acceleration, ca)));
        QVERIFY2(near(p.jerk, cj, 1e-12), qPrintable(describe("Cj", p.jerk, cj)));
        double v = 0, a = 0, j = 0;
        for (int k = 0; k <= 200000; ++k) {
            const LawSample s = sampleLaw(l, k / 200000.0);
            v = std::max(v, s.ds);
            a = std::max(a, std::abs(s.dds));
            j = std::max(j, std::abs(s.ddds));
        }
        // j at the very end points is the one-sided limit: sample just inside.
        j = std::max({j, std::abs(sampleLaw(l, 1e-12).ddds), std::abs(sampleLaw(l, 1.0 - 1e-12).ddds)});
        QVERIFY2(v <= p.velocity * (1 + 1e-12) && v >= p.velocity * (1 - 1e-9), qPrintable(describe("max s'", v, p.velocity)));
        QVERIFY2(a <= p.acceleration * (1 + 1e-12) && a >= p.acceleration * (1 - 1e-8),
                 qPrintable(describe("max s''", a, p.acceleration)));
        QVERIFY2(j <= p.jerk * (1 + 1e-9) && j >= p.jerk * (1 - 1e-8), qPrintable(describe("max s'''", j, p.jerk)));
    }

    void minimumDuration_meetsBindingLimitAndRespectsOthers_data()
    {
        QTest::addColumn<int>("law");
        QTest::addColumn<double>("distance");
        QTest::addColumn<double>("v");
        QTest::addColumn<double>("a");
        QTest::addColumn<double>("j");
        QTest::addColumn<int>("binding"); // 0 velocity, 1 acceleration, 2 jerk
        QTest::newRow("345 velocity-bound") << int(MotionLaw::Polynomial345) << 2.0 << 0.5 << 100.0 << 1e5 << 0;
        QTest::newRow("345 acceleration-bound") << int(MotionLaw::Polynomial345) << 0.305 << 10.0 << 5.0 << 1e5 << 1;
        QTest::newRow("4567 jerk-bound") << int(MotionLaw::Polynomial4567) << 0.025 << 10.0 << 100.0 << 50.0 << 2;
        QTest::newRow("cycloidal acceleration-bound, negative distance")
            << int(MotionLaw::Cycloidal) << -0.3 << 10.0 << 2.0 << 1e4 << 1;
    }
    void minimumDuration_meetsBindingLimitAndRespectsOthers()
    {
        QFETCH(int, law);
        QFETCH(double, distance);
        QFETCH(double, v);
        QFETCH(double, a);
        QFETCH(double, j);
        QFETCH(int, binding);
        const auto l = static_cast<MotionLaw>(law);
        const Result<double> T = minimumLawDuration(l, distance, AxisLimits{v, a, j});
        QVERIFY2(T.ok(), qPrintable(QString::fromStdString(T.message())));
        QVERIFY(*T > 0.0);
        const double L = std::abs(distance);
        double pv = 0, pa = 0, pj = 0;
        for (int k = 1; k < 100000; ++k) {
            const LawSample s = sampleLaw(l, k / 100000.0);
            pv = std::max(pv, L * s.ds / *T);
            pa = std::max(pa, L * std::abs(s.dds) / (*T * *T));
            pj = std::max(pj, L * std::abs(s.ddds) / (*T * *T * *T));
        }
        const double peaks[] = {pv, pa, pj}, limits[] = {v, a, j};
        for (int m = 0; m < 3; ++m)
            QVERIFY2(peaks[m] <= limits[m] * (1 + 1e-9), qPrintable(describe("peak", peaks[m], limits[m])));
        QVERIFY2(peaks[binding] >= limits[binding] * (1 - 1e-4), qPrintable(describe("binding peak", peaks[binding], limits[binding])));
    }

    void minimumDuration_zeroDistanceIsZero()
    {
        const Result<double> T = minimumLawDuration(MotionLaw::Cycloidal, 0.0, AxisLimits{1, 1, 1});
        QVERIFY(T.ok());
        QCOMPARE(*T, 0.0);
    }

    void minimumDuration_rejectsBadInputNamingIt_data()
    {
        QTest::addColumn<double>("distance");
        QTest::addColumn<double>("v");
        QTest::addColumn<double>("a");
        QTest::addColumn<double>("j");
        QTest::addColumn<QString>("expected");
        const double nan = std::nan("");
        QTest::newRow("nan distance") << nan << 1.0 << 1.0 << 1.0 << QStringLiteral("distance = nan");
        QTest::newRow("negative velocity") << 1.0 << -2.0 << 1.0 << 1.0 << QStringLiteral("maxVelocity = -2");
        QTest::newRow("zero acceleration") << 1.0 << 1.0 << 0.0 << 1.0 << QStringLiteral("maxAcceleration = 0");
        QTest::newRow("nan jerk") << 1.0 << 1.0 << 1.0 << nan << QStringLiteral("maxJerk = nan");
        QTest::newRow("infinite velocity") << 1.0 << HUGE_VAL << 1.0 << 1.0 << QStringLiteral("maxVelocity = inf");
    }
    void minimumDuration_rejectsBadInputNamingIt()
    {
        QFETCH(double, distance);
        QFETCH(double, v);
        QFETCH(double, a);
        QFETCH(double, j);
        QFETCH(QString, expected);
        const Result<double> T = minimumLawDuration(MotionLaw::Polynomial345, distance, AxisLimits{v, a, j});
        QVERIFY(!T.ok());
        const QString msg = QString::fromStdString(T.message());
        QVERIFY2(msg.startsWith(expected), qPrintable(msg));
        QVERIFY2(msg.contains(QLatin1String("must be")), qPrintable(msg));
    }

    void sampleOutsideUnitInterval_isClampedAndNanIsStart()
    {
        for (MotionLaw l : {MotionLaw::Polynomial345, MotionLaw::Polynomial4567, MotionLaw::Cycloidal}) {
            const LawSample before = sampleLaw(l, -0.5), after = sampleLaw(l, 7.0), nan = sampleLaw(l, std::nan(""));
            QVERIFY(before.s == 0.0 && before.ds == 0.0 && before.dds == 0.0 && before.ddds == 0.0);
            QVERIFY(after.s == 1.0 && after.ds == 0.0 && after.dds == 0.0 && after.ddds == 0.0);
            QVERIFY(nan.s == 0.0 && nan.ds == 0.0);
            QVERIFY(QByteArray(motionLawName(l)).size() > 5);
        }
    }
};

QTEST_APPLESS_MAIN(TestMotionLaws)
#include "test_motion_laws.moc"
