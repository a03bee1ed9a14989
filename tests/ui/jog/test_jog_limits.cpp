// The jog panel's pure parts: where an axis stands inside its limits (joint soft limits and the
// workspace envelope along a Cartesian axis), the colour and the allowed directions that follow, and
// the velocity and step targets a jog button asks for.
#include "ui/jog/jog_command.h"
#include "ui/jog/jog_limits.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace deltapick;
using namespace deltapick::ui;

Q_DECLARE_METATYPE(deltapick::ui::Severity)

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

kinematics::Pose along(const kinematics::Pose &p, int axis, double delta)
{
    Eigen::Vector4d v = p.vector();
    v[axis] += delta;
    return kinematics::Pose::fromVector(v);
}

} // namespace

class TestJogLimits : public QObject
{
    Q_OBJECT

private:
    kinematics::DeltaKinematics m_kin;
    kinematics::WorkspaceEnvelope m_envelope;

private slots:
    void initTestCase()
    {
        QVERIFY(m_kin.valid());
        m_envelope = kinematics::WorkspaceEnvelope::compute(m_kin);
        QVERIFY(!m_envelope.empty());
    }

    void joint_data()
    {
        QTest::addColumn<double>("q");
        QTest::addColumn<Severity>("severity");
        QTest::addColumn<bool>("minus");
        QTest::addColumn<bool>("plus");
        // Soft limits [−0.6, 1.5] rad: range 2.1 rad, amber within 0.21 rad, red within 0.015 rad.
        QTest::newRow("mid range") << 0.45 << Severity::Ok << true << true;
        QTest::newRow("just outside the amber zone") << 1.28 << Severity::Ok << true << true;
        QTest::newRow("near max") << 1.40 << Severity::Warning << true << true;
        QTest::newRow("near min") << -0.50 << Severity::Warning << true << true;
        QTest::newRow("at max") << 1.495 << Severity::Error << true << false;
        QTest::newRow("exactly max") << 1.5 << Severity::Error << true << false;
        QTest::newRow("past max") << 1.6 << Severity::Error << true << false;
        QTest::newRow("at min") << -0.59 << Severity::Error << false << true;
        QTest::newRow("past min") << -0.7 << Severity::Error << false << true;
    }

    void joint()
    {
        QFETCH(double, q);
        QFETCH(Severity, severity);
        QFETCH(bool, minus);
        QFETCH(bool, plus);
        const AxisLimit a = JogLimits().joint(q, -0.6, 1.5);
        QVERIFY(a.valid);
        QCOMPARE(a.severity, severity);
        QCOMPARE(a.minusAllowed, minus);
        QCOMPARE(a.plusAllowed, plus);
        QCOMPARE(a.inside, q >= -0.6 && q <= 1.5);
        QVERIFY(std::abs(a.toUpper() - (1.5 - q)) < 1e-12);
        QVERIFY(a.fraction() >= 0.0 && a.fraction() <= 1.0);
    }

    void joints_useEachJointsOwnLimits()
    {
        control::JointLimiterConfig limits;
        limits.positionMax[2] = 0.5;
        const AxisLimits a = JogLimits().joints(kinematics::JointVector(0.45, 0.45, 0.495, 0.45), limits);
        QCOMPARE(a[0].severity, Severity::Ok);
        QCOMPARE(a[2].severity, Severity::Error);
        QVERIFY(!a[2].plusAllowed);
        QVERIFY(a[2].minusAllowed);
        QVERIFY(std::abs(a[0].fraction() - 1.05 / 2.1) < 1e-12);
    }

    void joint_badInput_isInvalidAndAllowsNothing()
    {
        const JogLimits l;
        for (const AxisLimit &a : {l.joint(std::nan(""), -0.6, 1.5), l.joint(0.0, 1.5, -0.6), l.joint(0.0, 0.0, 0.0),
                                   l.joint(0.0, -INFINITY, 1.0)}) {
            QVERIFY(!a.valid);
            QVERIFY(!a.minusAllowed);
            QVERIFY(!a.plusAllowed);
            QCOMPARE(a.severity, Severity::Error);
            QCOMPARE(a.fraction(), 0.5);
        }
    }

