#include <QtTest>

// moc (Qt 6.4) fails to parse GCC 12's <numbers>, which the kinematics headers include; it needs
// none of these headers to generate the test class.
#ifndef Q_MOC_RUN
#include "core/motion/goal_post.h"
#include "core/motion/joint_rates.h"
#include "core/motion/path_trajectory.h"
#include "core/motion/time_scaling.h"
#include "core/motion/trajectory_check.h"

#include "motion_test_util.h"

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#endif

using namespace deltapick::motion;
using deltapick::kinematics::DeltaKinematics;
using deltapick::kinematics::IkStatus;
using deltapick::kinematics::JointVector;
using deltapick::kinematics::PlatformKind;
using deltapick::kinematics::Pose;
using motiontest::describe;

namespace {

/// Holds `a` before `switchTime`, then `b`: a trajectory that teleports (or turns NaN) in one sample.
class StepTrajectory final : public Trajectory
{
public:
    StepTrajectory(const Pose &a, const Pose &b, double switchTime, double duration)
        : m_a(a), m_b(b), m_switch(switchTime), m_duration(duration)
    {
    }
    double duration() const override { return m_duration; }
    TrajectorySample sample(double t) const override
    {
        TrajectorySample s;
        s.pose = t < m_switch ? m_a : m_b;
        return s;
    }

private:
    Pose m_a, m_b;
    double m_switch, m_duration;
};

std::shared_ptr<const PathTrajectory> line(const Pose &a, const Pose &b, double T)
{
    return std::make_shared<PathTrajectory>(
        *PathTrajectory::withLaw(std::make_shared<LinePath>(a, b), MotionLaw::Polynomial345, T));
}

std::shared_ptr<const GoalPostShape> benchmarkShape(const DeltaKinematics &kin)
{
    return std::make_shared<GoalPostShape>(
        *GoalPostShape::create(GoalPostSpec::benchmark(Pose{-0.1525, 0.0, kin.homePose().z - 0.05, 0.0})));
}

/// First time the exact joint rate (kind 0 velocity, 1 acceleration) of a scaled shape exceeds
/// `limit`, and the joint; from the analytic rates, independent of the finite differences under test.
std::pair<double, int> firstExcess(const MotionShape &shape, double T, const DeltaKinematics &kin, int kind,
                                   double limit)
{
    JointVector prev = kin.inverseChecked(shape.sampleShape(0.0).pose).joints;
    for (int k = 0; k <= 200000; ++k) {
        const double tau = k / 200000.0;
        const ShapeSample s = shape.sampleShape(tau);
        const auto ik = kin.inverseChecked(s.pose, &prev);
        prev = ik.joints;
        JointRates r;
        if (!jointRates(kin, s.pose, ik.joints, s.d1, s.d2, s.d3, r))
            continue;
        const JointVector v = kind == 0 ? JointVector(r.velocity.cwiseAbs() / T)
                                        : JointVector(r.acceleration.cwiseAbs() / (T * T));
        Eigen::Index j = 0;
        if (v.maxCoeff(&j) > limit)
            return {tau * T, int(j)};
    }
    return {-1.0, -1};
}

void addPlatforms()
{
    QTest::addColumn<int>("platform");
    for (int p : {int(PlatformKind::ArticulatedPlate), int(PlatformKind::PaperRigid), int(PlatformKind::ThreeArmsRotary)})
        QTest::newRow(deltapick::kinematics::platformKindName(static_cast<PlatformKind>(p))) << p;
}

/// The failure must be what IK says at that pose, and the sample before must have been fine.
QString verifyIkFailureIsFirst(const Trajectory &t, const DeltaKinematics &kin, const TrajectoryCheck &c,
                               IkStatus expected)
{
    const auto here = kin.inverseChecked(t.sample(c.time).pose);
    if (here.status != expected || here.arm != c.arm)
        return QStringLiteral("IK at the failing pose says %1").arg(QString::fromStdString(here.message()));
    if (std::abs(here.margin - c.margin) > 1e-12)
        return describe("margin", c.margin, here.margin);
    if (c.sample > 0 && !kin.inverseChecked(t.sample(c.time - c.step).pose).ok())
        return QStringLiteral("the sample before already failed");
    if (std::abs(c.time - c.sample * c.step) > 1e-12)
        return describe("time vs sample index", c.time, c.sample * c.step);
    return {};
}

} // namespace

