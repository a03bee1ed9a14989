#include <QtTest>

// moc (Qt 6.4) fails to parse GCC 12's <numbers>, which the kinematics headers include; it needs
// none of these headers to generate the test class.
#ifndef Q_MOC_RUN
#include "core/motion/goal_post.h"
#include "core/motion/path_trajectory.h"
#include "core/motion/time_scaling.h"
#include "core/motion/trajectory_check.h"

#include "motion_test_util.h"

#include <cmath>
#include <memory>
#include <numbers>
#endif

using namespace deltapick::motion;
using deltapick::kinematics::PlatformKind;
using deltapick::kinematics::Pose;
using motiontest::describe;

namespace {

enum Shape { GoalPostCentre, GoalPostEdge, Circle, Helix };
enum Mode { VelocityOnly, AccelerationOnly, JerkOnly, DriveTrainLimits };

std::shared_ptr<const MotionShape> makeShape(int shape, const deltapick::kinematics::DeltaKinematics &kin)
{
    const double z = kin.homePose().z;
    switch (shape) {
    case GoalPostCentre:
        return std::make_shared<GoalPostShape>(
            *GoalPostShape::create(GoalPostSpec::benchmark(Pose{-0.1525, 0.0, z - 0.05, 0.0})));
    case GoalPostEdge: // near the workspace edge, diagonal, turning the other way
        return std::make_shared<GoalPostShape>(
            *GoalPostShape::create(GoalPostSpec::benchmark(Pose{0.05, 0.12, z - 0.1, 0.3}, -2.4, -std::numbers::pi / 2)));
    case Circle:
        return std::make_shared<PathShape>(std::make_shared<ArcPath>(circlePath(0, 0, z, 0.100)), MotionLaw::Polynomial345);
    default:
        return std::make_shared<PathShape>(
            std::make_shared<ArcPath>(helixPath(0, 0, z - 0.05, 0.100, 0.0, 4 * std::numbers::pi, 0.1)), MotionLaw::Cycloidal);
    }
}

JointLimits limitsFor(int mode)
{
    const JointLimits d = JointLimits::from(DriveTrain{});
    switch (mode) {
    case VelocityOnly: return {d.maxVelocity, 0.0, 0.0};
    case AccelerationOnly: return {0.0, d.maxAcceleration, 0.0};
    case JerkOnly: return {0.0, 0.0, d.maxJerk};
    default: return d;
    }
}

} // namespace

