/// RobotView: draws reachable poses, refuses unreachable ones with a red cross and a greyed last pose,
/// never crashes on NaN, draws trajectories, and maps points consistently (ViewProjection).

#include "ui/robot_model/robot_model.h"
#include "ui/robot_view/robot_view.h"
#include "ui/robot_view/view_projection.h"
#include "gui_test_util.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <limits>

using namespace deltapick;
using namespace deltapick::ui;
using kinematics::Pose;

class TestRobotView : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;

    /// A view wired to a model's kinematics, sized like the main window's centre.
    struct Fixture
    {
        RobotModel model{kinematics::DeltaGeometry{}};
        RobotView view;
        Fixture()
        {
            view.setKinematics(model.kinematics(), model.envelope(), model.testCube(), model.bounds());
            view.resize(1000, 620);
        }
        void show(const Pose &p)
        {
            const auto ik = model.kinematics()->inverse(p);
            view.setPose(p, ik.joints, ik.ok(), QString::fromStdString(ik.message()));
        }
    };

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
        test::redirectSettings(m_dir.path());
    }

    void projection_mapsWorldCentreToPixelCentreWithUpAxisUp()
    {
        const QRectF px(10, 20, 400, 200);
        const double scale = ViewProjection::fitScale(px, 2.0, 1.0);
        QCOMPARE(scale, 200.0);
        const ViewProjection v(px, -1.0, 1.0, -1.0, 0.0, scale);
        QCOMPARE(v.toPixel(0.0, -0.5), px.center());
        QVERIFY(v.toPixel(0.0, 0.0).y() < v.toPixel(0.0, -0.5).y()); // +v is up on screen
        QVERIFY(v.toPixel(0.5, -0.5).x() > px.center().x());
        QCOMPARE(v.toPixels(0.1), 20.0);
        QCOMPARE(v.visibleWorld(), QRectF(-1.0, -1.0, 2.0, 1.0));
    }

    void reachablePose_drawsMechanismAndNoRed()
    {
        Fixture f;
        const Pose home = f.model.kinematics()->homePose();
        f.show(home);
        QCOMPARE(f.view.state(), RobotViewState::Reachable);
        QVERIFY(f.view.scene().mechanism.has_value());
        QVERIFY(f.view.scene().mechanismCurrent);

        const QImage image = f.view.grab().toImage();
        QCOMPARE(image.size(), f.view.size() * f.view.devicePixelRatio());
        // The upper arm of arm 1 runs from its motor to its elbow: its midpoint is mechanism blue.
        const auto &m = *f.view.scene().mechanism;
        const QPointF mid = f.view.topViewPosition(0.5 * (m.motor[0] + m.elbow[0]));
        QVERIFY2(test::countPixels(image, test::around(mid, 2), test::isMechanismBlue) > 0, "arm 1 not drawn in the top view");
        const QPointF midSide = f.view.sideViewPosition(0.5 * (m.motor[0] + m.elbow[0]));
        QVERIFY2(test::countPixels(image, test::around(midSide, 2), test::isMechanismBlue) > 0, "arm 1 not drawn in the side view");
        QCOMPARE(test::countPixels(image, image.rect(), test::isErrorRed), 0);
    }

    void unreachablePose_drawsRedCrossAndKeepsLastValidPoseGreyed()
    {
        Fixture f;
        const Pose home = f.model.kinematics()->homePose();
        f.show(home);
        const Pose below{0.0, 0.0, f.model.bounds().zMin, 0.0};
        const auto ik = f.model.kinematics()->inverse(below);
        QVERIFY2(!ik.ok(), "the lowest z of the explorer must be out of reach");
        f.view.setPose(below, ik.joints, false, QString::fromStdString(ik.message()));

        QCOMPARE(f.view.state(), RobotViewState::Unreachable);
        QVERIFY2(f.view.message().startsWith(QStringLiteral("unreachable: arm ")), qPrintable(f.view.message()));
        QVERIFY(f.view.scene().mechanism.has_value());
        QVERIFY(!f.view.scene().mechanismCurrent);
        QCOMPARE(f.view.scene().mechanismPose.z, home.z); // the last valid pose, not the refused one

        const QImage image = f.view.grab().toImage();
        const QPointF crossTop = f.view.topViewPosition(below.position());
        const QPointF crossSide = f.view.sideViewPosition(below.position());
        QVERIFY2(test::countPixels(image, test::around(crossTop, 8), test::isErrorRed) > 20, "no red cross in the top view");
        QVERIFY2(test::countPixels(image, test::around(crossSide, 8), test::isErrorRed) > 20, "no red cross in the side view");
        // Greyed: no mechanism blue left at arm 1's upper arm.
        const auto &m = *f.view.scene().mechanism;
        const QPointF mid = f.view.topViewPosition(0.5 * (m.motor[0] + m.elbow[0]));
        QCOMPARE(test::countPixels(image, test::around(mid, 2), test::isMechanismBlue), 0);
    }

    void unreachableWithoutHistory_drawsTargetOnly()
    {
        Fixture f;
        const Pose above{0.0, 0.0, -0.05, 0.0};
        const auto ik = f.model.kinematics()->inverse(above);
        QVERIFY(!ik.ok());
        f.view.setPose(above, ik.joints, false, QString::fromStdString(ik.message()));
        QCOMPARE(f.view.state(), RobotViewState::Unreachable);
        QVERIFY(!f.view.scene().mechanism.has_value());
        const QImage image = f.view.grab().toImage();
        QVERIFY(test::countPixels(image, test::around(f.view.topViewPosition(above.position()), 8), test::isErrorRed) > 20);
    }

    void nonFinitePose_isShownAsRefusedWithoutCrashing()
    {
        Fixture f;
        f.show(f.model.kinematics()->homePose());
        const double nan = std::numeric_limits<double>::quiet_NaN();
        kinematics::JointVector joints;
        joints.setConstant(nan);
        f.view.setPose(Pose{nan, 0.0, -0.6, 0.0}, joints, true, QStringLiteral("bogus"));
        QCOMPARE(f.view.state(), RobotViewState::Unreachable);
        QVERIFY(f.view.scene().mechanism.has_value()); // the last valid one
        QVERIFY(!f.view.grab().toImage().isNull());
    }

    void poseOutsideEnvelope_isNearLimit()
    {
        Fixture f;
        // Above the envelope's top slice but still within reach of the arms.
        const auto &env = f.model.envelope();
        Pose p{0.0, 0.0, env.zTop() + 0.005, 0.0};
        while (!f.model.kinematics()->inverse(p).ok() && p.z > env.zTop() + 0.2)
            p.z += 0.005;
        QVERIFY(f.model.kinematics()->inverse(p).ok());
        f.show(p);
        QCOMPARE(f.view.state(), RobotViewState::NearLimit);
        f.show(f.model.kinematics()->homePose());
        QCOMPARE(f.view.state(), RobotViewState::Reachable);
    }

    void platformChange_forgetsTheOldMechanism()
    {
        Fixture f;
        f.show(f.model.kinematics()->homePose());
        f.model.setPlatform(kinematics::PlatformKind::ThreeArmsRotary);
        f.view.setKinematics(f.model.kinematics(), f.model.envelope(), f.model.testCube(), f.model.bounds());
        QCOMPARE(f.view.state(), RobotViewState::Empty);
        QVERIFY(!f.view.scene().mechanism.has_value());
        QCOMPARE(f.view.scene().arms, 3);
        f.show(f.model.kinematics()->homePose());
        QCOMPARE(f.view.state(), RobotViewState::Reachable);
        QVERIFY(!f.view.grab().toImage().isNull());
    }

    void trajectory_isDrawnAndDropsNonFinitePoints()
    {
        Fixture f;
        const Pose home = f.model.kinematics()->homePose();
        f.show(home);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        std::vector<Pose> path{{-0.2, 0.25, home.z, 0}, {nan, 0, 0, 0}, {0.2, 0.25, home.z, 0}};
        f.view.setTrajectory(path);
        QCOMPARE(f.view.scene().trajectory.size(), std::size_t(2));
        const QImage image = f.view.grab().toImage();
        const QPointF mid = f.view.topViewPosition(kinematics::Vec3(0.0, 0.25, home.z));
        const auto teal = [](const QColor &c) { return c.green() > 80 && c.red() < 60 && c.green() - c.red() > 50 && c.blue() > 60; };
        QVERIFY2(test::countPixels(image, test::around(mid, 3), teal) > 0, "trajectory not drawn");
        f.view.setTrajectory({});
        QVERIFY(f.view.scene().trajectory.empty());
    }

    void paperRigidModel_hasNoEnvelopeAndStillDraws()
    {
        RobotModel model(kinematics::DeltaGeometry::defaultFor(kinematics::PlatformKind::PaperRigid));
        RobotView view;
        view.resize(900, 560);
        view.setKinematics(model.kinematics(), model.envelope(), model.testCube(), model.bounds());
        const Pose home = model.kinematics()->homePose();
        const auto ik = model.kinematics()->inverse(home);
        view.setPose(home, ik.joints, ik.ok(), QString::fromStdString(ik.message()));
        QVERIFY(view.scene().envelope.empty());
        QVERIFY(!view.grab().toImage().isNull());
    }
};

QTEST_MAIN(TestRobotView)
#include "test_robot_view.moc"
