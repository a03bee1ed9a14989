// The joint control laws: each term does what its equation says, anti-windup holds the integrator in
// saturation, feed-forward removes the lag of a P loop on an integrator plant, and bad input gives 0.
#include "core/control/joint_controller.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace deltapick::control;

namespace {

/// Joint as an ideal speed-mode drive with a one-cycle command delay: q̇ = u_{k−1}.
double trackSine(ControlLaw law, double kp, double ki, double kd, double period)
{
    ControllerGains g;
    g.law = law;
    g.kp = kp;
    g.ki = ki;
    g.kd = kd;
    g.maxVelocity = 0.0;
    JointController c(g);
    auto qd = [](double t) { return 0.5 * std::sin(2 * M_PI * 0.25 * t); };
    double q = 0.0, pendingU = 0.0, sumSq = 0.0;
    int n = 0;
    for (double t = 0.0; t < 8.0; t += period) {
        const double u = c.update({qd(t), qd(t + period), qd(t + 2 * period), q, period});
        q += pendingU * period; // the command of the previous cycle acts during this one
        pendingU = u;
        if (t > 2.0) {
            sumSq += (qd(t + period) - q) * (qd(t + period) - q);
            ++n;
        }
    }
    return std::sqrt(sumSq / n);
}

} // namespace

class TestJointController : public QObject
{
    Q_OBJECT

private slots:
    void proportional_isKpTimesError()
    {
        ControllerGains g;
        g.law = ControlLaw::P;
        g.kp = 10.0;
        g.maxVelocity = 0.0;
        JointController c(g);
        QCOMPARE(c.update({0.3, 0.9, 1.5, 0.1, 0.01}), 10.0 * 0.2);
    }

    void rawDerivative_isDifferenceOverPeriod()
    {
        ControllerGains g;
        g.law = ControlLaw::PdRaw;
        g.kp = 0.0;
        g.kd = 2.0;
        g.maxVelocity = 0.0;
        JointController c(g);
        QCOMPARE(c.update({0.1, 0, 0, 0.0, 0.01}), 0.0); // no previous error yet
        QVERIFY(std::abs(c.update({0.2, 0, 0, 0.0, 0.01}) - 2.0 * (0.1 / 0.01)) < 1e-9);
    }

    void filteredDerivative_isSmallerThanRawOnAStep()
    {
        ControllerGains g;
        g.law = ControlLaw::PdFiltered;
        g.kp = 0.0;
        g.kd = 1.0;
        g.derivativeTau = 0.04;
        g.maxVelocity = 0.0;
        JointController c(g);
        (void)c.update({0.0, 0, 0, 0.0, 0.01});
        const double filtered = c.update({0.1, 0, 0, 0.0, 0.01});
        QVERIFY(std::abs(filtered - 10.0 * 0.01 / 0.05) < 1e-9); // α = T/(τ+T) = 0.2 of the raw 10 rad/s
    }

    void integrator_stopsWindingUpInSaturation()
    {
        ControllerGains g;
        g.law = ControlLaw::Pid;
        g.kp = 1.0;
        g.ki = 10.0;
        g.maxVelocity = 1.0;
        g.integralLimit = 0.0;
        JointController c(g);
        for (int k = 0; k < 1000; ++k)
            QCOMPARE(c.update({5.0, 5.0, 5.0, 0.0, 0.01}), 1.0); // error 5 rad: always saturated
        QVERIFY2(std::abs(c.integral()) < 0.06, "integral kept growing while saturated");
        // As soon as the error reverses, the output leaves saturation immediately.
        QVERIFY(c.update({-0.5, -0.5, -0.5, 0.0, 0.01}) < 0.0);
    }

    void feedForward_beatsProportionalLag()
    {
        const double p = trackSine(ControlLaw::P, 20.0, 0, 0, 0.01);
        const double ff = trackSine(ControlLaw::FeedForwardPid, 20.0, 0.0, 0, 0.01);
        qInfo("slow sine, 10 ms loop, one-cycle delay: P %.5f rad RMS, FF %.6f rad RMS", p, ff);
        QVERIFY(p > 0.005);           // P lags by q̇_d / Kp: ~0.04 rad at peak speed
        QVERIFY(ff < p / 20.0);       // feed-forward + delay compensation
    }

    void nonFiniteOrBadPeriod_givesZero_data()
    {
        QTest::addColumn<double>("measured");
        QTest::addColumn<double>("period");
        QTest::newRow("nan measured") << std::numeric_limits<double>::quiet_NaN() << 0.01;
        QTest::newRow("zero period") << 0.0 << 0.0;
        QTest::newRow("negative period") << 0.0 << -0.01;
        QTest::newRow("inf period") << 0.0 << std::numeric_limits<double>::infinity();
    }
    void nonFiniteOrBadPeriod_givesZero()
    {
        QFETCH(double, measured);
        QFETCH(double, period);
        JointController c;
        QCOMPARE(c.update({1.0, 1.0, 1.0, measured, period}), 0.0);
        QCOMPARE(c.integral(), 0.0);
    }

    void outputClamp_holds()
    {
        ControllerGains g;
        g.maxVelocity = 2.0;
        JointController c(g);
        QCOMPARE(c.update({100.0, 100.0, 100.0, 0.0, 0.01}), 2.0);
        QCOMPARE(c.update({-100.0, -100.0, -100.0, 0.0, 0.01}), -2.0);
    }
};

QTEST_APPLESS_MAIN(TestJointController)
#include "test_joint_controller.moc"
