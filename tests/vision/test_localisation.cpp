// End to end on the virtual rig: calibrate on rendered boards, render parts at known poses (several
// heights, angles, lighting), detect, map to the belt frame and on to the robot frame: positions within
// 1 mm and angles within 2° of the ground truth.
#include "vision_test_support.h"

#include "core/vision/calibration/registration.h"
#include "core/vision/detector_fast.h"
#include "core/vision/localiser.h"

#include <QTest>

#include <random>

using namespace deltapick::vision;
using namespace deltapick::vision::testing;

class TestLocalisation : public QObject
{
    Q_OBJECT

private slots:
    void partsAreLocatedWithin1mmAnd2deg_data()
    {
        QTest::addColumn<int>("width");
        QTest::addColumn<int>("height");
        QTest::newRow("1280x720") << 1280 << 720;
        QTest::newRow("640x480") << 640 << 480;
    }
    void partsAreLocatedWithin1mmAnd2deg()
    {
        QFETCH(int, width);
        QFETCH(int, height);
        const CameraModel cam = CameraModel::rigDefault({width, height});
        const SceneRenderer renderer(cam);
        const VirtualCalibration chain = calibrateVirtualRig(renderer, 77 + std::uint64_t(width));
        QVERIFY2(chain.ok(), qPrintable(chain.error()));
        const BeltMapping mapping(chain.intrinsics.calibration, chain.plane.calibration, chain.motion.calibration);

        // Registration: belt frame → a robot frame, from 5 noisy touches of board corners.
        Eigen::Isometry3d robotTruth = Eigen::Isometry3d::Identity();
        robotTruth.rotate(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()));
        robotTruth.pretranslate(Eigen::Vector3d(0.2, 0.05, -0.55));
        // The calibrated belt frame is the true one shifted to the board centre.
        const Eigen::Vector3d shift(chain.boardCentre.x, chain.boardCentre.y, 0.0);
        std::mt19937_64 rng(5);
        std::normal_distribution<double> touchNoise(0.0, 0.0002);
        std::vector<PointPair> touches;
        for (const auto &[x, y] : {std::pair{-0.2, -0.1}, std::pair{0.2, -0.12}, std::pair{0.25, 0.1}, std::pair{-0.15, 0.12},
                                   std::pair{0.0, 0.0}}) {
            PointPair p;
            p.belt = Eigen::Vector3d(x, y, 0.0);
            p.robot = robotTruth * (p.belt + shift) + Eigen::Vector3d(touchNoise(rng), touchNoise(rng), touchNoise(rng));
            touches.push_back(p);
        }
        const RegistrationResult registration = registerBeltToRobot(touches);
        QVERIFY2(registration.ok, qPrintable(registration.error));

