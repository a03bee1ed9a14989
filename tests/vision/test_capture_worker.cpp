// The capture thread: frames stamped with sequence, times and the conveyor position latched at
// mid-exposure; a camera that disappears is reported lost and capture resumes when it returns; a frozen
// camera (identical frames, or no frames at all) is reported frozen; the end of a recording is reported.
#include "core/vision/capture_worker.h"
#include "core/vision/rendered_camera.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

#include <atomic>
#include <thread>

using namespace deltapick::vision;

namespace {

/// A camera whose behaviour the test scripts: frames with fresh noise, then a failure phase, etc.
class ScriptedCamera final : public CameraSource
{
public:
    enum class Mode { Frames, Unplugged, Silent, Ended };

    std::atomic<Mode> mode{Mode::Frames};
    std::atomic<int> opens{0};

    [[nodiscard]] bool open() override
    {
        if (mode.load() == Mode::Unplugged) {
            setError(QStringLiteral("scripted camera unplugged"));
            return false;
        }
        ++opens;
        m_open = true;
        return true;
    }
    void close() override { m_open = false; }
    [[nodiscard]] bool isOpen() const override { return m_open; }
    [[nodiscard]] GrabStatus grab(Frame &frame) override
    {
        switch (mode.load()) {
        case Mode::Unplugged:
            setError(QStringLiteral("scripted camera unplugged"));
            return GrabStatus::Disconnected;
        case Mode::Silent:
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            return GrabStatus::Timeout;
        case Mode::Ended:
            return GrabStatus::EndOfStream;
        case Mode::Frames:
            break;
        }
        frame.bgr = cv::Mat(48, 64, CV_8UC3);
        m_rng.fill(frame.bgr, cv::RNG::UNIFORM, 0, 255);
        frame.timestamp = steadyNow();
        return GrabStatus::Ok;
    }
    [[nodiscard]] bool isDevicePaced() const override { return false; }
    [[nodiscard]] double frameRate() const override { return 100.0; }
    [[nodiscard]] QString description() const override { return QStringLiteral("scripted camera"); }

private:
    bool m_open = false;
    cv::RNG m_rng{1};
};

bool sawState(const QSignalSpy &spy, CaptureWorker::State state, int from = 0)
{
    for (qsizetype i = from; i < spy.size(); ++i)
        if (spy.at(i).at(0).value<CaptureWorker::State>() == state)
            return true;
    return false;
}

} // namespace

class TestCaptureWorker : public QObject
{
    Q_OBJECT

private slots:
    void frames_areStampedWithSequenceTimesAndConveyorPosition()
    {
        auto source = std::make_unique<ScriptedCamera>();
        CaptureSettings s;
        s.exposure = 0.01;
        s.transferDelay = 0.003;
        CaptureWorker worker(std::move(source), s);
        worker.setConveyorClock([](double t) { return 2000.0 * t; }); // 2000 counts/s
        QSignalSpy frames(&worker, &CaptureWorker::frameReady);
        worker.start();
        QTRY_VERIFY_WITH_TIMEOUT(frames.size() >= 5, 3000);
        worker.stop();
        const std::optional<Frame> f = worker.frames().latest();
        QVERIFY(f);
        QVERIFY(f->sequence >= 5);
        QVERIFY(std::abs(f->exposureMid - (f->timestamp - 0.003 - 0.005)) < 1e-9);
        QVERIFY(std::abs(f->conveyorPosition - 2000.0 * f->exposureMid) < 1e-6);
        QVERIFY(!worker.frames().newerThan(f->sequence));
        QCOMPARE(frames.at(0).at(0).toULongLong(), 1ull);
        QCOMPARE(worker.statistics().published, f->sequence);
    }

    void cameraThatDisappears_isReportedLost_andCaptureResumesWhenItReturns()
    {
        auto owned = std::make_unique<ScriptedCamera>();
        ScriptedCamera *camera = owned.get();
        CaptureSettings s;
        s.retryInterval = 0.05;
        CaptureWorker worker(std::move(owned), s);
        QSignalSpy states(&worker, &CaptureWorker::stateChanged);
        worker.start();
        QTRY_COMPARE_WITH_TIMEOUT(worker.state(), CaptureWorker::State::Running, 3000);
        const std::uint64_t before = worker.frames().latestSequence();

        camera->mode = ScriptedCamera::Mode::Unplugged;
        QTRY_COMPARE_WITH_TIMEOUT(worker.state(), CaptureWorker::State::Lost, 3000);
        QVERIFY(worker.stateMessage().contains(QStringLiteral("unplugged")));
        QTest::qWait(150); // several failed re-opens
        const std::uint64_t during = worker.frames().latestSequence();

        const qsizetype mark = states.size();
        camera->mode = ScriptedCamera::Mode::Frames;
        QTRY_COMPARE_WITH_TIMEOUT(worker.state(), CaptureWorker::State::Running, 3000);
        QTRY_VERIFY_WITH_TIMEOUT(worker.frames().latestSequence() > during + 3, 3000);
        QVERIFY(worker.stateMessage().contains(QStringLiteral("resumed")));
        QVERIFY(sawState(states, CaptureWorker::State::Running, int(mark)));
        QVERIFY(during >= before);
        QCOMPARE(worker.statistics().reconnects, std::uint64_t(1));
        QVERIFY(camera->opens.load() == 2);
        worker.stop();
    }

