#include <QtTest>

// moc (Qt 6.4) fails to parse GCC 12's <numbers>, which the kinematics headers include; it needs
// none of these headers to generate the test class.
#ifndef Q_MOC_RUN
#include "core/motion/goal_post.h"
#include "core/motion/time_scaling.h"

#include "motion_test_util.h"

#include <cmath>
#include <numbers>
#endif

using namespace deltapick::motion;
using deltapick::kinematics::Pose;
using motiontest::describe;
using motiontest::near;

namespace {

constexpr double kPi = std::numbers::pi;

GoalPostSpec specWith(double overlap, double endDz, int law)
{
    GoalPostSpec s = GoalPostSpec::benchmark(Pose{-0.1525, 0.02, -0.66, 0.1});
    s.end.z += endDz;
    s.overlap = overlap;
    s.verticalLaw = static_cast<MotionLaw>(law);
    s.horizontalLaw = static_cast<MotionLaw>(law);
    return s;
}

void addOverlapRows()
{
    QTest::addColumn<double>("overlap");
    QTest::addColumn<double>("endDz");
    QTest::addColumn<int>("law");
    for (double o : {0.0, 0.3, 0.5, 0.9, 1.0})
        for (double dz : {0.0, -0.02, 0.015})
            QTest::addRow("overlap %.1f, place %+.0f mm", o, dz * 1000) << o << dz << int(MotionLaw::Polynomial345);
    QTest::newRow("4567, overlap 0.5") << 0.5 << 0.0 << int(MotionLaw::Polynomial4567);
    QTest::newRow("cycloidal, overlap 0.7, lower place") << 0.7 << -0.01 << int(MotionLaw::Cycloidal);
}

} // namespace

class TestGoalPost : public QObject
{
    Q_OBJECT

private slots:
    void benchmark_hasThePaperDimensionsAndExactEnds()
    {
        const Pose pick{-0.1525, 0.0, -0.66, 0.0};
        const GoalPostSpec spec = GoalPostSpec::benchmark(pick, kPi / 2, kPi / 2);
        QVERIFY(near(spec.end.x, pick.x, 1e-15) && near(spec.end.y, 0.305, 1e-15));
        QCOMPARE(spec.end.z, pick.z);
        QCOMPARE(spec.end.phi, kPi / 2);
        QCOMPARE(spec.liftHeight, 0.025);
        const Result<GoalPostShape> shape = GoalPostShape::create(spec);
        QVERIFY(shape.ok());
        QVERIFY(near(shape->topHeight(), -0.635, 1e-15));
        const ShapeSample a = shape->sampleShape(0.0), b = shape->sampleShape(1.0);
        QVERIFY(a.pose.x == pick.x && a.pose.y == pick.y && a.pose.z == pick.z && a.pose.phi == pick.phi);
        QVERIFY(b.pose.x == spec.end.x && b.pose.y == spec.end.y && b.pose.z == spec.end.z && b.pose.phi == spec.end.phi);
        QVERIFY(a.d1.isZero(0.0) && a.d2.isZero(0.0) && b.d1.isZero(0.0) && b.d2.isZero(0.0));
        // The top of the post is reached: z = zTop somewhere in the middle.
        QVERIFY(near(shape->sampleShape(0.5).pose.z, -0.635, 1e-15));
    }

    void tool_neverDipsBelowPickOrPlacePlane_data() { addOverlapRows(); }
    void tool_neverDipsBelowPickOrPlacePlane()
    {
        QFETCH(double, overlap);
        QFETCH(double, endDz);
        QFETCH(int, law);
        const GoalPostSpec spec = specWith(overlap, endDz, law);
        const Result<GoalPostShape> shape = GoalPostShape::create(spec);
        QVERIFY(shape.ok());
        const GoalPostPhases &p = shape->phases();
        QVERIFY2(p.liftEnd <= p.descentStart, "the descent must not start before the lift ends");
        QVERIFY(p.strokeStart <= p.liftEnd && p.descentStart <= p.strokeEnd);
        const int n = 20000;
        for (int k = 0; k <= n; ++k) {
            const double tau = double(k) / n;
            const Pose q = shape->sampleShape(tau).pose;
            // Strict: not even an ulp below the plane.
            if (tau <= p.descentStart)
                QVERIFY2(q.z >= spec.start.z, qPrintable(describe("z before the descent", q.z, spec.start.z)));
            if (tau >= p.liftEnd)
                QVERIFY2(q.z >= spec.end.z, qPrintable(describe("z after the lift", q.z, spec.end.z)));
            QVERIFY(q.z <= shape->topHeight());
        }
    }