    void cartesian_atHome_distancesAreFinitePositiveAndOnTheBoundary()
    {
        const JogLimits l;
        const kinematics::Pose home = m_kin.homePose();
        QVERIFY(m_envelope.contains(home));
        for (int axis = 0; axis < 4; ++axis) {
            const AxisLimit a = l.cartesian(home, axis, m_envelope);
            const QByteArray which = QByteArray("axis ") + QByteArray::number(axis);
            QVERIFY2(a.valid && a.inside, which.constData());
            QVERIFY2(std::isfinite(a.toLower()) && a.toLower() > 0.01, which.constData());
            QVERIFY2(std::isfinite(a.toUpper()) && a.toUpper() > 0.01, which.constData());
            QVERIFY2(a.toUpper() < l.settings().linearSearchRange, which.constData());
            QVERIFY2(a.minusAllowed && a.plusAllowed, which.constData());
            QCOMPARE(a.severity, Severity::Ok);
            // The limit is where contains() changes: just short of it inside, just past it outside.
            const double eps = axis == 3 ? 0.002 : 0.0005;
            QVERIFY2(m_envelope.contains(along(home, axis, a.toUpper() - eps)), which.constData());
            QVERIFY2(!m_envelope.contains(along(home, axis, a.toUpper() + eps)), which.constData());
            QVERIFY2(m_envelope.contains(along(home, axis, -a.toLower() + eps)), which.constData());
            QVERIFY2(!m_envelope.contains(along(home, axis, -a.toLower() - eps)), which.constData());
        }
        // The envelope is a stack of discs around the z axis: x and y reach equally far from the centre.
        const AxisLimit x = l.cartesian(home, 0, m_envelope);
        QVERIFY(std::abs(x.toUpper() - x.toLower()) < 0.001);
        QVERIFY(std::abs(x.toUpper() - m_envelope.radiusAt(home.z)) < 0.001);
    }

    void cartesian_nearAndAtTheBoundary_amberThenRed()
    {
        const JogLimits l;
        const kinematics::Pose home = m_kin.homePose();
        const AxisLimit atHome = l.cartesian(home, 0, m_envelope);
        const double range = atHome.upper - atHome.lower;

        const kinematics::Pose near = along(home, 0, atHome.toUpper() - 0.05 * range);
        const AxisLimit amber = l.cartesian(near, 0, m_envelope);
        QCOMPARE(amber.severity, Severity::Warning);
        QVERIFY(amber.plusAllowed);

        const kinematics::Pose at = along(home, 0, atHome.toUpper() - 0.0005);
        const AxisLimit red = l.cartesian(at, 0, m_envelope);
        QCOMPARE(red.severity, Severity::Error);
        QVERIFY(!red.plusAllowed);
        QVERIFY(red.minusAllowed);
        QVERIFY(red.inside);

        // Outside: red, and either way allowed so the operator can come back.
        const AxisLimit out = l.cartesian(along(home, 0, atHome.toUpper() + 0.05), 0, m_envelope);
        QVERIFY(out.valid);
        QVERIFY(!out.inside);
        QCOMPARE(out.severity, Severity::Error);
        QVERIFY(out.minusAllowed && out.plusAllowed);
    }

    void cartesian_badInput_isInvalid()
    {
        const JogLimits l;
        kinematics::Pose nan = m_kin.homePose();
        nan.y = std::nan("");
        QVERIFY(!l.cartesian(nan, 0, m_envelope).valid);
        QVERIFY(!l.cartesian(m_kin.homePose(), 0, kinematics::WorkspaceEnvelope{}).valid);
        QVERIFY(!l.cartesian(m_kin.homePose(), 4, m_envelope).valid);
        QVERIFY(l.distanceToBoundary(m_kin.homePose(), 0, 2, m_envelope) < 0.0);
        QVERIFY(l.distanceToBoundary(m_kin.homePose(), -1, 1, m_envelope) < 0.0);
        kinematics::Pose far = m_kin.homePose();
        far.x = 3.0;
        QCOMPARE(l.distanceToBoundary(far, 0, -1, m_envelope), 0.0);
    }

