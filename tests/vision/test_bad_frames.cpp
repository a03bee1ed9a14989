// Frames a camera can deliver when something is wrong (empty, black, over-exposed, wrong pixel format,
// ROI outside the frame), an unplugged camera and a corrupt calibration file: each gives a clear error,
// nothing crashes, and detection works again on the next good frame.
#include "vision_test_support.h"

#include "core/vision/calibration/calibration_store.h"
#include "core/vision/capture_worker.h"
#include "core/vision/detector_fast.h"
#include "core/vision/detector_paper.h"
#include "core/vision/opencv_camera.h"
#include "core/vision/overlay.h"

#include <opencv2/imgproc.hpp>

#include <QFile>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace deltapick::vision;
using namespace deltapick::vision::testing;

Q_DECLARE_METATYPE(cv::Mat)

namespace {

cv::Mat goodFrame()
{
    static const cv::Mat frame = [] {
        const SceneRenderer renderer(CameraModel::rigDefault({640, 480}));
        RenderScene scene;
        ScenePart p;
        scene.parts.push_back(p);
        return renderer.render(scene, 1);
    }();
    return frame;
}

} // namespace

class TestBadFrames : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void badFrame_isReported_andTheNextGoodFrameIsDetected_data()
    {
        QTest::addColumn<cv::Mat>("frame");
        QTest::addColumn<int>("status");
        QTest::addColumn<QString>("words");
        QTest::newRow("empty") << cv::Mat() << int(FrameStatus::Empty) << QStringLiteral("empty frame");
        QTest::newRow("black") << cv::Mat(480, 640, CV_8UC3, cv::Scalar(3, 3, 3)) << int(FrameStatus::Black)
                               << QStringLiteral("black frame");
        QTest::newRow("over-exposed") << cv::Mat(480, 640, CV_8UC3, cv::Scalar(255, 255, 255))
                                      << int(FrameStatus::OverExposed) << QStringLiteral("over-exposed");
        cv::Mat mostlyWhite = goodFrame().clone();
        mostlyWhite(cv::Rect(0, 0, 640, 400)).setTo(cv::Scalar(252, 253, 255));
        QTest::newRow("mostly saturated") << mostlyWhite << int(FrameStatus::OverExposed) << QStringLiteral("saturated");
        cv::Mat deep;
        goodFrame().convertTo(deep, CV_16UC3, 256.0);
        QTest::newRow("16-bit") << deep << int(FrameStatus::WrongFormat) << QStringLiteral("CV_16UC3");
        cv::Mat grey;
        cv::cvtColor(goodFrame(), grey, cv::COLOR_BGR2GRAY);
        QTest::newRow("single channel") << grey << int(FrameStatus::WrongFormat) << QStringLiteral("CV_8UC1");
        cv::Mat bgra;
        cv::cvtColor(goodFrame(), bgra, cv::COLOR_BGR2BGRA);
        QTest::newRow("four channels") << bgra << int(FrameStatus::WrongFormat) << QStringLiteral("CV_8UC4");
        cv::Mat real;
        goodFrame().convertTo(real, CV_32FC3);
        QTest::newRow("float") << real << int(FrameStatus::WrongFormat) << QStringLiteral("8-bit BGR");
    }
    void badFrame_isReported_andTheNextGoodFrameIsDetected()
    {
        QFETCH(cv::Mat, frame);
        QFETCH(int, status);
        QFETCH(QString, words);
        PaperDetector paper;
        FastDetector fast;
        for (const DetectionResult &r : {paper.detect(frame), fast.detect(frame)}) {
            QCOMPARE(int(r.status), status);
            QVERIFY2(r.message.contains(words), qPrintable(r.message));
            QVERIFY(r.detections.empty());
        }
        QCOMPARE(paper.detect(goodFrame()).detections.size(), std::size_t(1));
        QCOMPARE(fast.detect(goodFrame()).detections.size(), std::size_t(1));
        // The overlay draws the banner on what can be drawn on and ignores the rest.
        cv::Mat canvas = frame.empty() ? cv::Mat() : frame.clone();
        drawStatusBanner(canvas, fast.detect(frame));
        drawOverlay(canvas, {}, fast.params());
    }

    void roiOutsideTheFrame_isReported()
    {
        DetectorParams p = defaultDetectorParams();
        p.roi = cv::Rect(2000, 2000, 100, 100);
        FastDetector fast(p);
        const DetectionResult r = fast.detect(goodFrame());
        QCOMPARE(r.status, FrameStatus::RoiOutside);
        QVERIFY(r.message.contains(QStringLiteral("re-teach")));
        PaperDetector paper(p);
        QCOMPARE(paper.detect(goodFrame()).status, FrameStatus::RoiOutside);
    }

    void subImageView_isDetectedLikeACopy()
    {
        const cv::Mat big = goodFrame();
        const cv::Mat view = big(cv::Rect(100, 50, 440, 380)); // not continuous
        FastDetector fast;
        PaperDetector paper;
        const DetectionResult a = fast.detect(view), b = paper.detect(view.clone());
        QCOMPARE(a.detections.size(), std::size_t(1));
        QCOMPARE(a.detections[0].centroid, b.detections[0].centroid);
    }

    void unpluggedCamera_givesAClearError_andCaptureKeepsRetrying()
    {
        OpenCvCameraSettings s;
        s.location = QStringLiteral("/dev/video-deltapick-test-absent");
        OpenCvCamera camera(s);
        QVERIFY(!camera.open());
        QVERIFY2(camera.errorString().contains(QStringLiteral("unplugged")), qPrintable(camera.errorString()));
        Frame f;
        QCOMPARE(camera.grab(f), GrabStatus::Disconnected);

        CaptureSettings settings;
        settings.retryInterval = 0.05;
        CaptureWorker worker(std::make_unique<OpenCvCamera>(s), settings);
        QSignalSpy spy(&worker, &CaptureWorker::stateChanged);
        worker.start();
        QTRY_COMPARE_WITH_TIMEOUT(worker.state(), CaptureWorker::State::Lost, 3000);
        QTest::qWait(200); // four retries
        QVERIFY(worker.isRunning());
        QCOMPARE(worker.state(), CaptureWorker::State::Lost);
        QVERIFY2(worker.stateMessage().contains(QStringLiteral("retrying")), qPrintable(worker.stateMessage()));
        // Opening once, then Lost for the whole outage: no flapping back to Opening before each retry
        // (the cell took every Opening for a recovery and logged it).
        QCOMPARE(spy.count(), 2);
        QCOMPARE(spy.at(0).at(0).value<CaptureWorker::State>(), CaptureWorker::State::Opening);
        QCOMPARE(spy.at(1).at(0).value<CaptureWorker::State>(), CaptureWorker::State::Lost);
        QCOMPARE(worker.frames().latestSequence(), std::uint64_t(0));
        worker.stop();
        QCOMPARE(worker.state(), CaptureWorker::State::Stopped);
    }

    void missingVideoFile_givesAClearError()
    {
        OpenCvCameraSettings s;
        s.kind = OpenCvCameraSettings::Kind::File;
        s.location = QStringLiteral("/nonexistent/belt.avi");
        OpenCvCamera camera(s);
        QVERIFY(!camera.open());
        QVERIFY(camera.errorString().contains(QStringLiteral("does not exist")));
    }

    void corruptCalibrationFile_givesAClearError_andDetectionStillRuns()
    {
        QTemporaryDir dir;
        CalibrationStore store(dir.path());
        QFile file(store.filePath(CalibrationStep::Intrinsics));
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("{\"format\": \"deltapick-calibration\", \"step\": \"intr");
        file.close();
        QString error;
        QVERIFY(!store.loadMapping(&error));
        QVERIFY2(error.contains(QStringLiteral("corrupt")), qPrintable(error));
        QStringList problems;
        QVERIFY(!store.readyForProduction(QStringLiteral("cam"), &problems));
        QVERIFY(problems.join(QLatin1Char(' ')).contains(QStringLiteral("corrupt")));
        FastDetector fast;
        QCOMPARE(fast.detect(goodFrame()).detections.size(), std::size_t(1));
    }
};

QTEST_GUILESS_MAIN(TestBadFrames)
#include "test_bad_frames.moc"