        DetectorParams params = defaultDetectorParams();
        params.roi = beltRoiPixels(cam, 0.44, 4);
        FastDetector detector(params);
        // Large enough parts that a 1.4 mm pixel still gives a 2° angle.
        std::vector<PartKind> kinds = referencePartKinds();
        for (PartKind &k : kinds) {
            k.length *= 1.4;
            k.width *= 1.4;
        }
        double worstPosition = 0, worstAngle = 0, worstRobot = 0, sumPosition2 = 0;
        int located = 0;
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            const auto parts = generateParts(kinds, 12, visibleBeltArea(cam, 0.4, 12), 0.01, seed * 7);
            const RenderScene scene = makeScene(parts, seed);
            const DetectionResult result = detector.detect(renderer.render(scene, seed));
            QVERIFY2(result.ok(), qPrintable(result.message));
            const std::vector<PartObservation> seen = locateParts(mapping, result.detections, params);
            QCOMPARE(seen.size(), parts.size());
            for (const GeneratedPart &g : parts) {
                const cv::Point2d expected(g.part.x - chain.boardCentre.x, g.part.y - chain.boardCentre.y);
                const PartObservation *best = nullptr;
                for (const PartObservation &o : seen)
                    if (o.classIndex == g.kind && (!best || cv::norm(o.position - expected) < cv::norm(best->position - expected)))
                        best = &o;
                QVERIFY(best);
                const double error = cv::norm(best->position - expected);
                worstPosition = std::max(worstPosition, error);
                sumPosition2 += error * error;
                ++located;
                if (g.part.shape == PartShape::Rectangle)
                    worstAngle = std::max(worstAngle, axisDifference(best->angle, g.part.angle));
                const Eigen::Vector3d robot = beltToRobot(registration.calibration.robotFromBelt, best->position, best->height);
                const Eigen::Vector3d robotExpected = robotTruth * Eigen::Vector3d(g.part.x, g.part.y, g.part.height);
                worstRobot = std::max(worstRobot, (robot - robotExpected).norm());
            }
        }
        qInfo("%dx%d: %d parts, belt position RMS %.3f mm, max %.3f mm; angle max %.2f deg; robot frame max %.3f mm",
              width, height, located, 1e3 * std::sqrt(sumPosition2 / located), 1e3 * worstPosition, worstAngle / kDegree,
              1e3 * worstRobot);
        QVERIFY2(worstPosition < 1e-3, qPrintable(QString::number(worstPosition * 1e3)));
        QVERIFY2(worstAngle < 2 * kDegree, qPrintable(QString::number(worstAngle / kDegree)));
        QVERIFY2(worstRobot < 1e-3, qPrintable(QString::number(worstRobot * 1e3)));
    }

    void touchingPartsOfOneColour_areNotLocatedAsOne()
    {
        // Two parts of one colour touching make one blob, whose centroid lies between them: a pick there
        // lands on neither (the soak's "picks at no part"). With the class's nominal size the blob is
        // left out and counted; a single part of the class is still located.
        const CameraModel cam = CameraModel::rigDefault({640, 480});
        const SceneRenderer renderer(cam);
        const VirtualCalibration chain = calibrateVirtualRig(renderer, 31);
        QVERIFY2(chain.ok(), qPrintable(chain.error()));
        const BeltMapping mapping(chain.intrinsics.calibration, chain.plane.calibration, chain.motion.calibration);
        DetectorParams params = defaultDetectorParams();
        params.roi = beltRoiPixels(cam, 0.44, 4);
        const PartKind kind = referencePartKinds().front(); // red block 44 x 22 mm
        const double cx = chain.boardCentre.x, cy = chain.boardCentre.y;
        std::vector<GeneratedPart> parts;
        auto add = [&](double x, double y, double angle) {
            GeneratedPart g;
            g.kind = 0;
            g.part.colour = kind.colour;
            g.part.length = kind.length;
            g.part.width = kind.width;
            g.part.height = kind.height;
            g.part.x = cx + x;
            g.part.y = cy + y;
            g.part.angle = angle;
            parts.push_back(g);
        };
        add(-0.12, -0.06, 0.0);                       // side by side, touching
        add(-0.12, -0.06 + kind.width, 0.0);
        add(0.03, 0.07, 0.3);                         // end to end, touching
        add(0.03 + kind.length * std::cos(0.3), 0.07 + kind.length * std::sin(0.3), 0.3);
        add(0.12, -0.05, 1.0);                        // alone
        const DetectionResult result = FastDetector(params).detect(renderer.render(makeScene(parts, 3), 3));
        QVERIFY2(result.ok(), qPrintable(result.message));
        int red = 0;
        for (const Detection &d : result.detections)
            red += d.classIndex == 0 ? 1 : 0;
        QCOMPARE(red, 3); // two merged pairs and the single part

        std::size_t oversize = 0;
        const auto unchecked = locateParts(mapping, result.detections, params, &oversize);
        QCOMPARE(std::count_if(unchecked.begin(), unchecked.end(), [](const PartObservation &o) { return o.classIndex == 0; }), 3);
        QCOMPARE(oversize, std::size_t(0)); // without a nominal size nothing is checked

        params.classes[0].partLength = kind.length;
        params.classes[0].partWidth = kind.width;
        QVERIFY(validateParams(params).isEmpty());
        const auto checked = locateParts(mapping, result.detections, params, &oversize);
        std::vector<PartObservation> reds;
        std::copy_if(checked.begin(), checked.end(), std::back_inserter(reds), [](const PartObservation &o) { return o.classIndex == 0; });
        QCOMPARE(reds.size(), std::size_t(1));
        QCOMPARE(oversize, std::size_t(2));
        QVERIFY(cv::norm(reds.front().position - cv::Point2d(0.12, -0.05)) < 1e-3);
    }
};

QTEST_GUILESS_MAIN(TestLocalisation)
#include "test_localisation.moc"
