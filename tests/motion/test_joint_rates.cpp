#include <QtTest>

// moc (Qt 6.4) fails to parse GCC 12's <numbers>, which the kinematics headers include; it needs
// none of these headers to generate the test class.
#ifndef Q_MOC_RUN
#include "core/motion/goal_post.h"
#include "core/motion/joint_rates.h"
#include "core/motion/path_trajectory.h"

#include "motion_test_util.h"

#include <cmath>
#include <memory>
#include <numbers>
#endif

using namespace deltapick::motion;
using deltapick::kinematics::JointVector;
using deltapick::kinematics::PlatformKind;
using deltapick::kinematics::Pose;

namespace {

std::shared_ptr<const MotionShape> shapeFor(int which)
{
    if (which == 0) {
        auto helix = std::make_shared<ArcPath>(helixPath(0.02, -0.01, -0.68, 0.1, 0.4, 2 * std::numbers::pi, 0.06));
        return std::make_shared<PathShape>(helix, MotionLaw::Polynomial4567);
    }
    GoalPostSpec spec = GoalPostSpec::benchmark(Pose{-0.1525, 0.03, -0.7, -0.2}, 0.1, std::numbers::pi / 2);
    return std::make_shared<GoalPostShape>(*GoalPostShape::create(spec));
}

} // namespace

class TestJointRates : public QObject
{
    Q_OBJECT

private slots:
    void rates_matchFiniteDifferencesOfInverseKinematics_data()
    {
        QTest::addColumn<int>("platform");
        QTest::addColumn<int>("shape");
        for (int p : {int(PlatformKind::ArticulatedPlate), int(PlatformKind::PaperRigid), int(PlatformKind::ThreeArmsRotary)})
            for (int s : {0, 1})
                QTest::addRow("%s, %s", deltapick::kinematics::platformKindName(static_cast<PlatformKind>(p)),
                              s == 0 ? "helix 4567" : "goal post with rotation")
                    << p << s;
    }
    void rates_matchFiniteDifferencesOfInverseKinematics()
    {
        QFETCH(int, platform);
        QFETCH(int, shape);
        const auto kin = motiontest::kinematicsFor(platform);
        const auto sh = shapeFor(shape);
        const double h = 1e-5;
        JointVector prev = kin.inverseChecked(sh->sampleShape(0.0).pose).joints;
        double worst[3] = {0, 0, 0};
        for (int k = 1; k < 100; ++k) {
            const double tau = k / 100.0;
            auto solve = [&](double t, JointRates &r) {
                const ShapeSample s = sh->sampleShape(t);
                const auto ik = kin.inverseChecked(s.pose, &prev);
                QVERIFY2(ik.ok(), ik.message().c_str());
                QVERIFY(jointRates(kin, s.pose, ik.joints, s.d1, s.d2, s.d3, r));
                prev = ik.joints;
            };
            JointRates m, c, p;
            solve(tau - h, m);
            const JointVector qm = prev;
            solve(tau, c);
            const JointVector qc = prev;
            solve(tau + h, p);
            const JointVector qp = prev;
            prev = qc;
            const JointVector fdV = (qp - qm) / (2 * h);
            const JointVector fdA = (p.velocity - m.velocity) / (2 * h);
            const JointVector fdJ = (p.acceleration - m.acceleration) / (2 * h);
            worst[0] = std::max(worst[0], (fdV - c.velocity).cwiseAbs().maxCoeff() / (1 + c.velocity.cwiseAbs().maxCoeff()));
            worst[1] = std::max(worst[1], (fdA - c.acceleration).cwiseAbs().maxCoeff() / (1 + c.acceleration.cwiseAbs().maxCoeff()));
            worst[2] = std::max(worst[2], (fdJ - c.jerk).cwiseAbs().maxCoeff() / (1 + c.jerk.cwiseAbs().maxCoeff()));
            // Independent of the Jacobian code path: q̇ = J ẋ.
            const auto jac = kin.jacobian(sh->sampleShape(tau).pose, qc);
            QVERIFY(jac.ok);
            const JointVector jv = jac.J * sh->sampleShape(tau).d1;
            QVERIFY2((jv - c.velocity).cwiseAbs().maxCoeff() < 1e-9 * (1 + jv.cwiseAbs().maxCoeff()),
                     qPrintable(QStringLiteral("J x' differs by %1").arg((jv - c.velocity).cwiseAbs().maxCoeff())));
        }
        // Central differences with h = 1e-5 are good to ~1e-8 relative here; a wrong term (e.g. a
        // missing b'' φ̇² of the rotation) shows up at 1e-2 or more.
        QVERIFY2(worst[0] < 1e-7, qPrintable(QStringLiteral("velocity %1").arg(worst[0])));
        QVERIFY2(worst[1] < 1e-6, qPrintable(QStringLiteral("acceleration %1").arg(worst[1])));
        QVERIFY2(worst[2] < 1e-5, qPrintable(QStringLiteral("jerk %1").arg(worst[2])));
    }

    void threeArmsRotary_fourthJointFollowsToolRotation()
    {
        const auto kin = motiontest::kinematicsFor(int(PlatformKind::ThreeArmsRotary));
        const Pose p = kin.homePose();
        const auto ik = kin.inverseChecked(p);
        JointRates r;
        QVERIFY(jointRates(kin, p, ik.joints, Eigen::Vector4d(0, 0, 0, 1.5), Eigen::Vector4d(0, 0, 0, -2.0),
                           Eigen::Vector4d(0, 0, 0, 7.0), r));
        QCOMPARE(r.velocity[3], 1.5);
        QCOMPARE(r.acceleration[3], -2.0);
        QCOMPARE(r.jerk[3], 7.0);
        QVERIFY(r.velocity.head<3>().isZero(1e-15)); // a pure rotation does not move the three arms
    }

    void restingShape_givesZeroRates()
    {
        const auto kin = motiontest::kinematicsFor(int(PlatformKind::ArticulatedPlate));
        const Pose p = kin.homePose();
        const auto ik = kin.inverseChecked(p);
        JointRates r;
        r.velocity.setConstant(9.0);
        QVERIFY(jointRates(kin, p, ik.joints, Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero(), r));
        QVERIFY(r.velocity.isZero(0.0) && r.acceleration.isZero(0.0) && r.jerk.isZero(0.0));
    }
};

QTEST_APPLESS_MAIN(TestJointRates)
#include "test_joint_rates.moc"
