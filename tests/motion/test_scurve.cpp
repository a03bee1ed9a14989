#include <QtTest>

// moc (Qt 6.4) fails to parse GCC 12's <numbers>, which the kinematics headers include; it needs
// none of these headers to generate the test class.
#ifndef Q_MOC_RUN
#include "core/motion/scurve.h"
#include "core/motion/scurve_sync.h"

#include "motion_test_util.h"

#include <cmath>
#include <random>
#include <vector>
#endif
using namespace deltapick::motion;
using motiontest::describe;
using motiontest::near;

namespace {

/// Dense check of one profile: limits, monotonic position, exact ends, continuity of p, v, a.
QString verifyProfile(const SCurve &c, const AxisLimits &l)
{
    const double T = c.duration(), L = c.distance();
    const SCurveSample s0 = c.sample(0.0), s1 = c.sample(T);
    if (!(s0.position == 0.0 && s0.velocity == 0.0 && s0.acceleration == 0.0))
        return QStringLiteral("start not at rest at 0");
    if (!(s1.position == L && s1.velocity == 0.0 && s1.acceleration == 0.0))
        return describe("end position", s1.position, L);
    const int n = 4000;
    SCurveSample prev = s0;
    const double dt = T / n;
    for (int k = 1; k <= n; ++k) {
        const double t = k * dt;
        const SCurveSample s = c.sample(t);
        if (!(std::abs(s.velocity) <= l.maxVelocity * (1 + 1e-12)))
            return describe("velocity", s.velocity, l.maxVelocity);
        if (!(std::abs(s.acceleration) <= l.maxAcceleration * (1 + 1e-12)))
            return describe("acceleration", s.acceleration, l.maxAcceleration);
        if (!(std::abs(s.jerk) <= l.maxJerk * (1 + 1e-12)))
            return describe("jerk", s.jerk, l.maxJerk);
        if (s.position < prev.position - 1e-15 * std::max(1.0, L))
            return describe("position decreased", s.position, prev.position);
        if (s.velocity < -1e-12 * l.maxVelocity)
            return describe("negative velocity", s.velocity, 0.0);
        // No jumps: each step changes p, v, a by at most what the limits allow (plus round-off).
        if (std::abs(s.position - prev.position) > l.maxVelocity * dt * (1 + 1e-9) + 1e-15 * L)
            return describe("position jump", s.position - prev.position, l.maxVelocity * dt);
        if (std::abs(s.velocity - prev.velocity) > l.maxAcceleration * dt * (1 + 1e-9) + 1e-12 * l.maxVelocity)
            return describe("velocity jump", s.velocity - prev.velocity, l.maxAcceleration * dt);
        if (std::abs(s.acceleration - prev.acceleration) > l.maxJerk * dt * (1 + 1e-9) + 1e-12 * l.maxAcceleration)
            return describe("acceleration jump", s.acceleration - prev.acceleration, l.maxJerk * dt);
        prev = s;
    }
    // Analytic derivatives against central differences, away from the segment joints.
    double t0 = 0.0;
    for (double d : c.segmentDurations()) {
        if (d > 1e-6 * T) {
            const double t = t0 + 0.5 * d, h = 1e-4 * d;
            const SCurveSample m = c.sample(t - h), s = c.sample(t), p = c.sample(t + h);
            // Tolerances: truncation of the central difference plus its round-off, ~ε·|value| / h.
            if (!near((p.position - m.position) / (2 * h), s.velocity, 1e-7 * l.maxVelocity + 1e-15 * L / h))
                return describe("v vs dp/dt", s.velocity, (p.position - m.position) / (2 * h));
            if (!near((p.velocity - m.velocity) / (2 * h), s.acceleration, 1e-6 * l.maxAcceleration + 1e-15 * l.maxVelocity / h))
                return describe("a vs dv/dt", s.acceleration, (p.velocity - m.velocity) / (2 * h));
            if (!near((p.acceleration - m.acceleration) / (2 * h), s.jerk, 1e-6 * l.maxJerk + 1e-15 * l.maxAcceleration / h))
                return describe("j vs da/dt", s.jerk, (p.acceleration - m.acceleration) / (2 * h));
        }
        t0 += d;
    }
    return {};
}

} // namespace