class TestTrajectoryCheck : public QObject
{
    Q_OBJECT

private slots:
    void feasibleGoalPost_passesWithEverySampleIncludingTheEnd_data() { addPlatforms(); }
    void feasibleGoalPost_passesWithEverySampleIncludingTheEnd()
    {
        QFETCH(int, platform);
        const auto kin = motiontest::kinematicsFor(platform);
        const JointLimits lim = JointLimits::from(DriveTrain{});
        const auto shape = benchmarkShape(kin);
        const Result<TimeScaling> ts = minimumDuration(*shape, kin, lim);
        QVERIFY(ts.ok());
        const Result<ScaledTrajectory> t = ScaledTrajectory::create(shape, ts->duration);
        const double dt = 0.001;
        const TrajectoryCheck c = checkTrajectory(*t, kin, lim, dt);
        QVERIFY2(c.ok(), c.message().c_str());
        const int n = int(std::ceil(ts->duration / dt));
        QCOMPARE(c.samples, n + 1);
        QVERIFY(c.step <= dt && c.step > 0.99 * dt);
        QVERIFY(std::abs(c.step * n - ts->duration) < 1e-12);
        QVERIFY(c.sample == -1 && c.failure == CheckFailure::None);
        QVERIFY2(QString::fromStdString(c.message()).startsWith(QLatin1String("ok: ")), c.message().c_str());
        // The last sample is the end pose.
        const auto end = kin.inverseChecked(shape->sampleShape(1.0).pose, &c.finalJoints);
        QVERIFY((end.joints - c.finalJoints).norm() < 1e-12);
        const Eigen::Vector4d peaks = ts->limitedBy == RateKind::Velocity       ? c.peakVelocity
                                      : ts->limitedBy == RateKind::Acceleration ? c.peakAcceleration
                                                                                : c.peakJerk;
        const double limit = ts->limitedBy == RateKind::Velocity       ? lim.maxVelocity
                             : ts->limitedBy == RateKind::Acceleration ? lim.maxAcceleration
                                                                       : lim.maxJerk;
        // At a 1 ms step the third difference averages a jerk peak that sits at a jump over 3 ms (~8 %
        // low); test_time_scaling checks the accuracy at finer steps.
        QVERIFY2(peaks.maxCoeff() > 0.9 * limit && peaks.maxCoeff() <= limit, qPrintable(describe("binding peak", peaks.maxCoeff(), limit)));
    }

    void lineThroughOutOfReachPoint_reportsUnreachableNamingTheArm_data() { addPlatforms(); }
    void lineThroughOutOfReachPoint_reportsUnreachableNamingTheArm()
    {
        QFETCH(int, platform);
        const auto kin = motiontest::wideLimitKinematics(platform); // so reach, not a joint limit, binds
        const auto t = line(kin.homePose(), Pose{0.9, 0.0, kin.homePose().z, 0.0}, 1.0);
        const TrajectoryCheck c = checkTrajectory(*t, kin, JointLimits{}, 0.002);
        QCOMPARE(c.failure, CheckFailure::Unreachable);
        QVERIFY(c.arm >= 0 && c.arm < kin.motorArms());
        QVERIFY(c.margin < 0.0);
        const QString why = verifyIkFailureIsFirst(*t, kin, c, IkStatus::Unreachable);
        QVERIFY2(why.isEmpty(), qPrintable(why));
        const QString msg = QString::fromStdString(c.message());
        const QString expected = QStringLiteral("unreachable: arm %1, out of reach by").arg(c.arm + 1);
        QVERIFY2(msg.contains(expected), qPrintable(msg));
        QVERIFY2(QRegularExpression(QStringLiteral("^t = 0\\.\\d{3} s, sample \\d+: unreachable: arm \\d, out of reach by \\d+\\.\\d mm$"))
                     .match(msg).hasMatch(),
                 qPrintable(msg));
        QCOMPARE(c.pose.x, t->sample(c.time).pose.x);
    }

