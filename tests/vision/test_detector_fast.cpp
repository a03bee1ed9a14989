// The fast detector gives the paper pipeline's answers: the same parts, contours, centroids, areas and
// angles on many rendered scenes (resolutions, part counts, ROIs, lighting, blur, noise, kernels); and its
// colour table classifies every one of the 2²⁴ BGR colours exactly as cvtColor + inRange do.
#include "vision_test_support.h"

#include "core/vision/detector_fast.h"
#include "core/vision/detector_paper.h"

#include <opencv2/imgproc.hpp>

#include <QTest>

#include <random>

using namespace deltapick::vision;
using namespace deltapick::vision::testing;

namespace {

struct Comparison
{
    bool sameParts = true;
    double maxCentroid = 0, maxAngle = 0, maxArea = 0;
    QString why;
};

Comparison compare(const DetectionResult &paper, const DetectionResult &fast)
{
    Comparison c;
    if (paper.status != fast.status || paper.detections.size() != fast.detections.size()) {
        c.sameParts = false;
        c.why = QStringLiteral("paper %1 parts (%2), fast %3 parts (%4)")
                    .arg(paper.detections.size()).arg(QLatin1String(frameStatusName(paper.status)))
                    .arg(fast.detections.size()).arg(QLatin1String(frameStatusName(fast.status)));
        return c;
    }
    for (std::size_t i = 0; i < paper.detections.size(); ++i) {
        const Detection &a = paper.detections[i], &b = fast.detections[i];
        if (a.classIndex != b.classIndex || a.boundingBox != b.boundingBox || a.contour != b.contour) {
            c.sameParts = false;
            c.why = QStringLiteral("detection %1 differs (class %2/%3)").arg(i).arg(a.classIndex).arg(b.classIndex);
        }
        c.maxCentroid = std::max(c.maxCentroid, cv::norm(a.centroid - b.centroid));
        c.maxAngle = std::max(c.maxAngle, axisDifference(a.angle, b.angle));
        c.maxArea = std::max(c.maxArea, std::abs(a.area - b.area));
    }
    return c;
}

} // namespace

class TestDetectorFast : public QObject
{
    Q_OBJECT

private slots:
    void lut_classifiesAllColoursExactlyAsInRange()
    {
        const DetectorParams params = defaultDetectorParams();
        ColourLut lut;
        lut.build(params.classes);
        QVERIFY(lut.mixedBinFraction() < 0.25);
        // Every 24-bit colour, one B value at a time: the paper's masks against the table.
        cv::Mat slab(256, 256, CV_8UC3), hsv, mask, wrap;
        long mismatches = 0;
        for (int b = 0; b < 256; ++b) {
            for (int g = 0; g < 256; ++g)
                for (int r = 0; r < 256; ++r)
                    slab.at<cv::Vec3b>(g, r) = cv::Vec3b(uchar(b), uchar(g), uchar(r));
            cv::cvtColor(slab, hsv, cv::COLOR_BGR2HSV);
            cv::Mat expected(256, 256, CV_8U, cv::Scalar(0));
            for (std::size_t c = 0; c < params.classes.size(); ++c) {
                const HsvRange &h = params.classes[c].range;
                if (h.wraps()) {
                    cv::inRange(hsv, cv::Scalar(h.hueMin, h.satMin, h.valMin), cv::Scalar(179, h.satMax, h.valMax), mask);
                    cv::inRange(hsv, cv::Scalar(0, h.satMin, h.valMin), cv::Scalar(h.hueMax, h.satMax, h.valMax), wrap);
                    mask |= wrap;
                } else {
                    cv::inRange(hsv, cv::Scalar(h.hueMin, h.satMin, h.valMin), cv::Scalar(h.hueMax, h.satMax, h.valMax), mask);
                }
                expected.setTo(cv::Scalar(double(c + 1)), mask);
            }
            for (int g = 0; g < 256; ++g)
                for (int r = 0; r < 256; ++r)
                    mismatches += lut.label(uchar(b), uchar(g), uchar(r)) != expected.at<uchar>(g, r) ? 1 : 0;
        }
        QCOMPARE(mismatches, 0L);
    }

