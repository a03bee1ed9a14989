// The paper's pipeline (the reference): parts found at their projected positions with the right class,
// area and angle; ROI, area and aspect filters; hue ranges through red; parameter validation.
#include "vision_test_support.h"

#include "core/vision/detector_paper.h"

#include <opencv2/imgproc.hpp>

#include <QTest>

using namespace deltapick::vision;
using namespace deltapick::vision::testing;

namespace {

ScenePart part(int kind, double x, double y, double angle)
{
    const PartKind k = referencePartKinds()[std::size_t(kind)];
    ScenePart p;
    p.colour = k.colour;
    p.shape = k.shape;
    p.length = k.length;
    p.width = k.width;
    p.height = k.height;
    p.x = x;
    p.y = y;
    p.angle = angle;
    return p;
}

} // namespace

class TestDetectorPaper : public QObject
{
    Q_OBJECT

private slots:
    void eachClass_isFoundAtItsProjectedCentre_withItsAngle_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<double>("angle");
        QTest::newRow("red block, hue wraps through 0") << 0 << 0.10 << 0.05 << 0.4;
        QTest::newRow("green block") << 1 << -0.2 << -0.1 << -1.1;
        QTest::newRow("blue disc") << 2 << 0.0 << 0.0 << 0.0;
        QTest::newRow("yellow bar") << 3 << 0.3 << 0.15 << 1.5;
    }
    void eachClass_isFoundAtItsProjectedCentre_withItsAngle()
    {
        QFETCH(int, kind);
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, angle);
        const SceneRenderer renderer(CameraModel::rigDefault({1280, 720}));
        RenderScene scene;
        scene.parts.push_back(part(kind, x, y, angle));
        PaperDetector detector;
        const DetectionResult r = detector.detect(renderer.render(scene, 11));
        QVERIFY2(r.ok(), qPrintable(r.message));
        QCOMPARE(int(r.detections.size()), 1);
        const Detection &d = r.detections[0];
        QCOMPARE(d.classIndex, kind);
        const cv::Point2d truth = renderer.partCentrePixel(scene.parts[0]);
        QVERIFY2(cv::norm(d.centroid - truth) < 0.5, qPrintable(QString::number(cv::norm(d.centroid - truth))));
        // The top face's image area, from its projected outline.
        std::vector<cv::Point2f> outline;
        for (const cv::Point2d &p : renderer.camera().project(SceneRenderer::topFaceOutline(scene.parts[0])))
            outline.emplace_back(p);
        const double area = cv::contourArea(outline);
        QVERIFY2(std::abs(d.area - area) < 0.08 * area, qPrintable(QStringLiteral("%1 vs %2").arg(d.area).arg(area)));
        if (scene.parts[0].shape == PartShape::Rectangle) {
            // Image angle of the part's long axis: project two points on it.
            const double c = std::cos(angle), s = std::sin(angle), h = scene.parts[0].height;
            const cv::Point2d a = renderer.camera().project(cv::Point3d(x - 0.02 * c, y - 0.02 * s, h));
            const cv::Point2d b = renderer.camera().project(cv::Point3d(x + 0.02 * c, y + 0.02 * s, h));
            const double expected = std::atan2(b.y - a.y, b.x - a.x);
            QVERIFY2(axisDifference(d.angle, expected) < 1.5 * kDegree,
                     qPrintable(QStringLiteral("%1 vs %2 deg").arg(d.angle / kDegree).arg(expected / kDegree)));
            QVERIFY(d.aspect() > 1.3);
        } else {
            QVERIFY(d.aspect() < 1.15);
        }
        QVERIFY(d.boundingBox.contains(cv::Point(int(truth.x), int(truth.y))));
        QVERIFY(d.contour.size() >= 4);
    }

    void crowdedScene_findsEveryPartOnce()
    {
        const CameraModel cam = CameraModel::rigDefault({1280, 720});
        const SceneRenderer renderer(cam);
        const auto parts = generateParts(referencePartKinds(), 20, visibleBeltArea(cam, 0.4, 8), 0.01, 5);
        const RenderScene scene = makeScene(parts, 5);
        PaperDetector detector;
        const DetectionResult r = detector.detect(renderer.render(scene, 5));
        QVERIFY(r.ok());
        QCOMPARE(r.detections.size(), parts.size());
        for (const GeneratedPart &g : parts) {
            const cv::Point2d truth = renderer.partCentrePixel(g.part);
            int matches = 0;
            for (const Detection &d : r.detections)
                matches += (d.classIndex == g.kind && cv::norm(d.centroid - truth) < 0.6) ? 1 : 0;
            QCOMPARE(matches, 1);
        }
    }

    void roi_ignoresPartsOutsideAndPartsCutByItsBorder()
    {
        const SceneRenderer renderer(CameraModel::rigDefault({640, 480}));
        RenderScene scene;
        scene.parts = {part(0, -0.25, 0.0, 0.0), part(1, 0.0, 0.0, 0.3), part(3, 0.25, 0.0, 0.0)};
        const cv::Mat image = renderer.render(scene, 2);
        DetectorParams params = defaultDetectorParams();
        const cv::Point2d middle = renderer.partCentrePixel(scene.parts[1]);
        const cv::Point2d right = renderer.partCentrePixel(scene.parts[2]);
        // ROI from just left of the middle part to the centre of the right one.
        params.roi = cv::Rect(int(middle.x) - 60, 0, int(right.x) - int(middle.x) + 60, image.rows);
        PaperDetector detector(params);
        const DetectionResult r = detector.detect(image);
        QVERIFY(r.ok());
        QCOMPARE(int(r.detections.size()), 1);
        QCOMPARE(r.detections[0].classIndex, 1);
    }

    void areaAndAspectLimits_rejectSpecksAndSlivers()
    {
        const SceneRenderer renderer(CameraModel::rigDefault({640, 480}));
        RenderScene scene;
        scene.parts.push_back(part(1, 0.0, 0.0, 0.0));
        cv::Mat image = renderer.render(scene, 3);
        cv::circle(image, cv::Point(100, 240), 4, cv::Scalar(60, 180, 50), cv::FILLED);      // speck: ~50 px²
        cv::rectangle(image, cv::Rect(400, 100, 120, 6), cv::Scalar(60, 180, 50), cv::FILLED); // sliver: aspect 20
        PaperDetector detector;
        const DetectionResult r = detector.detect(image);
        QVERIFY(r.ok());
        QCOMPARE(int(r.detections.size()), 1);
        DetectorParams loose = defaultDetectorParams();
        loose.minArea = 10;
        loose.maxAspect = 30;
        PaperDetector looseDetector(loose);
        QCOMPARE(int(looseDetector.detect(image).detections.size()), 3);
    }

    void morphology_removesNoiseAndFillsGlints()
    {
        const SceneRenderer renderer(CameraModel::rigDefault({640, 480}));
        RenderScene scene;
        scene.parts.push_back(part(0, 0.0, 0.0, 0.0));
        scene.noiseSigma = 2.0;
        cv::Mat image = renderer.render(scene, 4);
        const cv::Point2d c = renderer.partCentrePixel(scene.parts[0]);
        cv::circle(image, cv::Point(int(c.x), int(c.y)), 1, cv::Scalar(230, 230, 230), cv::FILLED); // a glint
        cv::RNG rng(4);
        for (int i = 0; i < 300; ++i) // isolated red pixels on the belt
            image.at<cv::Vec3b>(rng.uniform(0, image.rows), rng.uniform(0, image.cols)) = cv::Vec3b(40, 40, 210);
        PaperDetector detector;
        DetectorParams tight = defaultDetectorParams();
        tight.minArea = 1;
        detector.setParams(tight);
        const DetectionResult r = detector.detect(image);
        QCOMPARE(int(r.detections.size()), 1);
        QVERIFY(cv::norm(r.detections[0].centroid - c) < 0.5);
    }

    void invalidParameters_areRefusedWithTheFieldNamed()
    {
        DetectorParams p = defaultDetectorParams();
        p.classes[1].range.hueMin = 5; // green 5..75 now overlaps red 170..10
        QStringList errors = validateParams(p);
        QVERIFY(!errors.isEmpty());
        QVERIFY(errors.join(QLatin1Char(' ')).contains(QStringLiteral("overlaps")));
        p = defaultDetectorParams();
        p.openSize = 4;
        p.minArea = 600;
        p.maxArea = 500;
        errors = validateParams(p);
        QCOMPARE(errors.size(), 2);
        QVERIFY(errors[0].contains(QStringLiteral("openSize = 4")));
        QVERIFY(errors[1].contains(QStringLiteral("minArea = 600")));
        PaperDetector detector;
        QVERIFY(!detector.setParams(p).isEmpty());
        QCOMPARE(detector.params().openSize, 3); // the old parameters stay in force
        PaperDetector broken(p);
        const DetectionResult r = broken.detect(cv::Mat(100, 100, CV_8UC3, cv::Scalar(50, 50, 50)));
        QCOMPARE(r.status, FrameStatus::BadParameters);
        QVERIFY(r.message.contains(QStringLiteral("openSize")));
    }
};

QTEST_GUILESS_MAIN(TestDetectorPaper)
#include "test_detector_paper.moc"