class TestSCurve : public QObject
{
    Q_OBJECT

private slots:
    void plan_knownCases_haveExactDurationAndPeaks_data()
    {
        QTest::addColumn<double>("L");
        QTest::addColumn<double>("v");
        QTest::addColumn<double>("a");
        QTest::addColumn<double>("j");
        QTest::addColumn<double>("T");
        QTest::addColumn<double>("vp");
        QTest::addColumn<double>("ap");
        // T = 2 Ta + Tv with Ta = v/a + a/j = 1, Tv = (10 − 2·1)/2 = 4.
        QTest::newRow("all limits reached") << 10.0 << 2.0 << 4.0 << 8.0 << 6.0 << 2.0 << 4.0;
        // Jerk only: T = 4 (L / 2j)^(1/3), vp = (L √j / 2)^(2/3), ap = √(vp j).
        QTest::newRow("neither v nor a reached")
            << 1.0 << 1.0 << 1.0 << 1.0 << 4.0 * std::cbrt(0.5) << std::cbrt(0.25) << std::sqrt(std::cbrt(0.25));
        // vp = (a/2)(√(a²/j² + 4L/a) − a/j), T = 2 (vp/a + a/j).
        QTest::newRow("a reached, v not") << 1.0 << 10.0 << 1.0 << 10.0
                                          << 2.0 * (0.5 * (std::sqrt(4.01) - 0.1) + 0.1) << 0.5 * (std::sqrt(4.01) - 0.1)
                                          << 1.0;
        // v·j < a²: a is never reached; Ta = 2√(v/j), T = L/v + Ta.
        QTest::newRow("v reached, a not") << 10.0 << 1.0 << 10.0 << 10.0 << 10.0 + 2.0 * std::sqrt(0.1) << 1.0
                                          << std::sqrt(10.0);
        QTest::newRow("zero distance") << 0.0 << 1.0 << 1.0 << 1.0 << 0.0 << 0.0 << 0.0;
        // The pick stroke with a joint-like limit set, a and v both reached.
        QTest::newRow("305 mm stroke") << 0.305 << 2.0 << 20.0 << 400.0 << 0.305 / 2.0 + 2.0 / 20.0 + 20.0 / 400.0 << 2.0
                                       << 20.0;
    }
    void plan_knownCases_haveExactDurationAndPeaks()
    {
        QFETCH(double, L);
        QFETCH(double, v);
        QFETCH(double, a);
        QFETCH(double, j);
        QFETCH(double, T);
        QFETCH(double, vp);
        QFETCH(double, ap);
        const Result<SCurve> c = SCurve::plan(L, AxisLimits{v, a, j});
        QVERIFY2(c.ok(), qPrintable(QString::fromStdString(c.message())));
        QVERIFY2(near(c->duration(), T, 1e-12, 1e-12), qPrintable(describe("duration", c->duration(), T)));
        QVERIFY2(near(c->peakVelocity(), vp, 1e-12, 1e-12), qPrintable(describe("peak velocity", c->peakVelocity(), vp)));
        QVERIFY2(near(c->peakAcceleration(), ap, 1e-12, 1e-12),
                 qPrintable(describe("peak acceleration", c->peakAcceleration(), ap)));
        if (L > 0.0) {
            const QString why = verifyProfile(*c, AxisLimits{v, a, j});
            QVERIFY2(why.isEmpty(), qPrintable(why));
            // The sampled peak velocity is the planned one (the plateau or the apex at T/2).
            QVERIFY(near(c->sample(0.5 * T).velocity, vp, 1e-12, 1e-9));
        } else {
            QCOMPARE(c->sample(0.3).position, 0.0);
        }
    }

