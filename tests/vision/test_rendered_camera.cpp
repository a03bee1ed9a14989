// The virtual rig's camera: deterministic for a seed, parts where the camera model puts them, lens
// distortion, sensor noise, lighting and motion blur as configured, and fault injection for the capture path.
#include "vision_test_support.h"

#include "core/vision/calibration/chessboard.h"
#include "core/vision/rendered_camera.h"

#include <opencv2/imgproc.hpp>

#include <QTest>

using namespace deltapick::vision;
using namespace deltapick::vision::testing;

namespace {

RenderScene onePart(double x, double y, double angle)
{
    RenderScene s;
    ScenePart p;
    p.x = x;
    p.y = y;
    p.angle = angle;
    p.length = 0.06;
    p.width = 0.03;
    s.parts.push_back(p);
    return s;
}

} // namespace

class TestRenderedCamera : public QObject
{
    Q_OBJECT

private slots:
    void sameSeed_givesIdenticalImage_otherSeedOnlyNoise()
    {
        const SceneRenderer renderer(CameraModel::rigDefault({640, 480}));
        const RenderScene scene = onePart(0.05, -0.02, 0.3);
        const cv::Mat a = renderer.render(scene, 7), b = renderer.render(scene, 7), c = renderer.render(scene, 8);
        QCOMPARE(a.type(), CV_8UC3);
        QCOMPARE(a.size(), cv::Size(640, 480));
        QCOMPARE(cv::norm(a, b, cv::NORM_INF), 0.0);
        QVERIFY(cv::norm(a, c, cv::NORM_INF) > 0.0);
        cv::Mat diff;
        cv::absdiff(a, c, diff);
        const cv::Scalar mean = cv::mean(diff);
        // Two independent N(0, 2) noises differ by about 2·√2·√(2/π) ≈ 2.3 grey levels on average.
        QVERIFY2(mean[1] > 1.0 && mean[1] < 4.0, qPrintable(QString::number(mean[1])));
    }

    void part_appearsWhereTheCameraProjectsIt()
    {
        const SceneRenderer renderer(CameraModel::rigDefault({1280, 720}));
        RenderScene scene = onePart(0.12, 0.08, 0.0);
        scene.noiseSigma = 0.0;
        scene.lighting.vignetting = 0.0;
        scene.lighting.gradient = 0.0;
        const cv::Mat image = renderer.render(scene, 1);
        const cv::Point2d c = renderer.partCentrePixel(scene.parts[0]);
        const cv::Vec3b centre = image.at<cv::Vec3b>(int(std::lround(c.y)), int(std::lround(c.x)));
        QVERIFY(std::abs(centre[2] - 210) <= 3 && std::abs(centre[0] - 40) <= 3);
        // 30 mm beside the part is belt.
        const cv::Point2d beside = renderer.camera().project(cv::Point3d(0.12, 0.08 + 0.035, 0.0));
        const cv::Vec3b belt = image.at<cv::Vec3b>(int(std::lround(beside.y)), int(std::lround(beside.x)));
        QVERIFY(std::abs(int(belt[2]) - 75) < 25 && std::abs(int(belt[0]) - 70) < 25);
    }

    void lensDistortion_bendsStraightBeltLines()
    {
        const CameraModel cam = CameraModel::rigDefault({1280, 720});
        // A straight line on the belt near the image edge projects to a curve with barrel distortion.
        const cv::Point2d a = cam.project(cv::Point3d(-0.4, 0.2, 0)), b = cam.project(cv::Point3d(0.4, 0.2, 0));
        const cv::Point2d mid = cam.project(cv::Point3d(0.0, 0.2, 0));
        const double sagitta = std::abs(mid.y - 0.5 * (a.y + b.y));
        QVERIFY2(sagitta > 2.0, qPrintable(QString::number(sagitta)));
        CameraModel pinhole = cam;
        pinhole.distortion = {0, 0, 0, 0, 0};
        const double straight = std::abs(pinhole.project(cv::Point3d(0.0, 0.2, 0)).y
                                         - 0.5 * (pinhole.project(cv::Point3d(-0.4, 0.2, 0)).y
                                                  + pinhole.project(cv::Point3d(0.4, 0.2, 0)).y));
        QVERIFY(straight < 0.5);
        // pixelToPlane inverts project().
        const cv::Point3d back = cam.pixelToPlane(cam.project(cv::Point3d(0.31, -0.17, 0.02)), 0.02);
        QVERIFY(std::hypot(back.x - 0.31, back.y + 0.17) < 1e-7);
    }

    void lighting_gainAndOffsetScaleTheImage()
    {
        const SceneRenderer renderer(CameraModel::rigDefault({640, 480}));
        RenderScene dim = onePart(0, 0, 0), bright = dim;
        dim.lighting.gain = 0.6;
        bright.lighting.gain = 1.2;
        bright.lighting.offset = 10;
        QVERIFY(cv::mean(renderer.render(bright, 3))[1] > 1.8 * cv::mean(renderer.render(dim, 3))[1]);
    }

