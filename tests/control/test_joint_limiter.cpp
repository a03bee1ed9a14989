// The limiter stage: velocity and acceleration bounds, braking before soft limits so the joint never
// crosses them, NaN commands become zero.
#include "core/control/joint_limiter.h"

#include <QTest>

#include <limits>

using namespace deltapick::control;

class TestJointLimiter : public QObject
{
    Q_OBJECT

private slots:
    void velocityAndAcceleration_areBounded()
    {
        JointLimiter l;
        Eigen::Vector4d q(0.5, 0.5, 0.5, 0.5), prev = Eigen::Vector4d::Zero();
        Eigen::Vector4d v(100.0, -100.0, 0.5, 0.0);
        const LimiterReport r = l.enforce(q, prev, v, 0.01);
        QVERIFY(r.changed);
        QCOMPARE(r.joint, 0);
        QVERIFY(std::abs(v[0] - 1.5) < 1e-12);  // 150 rad/s² × 10 ms
        QVERIFY(std::abs(v[1] + 1.5) < 1e-12);
        QCOMPARE(v[2], 0.5);
        QCOMPARE(v[3], 0.0);
    }

    void drivingIntoSoftLimit_stopsBeforeIt()
    {
        // Simulate a joint that follows its command exactly, driven at full speed towards the limit.
        JointLimiter l;
        const double dt = 0.05; // a slow Modbus cycle: the worst case for braking
        Eigen::Vector4d q(0.0, 0.0, 0.0, 0.0), prev = Eigen::Vector4d::Zero();
        double maxQ = -1e9;
        for (int k = 0; k < 200; ++k) {
            Eigen::Vector4d v(6.0, -6.0, 0.0, 0.0);
            l.enforce(q, prev, v, dt);
            q += v * dt;
            prev = v;
            maxQ = std::max(maxQ, q[0]);
            QVERIFY2(q[0] <= l.config().positionMax[0] + 1e-9, "crossed the upper soft limit");
            QVERIFY2(q[1] >= l.config().positionMin[1] - 1e-9, "crossed the lower soft limit");
        }
        QVERIFY(maxQ > l.config().positionMax[0] - 0.05); // and it does get close
    }

    void pastTheLimit_onlyMovingBackIsAllowed()
    {
        JointLimiter l;
        Eigen::Vector4d q(1.6, 0, 0, 0), prev(0.5, 0, 0, 0);
        Eigen::Vector4d out(0.5, 0, 0, 0);
        l.enforce(q, prev, out, 0.01);
        QCOMPARE(out[0], 0.0);
        Eigen::Vector4d back(-0.5, 0, 0, 0);
        Eigen::Vector4d prevBack(-0.5, 0, 0, 0);
        const LimiterReport r = l.enforce(q, prevBack, back, 0.01);
        QCOMPARE(back[0], -0.5);
        QVERIFY(!r.changed);
    }

    void nonFinite_becomesZero()
    {
        JointLimiter l;
        Eigen::Vector4d q(0, 0, 0, 0), prev = Eigen::Vector4d::Zero();
        Eigen::Vector4d v(std::numeric_limits<double>::quiet_NaN(), 0.1, 0, 0);
        const LimiterReport r = l.enforce(q, prev, v, 0.01);
        QCOMPARE(v[0], 0.0);
        QCOMPARE(r.reason, LimitReason::NonFinite);
        QCOMPARE(r.joint, 0);
    }
};

QTEST_APPLESS_MAIN(TestJointLimiter)
#include "test_joint_limiter.moc"
