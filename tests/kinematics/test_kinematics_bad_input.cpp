// Bad input never gives NaN or a crash: NaN/infinite poses and joints, impossible geometry,
// unreachable targets and limits each give an error status with a message.
#include "core/kinematics/delta_kinematics.h"

#include <QTest>

#include <limits>

using namespace deltapick::kinematics;

class TestKinematicsBadInput : public QObject
{
    Q_OBJECT

private slots:
    void nonFinitePose_isRefused_data()
    {
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("phi");
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        QTest::newRow("nan x") << nan << 0.0;
        QTest::newRow("inf x") << inf << 0.0;
        QTest::newRow("-inf x") << -inf << 0.0;
        QTest::newRow("nan phi") << 0.0 << nan;
    }
    void nonFinitePose_isRefused()
    {
        QFETCH(double, x);
        QFETCH(double, phi);
        for (auto kind : {PlatformKind::ArticulatedPlate, PlatformKind::PaperRigid, PlatformKind::ThreeArmsRotary}) {
            const DeltaKinematics kin(DeltaGeometry::defaultFor(kind));
            const IkResult r = kin.inverseChecked(Pose{x, 0, -0.6, phi});
            QCOMPARE(r.status, IkStatus::NonFinitePose);
            QVERIFY(r.joints.allFinite());
            QVERIFY(QString::fromStdString(r.message()).contains(QLatin1String("NaN")));
        }
    }

    void unreachableTarget_namesArmAndMargin()
    {
        const DeltaKinematics kin;
        const IkResult r = kin.inverse(Pose{0.0, 0.0, -1.2, 0.0}); // below full stretch
        QCOMPARE(r.status, IkStatus::Unreachable);
        QVERIFY(r.arm >= 0 && r.arm < 4);
        QVERIFY(r.margin < 0.0);
        QVERIFY(r.joints.allFinite());
        const QString msg = QString::fromStdString(r.message());
        QVERIFY2(msg.startsWith(QLatin1String("unreachable: arm ")), qPrintable(msg));
        QVERIFY(msg.contains(QLatin1String(" mm")));
    }

    void farSideTarget_failsOnTheFarArm()
    {
        const DeltaKinematics kin;
        const IkResult r = kin.inverse(Pose{-0.9, 0.0, -0.5, 0.0});
        QVERIFY(!r.ok());
        QCOMPARE(r.arm, 0); // arm 1 sits at +x: it is the one that cannot reach −x
    }

    void jointAndRotationLimits_reported()
    {
        const DeltaKinematics kin;
        const IkResult high = kin.inverse(Pose{0, 0, -0.12, 0}); // arms fold above their upper limit
        QVERIFY(high.status == IkStatus::JointLimit || high.status == IkStatus::Unreachable);
        const IkResult turn = kin.inverse(Pose{0, 0, kin.homePose().z, 4.0});
        QCOMPARE(turn.status, IkStatus::ToolRotationLimit);
        QVERIFY(QString::fromStdString(turn.message()).contains(QLatin1String("rotation")));
    }

    void nonFiniteJoints_forwardRefuses()
    {
        const DeltaKinematics kin;
        JointVector q(0.5, 0.5, std::numeric_limits<double>::quiet_NaN(), 0.5);
        const FkResult f = kin.forward(q);
        QCOMPARE(f.status, FkStatus::NonFiniteJoints);
        QVERIFY(f.pose.isFinite());
    }

    void impossibleJoints_forwardFailsCleanly()
    {
        // Elbows pointing straight up with a short forearm cannot close the loops.
        DeltaGeometry g;
        g.forearm = 0.31;
        const DeltaKinematics kin(g);
        QVERIFY(kin.valid());
        const FkResult f = kin.forward(JointVector(-1.5, 1.5, -1.5, 1.5));
        QVERIFY(!f.ok());
        QVERIFY(f.pose.isFinite());
        const DeltaKinematics three(DeltaGeometry::defaultFor(PlatformKind::ThreeArmsRotary));
        const FkResult f3 = three.forward(JointVector(-3.0, 3.0, -3.0, 0.0));
        QVERIFY(f3.pose.isFinite());
    }

    void impossibleGeometry_isRejectedWithField_data()
    {
        QTest::addColumn<QString>("field");
        QTest::addColumn<double>("value");
        QTest::newRow("negative upper arm") << QStringLiteral("geometry.upperArm") << -0.3;
        QTest::newRow("zero base") << QStringLiteral("geometry.baseRadius") << 0.0;
        QTest::newRow("nan forearm") << QStringLiteral("geometry.forearm") << std::numeric_limits<double>::quiet_NaN();
        QTest::newRow("forearm too short") << QStringLiteral("geometry.forearm") << 0.1;
        QTest::newRow("gear ratio") << QStringLiteral("geometry.plateGearRatio") << 0.0;
    }
    void impossibleGeometry_isRejectedWithField()
    {
        QFETCH(QString, field);
        QFETCH(double, value);
        DeltaGeometry g;
        if (field == QLatin1String("geometry.upperArm")) g.upperArm = value;
        if (field == QLatin1String("geometry.baseRadius")) g.baseRadius = value;
        if (field == QLatin1String("geometry.forearm")) g.forearm = value;
        if (field == QLatin1String("geometry.plateGearRatio")) g.plateGearRatio = value;
        const auto e = validate(g);
        QVERIFY(e.has_value());
        QCOMPARE(QString::fromStdString(e->field), field);
        QVERIFY(QString::fromStdString(e->message()).startsWith(field + QLatin1String(" = ")));

        // A solver built from it falls back to the defaults and says so, instead of producing NaN.
        const DeltaKinematics kin(g);
        QVERIFY(!kin.valid());
        QVERIFY(kin.inverse(kin.homePose()).ok());
    }

    void limitsOutOfOrder_rejected()
    {
        DeltaGeometry g;
        g.jointMin[2] = 1.0;
        g.jointMax[2] = 0.5;
        const auto e = validate(g);
        QVERIFY(e.has_value());
        QCOMPARE(QString::fromStdString(e->field), QStringLiteral("limits.jointMax[2]"));
    }
};

QTEST_APPLESS_MAIN(TestKinematicsBadInput)
#include "test_kinematics_bad_input.moc"