    void overlap_startsTheStrokeBeforeTheLiftEnds_data() { addOverlapRows(); }
    void overlap_startsTheStrokeBeforeTheLiftEnds()
    {
        QFETCH(double, overlap);
        QFETCH(double, endDz);
        QFETCH(int, law);
        const GoalPostSpec spec = specWith(overlap, endDz, law);
        const Result<GoalPostShape> shape = GoalPostShape::create(spec);
        const GoalPostPhases &p = shape->phases();
        // The benchmark stroke is long enough that the requested overlap is used as given.
        QCOMPARE(shape->effectiveOverlap(), overlap);
        QVERIFY(near(p.liftEnd - p.strokeStart, overlap * p.liftEnd, 1e-15));
        QVERIFY(near(p.strokeEnd - p.descentStart, overlap * (1.0 - p.descentStart), 1e-15));
        // Horizontal motion and rotation only inside the stroke window; height changes only in lift/descent.
        for (int k = 0; k <= 1000; ++k) {
            const double tau = k / 1000.0;
            const ShapeSample s = shape->sampleShape(tau);
            if (tau < p.strokeStart || tau > p.strokeEnd) {
                QVERIFY(s.d1[0] == 0.0 && s.d1[1] == 0.0 && s.d1[3] == 0.0);
                QVERIFY(s.pose.x == (tau < p.strokeStart ? spec.start.x : spec.end.x));
            }
            if (tau > p.liftEnd && tau < p.descentStart)
                QVERIFY(s.d1[2] == 0.0 && s.pose.z == shape->topHeight());
        }
        if (overlap > 0.0) { // at the blended corner both move at once
            const ShapeSample corner = shape->sampleShape(0.5 * (p.strokeStart + p.liftEnd));
            QVERIFY(corner.d1[2] > 0.0 && corner.d1[0] > 0.0);
        }
    }

    void motion_isContinuousInPositionVelocityAcceleration_data() { addOverlapRows(); }
    void motion_isContinuousInPositionVelocityAcceleration()
    {
        QFETCH(double, overlap);
        QFETCH(double, endDz);
        QFETCH(int, law);
        const Result<GoalPostTrajectory> t = GoalPostTrajectory::create(specWith(overlap, endDz, law), 0.4);
        QVERIFY(t.ok());
        const double T = t->duration();
        // Analytic derivatives against central differences.
        const double h = 1e-7;
        for (int k = 1; k < 400; ++k) {
            const double time = T * k / 400.0;
            const TrajectorySample m = t->sample(time - h), c = t->sample(time), p = t->sample(time + h);
            const Eigen::Vector4d v = (p.pose.vector() - m.pose.vector()) / (2 * h);
            const Eigen::Vector4d a = (p.velocity - m.velocity) / (2 * h);
            QVERIFY2((v - c.velocity).norm() < 1e-6 * (1 + c.velocity.norm()),
                     qPrintable(QStringLiteral("velocity at %1: %2").arg(time).arg((v - c.velocity).norm())));
            QVERIFY2((a - c.acceleration).norm() < 1e-4 * (1 + c.acceleration.norm()),
                     qPrintable(QStringLiteral("acceleration at %1: %2").arg(time).arg((a - c.acceleration).norm())));
        }
        // No jumps anywhere, including across the phase boundaries: with the shape's jerk bounded,
        // acceleration changes per step are O(dt), velocity and position changes O(dt) as well.
        const Result<GoalPostShape> shape = GoalPostShape::create(specWith(overlap, endDz, law));
        const GoalPostPhases &ph = shape->phases();
        for (double b : {ph.strokeStart, ph.liftEnd, ph.descentStart, ph.strokeEnd}) {
            const double tb = b * T, e = 1e-9;
            const TrajectorySample l = t->sample(tb - e), r = t->sample(tb + e);
            // Over 2e-9 s, a continuous position moves by at most ~2e·|v| and the velocity by ~2e·|a|.
            const double vMax = std::max(l.velocity.norm(), r.velocity.norm());
            const double aMax = std::max(l.acceleration.norm(), r.acceleration.norm());
            QVERIFY2((l.pose.vector() - r.pose.vector()).norm() <= 2 * e * vMax * 1.01 + 1e-13, "position jump at a phase boundary");
            QVERIFY2((l.velocity - r.velocity).norm() <= 2 * e * aMax * 1.01 + 1e-9, "velocity jump at a phase boundary");
            QVERIFY2((l.acceleration - r.acceleration).norm() < 1e-3, "acceleration jump at a phase boundary");
        }
        QVERIFY(t->sample(0.0).velocity.isZero(0.0) && t->sample(T).velocity.isZero(0.0));
        QVERIFY(t->sample(T).acceleration.isZero(0.0) && t->sample(T + 1).pose.z == t->shape().spec().end.z);
    }