    void jointAndToolAndBallJointLimits_areReportedWithArmAndMargin_data()
    {
        QTest::addColumn<int>("kind");
        QTest::newRow("joint limit") << int(CheckFailure::JointLimit);
        QTest::newRow("tool rotation") << int(CheckFailure::ToolRotationLimit);
        QTest::newRow("ball joint") << int(CheckFailure::BallJointLimit);
    }
    void jointAndToolAndBallJointLimits_areReportedWithArmAndMargin()
    {
        QFETCH(int, kind);
        const auto kin = motiontest::kinematicsFor(int(PlatformKind::ArticulatedPlate));
        const Pose h = kin.homePose();
        Pose end = h;
        IkStatus status = IkStatus::JointLimit;
        const char *text = "joint limit: arm ";
        switch (static_cast<CheckFailure>(kind)) {
        case CheckFailure::JointLimit: end.x = 0.9; break;
        case CheckFailure::ToolRotationLimit:
            end.phi = 3.5;
            status = IkStatus::ToolRotationLimit;
            text = "tool rotation limit: over by";
            break;
        default:
            end.x = 0.6;
            end.z = h.z + 0.2;
            status = IkStatus::BallJointLimit;
            text = "ball-joint limit: arm ";
            break;
        }
        const auto t = line(h, end, 1.0);
        const TrajectoryCheck c = checkReachability(*t, kin, 0.001);
        QCOMPARE(int(c.failure), kind);
        QVERIFY(c.margin > 0.0);
        const QString why = verifyIkFailureIsFirst(*t, kin, c, status);
        QVERIFY2(why.isEmpty(), qPrintable(why));
        QVERIFY2(c.message().find(text) != std::string::npos, c.message().c_str());
        if (status == IkStatus::ToolRotationLimit)
            QVERIFY(c.pose.phi > std::numbers::pi && c.arm == -1);
        if (status == IkStatus::BallJointLimit) // without the cone check the pose is reachable
            QVERIFY(kin.inverse(c.pose).ok());
    }

    void tooShortDuration_reportsJointVelocityNamingTheJoint_data() { addPlatforms(); }
    void tooShortDuration_reportsJointVelocityNamingTheJoint()
    {
        QFETCH(int, platform);
        const auto kin = motiontest::kinematicsFor(platform);
        const JointLimits lim{JointLimits::from(DriveTrain{}).maxVelocity, 0.0, 0.0};
        const auto shape = benchmarkShape(kin);
        const double T = minimumDuration(*shape, kin, lim)->exactDuration * 0.8;
        const TrajectoryCheck c = checkTrajectory(*ScaledTrajectory::create(shape, T), kin, lim, 0.0005);
        QCOMPARE(c.failure, CheckFailure::JointVelocity);
        const auto [tStar, joint] = firstExcess(*shape, T, kin, 0, lim.maxVelocity);
        QVERIFY(tStar > 0.0);
        QCOMPARE(c.arm, joint);
        // The backward difference lags the true rate by about half a step.
        QVERIFY2(c.time >= tStar && c.time <= tStar + 3 * c.step, qPrintable(describe("failure time", c.time, tStar)));
        QVERIFY(c.value > c.limit && c.limit == lim.maxVelocity);
        const QString expected = QStringLiteral("joint %1 speed ").arg(joint + 1);
        QVERIFY2(QString::fromStdString(c.message()).contains(expected), c.message().c_str());
        QVERIFY(c.message().find("exceeds the limit 6.28 rad/s") != std::string::npos);
    }

    void tooShortDuration_reportsJointAccelerationNamingTheJoint_data() { addPlatforms(); }
    void tooShortDuration_reportsJointAccelerationNamingTheJoint()
    {
        QFETCH(int, platform);
        const auto kin = motiontest::kinematicsFor(platform);
        const JointLimits lim{0.0, JointLimits::from(DriveTrain{}).maxAcceleration, 0.0};
        const auto shape = benchmarkShape(kin);
        const double T = minimumDuration(*shape, kin, lim)->exactDuration * 0.8;
        const TrajectoryCheck c = checkTrajectory(*ScaledTrajectory::create(shape, T), kin, lim, 0.0005);
        QCOMPARE(c.failure, CheckFailure::JointAcceleration);
        const auto [tStar, joint] = firstExcess(*shape, T, kin, 1, lim.maxAcceleration);
        QVERIFY(tStar > 0.0);
        QCOMPARE(c.arm, joint);
        QVERIFY2(c.time >= tStar && c.time <= tStar + 4 * c.step, qPrintable(describe("failure time", c.time, tStar)));
        QVERIFY2(QString::fromStdString(c.message()).contains(QStringLiteral("joint %1 acceleration ").arg(joint + 1)),
                 c.message().c_str());
    }

