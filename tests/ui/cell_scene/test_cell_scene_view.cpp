/// CellSceneView: parts appear in their class colour where the view's own projection puts them, the
/// next pick is ringed, the trajectory is drawn, empty and NaN inputs draw without garbage, rejected
/// inputs are named; scenePartsFrom carries a belt-frame track to the robot frame.

#include "ui/cell_scene/cell_scene_view.h"
#include "ui/cell_scene/scene_parts.h"
#include "ui/robot_model/robot_model.h"

#include "core/cell/cell_types.h"
#include "core/rig/camera/cell_layout.h"

#include "ui/gui_test_util.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <limits>

using namespace deltapick;
using namespace deltapick::ui;
using kinematics::Pose;
using kinematics::Vec3;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

/// A straight move at constant speed; NaN from `nanFrom` [s] on when given (a broken trajectory).
class LineTrajectory final : public motion::Trajectory
{
public:
    LineTrajectory(const Pose &a, const Pose &b, double duration, double nanFrom = kNan)
        : m_a(a), m_b(b), m_duration(duration), m_nanFrom(nanFrom)
    {
    }
    [[nodiscard]] double duration() const override { return m_duration; }
    [[nodiscard]] motion::TrajectorySample sample(double t) const override
    {
        motion::TrajectorySample s;
        if (t >= m_nanFrom) {
            s.pose = Pose{kNan, kNan, kNan, kNan};
            return s;
        }
        const double u = std::clamp(t / m_duration, 0.0, 1.0);
        s.pose = Pose::fromVector(m_a.vector() + u * (m_b.vector() - m_a.vector()));
        return s;
    }

private:
    Pose m_a, m_b;
    double m_duration, m_nanFrom;
};

/// The virtual cell's belt frame in the robot frame (core/rig/camera/cell_layout.h).
Eigen::Isometry3d virtualBelt()
{
    const rig::BeltGeometry g = rig::virtualCellLayout().conveyor.geometry;
    return Eigen::Translation3d(g.origin) * Eigen::AngleAxisd(g.yaw, Eigen::Vector3d::UnitZ());
}

bool near(const QColor &a, const QColor &b, int tolerance = 6)
{
    return std::abs(a.red() - b.red()) <= tolerance && std::abs(a.green() - b.green()) <= tolerance &&
           std::abs(a.blue() - b.blue()) <= tolerance;
}

vision::ColourClass colourClass(const char *name, double b, double g, double r)
{
    vision::ColourClass c;
    c.name = QString::fromLatin1(name);
    c.overlayColour = cv::Scalar(b, g, r);
    return c;
}

} // namespace