class TestTimeScaling : public QObject
{
    Q_OBJECT

private slots:
    void scaledTrajectory_peaksJustBelowTheLimit_data()
    {
        QTest::addColumn<int>("platform");
        QTest::addColumn<int>("shape");
        QTest::addColumn<int>("mode");
        const char *shapes[] = {"goal post centre", "goal post edge", "circle r 100 mm", "helix"};
        const char *modes[] = {"velocity", "acceleration", "jerk", "drive train"};
        for (int p : {int(PlatformKind::ArticulatedPlate), int(PlatformKind::PaperRigid), int(PlatformKind::ThreeArmsRotary)})
            for (int s : {GoalPostCentre, GoalPostEdge, Circle, Helix})
                for (int m : {VelocityOnly, AccelerationOnly, JerkOnly, DriveTrainLimits})
                    QTest::addRow("%s, %s, %s", deltapick::kinematics::platformKindName(static_cast<PlatformKind>(p)),
                                  shapes[s], modes[m])
                        << p << s << m;
    }
    void scaledTrajectory_peaksJustBelowTheLimit()
    {
        QFETCH(int, platform);
        QFETCH(int, shape);
        QFETCH(int, mode);
        const auto kin = motiontest::kinematicsFor(platform);
        const auto sh = makeShape(shape, kin);
        const JointLimits lim = limitsFor(mode);
        const Result<TimeScaling> ts = minimumDuration(*sh, kin, lim);
        QVERIFY2(ts.ok(), ts.message().c_str());
        QVERIFY(ts->duration > 0.05 && ts->duration < 10.0);
        QVERIFY(std::abs(ts->duration - ts->exactDuration * 1.001) < 1e-15 * ts->duration);
        QVERIFY(ts->joint >= 0 && ts->joint < 4);
        if (mode != DriveTrainLimits)
            QCOMPARE(int(ts->limitedBy), mode);

        // Independent check: finite differences of IK along the scaled trajectory. The jerk peak of a
        // 3-4-5 or cycloidal law sits at a jump (the start of the lift), where the third difference
        // is the mean over the first 3 steps: a finer step keeps that bias at ~0.1 %.
        const double dt = ts->limitedBy == RateKind::Jerk ? 2e-5 : 1e-4;
        const Result<ScaledTrajectory> traj = ScaledTrajectory::create(sh, ts->duration);
        QVERIFY(traj.ok());
        const TrajectoryCheck c = checkTrajectory(*traj, kin, lim, dt);
        QVERIFY2(c.ok(), c.message().c_str());
        const double peak[3] = {c.peakVelocity.maxCoeff(), c.peakAcceleration.maxCoeff(), c.peakJerk.maxCoeff()};
        const double limit[3] = {lim.maxVelocity, lim.maxAcceleration, lim.maxJerk};
        const int k = int(ts->limitedBy);
        // Never above any limit; the binding one reached within 1 %.
        for (int m = 0; m < 3; ++m)
            if (limit[m] > 0)
                QVERIFY2(peak[m] <= limit[m], qPrintable(describe("peak", peak[m], limit[m])));
        QVERIFY2(peak[k] >= 0.99 * limit[k], qPrintable(describe("binding peak", peak[k], limit[k])));
        const Eigen::Vector4d peaks = k == 0 ? c.peakVelocity : k == 1 ? c.peakAcceleration : c.peakJerk;
        QVERIFY2(peaks[ts->joint] >= 0.999 * peaks.maxCoeff(), "the reported joint is the one at the limit");

        // Tight: 2 % faster fails, for the binding reason when only one limit is set.
        const Result<ScaledTrajectory> fast = ScaledTrajectory::create(sh, ts->duration * 0.98);
        const TrajectoryCheck f = checkTrajectory(*fast, kin, lim, dt);
        QVERIFY2(!f.ok(), "a 2 % shorter duration must break a limit");
        const CheckFailure expected[3] = {CheckFailure::JointVelocity, CheckFailure::JointAcceleration,
                                          CheckFailure::JointJerk};
        if (mode != DriveTrainLimits)
            QVERIFY2(f.failure == expected[k], f.message().c_str());
        else
            QVERIFY2(f.failure == CheckFailure::JointVelocity || f.failure == CheckFailure::JointAcceleration ||
                         f.failure == CheckFailure::JointJerk,
                     f.message().c_str());
    }

    void peaks_areIndependentOfTheSamplingGridAfterRefinement()
    {
        const auto kin = motiontest::kinematicsFor(int(PlatformKind::ArticulatedPlate));
        const auto sh = makeShape(GoalPostCentre, kin);
        const JointLimits lim = limitsFor(VelocityOnly);
        TimeScalingOptions coarse;
        coarse.samples = 48;
        TimeScalingOptions fine;
        fine.samples = 4096;
        TimeScalingOptions raw = coarse;
        raw.refineIterations = 0;
        const Result<TimeScaling> a = minimumDuration(*sh, kin, lim, coarse), b = minimumDuration(*sh, kin, lim, fine),
                                  c = minimumDuration(*sh, kin, lim, raw);
        QVERIFY(a.ok() && b.ok() && c.ok());
        QVERIFY2(std::abs(a->exactDuration - b->exactDuration) < 1e-6 * b->exactDuration,
                 qPrintable(describe("48 refined vs 4096 refined", a->exactDuration, b->exactDuration)));
        // Without refinement a coarse grid misses the top of the peak (it can only under-estimate).
        QVERIFY(c->exactDuration < a->exactDuration);
        QVERIFY(c->exactDuration > 0.95 * a->exactDuration);
    }

