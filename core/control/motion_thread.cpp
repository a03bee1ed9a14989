#include "core/control/motion_thread.h"

#include "core/control/emergency_frames.h"

#include <QEventLoop>
#include <QLoggingCategory>
#include <QTimer>

Q_DECLARE_LOGGING_CATEGORY(lcMotion)

namespace deltapick::control {

MotionThread::MotionThread(const MotionConfig &config, QObject *parent)
    : QObject(parent)
    , m_config(config)
    , m_telemetry(std::make_shared<TelemetryBuffer>())
{
    m_thread.setObjectName(QStringLiteral("motion"));
    connect(&m_thread, &QThread::started, &m_thread, [this] {
        // QThread's priorities do nothing for a normal Linux thread: ask for SCHED_FIFO (thread_scheduling.h).
        m_scheduling = platform::requestRealTimeScheduling(m_config.realTimePriority);
        if (m_scheduling.realTime || m_config.realTimePriority == 0)
            qCInfo(lcMotion, "motion thread: %s", m_scheduling.description.c_str());
        else
            qCWarning(lcMotion, "motion thread: %s", m_scheduling.description.c_str());
        // Created here, so it and its buses and timers live in the worker thread.
        auto *controller = new MotionController(m_config, m_telemetry);
        m_controller.store(controller);
        emit controllerReady(controller);
    }, Qt::DirectConnection);
}

MotionThread::~MotionThread()
{
    stop();
}

void MotionThread::start()
{
    if (m_thread.isRunning())
        return;
    // A process that drives motors stops them if it crashes (emergency_frames.h). Sanitizer builds
    // keep their own handlers, which report the crash.
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
    static const bool crashHandlerInstalled = installCrashHandler();
    Q_UNUSED(crashHandlerInstalled);
#endif
    m_thread.start();
    // Wait until the controller exists so callers can invoke() at once.
    while (!m_controller.load() && m_thread.isRunning())
        QThread::msleep(1);
}

void MotionThread::stop(int timeoutMs)
{
    if (!m_thread.isRunning())
        return;
    MotionController *c = m_controller.load();
    if (c) {
        QMetaObject::invokeMethod(c, [c, timeoutMs] {
            c->shutdown(std::max(100, timeoutMs / 2));
            delete c;
        }, Qt::BlockingQueuedConnection);
    }
    m_controller.store(nullptr);
    m_thread.quit();
    m_thread.wait(QDeadlineTimer(timeoutMs));
}

} // namespace deltapick::control
