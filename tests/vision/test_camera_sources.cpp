// The non-rendered sources behind the camera interface: a folder of images (name order, looping, a
// corrupt image skipped with an error), a video file (frames, end of stream, looping), and devices that
// are not there.
#include "core/vision/image_folder_camera.h"
#include "core/vision/opencv_camera.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace deltapick::vision;

namespace {

cv::Mat numbered(int n)
{
    return cv::Mat(60, 80, CV_8UC3, cv::Scalar(n * 10, 100, 200 - n * 10));
}

} // namespace

class TestCameraSources : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void imageFolder_replaysInNameOrder_loops_andSkipsCorruptImages()
    {
        QTemporaryDir dir;
        for (int i : {2, 0, 1})
            QVERIFY(cv::imwrite(dir.filePath(QStringLiteral("frame_%1.png").arg(i)).toStdString(), numbered(i)));
        QFile bad(dir.filePath(QStringLiteral("frame_3.png")));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("this is not a PNG");
        bad.close();
        QFile text(dir.filePath(QStringLiteral("notes.txt")));
        QVERIFY(text.open(QIODevice::WriteOnly));
        text.close();

        ImageFolderCamera camera({dir.path(), 10.0, true});
        QVERIFY2(camera.open(), qPrintable(camera.errorString()));
        QCOMPARE(camera.files().size(), 4);
        for (int i = 0; i < 3; ++i) {
            Frame f;
            QCOMPARE(camera.grab(f), GrabStatus::Ok);
            QCOMPARE(int(f.bgr.at<cv::Vec3b>(0, 0)[0]), i * 10);
            QVERIFY(f.timestamp > 0);
        }
        Frame f;
        QCOMPARE(camera.grab(f), GrabStatus::BadFrame);
        QVERIFY(camera.errorString().contains(QStringLiteral("frame_3.png")));
        QCOMPARE(camera.grab(f), GrabStatus::Ok); // looped to the first image
        QCOMPARE(int(f.bgr.at<cv::Vec3b>(0, 0)[0]), 0);

        ImageFolderCamera once({dir.path(), 10.0, false});
        QVERIFY(once.open());
        for (int i = 0; i < 4; ++i)
            (void)once.grab(f);
        QCOMPARE(once.grab(f), GrabStatus::EndOfStream);
    }

    void imageFolder_missingOrEmpty_isAClearError()
    {
        ImageFolderCamera missing({QStringLiteral("/nonexistent/frames"), 10.0, true});
        QVERIFY(!missing.open());
        QVERIFY(missing.errorString().contains(QStringLiteral("does not exist")));
        QTemporaryDir dir;
        ImageFolderCamera empty({dir.path(), 10.0, true});
        QVERIFY(!empty.open());
        QVERIFY(empty.errorString().contains(QStringLiteral("no PNG")));
    }

    void videoFile_deliversItsFrames_thenEndOfStream_orLoops()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("belt.avi"));
        {
            cv::VideoWriter writer(path.toStdString(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25.0, cv::Size(80, 60));
            if (!writer.isOpened())
                QSKIP("this OpenCV build cannot write MJPEG AVI files");
            for (int i = 0; i < 5; ++i)
                writer.write(numbered(i));
        }
        OpenCvCameraSettings s;
        s.kind = OpenCvCameraSettings::Kind::File;
        s.location = path;
        s.fps = 0;
        OpenCvCamera camera(s);
        QVERIFY2(camera.open(), qPrintable(camera.errorString()));
        QVERIFY(std::abs(camera.frameRate() - 25.0) < 0.01);
        QVERIFY(!camera.isDevicePaced());
        Frame f;
        for (int i = 0; i < 5; ++i) {
            QCOMPARE(camera.grab(f), GrabStatus::Ok);
            QCOMPARE(f.bgr.type(), CV_8UC3);
            QCOMPARE(f.bgr.size(), cv::Size(80, 60));
            QVERIFY(std::abs(int(f.bgr.at<cv::Vec3b>(30, 40)[0]) - i * 10) < 8); // MJPEG is lossy
        }
        QCOMPARE(camera.grab(f), GrabStatus::EndOfStream);
        s.loop = true;
        OpenCvCamera looping(s);
        QVERIFY(looping.open());
        for (int i = 0; i < 12; ++i)
            QCOMPARE(looping.grab(f), GrabStatus::Ok);
    }

    void absentDevice_byIndexOrPath_isAClearError()
    {
        OpenCvCameraSettings byIndex;
        byIndex.deviceIndex = 63;
        OpenCvCamera a(byIndex);
        QVERIFY(!a.open());
        QVERIFY2(a.errorString().contains(QStringLiteral("/dev/video63")), qPrintable(a.errorString()));
        OpenCvCameraSettings byPath;
        byPath.location = QStringLiteral("/dev/v4l/by-id/usb-DeltaPick_Test_Camera-video-index0");
        OpenCvCamera b(byPath);
        QVERIFY(!b.open());
        QVERIFY(b.errorString().contains(QStringLiteral("does not exist")));
        QVERIFY(!b.isOpen());
    }
};

QTEST_GUILESS_MAIN(TestCameraSources)
#include "test_camera_sources.moc"