    void rotation_isAppliedDuringTheStroke()
    {
        GoalPostSpec spec = GoalPostSpec::benchmark(Pose{-0.1525, 0, -0.66, -0.3}, 0.0, kPi / 2);
        const Result<GoalPostShape> shape = GoalPostShape::create(spec);
        const GoalPostPhases &p = shape->phases();
        QCOMPARE(shape->sampleShape(p.strokeStart * 0.5).pose.phi, -0.3);
        QVERIFY(near(shape->sampleShape(0.5 * (p.strokeStart + p.strokeEnd)).pose.phi, -0.3 + kPi / 4, 1e-12));
        QCOMPARE(shape->sampleShape(1.0).pose.phi, -0.3 + kPi / 2);
    }

    void overlap_shortensTheTimeScaledCycle()
    {
        const auto kin = motiontest::kinematicsFor(int(deltapick::kinematics::PlatformKind::ArticulatedPlate));
        const JointLimits lim = JointLimits::from(DriveTrain{});
        const Result<GoalPostShape> sharp = GoalPostShape::create(specWith(0.0, 0.0, 0));
        const Result<GoalPostShape> blended = GoalPostShape::create(specWith(0.6, 0.0, 0));
        const Result<TimeScaling> a = minimumDuration(*sharp, kin, lim), b = minimumDuration(*blended, kin, lim);
        QVERIFY2(a.ok() && b.ok(), (a.message() + b.message()).c_str());
        QVERIFY2(b->duration < 0.95 * a->duration, qPrintable(describe("blended vs sharp", b->duration, a->duration)));
    }

    void shortStroke_capsOverlapSoLiftAndDescentNeverOverlap()
    {
        GoalPostSpec spec;
        spec.start = Pose{0, 0, -0.66, 0};
        spec.end = Pose{0.002, 0, -0.66, 0}; // 2 mm across, 25 mm up: the stroke is shorter than the corners
        spec.overlap = 1.0;
        const Result<GoalPostShape> shape = GoalPostShape::create(spec);
        QVERIFY(shape.ok());
        QVERIFY(shape->effectiveOverlap() < 1.0);
        QVERIFY(shape->phases().liftEnd <= shape->phases().descentStart);
        for (int k = 0; k <= 2000; ++k)
            QVERIFY(shape->sampleShape(k / 2000.0).pose.z >= spec.start.z);
    }

