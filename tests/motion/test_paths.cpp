#include <QtTest>

// moc (Qt 6.4) fails to parse GCC 12's <numbers>, which the kinematics headers include; it needs
// none of these headers to generate the test class.
#ifndef Q_MOC_RUN
#include "core/motion/path.h"
#include "core/motion/path_trajectory.h"

#include "motion_test_util.h"

#include <cmath>
#include <memory>
#include <numbers>
#endif

using namespace deltapick::motion;
using deltapick::kinematics::Pose;
using motiontest::describe;
using motiontest::near;

namespace {

constexpr double kPi = std::numbers::pi;

bool samePose(const Pose &a, const Pose &b, double tol)
{
    return near(a.x, b.x, tol) && near(a.y, b.y, tol) && near(a.z, b.z, tol) && near(a.phi, b.phi, tol);
}

/// Analytic d1, d2, d3 of a path against central differences of its pose / derivatives.
QString verifyPathDerivatives(const Path &p)
{
    const double h = 1e-5;
    for (int k = 1; k < 50; ++k) {
        const double s = k / 50.0;
        const PathSample m = p.sample(s - h), c = p.sample(s), q = p.sample(s + h);
        const Eigen::Vector4d fd1 = (q.pose.vector() - m.pose.vector()) / (2 * h);
        const Eigen::Vector4d fd2 = (q.d1 - m.d1) / (2 * h);
        const Eigen::Vector4d fd3 = (q.d2 - m.d2) / (2 * h);
        if (!((fd1 - c.d1).norm() <= 1e-8 * (1 + c.d1.norm())))
            return QStringLiteral("d1 at s = %1: error %2").arg(s).arg((fd1 - c.d1).norm());
        if (!((fd2 - c.d2).norm() <= 1e-7 * (1 + c.d2.norm())))
            return QStringLiteral("d2 at s = %1: error %2").arg(s).arg((fd2 - c.d2).norm());
        if (!((fd3 - c.d3).norm() <= 1e-6 * (1 + c.d3.norm())))
            return QStringLiteral("d3 at s = %1: error %2").arg(s).arg((fd3 - c.d3).norm());
        // Constant speed in s: |dp/ds| is the length everywhere.
        if (!near(c.d1.head<3>().norm(), p.length(), 1e-12, 1e-12))
            return describe("|dp/ds|", c.d1.head<3>().norm(), p.length());
    }
    return {};
}

/// Velocity and acceleration of a trajectory against central differences, and no jumps.
QString verifyTrajectoryDerivatives(const Trajectory &t)
{
    const double T = t.duration(), h = 1e-6 * T;
    for (int k = 1; k < 100; ++k) {
        const double time = T * k / 100.0;
        const TrajectorySample m = t.sample(time - h), c = t.sample(time), p = t.sample(time + h);
        const Eigen::Vector4d v = (p.pose.vector() - m.pose.vector()) / (2 * h);
        const Eigen::Vector4d a = (p.velocity - m.velocity) / (2 * h);
        if (!((v - c.velocity).norm() <= 1e-6 * (1 + c.velocity.norm())))
            return QStringLiteral("velocity at t = %1: error %2").arg(time).arg((v - c.velocity).norm());
        if (!((a - c.acceleration).norm() <= 1e-5 * (1 + c.acceleration.norm())))
            return QStringLiteral("acceleration at t = %1: error %2").arg(time).arg((a - c.acceleration).norm());
    }
    return {};
}

} // namespace