    void plan_randomInputs_respectLimitsAndLowerBounds()
    {
        std::mt19937 rng(20240611u);
        std::uniform_real_distribution<double> logU(-3.0, 2.0);
        for (int i = 0; i < 400; ++i) {
            const double L = std::pow(10.0, logU(rng)), v = std::pow(10.0, logU(rng)), a = std::pow(10.0, logU(rng)),
                         j = std::pow(10.0, logU(rng) + 1.0);
            const AxisLimits lim{v, a, j};
            const Result<SCurve> c = SCurve::plan(L, lim);
            QVERIFY2(c.ok(), qPrintable(QString::fromStdString(c.message())));
            const QString why = verifyProfile(*c, lim);
            QVERIFY2(why.isEmpty(), qPrintable(QStringLiteral("case %1 (L %2 v %3 a %4 j %5): %6")
                                                   .arg(i).arg(L).arg(v).arg(a).arg(j).arg(why)));
            // No profile can beat each limit alone; the S-curve must not claim to.
            const double bound = std::max({L / v, 2.0 * std::sqrt(L / a), std::cbrt(32.0 * L / j)});
            QVERIFY2(c->duration() >= bound * (1 - 1e-12), qPrintable(describe("duration vs bound", c->duration(), bound)));
            // Time-optimal: some limit is reached.
            const bool reached = near(c->peakVelocity(), v, 0, 1e-9) || near(c->peakAcceleration(), a, 0, 1e-9) ||
                                 c->segmentDurations()[1] == 0.0;
            QVERIFY(reached);
        }
    }

    void plan_rejectsInvalidInputNamingParameter_data()
    {
        QTest::addColumn<double>("L");
        QTest::addColumn<double>("v");
        QTest::addColumn<double>("a");
        QTest::addColumn<double>("j");
        QTest::addColumn<QString>("expected");
        const double nan = std::nan("");
        QTest::newRow("nan distance") << nan << 1.0 << 1.0 << 1.0 << QStringLiteral("distance = nan: must be finite and >= 0");
        QTest::newRow("negative distance") << -0.5 << 1.0 << 1.0 << 1.0 << QStringLiteral("distance = -0.5");
        QTest::newRow("zero velocity") << 1.0 << 0.0 << 1.0 << 1.0 << QStringLiteral("maxVelocity = 0: must be finite and > 0");
        QTest::newRow("negative acceleration") << 1.0 << 1.0 << -3.0 << 1.0 << QStringLiteral("maxAcceleration = -3");
        QTest::newRow("nan jerk") << 1.0 << 1.0 << 1.0 << nan << QStringLiteral("maxJerk = nan");
        QTest::newRow("infinite jerk") << 1.0 << 1.0 << 1.0 << HUGE_VAL << QStringLiteral("maxJerk = inf");
    }
    void plan_rejectsInvalidInputNamingParameter()
    {
        QFETCH(double, L);
        QFETCH(double, v);
        QFETCH(double, a);
        QFETCH(double, j);
        QFETCH(QString, expected);
        const Result<SCurve> c = SCurve::plan(L, AxisLimits{v, a, j});
        QVERIFY(!c.ok());
        const QString msg = QString::fromStdString(c.message());
        QVERIFY2(msg.startsWith(expected), qPrintable(msg));
    }

    void sample_outsideRangeAndNan_isClampedNeverNan()
    {
        const Result<SCurve> c = SCurve::plan(0.5, AxisLimits{1, 2, 10});
        QVERIFY(c.ok());
        const SCurveSample before = c->sample(-1.0), after = c->sample(1e9), nan = c->sample(std::nan(""));
        QCOMPARE(before.position, 0.0);
        QCOMPARE(after.position, 0.5);
        QCOMPARE(after.velocity, 0.0);
        QCOMPARE(nan.position, 0.0);
        QVERIFY(std::isfinite(nan.velocity) && std::isfinite(nan.acceleration) && std::isfinite(nan.jerk));
        const SCurve empty;
        QCOMPARE(empty.duration(), 0.0);
        QCOMPARE(empty.sample(1.0).position, 0.0);
    }