    void tooShortDuration_reportsJointJerk()
    {
        const auto kin = motiontest::kinematicsFor(int(PlatformKind::ArticulatedPlate));
        const JointLimits lim{0.0, 0.0, JointLimits::from(DriveTrain{}).maxJerk};
        const auto shape = benchmarkShape(kin);
        const double T = minimumDuration(*shape, kin, lim)->exactDuration * 0.9;
        const TrajectoryCheck c = checkTrajectory(*ScaledTrajectory::create(shape, T), kin, lim, 0.0005);
        QCOMPARE(c.failure, CheckFailure::JointJerk);
        QCOMPARE(c.sample, 3); // the 3-4-5 lift starts with its peak jerk: the first third difference fails
        QVERIFY(c.value > lim.maxJerk);
    }

    void nanPose_reportsNonFinite()
    {
        const auto kin = motiontest::kinematicsFor(int(PlatformKind::ArticulatedPlate));
        Pose bad = kin.homePose();
        bad.y = std::numeric_limits<double>::quiet_NaN();
        const auto t = line(kin.homePose(), bad, 1.0); // 0 · NaN = NaN: already the first sample
        const TrajectoryCheck c = checkTrajectory(*t, kin, JointLimits::from(DriveTrain{}), 0.01);
        QCOMPARE(c.failure, CheckFailure::NonFinite);
        QCOMPARE(c.sample, 0);
        QVERIFY(c.message().find("NaN") != std::string::npos);

        // NaN appearing later, and only at the very end: the end point is always sampled.
        const StepTrajectory later(kin.homePose(), bad, 0.3, 1.0);
        const TrajectoryCheck l = checkReachability(later, kin, 0.01);
        QCOMPARE(l.failure, CheckFailure::NonFinite);
        QCOMPARE(l.sample, 30);
        const StepTrajectory atEnd(kin.homePose(), bad, 0.995, 0.995);
        const TrajectoryCheck e = checkReachability(atEnd, kin, 0.01);
        QCOMPARE(e.failure, CheckFailure::NonFinite);
        QCOMPARE(e.sample, 100);
        QCOMPARE(e.time, 0.995);
    }

    void teleportAcrossTheSingularity_reportsBranchJump()
    {
        const auto kin = motiontest::wideLimitKinematics(int(PlatformKind::ArticulatedPlate));
        const Pose a = kin.homePose(), b{-0.68, 0.0, -0.05, 0.0};
        // Precondition, from IK alone: continuity from a picks the elbow-in solution of an arm at b.
        const JointVector qa = kin.inverseChecked(a).joints;
        const auto cont = kin.inverseChecked(b, &qa), fresh = kin.inverseChecked(b);
        QVERIFY(cont.ok() && fresh.ok());
        Eigen::Index arm = 0;
        QVERIFY((cont.joints - fresh.joints).cwiseAbs().maxCoeff(&arm) > 0.1);
        const StepTrajectory t(a, b, 0.5, 1.0);
        const TrajectoryCheck c = checkReachability(t, kin, 0.1);
        QCOMPARE(c.failure, CheckFailure::BranchJump);
        QCOMPARE(c.arm, int(arm));
        QCOMPARE(c.sample, 5);
        QVERIFY2(c.message().find("arm " + std::to_string(arm + 1) + " changed elbow branch") != std::string::npos,
                 c.message().c_str());
    }

    void invalidArguments_areRefusedWithoutSampling_data()
    {
        QTest::addColumn<double>("dt");
        QTest::addColumn<double>("duration");
        QTest::addColumn<QString>("expected");
        QTest::newRow("zero dt") << 0.0 << 1.0 << QStringLiteral("invalid argument: sampleDt = 0 s");
        QTest::newRow("negative dt") << -0.01 << 1.0 << QStringLiteral("invalid argument: sampleDt = -0.01 s");
        QTest::newRow("nan dt") << std::nan("") << 1.0 << QStringLiteral("invalid argument: sampleDt = nan s");
        QTest::newRow("nan duration") << 0.01 << std::nan("") << QStringLiteral("invalid argument: trajectory duration = nan s");
        QTest::newRow("too many samples") << 1e-12 << 1.0 << QStringLiteral("invalid argument: 999999999999 samples for T = 1 s at dt = 1e-12 s");
    }
    void invalidArguments_areRefusedWithoutSampling()
    {
        QFETCH(double, dt);
        QFETCH(double, duration);
        QFETCH(QString, expected);
        const auto kin = motiontest::kinematicsFor(int(PlatformKind::ArticulatedPlate));
        const StepTrajectory t(kin.homePose(), kin.homePose(), 0.5, duration);
        const TrajectoryCheck c = checkTrajectory(t, kin, JointLimits::from(DriveTrain{}), dt);
        QCOMPARE(c.failure, CheckFailure::InvalidArgument);
        QCOMPARE(c.samples, 0);
        QVERIFY2(QString::fromStdString(c.message()).startsWith(expected), c.message().c_str());
    }