    void roundOffHeight_doesNotStretchTheMove_data()
    {
        QTest::addColumn<double>("dz");
        QTest::newRow("1e-13 m") << 1e-13;
        QTest::newRow("1e-10 m") << 1e-10;
        QTest::newRow("5e-7 m") << 5e-7;
        QTest::newRow("-1e-12 m") << -1e-12;
    }
    void roundOffHeight_doesNotStretchTheMove()
    {
        // A manual move across at one height starts at the forward kinematics of the held joints,
        // which differs from the target height by round-off. The lift of 1e-13 m was a phase of
        // width ~sqrt(h) whose jerk grows as h^(-1/2): a 30 mm move was timed at 22 s (CI, session 3).
        QFETCH(double, dz);
        const auto kin = motiontest::kinematicsFor(int(deltapick::kinematics::PlatformKind::ArticulatedPlate));
        const JointLimits lim = JointLimits::from(DriveTrain{});
        GoalPostSpec level;
        level.start = Pose{0.04, -0.03, -0.6726, 0.3};
        level.end = Pose{0.01, -0.03, -0.6726, 0.3};
        level.liftHeight = 0.0;
        GoalPostSpec offByRoundOff = level;
        offByRoundOff.start.z += dz;
        const Result<GoalPostShape> a = GoalPostShape::create(level), b = GoalPostShape::create(offByRoundOff);
        QVERIFY(a.ok() && b.ok());
        const Result<TimeScaling> ta = minimumDuration(*a, kin, lim), tb = minimumDuration(*b, kin, lim);
        QVERIFY2(ta.ok() && tb.ok(), (ta.message() + tb.message()).c_str());
        QVERIFY2(tb->duration < 1.05 * ta->duration, qPrintable(describe("round-off height vs level", tb->duration, ta->duration)));
        // The tool still never goes below either end.
        for (int k = 0; k <= 1000; ++k)
            QVERIFY(b->sampleShape(k / 1000.0).pose.z >= std::min(offByRoundOff.start.z, offByRoundOff.end.z));
        QCOMPARE(b->sampleShape(1.0).pose.z, offByRoundOff.end.z);
    }

    void standingStill_isAConstantShape()
    {
        GoalPostSpec spec;
        spec.start = spec.end = Pose{0.01, 0.02, -0.6, 0.3};
        spec.liftHeight = 0.0;
        const Result<GoalPostShape> shape = GoalPostShape::create(spec);
        QVERIFY(shape.ok());
        for (double tau : {0.0, 0.3, 0.7, 1.0}) {
            const ShapeSample s = shape->sampleShape(tau);
            QVERIFY(s.pose.x == 0.01 && s.pose.z == -0.6 && s.pose.phi == 0.3);
            QVERIFY(s.d1.isZero(0.0) && s.d2.isZero(0.0));
        }
    }

    void create_rejectsBadSpecNamingTheField_data()
    {
        QTest::addColumn<int>("field");
        QTest::addColumn<QString>("expected");
        QTest::newRow("nan start") << 0 << QStringLiteral("start.z = nan");
        QTest::newRow("negative lift") << 1 << QStringLiteral("liftHeight = -0.01");
        QTest::newRow("overlap above 1") << 2 << QStringLiteral("overlap = 1.5: must be within [0, 1]");
        QTest::newRow("nan overlap") << 3 << QStringLiteral("overlap = nan");
        QTest::newRow("zero rotation radius") << 4 << QStringLiteral("rotationRadius = 0");
        QTest::newRow("zero duration") << 5 << QStringLiteral("duration = 0");
        QTest::newRow("infinite end") << 6 << QStringLiteral("end.phi = inf");
    }
    void create_rejectsBadSpecNamingTheField()
    {
        QFETCH(int, field);
        QFETCH(QString, expected);
        GoalPostSpec s = GoalPostSpec::benchmark(Pose{0, 0, -0.66, 0});
        double duration = 0.4;
        switch (field) {
        case 0: s.start.z = std::nan(""); break;
        case 1: s.liftHeight = -0.01; break;
        case 2: s.overlap = 1.5; break;
        case 3: s.overlap = std::nan(""); break;
        case 4: s.rotationRadius = 0.0; break;
        case 5: duration = 0.0; break;
        default: s.end.phi = HUGE_VAL; break;
        }
        const Result<GoalPostTrajectory> t = GoalPostTrajectory::create(s, duration);
        QVERIFY(!t.ok());
        QVERIFY2(QString::fromStdString(t.message()).startsWith(expected), t.message().c_str());
    }
};

QTEST_APPLESS_MAIN(TestGoalPost)
#include "test_goal_post.moc"