    void syncProportional_finishesTogetherProportionalAndWithinEveryAxisLimit()
    {
        const std::vector<double> d{0.4, -1.2, 0.0, 0.05};
        const std::vector<AxisLimits> lim{{2.0, 10.0, 100.0}, {6.0, 5.0, 300.0}, {1.0, 1.0, 1.0}, {0.1, 50.0, 50.0}};
        const Result<SyncedSCurves> s = SyncedSCurves::plan(d, lim);
        QVERIFY2(s.ok(), qPrintable(QString::fromStdString(s.message())));
        const double T = s->duration();
        QVERIFY(T > 0.0);
        // Not shorter than any axis alone.
        for (std::size_t i = 0; i < d.size(); ++i) {
            const Result<SCurve> alone = SCurve::plan(std::abs(d[i]), lim[i]);
            QVERIFY(alone.ok());
            QVERIFY2(T >= alone->duration() * (1 - 1e-12), qPrintable(describe("synced vs alone", T, alone->duration())));
        }
        double worst[3] = {0, 0, 0}; // largest fraction of a limit used, over all axes
        for (int k = 0; k <= 2000; ++k) {
            const double t = T * k / 2000.0;
            const double u = s->sample(0, t).position / d[0];
            for (std::size_t i = 0; i < d.size(); ++i) {
                const SCurveSample a = s->sample(i, t);
                if (d[i] != 0.0)
                    QVERIFY2(near(a.position / d[i], u, 1e-12), "axes must stay proportional (straight line)");
                else
                    QCOMPARE(a.position, 0.0);
                QVERIFY(std::abs(a.velocity) <= lim[i].maxVelocity * (1 + 1e-12));
                QVERIFY(std::abs(a.acceleration) <= lim[i].maxAcceleration * (1 + 1e-12));
                QVERIFY(std::abs(a.jerk) <= lim[i].maxJerk * (1 + 1e-12));
                worst[0] = std::max(worst[0], std::abs(a.velocity) / lim[i].maxVelocity);
                worst[1] = std::max(worst[1], std::abs(a.acceleration) / lim[i].maxAcceleration);
            }
        }
        for (std::size_t i = 0; i < d.size(); ++i)
            QVERIFY(s->sample(i, T).position == d[i] && s->sample(i, T).velocity == 0.0);
        // Time-optimal among proportional profiles: some axis reaches some limit.
        QVERIFY2(worst[0] > 0.999 || worst[1] > 0.999, qPrintable(QStringLiteral("%1 %2").arg(worst[0]).arg(worst[1])));
    }

    void syncProportional_slowestAxisBindingAll_equalsItsOwnProfileScaled()
    {
        // Axis 1 is the slowest in every limit: the synced profile is its own, the other axis scaled.
        const std::vector<double> d{0.1, 1.0};
        const std::vector<AxisLimits> lim{{1.0, 10.0, 100.0}, {1.0, 10.0, 100.0}};
        const Result<SyncedSCurves> s = SyncedSCurves::plan(d, lim);
        const Result<SCurve> slow = SCurve::plan(1.0, lim[1]);
        QVERIFY(s.ok() && slow.ok());
        QVERIFY(near(s->duration(), slow->duration(), 1e-12, 1e-12));
        for (double t : {0.05, 0.3, 0.77, 1.1}) {
            QVERIFY(near(s->sample(1, t).position, slow->sample(t).position, 1e-12));
            QVERIFY(near(s->sample(0, t).velocity, 0.1 * slow->sample(t).velocity, 1e-12));
        }
    }

