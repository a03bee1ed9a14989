#pragma once
/// Runs a MotionController in its own QThread and gives other threads (the GUI, the cell) a
/// thread-safe way to talk to it: every call is queued into the controller's thread, every signal
/// arrives queued in the caller's. The controller is created in QThread::started and destroyed in
/// the worker thread before it ends (drives at zero and disabled); stop() is bounded, never
/// QThread::terminate().

#include "core/control/motion_controller.h"
#include "core/platform/thread_scheduling.h"

#include <QThread>

#include <atomic>
#include <memory>

namespace deltapick::control {

class MotionThread : public QObject
{
    Q_OBJECT

public:
    explicit MotionThread(const MotionConfig &config, QObject *parent = nullptr);
    ~MotionThread() override;

    /// Starts the worker thread, which asks for SCHED_FIFO at MotionConfig::realTimePriority (granted
    /// where the user's RLIMIT_RTPRIO allows it, see scheduling()). The first start installs the crash
    /// handler that writes zero speed to every open RTU bus.
    void start();
    /// Zero speed, disable, close, join; waits at most timeoutMs.
    void stop(int timeoutMs = 2000);

    [[nodiscard]] std::shared_ptr<TelemetryBuffer> telemetry() const { return m_telemetry; }
    /// The controller object: connect to its signals (queued); call it only through invoke().
    [[nodiscard]] MotionController *controller() const { return m_controller.load(); }
    /// The worker thread's scheduling as the kernel reported it after the request (valid after start()).
    [[nodiscard]] platform::SchedulingResult scheduling() const { return m_scheduling; }

    /// Queues `fn(controller)` into the controller's thread.
    template<typename Fn>
    void invoke(Fn &&fn)
    {
        if (MotionController *c = m_controller.load())
            QMetaObject::invokeMethod(c, [c, f = std::forward<Fn>(fn)]() mutable { f(*c); }, Qt::QueuedConnection);
    }

signals:
    /// Emitted (in the worker thread) once the controller exists; connect to it before start().
    void controllerReady(deltapick::control::MotionController *controller);

private:
    MotionConfig m_config;
    std::shared_ptr<TelemetryBuffer> m_telemetry;
    QThread m_thread;
    platform::SchedulingResult m_scheduling; ///< written in the worker before m_controller, read after start()
    std::atomic<MotionController *> m_controller{nullptr};
};

} // namespace deltapick::control