    void velocity_scalesTheTopSpeedOfTheAxis()
    {
        using control::JogMode;
        QCOMPARE(jog::velocity(JogMode::Cartesian, 0, +1, 0.5), Eigen::Vector4d(0.05, 0, 0, 0));
        QCOMPARE(jog::velocity(JogMode::Cartesian, 2, -1, 1.0), Eigen::Vector4d(0, 0, -0.1, 0));
        QCOMPARE(jog::velocity(JogMode::Cartesian, 3, +1, 0.2), Eigen::Vector4d(0, 0, 0, 0.1));
        QCOMPARE(jog::velocity(JogMode::Joint, 1, -1, 0.01), Eigen::Vector4d(0, -0.005, 0, 0));
        for (const Eigen::Vector4d &v : {jog::velocity(JogMode::Joint, 4, 1, 0.5), jog::velocity(JogMode::Joint, 0, 0, 0.5),
                                         jog::velocity(JogMode::Joint, 0, 1, 0.0), jog::velocity(JogMode::Joint, 0, 1, 1.5),
                                         jog::velocity(JogMode::Joint, 0, 1, std::nan(""))})
            QVERIFY(v.isZero());
    }

    void stepTarget_cartesianAddsTheStep_jointGoesThroughForwardKinematics()
    {
        using control::JogMode;
        const kinematics::Pose home = m_kin.homePose();
        const kinematics::IkResult ik = m_kin.inverse(home);
        QVERIFY(ik.ok());
        const std::vector<JogStep> cartesian = jog::steps(JogMode::Cartesian);
        QCOMPARE(static_cast<qsizetype>(cartesian.size()), jog::stepLabels(JogMode::Cartesian).size());
        QVERIFY(cartesian.front().continuous());

        const StepTarget up = jog::stepTarget(JogMode::Cartesian, 2, +1, cartesian[3], home, ik.joints, m_kin);
        QVERIFY(up.ok);
        QVERIFY(std::abs(up.pose.z - home.z - 0.010) < 1e-12);
        QCOMPARE(up.pose.x, home.x);
        const StepTarget turn = jog::stepTarget(JogMode::Cartesian, 3, -1, cartesian[2], home, ik.joints, m_kin);
        QVERIFY(turn.ok);
        QVERIFY(std::abs(turn.pose.phi - home.phi + 1.0 * kDegree) < 1e-12);

        const std::vector<JogStep> joint = jog::steps(JogMode::Joint);
        const StepTarget q2 = jog::stepTarget(JogMode::Joint, 1, +1, joint[3], home, ik.joints, m_kin);
        QVERIFY2(q2.ok, qPrintable(q2.error));
        const kinematics::IkResult back = m_kin.inverse(q2.pose, &ik.joints);
        QVERIFY(back.ok());
        QVERIFY(std::abs(back.joints[1] - ik.joints[1] - 5.0 * kDegree) < 1e-6);
        QVERIFY(std::abs(back.joints[0] - ik.joints[0]) < 1e-6);

        const StepTarget continuous = jog::stepTarget(JogMode::Joint, 1, +1, joint[0], home, ik.joints, m_kin);
        QVERIFY(!continuous.ok);
        QVERIFY(continuous.error.contains(QLatin1String("q2")));
        kinematics::Pose nan = home;
        nan.phi = std::nan("");
        QVERIFY(!jog::stepTarget(JogMode::Cartesian, 0, 1, cartesian[1], nan, ik.joints, m_kin).ok);
        QVERIFY(!jog::stepTarget(JogMode::Cartesian, 7, 1, cartesian[1], home, ik.joints, m_kin).ok);
    }
};

QTEST_GUILESS_MAIN(TestJogLimits)
#include "test_jog_limits.moc"