    void zeroDurationTrajectory_checksItsSinglePose()
    {
        const auto kin = motiontest::kinematicsFor(int(PlatformKind::PaperRigid));
        auto point = std::make_shared<LinePath>(kin.homePose(), kin.homePose());
        const Result<PathTrajectory> t = PathTrajectory::withSCurve(point, AxisLimits{1, 1, 1}, AxisLimits{1, 1, 1});
        QVERIFY(t.ok());
        const TrajectoryCheck c = checkTrajectory(*t, kin, JointLimits::from(DriveTrain{}), 0.001);
        QVERIFY(c.ok());
        QCOMPARE(c.samples, 1);
    }

    void reachabilityVariant_ignoresRatesButNotReach()
    {
        const auto kin = motiontest::kinematicsFor(int(PlatformKind::ArticulatedPlate));
        const auto shape = benchmarkShape(kin);
        const Result<ScaledTrajectory> fast = ScaledTrajectory::create(shape, 0.05); // far too fast
        QVERIFY(checkReachability(*fast, kin, 0.001).ok());
        QVERIFY(!checkTrajectory(*fast, kin, JointLimits::from(DriveTrain{}), 0.001).ok());
        // Limits of 0 are not checked, as JointLimits documents.
        QVERIFY(checkTrajectory(*fast, kin, JointLimits{}, 0.001).ok());
    }

    void initialJoints_keepTheRobotsBranchFromTheFirstSample()
    {
        const auto kin = motiontest::wideLimitKinematics(int(PlatformKind::ArticulatedPlate));
        const Pose b{-0.68, 0.0, -0.05, 0.0};
        const auto t = line(b, Pose{-0.6, 0.0, -0.1, 0.0}, 0.5);
        // Started from the robot at home, arm 3's continuity branch at b differs from elbow-out.
        CheckOptions o;
        o.initialJoints = kin.inverseChecked(kin.homePose()).joints;
        const TrajectoryCheck withRobot = checkTrajectory(*t, kin, JointLimits{}, 0.01, o);
        const TrajectoryCheck fresh = checkTrajectory(*t, kin, JointLimits{}, 0.01);
        QVERIFY2(fresh.ok(), fresh.message().c_str());
        QVERIFY2(withRobot.ok(), withRobot.message().c_str());
        // Arm 3 stays on the branch the robot is on (elbow in here), all the way to the end.
        QVERIFY2(std::abs(withRobot.finalJoints[2] - fresh.finalJoints[2]) > 0.5,
                 qPrintable(describe("arm 3 final joint", withRobot.finalJoints[2], fresh.finalJoints[2])));
        QVERIFY((withRobot.finalJoints - fresh.finalJoints).cwiseAbs().maxCoeff() ==
                std::abs(withRobot.finalJoints[2] - fresh.finalJoints[2]));
    }

    void threeArmsRotary_fourthJointSpeedIsToolRotationRate()
    {
        const auto kin = motiontest::kinematicsFor(int(PlatformKind::ThreeArmsRotary));
        Pose end = kin.homePose();
        end.phi = 1.5; // pure rotation: only joint 4 moves
        const auto t = line(kin.homePose(), end, 0.5);
        const TrajectoryCheck c = checkTrajectory(*t, kin, JointLimits{1.0, 0.0, 0.0}, 0.001);
        QCOMPARE(c.failure, CheckFailure::JointVelocity);
        QCOMPARE(c.arm, 3);
        // 3-4-5 peak φ̇ = 1.875 · 1.5 / 0.5 = 5.6 rad/s ≫ 1 rad/s; unlimited it passes with that peak.
        const TrajectoryCheck free = checkTrajectory(*t, kin, JointLimits{}, 0.0005);
        QVERIFY(free.ok());
        QVERIFY(std::abs(free.peakVelocity[3] - 1.875 * 1.5 / 0.5) < 1e-3);
        QVERIFY(free.peakVelocity.head<3>().maxCoeff() < 1e-9);
    }
};

QTEST_APPLESS_MAIN(TestTrajectoryCheck)
#include "test_trajectory_check.moc"