    void identicalFrames_areReportedFrozen_andNotPublished()
    {
        RenderedCameraSettings rs;
        rs.camera = CameraModel::rigDefault({160, 120});
        rs.fps = 100;
        auto owned = std::make_unique<RenderedCamera>(rs, [](double) { return RenderScene{}; });
        RenderedCamera *camera = owned.get();
        CaptureSettings s;
        s.freezeFrames = 5;
        s.stallPeriods = 1000; // only the identical-frame rule here
        CaptureWorker worker(std::move(owned), s);
        QSignalSpy problems(&worker, &CaptureWorker::stateChanged);
        worker.start();
        QTRY_COMPARE_WITH_TIMEOUT(worker.state(), CaptureWorker::State::Running, 3000);
        camera->setFault(RenderedCamera::Fault::Frozen);
        QTRY_COMPARE_WITH_TIMEOUT(worker.state(), CaptureWorker::State::Frozen, 3000);
        QVERIFY(worker.stateMessage().contains(QStringLiteral("identical frames")));
        const std::uint64_t frozenAt = worker.frames().latestSequence();
        QTest::qWait(100);
        QCOMPARE(worker.frames().latestSequence(), frozenAt);
        QVERIFY(worker.statistics().repeated >= 4);
        camera->setFault(RenderedCamera::Fault::None);
        QTRY_COMPARE_WITH_TIMEOUT(worker.state(), CaptureWorker::State::Running, 3000);
        QVERIFY(worker.stateMessage().contains(QStringLiteral("resumed")));
        QTRY_VERIFY_WITH_TIMEOUT(worker.frames().latestSequence() > frozenAt, 3000);
        worker.stop();
    }

    void noNewFrames_areReportedFrozen()
    {
        auto owned = std::make_unique<ScriptedCamera>();
        ScriptedCamera *camera = owned.get();
        CaptureSettings s;
        s.stallPeriods = 10; // 100 ms at 100 fps
        CaptureWorker worker(std::move(owned), s);
        worker.start();
        QTRY_COMPARE_WITH_TIMEOUT(worker.state(), CaptureWorker::State::Running, 3000);
        camera->mode = ScriptedCamera::Mode::Silent;
        QTRY_COMPARE_WITH_TIMEOUT(worker.state(), CaptureWorker::State::Frozen, 3000);
        QVERIFY(worker.stateMessage().contains(QStringLiteral("no new frame")));
        camera->mode = ScriptedCamera::Mode::Frames;
        QTRY_COMPARE_WITH_TIMEOUT(worker.state(), CaptureWorker::State::Running, 3000);
        worker.stop();
    }

    void endOfRecording_isReported()
    {
        auto owned = std::make_unique<ScriptedCamera>();
        owned->mode = ScriptedCamera::Mode::Ended;
        CaptureWorker worker(std::move(owned), CaptureSettings{});
        worker.start();
        QTRY_COMPARE_WITH_TIMEOUT(worker.state(), CaptureWorker::State::Ended, 3000);
        worker.stop();
        QCOMPARE(worker.state(), CaptureWorker::State::Stopped);
    }

    void stop_isBoundedEvenWhileRetrying()
    {
        auto owned = std::make_unique<ScriptedCamera>();
        owned->mode = ScriptedCamera::Mode::Unplugged;
        CaptureSettings s;
        s.retryInterval = 5.0;
        CaptureWorker worker(std::move(owned), s);
        worker.start();
        QTRY_COMPARE_WITH_TIMEOUT(worker.state(), CaptureWorker::State::Lost, 3000);
        QElapsedTimer timer;
        timer.start();
        worker.stop();
        QVERIFY(timer.elapsed() < 1000);
    }
};

QTEST_GUILESS_MAIN(TestCaptureWorker)
#include "test_capture_worker.moc"