    void safetyFactor_stretchesTheDuration()
    {
        const auto kin = motiontest::kinematicsFor(int(PlatformKind::ArticulatedPlate));
        const auto sh = makeShape(Circle, kin);
        TimeScalingOptions o;
        o.safetyFactor = 1.1;
        const Result<TimeScaling> ts = minimumDuration(*sh, kin, limitsFor(AccelerationOnly), o);
        QVERIFY(ts.ok());
        QVERIFY(std::abs(ts->duration - 1.1 * ts->exactDuration) < 1e-15);
        // Acceleration-bound: a 10 % longer cycle peaks at 1/1.1² of the limit.
        const Result<ScaledTrajectory> t = ScaledTrajectory::create(sh, ts->duration);
        const TrajectoryCheck c = checkTrajectory(*t, kin, limitsFor(AccelerationOnly), 1e-4);
        QVERIFY(c.ok());
        const double expected = limitsFor(AccelerationOnly).maxAcceleration / (1.1 * 1.1);
        QVERIFY2(std::abs(c.peakAcceleration.maxCoeff() - expected) < 0.005 * expected,
                 qPrintable(describe("peak acceleration", c.peakAcceleration.maxCoeff(), expected)));
    }

    void unreachableShape_isRefusedWithWhereAndWhy()
    {
        const auto kin = motiontest::kinematicsFor(int(PlatformKind::ArticulatedPlate));
        auto line = std::make_shared<LinePath>(kin.homePose(), Pose{0.9, 0, kin.homePose().z, 0});
        const PathShape sh(line, MotionLaw::Polynomial345);
        const Result<TimeScaling> ts = minimumDuration(sh, kin, limitsFor(DriveTrainLimits));
        QVERIFY(!ts.ok());
        QCOMPARE(ts.error().parameter, std::string("tau"));
        QVERIFY(ts.error().value > 0.0 && ts.error().value < 1.0);
        const QString msg = QString::fromStdString(ts.message());
        QVERIFY2(msg.contains(QLatin1String("joint limit: arm 3")), qPrintable(msg));
    }

    void badInput_isRefusedNamingIt_data()
    {
        QTest::addColumn<double>("v");
        QTest::addColumn<double>("a");
        QTest::addColumn<int>("samples");
        QTest::addColumn<double>("safety");
        QTest::addColumn<QString>("expected");
        QTest::newRow("nan velocity") << std::nan("") << 1.0 << 512 << 1.001 << QStringLiteral("maxVelocity = nan");
        QTest::newRow("negative acceleration") << 1.0 << -5.0 << 512 << 1.001 << QStringLiteral("maxAcceleration = -5");
        QTest::newRow("no limit at all") << 0.0 << 0.0 << 512 << 1.001 << QStringLiteral("maxVelocity = 0: at least one");
        QTest::newRow("too few samples") << 1.0 << 1.0 << 4 << 1.001 << QStringLiteral("samples = 4");
        QTest::newRow("safety below 1") << 1.0 << 1.0 << 512 << 0.9 << QStringLiteral("safetyFactor = 0.9");
    }
    void badInput_isRefusedNamingIt()
    {
        QFETCH(double, v);
        QFETCH(double, a);
        QFETCH(int, samples);
        QFETCH(double, safety);
        QFETCH(QString, expected);
        const auto kin = motiontest::kinematicsFor(int(PlatformKind::ArticulatedPlate));
        const auto sh = makeShape(Circle, kin);
        TimeScalingOptions o;
        o.samples = samples;
        o.safetyFactor = safety;
        const Result<TimeScaling> ts = minimumDuration(*sh, kin, JointLimits{v, a, 0.0}, o);
        QVERIFY(!ts.ok());
        QVERIFY2(QString::fromStdString(ts.message()).startsWith(expected), ts.message().c_str());
    }

    void standingStill_needsNoTime()
    {
        const auto kin = motiontest::kinematicsFor(int(PlatformKind::PaperRigid));
        auto point = std::make_shared<LinePath>(kin.homePose(), kin.homePose());
        const PathShape sh(point, MotionLaw::Cycloidal);
        const Result<TimeScaling> ts = minimumDuration(sh, kin, limitsFor(DriveTrainLimits));
        QVERIFY(ts.ok());
        QCOMPARE(ts->duration, 0.0);
        QCOMPARE(ts->joint, -1);
        QVERIFY(!ScaledTrajectory::create(std::make_shared<PathShape>(point, MotionLaw::Cycloidal), ts->duration).ok());
    }
};

QTEST_APPLESS_MAIN(TestTimeScaling)
#include "test_time_scaling.moc"