    void motionBlur_smearsAlongTheBelt()
    {
        const SceneRenderer renderer(CameraModel::rigDefault({640, 480}));
        RenderScene sharp = onePart(0, 0, 0);
        sharp.noiseSigma = 0;
        RenderScene blurred = sharp;
        blurred.motionBlur = true;
        blurred.beltVelocity = 0.5;
        blurred.exposure = 0.02; // 10 mm of travel ≈ 7 px
        auto edgeWidth = [&](const cv::Mat &img) {
            // Count pixels along the row through the part centre that are neither part nor belt red.
            const cv::Point2d c = renderer.partCentrePixel(sharp.parts[0]);
            const int row = int(std::lround(c.y));
            int mixed = 0;
            for (int x = 0; x < img.cols; ++x) {
                const int red = img.at<cv::Vec3b>(row, x)[2];
                mixed += red > 100 && red < 180 ? 1 : 0;
            }
            return mixed;
        };
        const int sharpEdges = edgeWidth(renderer.render(sharp, 1));
        const int blurEdges = edgeWidth(renderer.render(blurred, 1));
        QVERIFY2(blurEdges >= sharpEdges + 6, qPrintable(QStringLiteral("%1 vs %2").arg(blurEdges).arg(sharpEdges)));
    }

    void chessboard_isFoundWhereItWasPlaced()
    {
        const SceneRenderer renderer(CameraModel::rigDefault({1280, 720}));
        const ChessboardSpec spec{{9, 6}, 0.035};
        const ChessboardTarget board = boardOnBelt(spec, 0.0, 0.0, 5 * kDegree);
        const cv::Mat image = renderer.render(RenderScene{}, 4, board);
        const CornerDetection d = findChessboard(image, spec);
        QVERIFY2(d.found, qPrintable(d.error));
        std::vector<cv::Point3d> truth;
        for (const cv::Point3f &p : spec.objectPoints())
            truth.push_back(board.toBelt(cv::Point3d(p.x, p.y, p.z)));
        const std::vector<cv::Point2d> expected = renderer.camera().project(truth);
        // Whatever corner OpenCV starts from, every true corner has a detected corner within 0.3 px.
        double worst = 0, sum2 = 0;
        for (const cv::Point2d &e : expected) {
            double nearest = 1e9;
            for (const cv::Point2f &c : d.corners)
                nearest = std::min(nearest, cv::norm(cv::Point2d(c) - e));
            worst = std::max(worst, nearest);
            sum2 += nearest * nearest;
        }
        const double rms = std::sqrt(sum2 / double(expected.size()));
        // Anti-aliased polygon edges and sensor noise leave corners a fraction of a pixel off, as on a real board.
        QVERIFY2(rms < 0.25 && worst < 0.6, qPrintable(QStringLiteral("RMS %1, worst %2").arg(rms).arg(worst)));
        qInfo("rendered board corners vs projected truth: RMS %.3f px, worst %.3f px", rms, worst);
    }

    void renderedCamera_stampsFrames_andInjectsFaults()
    {
        RenderedCameraSettings settings;
        settings.camera = CameraModel::rigDefault({320, 240});
        settings.simulatedTime = true;
        settings.fps = 50;
        RenderedCamera camera(settings, [](double t) {
            RenderScene s;
            s.conveyorPosition = 1000.0 * t;
            return s;
        });
        QVERIFY(camera.open());
        Frame f1, f2;
        QCOMPARE(camera.grab(f1), GrabStatus::Ok);
        QCOMPARE(camera.grab(f2), GrabStatus::Ok);
        QCOMPARE(f1.bgr.size(), cv::Size(320, 240));
        QVERIFY(std::abs((f2.timestamp - f1.timestamp) - 0.02) < 1e-9);
        QVERIFY(std::abs(f1.exposureMid - (f1.timestamp - 0.5 * settings.exposure)) < 1e-12);
        QVERIFY(std::abs(f2.conveyorPosition - 1000.0 * f2.exposureMid) < 1e-6);
        QVERIFY(f1.bgr.data != f2.bgr.data);

        camera.setFault(RenderedCamera::Fault::Frozen);
        Frame a, b;
        QCOMPARE(camera.grab(a), GrabStatus::Ok);
        QCOMPARE(camera.grab(b), GrabStatus::Ok);
        QCOMPARE(cv::norm(a.bgr, b.bgr, cv::NORM_INF), 0.0);

        camera.setFault(RenderedCamera::Fault::Unplugged);
        Frame c;
        QCOMPARE(camera.grab(c), GrabStatus::Disconnected);
        QVERIFY(!camera.isOpen());
        QVERIFY(!camera.open());
        QVERIFY(camera.errorString().contains(QStringLiteral("unplugged")));
        camera.setFault(RenderedCamera::Fault::None);
        QVERIFY(camera.open());
        QCOMPARE(camera.grab(c), GrabStatus::Ok);
    }

    void generator_placesPartsWithoutOverlapInsideTheView()
    {
        const CameraModel cam = CameraModel::rigDefault({640, 480});
        const cv::Rect2d area = visibleBeltArea(cam, 0.4, 10);
        QVERIFY(area.width > 0.6 && area.height > 0.3);
        const auto parts = generateParts(referencePartKinds(), 50, area, 0.008, 99);
        QCOMPARE(int(parts.size()), 50);
        for (std::size_t i = 0; i < parts.size(); ++i) {
            QVERIFY(area.contains(cv::Point2d(parts[i].part.x, parts[i].part.y)));
            for (std::size_t j = 0; j < i; ++j)
                QVERIFY(std::hypot(parts[i].part.x - parts[j].part.x, parts[i].part.y - parts[j].part.y) > 0.03);
        }
        const auto again = generateParts(referencePartKinds(), 50, area, 0.008, 99);
        QCOMPARE(again[17].part.x, parts[17].part.x);
    }
};

QTEST_GUILESS_MAIN(TestRenderedCamera)
#include "test_rendered_camera.moc"