    void sameAnswersAsPaper_onManyRenderedScenes_data()
    {
        QTest::addColumn<int>("width");
        QTest::addColumn<int>("height");
        QTest::addColumn<int>("parts");
        QTest::addColumn<bool>("beltRoi");
        QTest::addColumn<bool>("blur");
        QTest::addColumn<int>("kernelShape");
        QTest::newRow("640x480 1 part") << 640 << 480 << 1 << false << false << 0;
        QTest::newRow("640x480 10 parts roi") << 640 << 480 << 10 << true << false << 0;
        QTest::newRow("640x480 50 parts roi") << 640 << 480 << 50 << true << false << 0;
        QTest::newRow("1280x720 10 parts") << 1280 << 720 << 10 << false << false << 0;
        QTest::newRow("1280x720 10 parts roi blur") << 1280 << 720 << 10 << true << true << 0;
        QTest::newRow("1280x720 50 parts roi") << 1280 << 720 << 50 << true << false << 0;
        QTest::newRow("1280x720 30 parts ellipse") << 1280 << 720 << 30 << true << false << 1;
    }
    void sameAnswersAsPaper_onManyRenderedScenes()
    {
        QFETCH(int, width);
        QFETCH(int, height);
        QFETCH(int, parts);
        QFETCH(bool, beltRoi);
        QFETCH(bool, blur);
        QFETCH(int, kernelShape);
        const CameraModel cam = CameraModel::rigDefault({width, height});
        const SceneRenderer renderer(cam);
        DetectorParams params = defaultDetectorParams();
        if (beltRoi)
            params.roi = beltRoiPixels(cam, 0.4, 4);
        params.kernelShape = kernelShape == 0 ? KernelShape::Rect : KernelShape::Ellipse;
        PaperDetector paper(params);
        FastDetector fast(params);
        int total = 0;
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            // Parts may hang over the view and ROI edges: those must be dropped by both alike.
            const cv::Rect2d area = visibleBeltArea(cam, 0.44, -20);
            const auto generated = generateParts(referencePartKinds(), parts, area, 0.006, seed * 31 + std::uint64_t(width));
            RenderScene scene = makeScene(generated, seed);
            scene.motionBlur = blur;
            scene.beltVelocity = 0.3;
            scene.exposure = 0.01;
            scene.noiseSigma = 1.0 + double(seed);
            const cv::Mat image = renderer.render(scene, seed);
            const DetectionResult a = paper.detect(image), b = fast.detect(image);
            QVERIFY2(a.ok(), qPrintable(a.message));
            const Comparison c = compare(a, b);
            QVERIFY2(c.sameParts, qPrintable(QStringLiteral("seed %1: %2").arg(seed).arg(c.why)));
            QVERIFY(c.maxCentroid < 0.5);
            QVERIFY(c.maxAngle < 1.0 * kDegree);
            QCOMPARE(c.maxCentroid, 0.0); // identical contours give identical numbers
            total += int(a.detections.size());
        }
        QVERIFY(total >= 4 * parts / 2);
    }

    void sameAnswersAsPaper_onColourNoiseAndPartsAtTheFrameBorder()
    {
        const CameraModel cam = CameraModel::rigDefault({640, 480});
        const SceneRenderer renderer(cam);
        std::mt19937_64 rng(77);
        std::uniform_int_distribution<int> px(0, 639), py(0, 479), colour(0, 255), size(1, 14);
        DetectorParams params = defaultDetectorParams();
        params.minArea = 5;
        params.maxAspect = 20;
        for (int trial = 0; trial < 6; ++trial) {
            cv::Mat image = renderer.render(RenderScene{}, std::uint64_t(trial));
            // Random coloured blobs and lines, some over the image border, some touching each other.
            for (int i = 0; i < 150; ++i) {
                const cv::Scalar c(colour(rng), colour(rng), colour(rng));
                const cv::Point p(px(rng), py(rng));
                if (i % 3 == 0)
                    cv::circle(image, p, size(rng), c, cv::FILLED);
                else if (i % 3 == 1)
                    cv::rectangle(image, cv::Rect(p.x, p.y, 3 * size(rng), size(rng)), c, cv::FILLED);
                else
                    cv::line(image, p, cv::Point(px(rng), py(rng)), c, 1 + i % 3);
            }
            params.roi = trial % 2 == 0 ? cv::Rect() : cv::Rect(40 + trial, 30, 500, 400);
            PaperDetector paper(params);
            FastDetector fast(params);
            const Comparison c = compare(paper.detect(image), fast.detect(image));
            QVERIFY2(c.sameParts, qPrintable(QStringLiteral("trial %1: %2").arg(trial).arg(c.why)));
        }
    }

    void liveTuning_rebuildsTheTable()
    {
        const SceneRenderer renderer(CameraModel::rigDefault({640, 480}));
        RenderScene scene;
        ScenePart p;
        p.colour = cv::Scalar(60, 180, 50);
        scene.parts.push_back(p);
        const cv::Mat image = renderer.render(scene, 1);
        FastDetector fast;
        QCOMPARE(int(fast.detect(image).detections.size()), 1);
        DetectorParams p2 = defaultDetectorParams();
        p2.classes[1].range.hueMin = 66; // green part (H ≈ 62) no longer matches
        QVERIFY(fast.setParams(p2).isEmpty());
        QCOMPARE(int(fast.detect(image).detections.size()), 0);
        p2.classes[1].range.hueMin = 40;
        QVERIFY(fast.setParams(p2).isEmpty());
        QCOMPARE(int(fast.detect(image).detections.size()), 1);
    }
};

QTEST_GUILESS_MAIN(TestDetectorFast)
#include "test_detector_fast.moc"