    void syncStretched_finishesTogetherWithinLimits()
    {
        const std::vector<double> d{0.4, -1.2, 0.02};
        const std::vector<AxisLimits> lim{{2.0, 10.0, 100.0}, {6.0, 5.0, 300.0}, {0.1, 50.0, 50.0}};
        const Result<SyncedSCurves> s = SyncedSCurves::plan(d, lim, SyncMethod::Stretched);
        QVERIFY(s.ok());
        double longest = 0.0;
        for (std::size_t i = 0; i < d.size(); ++i)
            longest = std::max(longest, SCurve::plan(std::abs(d[i]), lim[i])->duration());
        QVERIFY2(near(s->duration(), longest, 1e-12, 1e-12), "the slowest axis sets the duration");
        for (std::size_t i = 0; i < d.size(); ++i) {
            double last = s->sample(i, 0.0).position;
            for (int k = 1; k <= 2000; ++k) {
                const SCurveSample a = s->sample(i, s->duration() * k / 2000.0);
                QVERIFY(std::abs(a.velocity) <= lim[i].maxVelocity * (1 + 1e-12));
                QVERIFY(std::abs(a.acceleration) <= lim[i].maxAcceleration * (1 + 1e-12));
                QVERIFY(std::abs(a.jerk) <= lim[i].maxJerk * (1 + 1e-12));
                QVERIFY(d[i] > 0 ? a.position >= last - 1e-15 : a.position <= last + 1e-15);
                last = a.position;
            }
            QVERIFY(s->sample(i, s->duration()).position == d[i]);
            // Still moving until the common end: the stretched axis does not arrive early.
            QVERIFY(std::abs(s->sample(i, 0.99 * s->duration()).position - d[i]) > 0.0);
        }
    }

    void sync_rejectsBadInputNamingAxis_data()
    {
        QTest::addColumn<int>("bad"); // which field of axis 1 to break
        QTest::addColumn<QString>("expected");
        QTest::newRow("distance") << 0 << QStringLiteral("distance[1] = nan");
        QTest::newRow("velocity") << 1 << QStringLiteral("maxVelocity[1] = -1");
        QTest::newRow("acceleration") << 2 << QStringLiteral("maxAcceleration[1] = 0");
        QTest::newRow("jerk") << 3 << QStringLiteral("maxJerk[1] = nan");
        QTest::newRow("limit count") << 4 << QStringLiteral("limits.size = 2");
    }
    void sync_rejectsBadInputNamingAxis()
    {
        QFETCH(int, bad);
        QFETCH(QString, expected);
        std::vector<double> d{0.1, 0.2, 0.3};
        std::vector<AxisLimits> lim(3, AxisLimits{1, 1, 1});
        switch (bad) {
        case 0: d[1] = std::nan(""); break;
        case 1: lim[1].maxVelocity = -1; break;
        case 2: lim[1].maxAcceleration = 0; break;
        case 3: lim[1].maxJerk = std::nan(""); break;
        default: lim.pop_back(); break;
        }
        for (SyncMethod m : {SyncMethod::Proportional, SyncMethod::Stretched}) {
            const Result<SyncedSCurves> s = SyncedSCurves::plan(d, lim, m);
            QVERIFY(!s.ok());
            QVERIFY2(QString::fromStdString(s.message()).startsWith(expected), s.message().c_str());
        }
    }

    void sync_sharedLimitsAndNoMotion_giveZeroDuration()
    {
        const std::vector<double> d{0.0, 0.0};
        const AxisLimits one{1, 1, 1};
        const Result<SyncedSCurves> s = SyncedSCurves::plan(d, std::span<const AxisLimits>(&one, 1));
        QVERIFY(s.ok());
        QCOMPARE(s->duration(), 0.0);
        QCOMPARE(s->axisCount(), std::size_t(2));
        QCOMPARE(s->sample(1, 0.5).position, 0.0);
        QCOMPARE(s->sample(7, 0.5).position, 0.0); // out-of-range axis: rest, not a crash
    }
};

QTEST_APPLESS_MAIN(TestSCurve)
#include "test_scurve.moc"