class TestPaths : public QObject
{
    Q_OBJECT

private slots:
    void line_endpointsExactAndConstantDerivative()
    {
        const Pose a{0.01, -0.02, -0.6, 0.1}, b{0.2, 0.05, -0.65, -0.4};
        const LinePath line(a, b);
        QVERIFY(samePose(line.startPose(), a, 0.0));
        QVERIFY(samePose(line.endPose(), b, 0.0)); // exact, not a + 1·(b − a)
        const PathSample mid = line.sample(0.5);
        QVERIFY(samePose(mid.pose, Pose{0.105, 0.015, -0.625, -0.15}, 1e-15));
        QVERIFY((mid.d1 - (b.vector() - a.vector())).norm() < 1e-15);
        QVERIFY(mid.d2.isZero(0.0) && mid.d3.isZero(0.0));
        QVERIFY(near(line.length(), std::sqrt(0.19 * 0.19 + 0.07 * 0.07 + 0.05 * 0.05), 1e-15));
        QVERIFY(near(line.rotation(), 0.5, 1e-15));
        const QString why = verifyPathDerivatives(line);
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    void path_parameterOutsideUnitInterval_isClamped()
    {
        const LinePath line(Pose{0, 0, -0.6, 0}, Pose{0.1, 0, -0.6, 0});
        QCOMPARE(line.sample(-2.0).pose.x, 0.0);
        QCOMPARE(line.sample(3.0).pose.x, 0.1);
        QCOMPARE(line.sample(std::nan("")).pose.x, 0.0);
        const ArcPath c = circlePath(0, 0, -0.6);
        QVERIFY(samePose(c.sample(5.0).pose, c.endPose(), 0.0));
    }

    void circle_paperRadiusConstantHeightAndClosed_data()
    {
        QTest::addColumn<double>("startAngle");
        QTest::addColumn<double>("sweep");
        QTest::newRow("full turn ccw") << 0.0 << 2 * kPi;
        QTest::newRow("half turn cw from 90 deg") << kPi / 2 << -kPi;
    }
    void circle_paperRadiusConstantHeightAndClosed()
    {
        QFETCH(double, startAngle);
        QFETCH(double, sweep);
        const ArcPath c = circlePath(0.05, -0.03, -0.62, 0.100, startAngle, sweep);
        for (int k = 0; k <= 100; ++k) {
            const PathSample s = c.sample(k / 100.0);
            QVERIFY(near(std::hypot(s.pose.x - 0.05, s.pose.y + 0.03), 0.100, 1e-15));
            QCOMPARE(s.pose.z, -0.62);
            QCOMPARE(s.pose.phi, 0.0);
            QCOMPARE(s.d1[2], 0.0);
        }
        QVERIFY(samePose(c.startPose(), Pose{0.05 + 0.1 * std::cos(startAngle), -0.03 + 0.1 * std::sin(startAngle), -0.62, 0}, 1e-15));
        QVERIFY(samePose(c.endPose(), Pose{0.05 + 0.1 * std::cos(startAngle + sweep), -0.03 + 0.1 * std::sin(startAngle + sweep), -0.62, 0}, 1e-15));
        QVERIFY(near(c.length(), 0.1 * std::abs(sweep), 1e-15));
        // Direction of travel: counter-clockwise for a positive sweep (z component of p × p' > 0).
        const PathSample s = c.sample(0.3);
        const double cross = (s.pose.x - 0.05) * s.d1[1] - (s.pose.y + 0.03) * s.d1[0];
        QVERIFY(sweep > 0 ? cross > 0 : cross < 0);
        const QString why = verifyPathDerivatives(c);
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    void helix_risesLinearlyOnTheCircle()
    {
        const ArcPath h = helixPath(0, 0, -0.65, 0.1, 0.0, 4 * kPi, 0.05);
        for (int k = 0; k <= 40; ++k) {
            const double s = k / 40.0;
            const PathSample p = h.sample(s);
            QVERIFY(near(p.pose.z, -0.65 + 0.05 * s, 1e-15));
            QVERIFY(near(std::hypot(p.pose.x, p.pose.y), 0.1, 1e-15));
            QCOMPARE(p.d1[2], 0.05);
        }
        QVERIFY(near(h.length(), std::hypot(0.4 * kPi, 0.05), 1e-15));
        const QString why = verifyPathDerivatives(h);
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    void zMove_changesOnlyHeight()
    {
        const Pose a{0.02, 0.03, -0.6, 0.4};
        const LinePath z = zMovePath(a, -0.1);
        QVERIFY(samePose(z.endPose(), Pose{0.02, 0.03, -0.7, 0.4}, 1e-15));
        for (double s : {0.1, 0.5, 0.9}) {
            const PathSample p = z.sample(s);
            QCOMPARE(p.pose.x, 0.02);
            QCOMPARE(p.pose.y, 0.03);
            QCOMPARE(p.pose.phi, 0.4);
        }
        QVERIFY(near(z.length(), 0.1, 1e-15));
        QCOMPARE(z.rotation(), 0.0);
    }

    void lawTrajectory_endsAtRestAndDerivativesContinuous_data()
    {
        QTest::addColumn<int>("law");
        QTest::newRow("345") << int(MotionLaw::Polynomial345);
        QTest::newRow("4567") << int(MotionLaw::Polynomial4567);
        QTest::newRow("cycloidal") << int(MotionLaw::Cycloidal);
    }
    void lawTrajectory_endsAtRestAndDerivativesContinuous()
    {
        QFETCH(int, law);
        auto circle = std::make_shared<ArcPath>(circlePath(0, 0, -0.6, 0.1));
        const Result<PathTrajectory> t = PathTrajectory::withLaw(circle, static_cast<MotionLaw>(law), 1.5);
        QVERIFY(t.ok());
        QCOMPARE(t->duration(), 1.5);
        QCOMPARE(t->timing(), PathTrajectory::Timing::Law);
        QVERIFY(samePose(t->sample(0.0).pose, circle->startPose(), 0.0));
        QVERIFY(samePose(t->sample(1.5).pose, circle->endPose(), 0.0));
        QVERIFY(t->sample(0.0).velocity.isZero(0.0) && t->sample(1.5).velocity.isZero(0.0));
        QVERIFY(t->sample(-1.0).velocity.isZero(0.0) && t->sample(9.0).acceleration.isZero(0.0));
        QVERIFY(samePose(t->sample(9.0).pose, circle->endPose(), 0.0));
        const QString why = verifyTrajectoryDerivatives(*t);
        QVERIFY2(why.isEmpty(), qPrintable(why));
        // Peak tool speed is Cv · length / T.
        double peak = 0;
        for (int k = 0; k <= 2000; ++k)
            peak = std::max(peak, t->sample(1.5 * k / 2000.0).velocity.head<3>().norm());
        const double expected = lawPeaks(static_cast<MotionLaw>(law)).velocity * circle->length() / 1.5;
        QVERIFY2(near(peak, expected, 0, 1e-6), qPrintable(describe("peak speed", peak, expected)));
    }

    void lawTrajectory_rejectsBadDurationAndNullPath_data()
    {
        QTest::addColumn<double>("duration");
        QTest::addColumn<bool>("nullPath");
        QTest::addColumn<QString>("expected");
        QTest::newRow("zero") << 0.0 << false << QStringLiteral("duration = 0");
        QTest::newRow("negative") << -1.0 << false << QStringLiteral("duration = -1");
        QTest::newRow("nan") << std::nan("") << false << QStringLiteral("duration = nan");
        QTest::newRow("null path") << 1.0 << true << QStringLiteral("path = 0: must not be null");
    }
    void lawTrajectory_rejectsBadDurationAndNullPath()
    {
        QFETCH(double, duration);
        QFETCH(bool, nullPath);
        QFETCH(QString, expected);
        std::shared_ptr<const Path> p;
        if (!nullPath)
            p = std::make_shared<LinePath>(Pose{0, 0, -0.6, 0}, Pose{0.1, 0, -0.6, 0});
        const Result<PathTrajectory> t = PathTrajectory::withLaw(p, MotionLaw::Cycloidal, duration);
        QVERIFY(!t.ok());
        QVERIFY2(QString::fromStdString(t.message()).startsWith(expected), t.message().c_str());
    }

    void scurveTrajectory_keepsToolSpeedAndRotationRateWithinLimits_data()
    {
        QTest::addColumn<double>("rotation");
        QTest::addColumn<double>("maxAngularVelocity");
        QTest::newRow("no rotation") << 0.0 << 1.0;
        QTest::newRow("rotation binds") << kPi / 2 << 0.5;
    }
    void scurveTrajectory_keepsToolSpeedAndRotationRateWithinLimits()
    {
        QFETCH(double, rotation);
        QFETCH(double, maxAngularVelocity);
        const Pose a{-0.15, 0.0, -0.62, 0.0}, b{0.15, 0.05, -0.6, rotation};
        auto line = std::make_shared<LinePath>(a, b);
        const AxisLimits linear{1.0, 8.0, 200.0}, angular{maxAngularVelocity, 5.0, 100.0};
        const Result<PathTrajectory> t = PathTrajectory::withSCurve(line, linear, angular);
        QVERIFY2(t.ok(), t.message().c_str());
        QCOMPARE(t->timing(), PathTrajectory::Timing::SCurve);
        const double T = t->duration();
        const Result<SCurve> alone = SCurve::plan(line->length(), linear);
        QVERIFY(T >= alone->duration() * (1 - 1e-12));
        if (rotation == 0.0)
            QVERIFY2(near(T, alone->duration(), 1e-12, 1e-12), "without rotation the linear S-curve sets T");
        double peakSpeed = 0, peakRate = 0, peakAccel = 0;
        for (int k = 0; k <= 4000; ++k) {
            const TrajectorySample s = t->sample(T * k / 4000.0);
            peakSpeed = std::max(peakSpeed, s.velocity.head<3>().norm());
            peakRate = std::max(peakRate, std::abs(s.velocity[3]));
            peakAccel = std::max(peakAccel, s.acceleration.head<3>().norm());
        }
        QVERIFY2(peakSpeed <= linear.maxVelocity * (1 + 1e-12), qPrintable(describe("speed", peakSpeed, linear.maxVelocity)));
        QVERIFY(peakAccel <= linear.maxAcceleration * (1 + 1e-12));
        QVERIFY(peakRate <= angular.maxVelocity * (1 + 1e-12));
        if (rotation > 0.0)
            QVERIFY2(near(peakRate, angular.maxVelocity, 0, 1e-6), qPrintable(describe("rotation rate", peakRate, angular.maxVelocity)));
        QVERIFY(samePose(t->sample(T).pose, b, 0.0));
        const QString why = verifyTrajectoryDerivatives(*t);
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    void scurveTrajectory_rejectsBadLimitsAndStandsStillOnEmptyPath()
    {
        auto line = std::make_shared<LinePath>(Pose{0, 0, -0.6, 0}, Pose{0.1, 0, -0.6, 0});
        const Result<PathTrajectory> bad = PathTrajectory::withSCurve(line, AxisLimits{1, 1, 1}, AxisLimits{1, -1, 1});
        QVERIFY(!bad.ok());
        QVERIFY2(bad.message().rfind("maxAngularAcceleration = -1", 0) == 0, bad.message().c_str());
        auto point = std::make_shared<LinePath>(Pose{0, 0, -0.6, 0}, Pose{0, 0, -0.6, 0});
        const Result<PathTrajectory> still = PathTrajectory::withSCurve(point, AxisLimits{1, 1, 1}, AxisLimits{1, 1, 1});
        QVERIFY(still.ok());
        QCOMPARE(still->duration(), 0.0);
        QCOMPARE(still->sample(0.5).pose.z, -0.6);
    }

    void pathShape_derivativesAreChainRule()
    {
        auto helix = std::make_shared<ArcPath>(helixPath(0, 0, -0.65, 0.1, 0.3, 2 * kPi, 0.04));
        const PathShape shape(helix, MotionLaw::Polynomial4567);
        const double h = 1e-5;
        for (int k = 1; k < 40; ++k) {
            const double tau = k / 40.0;
            const ShapeSample m = shape.sampleShape(tau - h), c = shape.sampleShape(tau), p = shape.sampleShape(tau + h);
            QVERIFY(((p.pose.vector() - m.pose.vector()) / (2 * h) - c.d1).norm() < 1e-7);
            QVERIFY(((p.d1 - m.d1) / (2 * h) - c.d2).norm() < 1e-5);
            QVERIFY(((p.d2 - m.d2) / (2 * h) - c.d3).norm() < 1e-3 * (1 + c.d3.norm()));
        }
        QVERIFY(shape.sampleShape(0.0).d1.isZero(0.0) && shape.sampleShape(1.0).d2.isZero(0.0));
    }
};

QTEST_APPLESS_MAIN(TestPaths)
#include "test_paths.moc"