class TestCellSceneView : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;

    /// The virtual cell: default robot, belt and pick window, two part classes.
    struct Fixture
    {
        RobotModel model{kinematics::DeltaGeometry{}};
        CellSceneView view;
        rig::BeltGeometry belt = rig::virtualCellLayout().conveyor.geometry;
        Fixture()
        {
            view.setRobot(*model.kinematics(), model.envelope());
            view.setBelt(virtualBelt(), belt.width, 0.0, belt.length);
            view.setPickWindow(cell::CellConfig{}.window);
            view.setClasses({colourClass("magenta", 200, 30, 230), colourClass("purple", 160, 40, 120)});
            view.resize(900, 640);
        }
        /// A confirmed part on the belt, `height` [m] above its surface.
        [[nodiscard]] ScenePart part(double x, double y, int cls, double height = 0.04) const
        {
            ScenePart p;
            p.position = {x, y};
            p.z = belt.origin.z() + height;
            p.phi = 0.3;
            p.classIndex = cls;
            p.trackId = 7;
            return p;
        }
    };

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
        test::redirectSettings(m_dir.path());
    }

    void part_isDrawnInItsClassColourAtItsProjection()
    {
        Fixture f;
        const QColor magenta(230, 30, 200);
        QCOMPARE(f.view.classColour(0), magenta);
        const ScenePart part = f.part(0.10, 0.05, 0);
        const Vec3 top(part.position.x(), part.position.y(), part.z);
        const QPointF at = f.view.topViewPosition(top);
        // Half-way down the part's side-view box, between its top face and the belt surface.
        const QPointF atSide = 0.5 * (f.view.sideViewPosition(top) + f.view.sideViewPosition(Vec3(top.x(), top.y(), f.belt.origin.z())));

        const QImage before = f.view.grab().toImage();
        QVERIFY2(!near(before.pixelColor(at.toPoint()), magenta), "the test pixel is magenta without a part");
        f.view.setParts({part});
        QCOMPARE(f.view.scene().parts().size(), std::size_t(1));
        const QImage image = f.view.grab().toImage();
        QCOMPARE(image.size(), f.view.size() * f.view.devicePixelRatio());
        QVERIFY2(near(image.pixelColor(at.toPoint()), magenta), qPrintable(image.pixelColor(at.toPoint()).name()));
        QVERIFY2(near(image.pixelColor(atSide.toPoint()), magenta), qPrintable(image.pixelColor(atSide.toPoint()).name()));
        // The second class has its own colour, and a class without one still gets a colour.
        f.view.setParts({f.part(0.10, 0.05, 1)});
        QVERIFY(near(f.view.grab().toImage().pixelColor(at.toPoint()), QColor(120, 40, 160)));
        QVERIFY(f.view.classColour(5) != f.view.classColour(0));
        QVERIFY(f.view.problems().isEmpty());
    }

    void nextTarget_isRinged()
    {
        Fixture f;
        ScenePart part = f.part(-0.05, -0.04, 0);
        const QPointF at = f.view.topViewPosition(Vec3(part.position.x(), part.position.y(), part.z));
        const auto dark = [](const QColor &c) { return c.red() < 70 && c.green() < 70 && c.blue() < 70; };
        f.view.setParts({part});
        const int plain = test::countPixels(f.view.grab().toImage(), test::around(at, 22), dark);
        part.nextTarget = true;
        f.view.setParts({part});
        const int ringed = test::countPixels(f.view.grab().toImage(), test::around(at, 22), dark);
        QVERIFY2(ringed > plain + 30, qPrintable(QStringLiteral("dark pixels %1 → %2").arg(plain).arg(ringed)));
    }

    void trajectory_isDrawnInBothViews()
    {
        Fixture f;
        const double z = -0.70;
        const auto teal = [](const QColor &c) { return c.green() > 80 && c.red() < 60 && c.green() - c.red() > 50 && c.blue() > 60; };
        const QPointF top = f.view.topViewPosition(Vec3(0.0, 0.25, z));
        const QPointF side = f.view.sideViewPosition(Vec3(0.0, 0.25, z));
        QCOMPARE(test::countPixels(f.view.grab().toImage(), test::around(top, 2), teal), 0);

        f.view.setTrajectory(std::make_shared<LineTrajectory>(Pose{-0.2, 0.25, z, 0.0}, Pose{0.2, 0.25, z, 0.5}, 0.5));
        QCOMPARE(f.view.scene().trajectory().size(), std::size_t(51)); // every 10 ms over 0.5 s
        const QImage image = f.view.grab().toImage();
        QVERIFY2(test::countPixels(image, test::around(top, 2), teal) > 0, "trajectory not drawn in the top view");
        QVERIFY2(test::countPixels(image, test::around(side, 2), teal) > 0, "trajectory not drawn in the side view");

        // Samples that are not finite are left out; null clears.
        f.view.setTrajectory(std::make_shared<LineTrajectory>(Pose{-0.2, 0.25, z, 0.0}, Pose{0.2, 0.25, z, 0.0}, 0.5, 0.25));
        QCOMPARE(f.view.scene().trajectory().size(), std::size_t(25));
        for (const Vec3 &p : f.view.scene().trajectory())
            QVERIFY(p.allFinite());
        f.view.setTrajectory(nullptr);
        QVERIFY(f.view.scene().trajectory().empty());
        QCOMPARE(test::countPixels(f.view.grab().toImage(), test::around(top, 2), teal), 0);
    }

    void emptyInputs_drawWithoutCrashing()
    {
        CellSceneView bare;
        bare.resize(600, 420);
        QVERIFY(!bare.grab().toImage().isNull());
        QVERIFY(bare.problems().isEmpty());
        bare.setParts({});
        bare.setTrajectory(nullptr);
        bare.setClasses({});
        QVERIFY(!bare.grab().toImage().isNull());
        // A view too small for its content still paints.
        bare.resize(1, 1);
        QVERIFY(!bare.grab().toImage().isNull());

        Fixture f;
        f.view.setToolPose(f.model.kinematics()->homePose());
        QVERIFY(f.view.scene().robot().mechanism.has_value());
        QVERIFY(f.view.scene().robot().mechanismCurrent);
        const QImage image = f.view.grab().toImage();
        // The tool at home is on the robot's axis: the mechanism is drawn around it in the top view.
        const auto &m = *f.view.scene().robot().mechanism;
        const QPointF arm = f.view.topViewPosition(0.5 * (m.motor[0] + m.elbow[0]));
        QVERIFY(test::countPixels(image, test::around(arm, 2), test::isMechanismBlue) > 0);
    }

    void nanInputs_areSkippedAndNamed()
    {
        Fixture f;
        const ScenePart good = f.part(0.10, 0.05, 0);
        f.view.setParts({good});
        const auto magenta = [](const QColor &c) { return near(c, QColor(230, 30, 200), 30); };
        const int alone = test::countPixels(f.view.grab().toImage(), f.view.rect(), magenta);
        QVERIFY(alone > 20);

        ScenePart bad = f.part(kNan, 0.02, 0);
        bad.trackId = 12;
        ScenePart badAngle = f.part(-0.1, 0.02, 0);
        badAngle.phi = std::numeric_limits<double>::infinity();
        f.view.setParts({bad, good, badAngle});
        QCOMPARE(f.view.scene().parts().size(), std::size_t(1));
        QCOMPARE(f.view.scene().parts().front().trackId, good.trackId);
        QCOMPARE(f.view.problems().size(), qsizetype(1));
        QVERIFY2(f.view.problems().front().contains(QStringLiteral("track #12")), qPrintable(f.view.problems().front()));
        QVERIFY2(f.view.problems().front().startsWith(QStringLiteral("parts: 2 not drawn")), qPrintable(f.view.problems().front()));
        // Exactly the good part's magenta: nothing drawn for the bad ones.
        QCOMPARE(test::countPixels(f.view.grab().toImage(), f.view.rect(), magenta), alone);

        f.view.setToolPose(Pose{kNan, 0.0, -0.6, 0.0});
        QVERIFY(!f.view.scene().tool().has_value());
        QVERIFY(f.view.problems().join(QLatin1Char('\n')).contains(QStringLiteral("tool pose: (nan")));
        QVERIFY(!f.view.grab().toImage().isNull());
        f.view.setToolPose(f.model.kinematics()->homePose());
        QVERIFY(f.view.scene().tool().has_value());

        QVERIFY(!f.view.setBelt(virtualBelt(), kNan, 0.0, 2.0));
        QVERIFY(!f.view.scene().belt().has_value());
        QVERIFY(f.view.problems().join(QLatin1Char('\n')).contains(QStringLiteral("belt width: nan m")));
        Eigen::Isometry3d broken = virtualBelt();
        broken.translation().x() = kNan;
        QVERIFY(!f.view.setBelt(broken, 0.3, 0.0, 2.0));
        QVERIFY(!f.view.setBelt(virtualBelt(), 0.3, 2.0, 0.0));
        QVERIFY(f.view.setBelt(virtualBelt(), 0.3, 0.0, 2.0));

        cell::PickWindow window;
        window.direction = {0.0, 0.0};
        QVERIFY(!f.view.setPickWindow(window));
        QVERIFY(!f.view.scene().pickWindow().has_value());
        window.direction = {2.0, 0.0};
        window.begin = 0.3;
        window.end = -0.3;
        QVERIFY(!f.view.setPickWindow(window));
        QVERIFY(f.view.problems().join(QLatin1Char('\n')).contains(QStringLiteral("pick window begin/end: 0.3")));
        window.end = 0.5;
        QVERIFY(f.view.setPickWindow(window));
        QCOMPARE(f.view.scene().pickWindow()->direction.norm(), 1.0);

        f.view.setParts({good});
        QVERIFY2(f.view.problems().isEmpty(), qPrintable(f.view.problems().join(QLatin1Char('\n'))));
    }

    void unreachableToolPose_greysTheLastMechanism()
    {
        Fixture f;
        f.view.setToolPose(f.model.kinematics()->homePose());
        f.view.setToolPose(Pose{0.0, 0.0, -0.05, 0.0}); // above the workspace: IK refuses
        QVERIFY(f.view.scene().robot().mechanism.has_value());
        QVERIFY(!f.view.scene().robot().mechanismCurrent);
        const QImage image = f.view.grab().toImage();
        QVERIFY(test::countPixels(image, test::around(f.view.topViewPosition(Vec3(0.0, 0.0, -0.05)), 8), test::isErrorRed) > 10);
    }

    void projection_sharesXColumnsAndScaleBetweenViews()
    {
        Fixture f;
        const Vec3 a(-0.8, 0.1, -0.8), b(0.3, 0.1, -0.2);
        QCOMPARE(f.view.topViewPosition(a).x(), f.view.sideViewPosition(a).x());
        QCOMPARE(f.view.topViewPosition(b).x(), f.view.sideViewPosition(b).x());
        const double scale = (f.view.topViewPosition(b).x() - f.view.topViewPosition(a).x()) / (b.x() - a.x());
        QVERIFY(scale > 50.0);
        // +z up in the side view, +y up in the top view, and the side view below the top view.
        QCOMPARE(f.view.sideViewPosition(a).y() - f.view.sideViewPosition(b).y(), scale * (b.z() - a.z()));
        QVERIFY(f.view.topViewPosition(Vec3(0, 0.2, 0)).y() < f.view.topViewPosition(Vec3(0, 0, 0)).y());
        QVERIFY(f.view.sideViewPosition(Vec3(0, 0, 0.1)).y() > f.view.topViewPosition(Vec3(0, -0.6, 0)).y());
        // The whole belt is in view.
        for (const Vec3 &c : f.view.scene().belt()->corners)
            QVERIFY(f.view.rect().contains(f.view.topViewPosition(c).toPoint()));
    }

    void scenePartsFrom_carriesBeltTracksIntoTheRobotFrame()
    {
        vision::TrackerParams params;
        params.scale = 2e-5;
        params.viewMinX = 0.0;
        params.viewMaxX = 0.7;
        params.exitX = 2.0;
        vision::Tracker tracker(params);
        vision::PartObservation a;
        a.classIndex = 1;
        a.position = {0.30, 0.05};
        a.height = 0.02;
        a.angle = 0.3;
        vision::PartObservation b = a;
        b.classIndex = 0;
        b.position = {0.50, -0.08};
        b.angle = -0.2;
        for (int frame = 0; frame < params.confirmHits; ++frame)
            tracker.update(0.0, frame / 30.0, {a, b});
        QCOMPARE(tracker.available().size(), std::size_t(2));
        const int idA = tracker.tracks()[0].id, idB = tracker.tracks()[1].id;
        QVERIFY(tracker.claim(idB).has_value());
        QVERIFY(tracker.markPicked(idB)); // picked: no longer on the belt

        const double yaw = 0.4;
        const Eigen::Isometry3d robotFromBelt =
            Eigen::Translation3d(-1.2, 0.1, -0.8) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
        const double counts = 10000.0; // 0.2 m downstream
        const std::vector<ScenePart> parts = scenePartsFrom(tracker, counts, robotFromBelt, idA);
        QCOMPARE(parts.size(), std::size_t(1));
        const ScenePart &p = parts.front();
        // Belt (0.50, 0.05, 0.02) → robot: rotate by yaw, then translate.
        const double bx = 0.30 + 0.2, by = 0.05;
        QVERIFY(std::abs(p.position.x() - (-1.2 + std::cos(yaw) * bx - std::sin(yaw) * by)) < 1e-9);
        QVERIFY(std::abs(p.position.y() - (0.1 + std::sin(yaw) * bx + std::cos(yaw) * by)) < 1e-9);
        QVERIFY(std::abs(p.z - (-0.8 + 0.02)) < 1e-9);
        QVERIFY(std::abs(p.phi - (0.3 + yaw)) < 1e-9);
        QCOMPARE(p.classIndex, 1);
        QCOMPARE(p.trackId, idA);
        QCOMPARE(p.state, vision::TrackState::Confirmed);
        QVERIFY(p.nextTarget);
        QVERIFY(!scenePartsFrom(tracker, counts, robotFromBelt, std::nullopt).front().nextTarget);
        QVERIFY(!scenePartsFrom(tracker, counts, robotFromBelt, idB).front().nextTarget);

        // Nothing can be placed without finite counts or a finite registration.
        QVERIFY(scenePartsFrom(tracker, kNan, robotFromBelt, idA).empty());
        Eigen::Isometry3d broken = robotFromBelt;
        broken.linear()(0, 0) = kNan;
        QVERIFY(scenePartsFrom(tracker, counts, broken, idA).empty());
    }
};

QTEST_MAIN(TestCellSceneView)
#include "test_cell_scene_view.moc"
