#pragma once
/// Runs one CameraSource in its own thread: grabs at the configured rate, stamps each frame with its
/// sequence number, capture time, mid-exposure time and the conveyor position latched at mid-exposure,
/// and publishes it to a LatestFrameBuffer. Watches the camera:
/// - Lost: grab reports the device gone, or open fails → retried every `retryInterval` until it returns;
/// - Frozen: `freezeFrames` byte-identical frames in a row (a hung driver re-delivering its buffer), or no
///   new frame for `stallPeriods` frame periods; frozen frames are not published (their content is stale);
/// - Running again as soon as a new, different frame arrives ("resumed").
/// State changes and transient problems are signalled (queued to receivers in other threads); the
/// consumer pulls frames from frames() when frameReady() arrives, at its own pace.
///
/// Shutdown is bounded by one grab: a source that blocks in grab() (a V4L2 camera) returns within its
/// driver timeout, files and the rendered camera return at once.

#include "core/vision/camera_source.h"
#include "core/vision/latest_frame_buffer.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

namespace deltapick::vision {

struct CaptureSettings
{
    double frameRate = 0.0;      ///< [1/s] pace for sources that do not block; 0 = the source's own rate
    int freezeFrames = 10;       ///< this many identical frames in a row mean frozen (noise makes real ones differ)
    double stallPeriods = 5.0;   ///< no new frame for this many frame periods means frozen
    double retryInterval = 0.5;  ///< [s] between attempts to reopen a lost camera
    double exposure = 0.004;     ///< [s] exposure time, to find mid-exposure from the delivery time
    double transferDelay = 0.0;  ///< [s] known delay from end of exposure to delivery (readout + USB)
    /// Latch every frame with the conveyor clock, even when the source reports a position itself: the
    /// cell then places frames on the belt with the very clock it plans the robot's motions with.
    bool alwaysUseClock = false;
};

/// Encoder position [counts] at a steady-clock time [s] (interpolated by the conveyor driver).
using ConveyorClock = std::function<double(double time)>;

struct CaptureStatistics
{
    std::uint64_t published = 0;   ///< frames handed to consumers
    std::uint64_t repeated = 0;    ///< identical frames dropped
    std::uint64_t badFrames = 0;   ///< unusable frames dropped
    std::uint64_t reconnects = 0;  ///< successful re-opens after a loss
};

class CaptureWorker : public QObject
{
    Q_OBJECT

public:
    enum class State { Stopped, Opening, Running, Frozen, Lost, Ended };
    Q_ENUM(State)

    CaptureWorker(std::unique_ptr<CameraSource> source, CaptureSettings settings, QObject *parent = nullptr);
    ~CaptureWorker() override;

    /// Call before start(); without a clock frames carry the source's own position (or NaN).
    void setConveyorClock(ConveyorClock clock);

    void start();
    void stop();
    [[nodiscard]] bool isRunning() const { return m_thread.joinable(); }

    [[nodiscard]] State state() const;
    [[nodiscard]] QString stateMessage() const;
    [[nodiscard]] CaptureStatistics statistics() const;
    [[nodiscard]] const LatestFrameBuffer &frames() const { return m_frames; }
    [[nodiscard]] QString sourceDescription() const;

    [[nodiscard]] static const char *stateName(State state);

signals:
    void frameReady(quint64 sequence);
    /// The state changed (a failed retry of a lost camera is not a change: it stays Lost).
    void stateChanged(deltapick::vision::CaptureWorker::State state, const QString &message);
    /// A transient problem that does not change the state (one bad frame).
    void problem(const QString &message);

private:
    void run();
    void watchdog();
    void setState(State state, const QString &message);
    [[nodiscard]] bool sleepFor(double seconds);  ///< false when stop() was requested meanwhile
    [[nodiscard]] double period() const;
    void updatePeriod();
    void publish(Frame frame);

    std::unique_ptr<CameraSource> m_source;
    const CaptureSettings m_settings;
    ConveyorClock m_clock;
    LatestFrameBuffer m_frames;

    std::thread m_thread;
    std::thread m_watchdog;
    std::atomic<bool> m_stopRequested{false};
    std::mutex m_wakeMutex;
    std::condition_variable m_wake;

    mutable std::mutex m_stateMutex;
    State m_state = State::Stopped;
    QString m_message;
    QString m_description;
    CaptureStatistics m_stats;
    std::atomic<double> m_lastNewFrame{0.0};
    std::atomic<double> m_period{1.0 / 30.0};
    cv::Mat m_previous;
    int m_identical = 0;
    std::uint64_t m_sequence = 0;
};

} // namespace deltapick::vision
